#pragma once
/// @file
/// Steering box with a Pitman arm (book section 2.4.3), and the replacement of a box by a rack and pinion
/// (the worked example of book section 2.7.3).
///
/// The Pitman arm of length r_p swinging phi either side of centre moves its ball joint L = 2 r_p sin(phi)
/// from lock to lock. Equal work at the wheels gives, for a box (efficiency eta_b, N_b steering-wheel turns)
/// replaced by a rack (eta_r, N_r turns) with the same travel,
///   T_rack = T_box (eta_b N_b) / (eta_r N_r),
/// and the rack gives the box's torque when N_r = N_b eta_b / eta_r, which sets the pinion PCD = L / (pi N_r)
/// and, for a given number of teeth, the module m = PCD / z, rounded to a standard module (ISO 54 series I).

#include <vector>

#include "chassis/core/explain.hpp"

namespace chassis::steering {

/// Travel L = 2 r_p sin(phi) of the Pitman arm's ball joint lock to lock, in m.
/// @param arm_length r_p in m, > 0; @param half_sweep phi in rad, (0, pi/2)
double PitmanTravel(double arm_length, double half_sweep);

/// Steering-wheel torque T_SW = M_SB / (n eta) for a moment M_SB at the box output (book section 2.7.3).
/// @param box_moment in N m; @param box_ratio n, > 0; @param efficiency eta, (0, 1]
double BoxSteeringWheelTorque(double box_moment, double box_ratio, double efficiency);

/// Feedback torque at the steering wheel of a moment M_SB at the box from the road: T_SW = M_SB eta_r / n.
double BoxFeedbackTorque(double box_moment, double box_ratio, double reverse_efficiency);

/// ISO 54 series I modules in m: 0.5, 0.6, 0.8, 1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10 mm.
const std::vector<double>& StandardModules();
/// The standard module nearest to `module` (m).
double NearestStandardModule(double module);

struct BoxToRackInput {
  double box_torque = 0.0;         ///< T_box in N m at the steering wheel with the box, > 0
  double box_efficiency = 0.0;     ///< eta_b, (0, 1]
  double box_turns = 0.0;          ///< N_b, steering-wheel turns lock to lock with the box, > 0
  double pitman_arm_length = 0.0;  ///< r_p in m, > 0
  double pitman_half_sweep = 0.0;  ///< phi in rad either side of centre, (0, pi/2)
  double rack_efficiency = 0.0;    ///< eta_r, (0, 1]
  int pinion_teeth = 0;            ///< z of the first trial pinion, [5, 40]
  double pinion_module = 0.0;      ///< m in m of the first trial pinion, > 0
};

struct BoxToRackResult {
  double travel = 0.0;  ///< L in m, the rack travel needed (equal to the Pitman arm's)
  // First analysis: the trial pinion.
  double pcd = 0.0;                ///< m
  double revolutions = 0.0;        ///< N_r
  double torque = 0.0;             ///< T_rack in N m
  double torque_change_pct = 0.0;  ///< 100 (T_rack / T_box - 1)
  // Second analysis: the pinion that keeps the box's torque, with the same number of teeth.
  double turns_for_equal_torque = 0.0;  ///< N_b eta_b / eta_r
  double pcd_for_equal_torque = 0.0;    ///< m
  double module_exact = 0.0;            ///< m
  double module_standard = 0.0;         ///< m, nearest standard module
  double pcd_standard = 0.0;            ///< m
  double revolutions_standard = 0.0;
  double torque_standard = 0.0;  ///< N m
  double torque_change_standard_pct = 0.0;
};

/// @throws chassis::InputError when a parameter is outside its range
BoxToRackResult ConvertBoxToRack(const BoxToRackInput& in, Explanation* explain = nullptr);

}  // namespace chassis::steering
