#include "chassis/mechanics/towing_traction.hpp"

#include "chassis/mechanics/towing.hpp"
#include "traction_solver.hpp"

namespace chassis::mechanics {
namespace detail {

DriveModel TowingDriveModel(const Vehicle& car, const Trailer& trailer, double speed,
                            const RoadConditions& road, double friction) {
  return [&car, &trailer, speed, road, friction](double acceleration, double grade) {
    TowingCase c;
    c.acceleration = acceleration;
    c.speed = speed;
    c.road = road;
    c.road.grade = grade;
    c.friction = friction;
    const TowingLoads l = SolveTowingLoads(car, trailer, c);
    return DriveState{l.front, l.rear, l.ground_force};
  };
}

}  // namespace detail

FrictionDemand TowingFrictionDemand(const Vehicle& car, const Trailer& trailer, const DriveDistribution& d,
                                    double acceleration, double speed, const RoadConditions& road) {
  detail::CheckDistribution(d);
  return detail::DemandOf(detail::TowingDriveModel(car, trailer, speed, road, 0.0)(acceleration, road.grade),
                          d);
}

TractionCapability TowingMaxAcceleration(const Vehicle& car, const Trailer& trailer,
                                         const DriveDistribution& d, double friction, double speed,
                                         const RoadConditions& road) {
  detail::CheckFriction(friction);
  detail::CheckDistribution(d);
  return detail::SolveMaxAcceleration(detail::TowingDriveModel(car, trailer, speed, road, friction), d,
                                      friction, road.grade);
}

StartGrade TowingMaxStartGrade(const Vehicle& car, const Trailer& trailer, const DriveDistribution& d,
                               double friction) {
  detail::CheckFriction(friction);
  detail::CheckDistribution(d);
  return detail::SolveMaxStartGrade(detail::TowingDriveModel(car, trailer, 0.0, {}, friction), d, friction);
}

}  // namespace chassis::mechanics
