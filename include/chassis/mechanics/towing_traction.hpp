#pragma once
/// @file
/// Traction limits of a car towing a trailer (book sections 1.5.3-1.5.4): the friction demand of the car's
/// driven axle(s), the greatest acceleration before wheelspin and the steepest grade the combination can
/// start on. The trailer adds its mass, resistances and drawbar pull to the force the car's tyres must give,
/// and moves load between the car's axles through the coupling, which is why a trailer can change which drive
/// layout is best (the book's point in section 1.5.3). Same model as drive_traction.hpp, with
/// SolveTowingLoads for the loads.

#include "chassis/mechanics/drive_traction.hpp"
#include "chassis/mechanics/resistance.hpp"
#include "chassis/mechanics/trailer.hpp"
#include "chassis/mechanics/vehicle.hpp"

namespace chassis::mechanics {

/// Friction demand of the car's driven axle(s) at acceleration a (m/s^2, |a| <= 30) and road speed (m/s).
/// @throws chassis::InputError when a parameter is out of range
FrictionDemand TowingFrictionDemand(const Vehicle& car, const Trailer& trailer, const DriveDistribution& d,
                                    double acceleration, double speed, const RoadConditions& road = {});

/// Greatest acceleration of the combination before the car's driven tyres slip (or its front lifts).
/// @param friction  mu in (0, 2]
/// @throws chassis::InputError when a parameter is out of range
TractionCapability TowingMaxAcceleration(const Vehicle& car, const Trailer& trailer,
                                         const DriveDistribution& d, double friction, double speed = 0.0,
                                         const RoadConditions& road = {});

/// Steepest grade the combination can start on (a -> 0, v = 0, starting resistances).
/// @throws chassis::InputError when mu is out of range
StartGrade TowingMaxStartGrade(const Vehicle& car, const Trailer& trailer, const DriveDistribution& d,
                               double friction);

}  // namespace chassis::mechanics
