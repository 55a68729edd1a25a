#include "chassis/mechanics/drive_traction.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/mechanics/axle_loads.hpp"
#include "traction_solver.hpp"

namespace chassis::mechanics {
namespace {

void CheckState(double acceleration, double speed) {
  ParameterChecker c;
  c.InRange("acceleration", acceleration, Range::Closed(-30.0, 30.0), units::Dimension::kAcceleration,
            "m/s^2");
  c.InRange("speed", speed, Range::Closed(0.0, 150.0), units::Dimension::kSpeed, "km/h");
  c.ThrowIfAny();
}

}  // namespace

namespace detail {
DriveModel CarDriveModel(const Vehicle& v, double speed, const RoadConditions& road) {
  const double m_c = ContactPatchMass(v);
  return [&v, speed, road, m_c](double acceleration, double grade) {
    RoadConditions r = road;
    r.grade = grade;
    const AxleLoads loads = DynamicAxleLoads(v, acceleration, speed, r);
    return DriveState{loads.front, loads.rear, m_c * acceleration + TractiveResistance(v, speed, r).total};
  };
}
}  // namespace detail

std::string DriveDistribution::Name() const {
  if (ideal) return "4WD ideal";
  if (front_share >= 1.0) return "FWD";
  if (front_share <= 0.0) return "RWD";
  const long front = std::lround(front_share * 100.0);
  return "4WD " + std::to_string(front) + "/" + std::to_string(100 - front);
}

DriveDistribution DriveDistributionOf(const Vehicle& v) {
  switch (v.powertrain.drive) {
    case DriveLayout::kFrontWheelDrive:
      return DriveDistribution::FrontWheelDrive();
    case DriveLayout::kRearWheelDrive:
      return DriveDistribution::RearWheelDrive();
    case DriveLayout::kFourWheelDrive:
      return DriveDistribution::FourWheelDrive(v.powertrain.front_torque_share);
  }
  return DriveDistribution::FrontWheelDrive();
}

FrictionDemand DriveFrictionDemand(const Vehicle& v, const DriveDistribution& d, double acceleration,
                                   double speed, const RoadConditions& road) {
  CheckState(acceleration, speed);
  detail::CheckDistribution(d);
  return detail::DemandOf(detail::CarDriveModel(v, speed, road)(acceleration, road.grade), d);
}

TractionCapability MaxTractionAcceleration(const Vehicle& v, const DriveDistribution& d, double friction,
                                           double speed, const RoadConditions& road) {
  CheckState(0.0, speed);
  detail::CheckFriction(friction);
  detail::CheckDistribution(d);
  return detail::SolveMaxAcceleration(detail::CarDriveModel(v, speed, road), d, friction, road.grade);
}

StartGrade MaxStartGrade(const Vehicle& v, const DriveDistribution& d, double friction) {
  detail::CheckFriction(friction);
  detail::CheckDistribution(d);
  return detail::SolveMaxStartGrade(detail::CarDriveModel(v, 0.0, {}), d, friction);
}

}  // namespace chassis::mechanics
