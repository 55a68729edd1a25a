#pragma once
/// @file
/// Traction limits of rear-, front- and four-wheel drive (book section 1.5.3): the friction the driven
/// axle(s) must find to accelerate at a on a grade, the greatest acceleration before wheelspin, and the
/// steepest grade the vehicle can start on, at a friction coefficient mu. The same functions for a car towing
/// a trailer are in towing_traction.hpp.
///
/// Model: the tyres' total longitudinal force is F = m_c a + TR (m_c = ContactPatchMass, TR of book Eq. 1.7),
/// the axle loads are those of DynamicAxleLoads (book Eqs. 1.29, 1.31 with the grade), and the driven axles
/// share F as the drive distribution says. Friction demand (book Eqs. 1.32-1.33):
///   RWD  mu_r = F / N_2 = F L / (m g a cos + (m g sin + m a) h + D h_a)
///   FWD  mu_f = F / N_1 = F L / (m g b cos - (m g sin + m a) h - D h_a)
///   4WD with front share s: mu_f = s F / N_1, mu_r = (1 - s) F / N_2
///   4WD ideal (share following the axle loads): mu = F / (N_1 + N_2) at both axles (book section 1.5.3.3).

#include <string>

#include "chassis/mechanics/resistance.hpp"
#include "chassis/mechanics/vehicle.hpp"

namespace chassis::mechanics {

/// How the drive force is shared between the axles.
struct DriveDistribution {
  double front_share = 1.0;  ///< s, share of the drive force at the front axle, [0, 1]
  bool ideal = false;        ///< 4WD whose share follows the axle loads (both at the same friction demand)

  static DriveDistribution FrontWheelDrive() { return {1.0, false}; }
  static DriveDistribution RearWheelDrive() { return {0.0, false}; }
  static DriveDistribution FourWheelDrive(double front_share) { return {front_share, false}; }
  static DriveDistribution IdealFourWheelDrive() { return {0.5, true}; }
  /// "FWD", "RWD", "4WD 40/60" (front/rear per cent) or "4WD ideal".
  std::string Name() const;
};

/// The vehicle's own distribution: its drive layout and, for 4WD, its front_torque_share.
DriveDistribution DriveDistributionOf(const Vehicle& v);

/// Friction demand of each axle in one state; an undriven axle has 0.
struct FrictionDemand {
  double front = 0.0;        ///< mu_f = F_f / N_1 (+inf when a driven axle carries no load)
  double rear = 0.0;         ///< mu_r = F_r / N_2
  double drive_force = 0.0;  ///< F in N
  double front_force = 0.0;  ///< F_f in N
  double rear_force = 0.0;   ///< F_r in N
  double front_load = 0.0;   ///< N_1 in N
  double rear_load = 0.0;    ///< N_2 in N
  double Max() const { return front > rear ? front : rear; }
};

/// Friction demand of the driven axle(s) at acceleration a on the road's grade.
/// @param acceleration  a in m/s^2, |a| <= 30
/// @param speed         m/s, >= 0 (drag and lift; at 0 the starting resistance applies)
/// @throws chassis::InputError when a parameter is out of range
FrictionDemand DriveFrictionDemand(const Vehicle& v, const DriveDistribution& d, double acceleration,
                                   double speed, const RoadConditions& road = {});

/// The traction limit of one distribution.
struct TractionCapability {
  double max_acceleration =
      0.0;                 ///< m/s^2 before wheelspin or front lift; negative: the grade cannot be held
  std::string limited_by;  ///< "front" or "rear" axle slip, "both" (ideal 4WD), or "front lift" (wheelie)
  FrictionDemand demand;   ///< at the limit
};

/// Greatest acceleration before the driven tyres slip: the largest a with every driven axle's demand <= mu,
/// and the front axle not lifting (N_1 >= 0). Each axle's limit s_i F(a) = mu N_i(a) is linear in a and
/// solved in closed form; it agrees with DriveTractionLimit (a test checks it).
/// @param friction  mu in (0, 2]
/// @throws chassis::InputError when a parameter is out of range
TractionCapability MaxTractionAcceleration(const Vehicle& v, const DriveDistribution& d, double friction,
                                           double speed = 0.0, const RoadConditions& road = {});

/// The steepest grade the vehicle can start on (a -> 0, v = 0, starting resistance C_Rs).
struct StartGrade {
  double grade = 0.0;      ///< theta in rad; negative when it cannot start even on the level
  std::string limited_by;  ///< "front", "rear", "both" or "front lift" (tipping backwards)
};

/// Steepest start grade from the driven axles' friction limit. Closed forms on which the tests rely:
///   RWD  tan(theta) = (mu a / L - C_Rs) / (1 - mu h / L)
///   FWD  tan(theta) = (mu b / L - C_Rs) / (1 + mu h / L)
///   4WD ideal  tan(theta) = mu - C_Rs
/// (here solved numerically on the same model that gives the friction demand, so that a trailer fits in).
/// @param friction  mu in (0, 2]
/// @throws chassis::InputError when mu is out of range
StartGrade MaxStartGrade(const Vehicle& v, const DriveDistribution& d, double friction);

}  // namespace chassis::mechanics
