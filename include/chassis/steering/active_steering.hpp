#pragma once
/// @file
/// Steering assistance with active torque (book section 2.10), as simple steady-state models on the linear
/// two-degree-of-freedom vehicle (yaw_plane_model.hpp):
///  - active yaw damping (2.10.1): the assist motor steers against the yaw rate, delta_f = delta_driver - k_r
///  r,
///    which lowers the steady yaw gain to G / (1 + k_r G) and raises the damping of the yaw mode;
///  - active torque input (2.10.2): on split-mu braking (left wheels on mu_high) the brake forces give a yaw
///  moment
///    M_z = (mu_high - mu_low) (m g / 2) (t / 2) towards the high side (each side braking at its friction
///    limit, the loads equal left and right); holding a straight line needs the counter-steer delta_f = -(M_z
///    / L)(1 / C_f + 1 / C_r), and the steering must resist the brake forces' moments about the kingpins
///    (scrub radius d) and the aligning moment of the front side force: the torque the assist must add at the
///    steering wheel so the driver need not.

#include <optional>
#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/steering/bicycle_model.hpp"
#include "chassis/steering/steering_layout.hpp"
#include "chassis/steering/yaw_plane_model.hpp"

namespace chassis::steering {

struct YawDampingPoint {
  double speed = 0.0;                                         ///< m/s
  double yaw_gain_passive = 0.0, yaw_gain_active = 0.0;       ///< 1/s
  std::optional<double> damping_passive, damping_active;      ///< zeta
  std::optional<double> frequency_passive, frequency_active;  ///< rad/s
};

struct ActiveSteeringOptions {
  double yaw_rate_feedback = 0.05;     ///< k_r in s (rad of front steer per rad/s of yaw rate), >= 0
  double max_speed = 160.0 / 3.6;      ///< m/s, > 5 km/h
  int points = 16;                     ///< [2, 10000]
  double mu_high = 0.9;                ///< split-mu case, (0, 2]
  double mu_low = 0.2;                 ///< [0, mu_high]
  double split_mu_speed = 80.0 / 3.6;  ///< m/s, > 0 (the speed does not enter the steady straight line)
};

struct SplitMuResult {
  double mu_high = 0.0, mu_low = 0.0;
  double deceleration = 0.0;            ///< m/s^2, (mu_high + mu_low) g / 2
  double yaw_moment = 0.0;              ///< M_z in N m, towards the high side (left, positive)
  double counter_steer = 0.0;           ///< delta_f in rad (negative: to the right, the low side)
  double counter_steering_wheel = 0.0;  ///< rad at the steering wheel (on-centre ratio)
  double sideslip = 0.0;                ///< rad
  double kingpin_moment_left = 0.0, kingpin_moment_right = 0.0;  ///< N m, positive anticlockwise
  double steering_wheel_torque =
      0.0;  ///< N m the steering must supply to hold delta_f (positive: to the left)
};

struct ActiveSteeringResult {
  double yaw_rate_feedback = 0.0;
  std::vector<YawDampingPoint> yaw_damping;
  std::optional<SplitMuResult> split_mu;
};

/// @throws chassis::InputError when an option is out of range
ActiveSteeringResult AnalyseActiveSteering(const SteeringLayout& layout, const BicycleParameters& p,
                                           const ActiveSteeringOptions& o = {},
                                           Explanation* explain = nullptr);

}  // namespace chassis::steering
