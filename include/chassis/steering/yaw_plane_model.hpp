#pragma once
/// @file
/// The linear two-degree-of-freedom (sideslip beta, yaw rate r) model of a vehicle at constant speed V with
/// front and rear steer, the dynamic form of the bicycle model (Gillespie, Fundamentals of Vehicle Dynamics,
/// section 6; Milliken & Milliken, Race Car Vehicle Dynamics, chapter 5):
///   m V (beta' + r) = F_f + F_r,   I_z r' = a F_f - b F_r,
///   F_f = C_f (delta_f - beta - a r / V),   F_r = C_r (delta_r - beta + b r / V),
/// optionally with a yaw-rate feedback to the front steer, delta_f = delta_driver - k_r r (active yaw
/// damping, book section 2.10.1), and an external yaw moment M_z (split-mu braking, book section 2.10.2).

#include <array>
#include <optional>
#include <vector>

#include "chassis/steering/bicycle_model.hpp"

namespace chassis::steering {

struct YawPlaneInput {
  double speed = 0.0;              ///< V in m/s, > 0
  double rear_steer_ratio = 0.0;   ///< k, delta_r = k delta_f (0 for front steer only)
  double yaw_rate_feedback = 0.0;  ///< k_r in s: delta_f = delta_driver - k_r r, >= 0
};

struct YawPlaneSteady {
  double yaw_rate_gain = 0.0;              ///< r / delta_driver in 1/s
  double sideslip_gain = 0.0;              ///< beta / delta_driver (rad/rad)
  double lateral_acceleration_gain = 0.0;  ///< a_y / delta_driver in (m/s^2)/rad, a_y = V r in a steady turn
};

struct YawPlaneModes {
  std::optional<double>
      natural_frequency;  ///< omega_n in rad/s when the roots are complex or the system is stable
  std::optional<double> damping_ratio;  ///< zeta
  bool stable = true;                   ///< both eigenvalues have negative real parts
};

/// Steady state per unit driver steer.
/// @throws chassis::InputError when the speed is not > 0 or the parameters are out of range
YawPlaneSteady SteadyResponse(const BicycleParameters& p, const YawPlaneInput& in);

/// Eigenvalues of the state matrix as natural frequency and damping ratio.
YawPlaneModes Modes(const BicycleParameters& p, const YawPlaneInput& in);

struct StepPoint {
  double time = 0.0;      ///< s
  double yaw_rate = 0.0;  ///< rad/s per rad of driver steer
  double sideslip = 0.0;  ///< rad per rad
};

/// Response to a unit step of driver steer from rest, integrated by 4th-order Runge-Kutta with step dt (s).
std::vector<StepPoint> StepResponse(const BicycleParameters& p, const YawPlaneInput& in, double duration,
                                    double dt = 0.002, int every = 10);

/// Front steer (rad) and sideslip that hold a straight line (r = 0) against an external yaw moment M_z (N m,
/// +left): delta_f = -(M_z / L)(1 / C_f + 1 / C_r), beta = -M_z / (L C_r) (from the two steady equations with
/// r = 0).
std::array<double, 2> StraightLineCounterSteer(const BicycleParameters& p, double yaw_moment);

}  // namespace chassis::steering
