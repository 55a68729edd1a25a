#pragma once
/// @file
/// A vehicle parked on a slope with its parking brake on one axle (book section 1.5.1): the braked axle's
/// contact force must equal the downhill weight component m g sin(theta), and its tyres can give at most mu
/// times that axle's load, which itself depends on the slope.

#include "chassis/core/explain.hpp"
#include "chassis/mechanics/vehicle.hpp"

namespace chassis::mechanics {

/// Steepest slopes a parking brake holds, as angles in rad (tan is the grade), by the closed forms of the
/// static axle loads N_1 = m g (b cos - h sin) / L and N_2 = m g (a cos + h sin) / L (front uphill):
///   rear brake,  facing uphill:   tan(theta) = mu a / (L - mu h)     facing downhill: mu a / (L + mu h)
///   front brake, facing uphill:   tan(theta) = mu b / (L + mu h)     facing downhill: mu b / (L - mu h)
/// and never steeper than the slope that tips the vehicle over its lower axle, tan(theta) = b / h (front
/// uphill) or a / h (rear uphill).
struct ParkingBrakeSlopes {
  double facing_uphill = 0.0;         ///< rad, front of the vehicle uphill
  double facing_downhill = 0.0;       ///< rad, front downhill
  bool uphill_tip_limited = false;    ///< the tipping slope, not friction, limits facing uphill
  bool downhill_tip_limited = false;  ///< the same facing downhill
};

/// @param axle      the braked axle
/// @param friction  mu, (0, 2]
/// @throws chassis::InputError when mu is out of range
ParkingBrakeSlopes SteepestParkingSlopes(const Vehicle& v, ParkingBrakeAxle axle, double friction);

/// The parking-brake case on one slope.
struct ParkingBrakeResult {
  ParkingBrakeAxle axle = ParkingBrakeAxle::kRear;  ///< the axle that holds the vehicle
  double grade = 0.0;                               ///< theta in rad, positive with the front uphill
  double front_load = 0.0;                          ///< N_1 in N (book Eq. 1.13 with D = 0)
  double rear_load = 0.0;                           ///< N_2 in N (Eq. 1.14)
  double brake_force = 0.0;      ///< |m g sin(theta)| in N at the braked axle's contact patches
  double friction_demand = 0.0;  ///< brake_force / braked axle load; +inf when that axle carries nothing
  bool holds = false;            ///< friction_demand <= mu and neither axle has lifted
  ParkingBrakeSlopes steepest;   ///< the steepest slopes this brake holds at mu
};

/// Parking-brake case: static loads on the slope, the force the braked axle must hold, its friction demand
/// against mu, and the steepest slopes held facing up and down.
/// @param grade     theta in rad, positive with the front uphill, |theta| < pi/2
/// @param friction  mu, (0, 2]
/// @param axle      the braked axle; when absent, the vehicle's [brakes] parking_brake_axle, else the rear
/// @throws chassis::InputError when a parameter is out of range
ParkingBrakeResult ParkingBrakeHold(const Vehicle& v, double grade, double friction,
                                    std::optional<ParkingBrakeAxle> axle = std::nullopt,
                                    Explanation* explain = nullptr);

/// "front" or "rear".
const char* ParkingBrakeAxleName(ParkingBrakeAxle axle);

}  // namespace chassis::mechanics
