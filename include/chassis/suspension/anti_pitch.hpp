#pragma once
/// @file
/// Anti-dive and anti-squat geometry (book Sect. 3.11) from the side-view motion of the wheels, and the pitch
/// of the body under braking and acceleration. In side view a wheel carrier turns about its side-view instant
/// centre; the slope of its path dx/dz (forward per unit bump) at the point where the longitudinal force is
/// reacted sets the share of the load transfer that the linkage carries instead of the springs:
///   the contact patch, for brakes on the upright (outboard) and for a beam axle's drive (its housing reacts
///   the torque); the wheel centre, for brakes or a differential on the body (inboard; the torque goes to the
///   body).
/// With tan(theta) the path slope taken positive in the anti sense (front wheel forward in bump, rear wheel
/// rearward), the wheelbase L, the CG height h, the front brake share beta and the front drive share xi
/// (Milliken & Milliken, RCVD, Sect. 17.4; Dixon, Suspension Geometry and Computation, ch. 7):
///   anti-dive (front, braking)        AD = beta tan(theta_f) L / h
///   anti-lift (rear, braking)         AL_r = (1 - beta) tan(theta_r) L / h
///   anti-squat (rear, driving)        AS = (1 - xi) tan(theta_r) L / h
///   anti-lift (front, driving)        AL_f = xi tan(theta_f) L / h
/// 100 % means no pitch of that axle's springs. The pitch angle under a deceleration D (load transfer
/// dW = m D h / L): the front sinks by dW (1 - AD) / (2 k_wf) + dW / (2 k_tf), the rear rises by
/// dW (1 - AL_r) / (2 k_wr) + dW / (2 k_tr), theta = (sink + rise) / L (nose down); likewise nose up in
/// acceleration. The zero-pitch anti-dive under braking is the AD that makes this pitch angle zero, with the
/// same tyre model (the tyres of an axle with tyre_rate deflect, the others are rigid):
///   AD_0 = 1 + k_wf [ (1 - AL_r) / k_wr + 1 / k_tf + 1 / k_tr ]
/// which is 1 + (k_wf / k_wr)(1 - AL_r) with rigid tyres; then 100 % anti at both axles gives zero pitch, while
/// the tyres' own deflection (the full load transfer, which no linkage can relieve) needs AD_0 above 100 %.

#include <optional>

#include "chassis/core/explain.hpp"

namespace chassis::suspension {

/// Side-view data of one axle.
struct AxlePitchGeometry {
  double patch_path_slope = 0.0;  ///< dx/dz of the carrier's point at the contact patch (corner_geometry.hpp)
  double centre_path_slope = 0.0;   ///< dx/dz of the wheel centre
  bool inboard_brakes = false;      ///< brake torque reacted by the body
  bool beam_axle = false;           ///< drive torque reacted by the axle housing (contact-patch line)
  double wheel_rate = 0.0;          ///< k_w per wheel in N/m, > 0
  std::optional<double> tyre_rate;  ///< k_t per wheel in N/m, (0, 1e8]; absent: rigid tyre
};

struct AntiPitchInput {
  double mass = 0.0;               ///< m in kg
  double cg_height = 0.0;          ///< h in m
  double wheelbase = 0.0;          ///< L in m
  double brake_front_share = 0.0;  ///< beta in [0, 1]
  double drive_front_share = 0.0;  ///< xi in [0, 1]: 1 FWD, 0 RWD
  AxlePitchGeometry front, rear;
};

struct AntiPitchResult {
  double anti_dive = 0.0;        ///< AD, fraction (1 = 100 %)
  double anti_lift_rear = 0.0;   ///< AL_r under braking, fraction
  double anti_squat = 0.0;       ///< AS, fraction
  double anti_lift_front = 0.0;  ///< AL_f under acceleration, fraction
  double tan_front_braking = 0.0, tan_rear_braking = 0.0, tan_front_drive = 0.0, tan_rear_drive = 0.0;
  double pitch_per_braking = 0.0;       ///< rad of nose-down pitch per m/s^2 of deceleration
  double pitch_per_acceleration = 0.0;  ///< rad of nose-up pitch per m/s^2 of acceleration
  double zero_pitch_anti_dive = 0.0;    ///< AD_0, fraction: pitch_per_braking is zero at AD = AD_0
  Explanation explanation;
};

/// @throws chassis::InputError when an input is out of range
AntiPitchResult AnalyseAntiPitch(const AntiPitchInput& in);

}  // namespace chassis::suspension
