#pragma once
/// @file
/// Damper characteristics (book Sect. 3.5): force against the damper's velocity, positive in bump
/// (compression), the force resisting the motion (same sign as the velocity):
///   linear       F = c v                                 (c_b in bump, c_r in rebound)
///   bilinear     F = c_low v for |v| <= v_k, then F = c_low v_k + c_high (|v| - v_k), signed (blow-off
///   valve) digressive   F = F_k (|v| / v_k)^e, signed, e in (0, 1] (a valve that opens progressively) table
///   F from measured points (v, F), linear in between
/// The damping of a corner refers the damper to the wheel through its motion ratio, c_w = c MR^2, and
/// compares it with the critical damping of the sprung corner mass m on the ride rate k: zeta = c_w / (2
/// sqrt(k m)). Semi-active "skyhook" control (book Sect. 3.5.2; Karnopp, Crosby & Harwood, 1974): the damper
/// follows the force -c_sky v_body of a damper hung from the sky when it can (a damper between body and wheel
/// can only push against their relative velocity: when v_body (v_body - v_wheel) > 0) and falls back to its
/// least setting otherwise.

#include <optional>
#include <vector>

#include "chassis/core/interpolation.hpp"

namespace chassis::suspension {

enum class DamperType { kLinear, kBilinear, kDigressive, kTable };

struct Damper {
  DamperType type = DamperType::kLinear;
  // Bump (compression, v > 0) and rebound (v < 0) are set separately; rebound is usually 2-4 times stiffer.
  double bump_coefficient = 0.0;     ///< c_b (linear) or c_low in bump (bilinear), N s/m, (0, 1e6]
  double rebound_coefficient = 0.0;  ///< c_r or c_low in rebound, N s/m, (0, 1e6]
  double bump_high = 0.0;            ///< c_high in bump (bilinear), N s/m, [0, 1e6]
  double rebound_high = 0.0;         ///< c_high in rebound (bilinear), N s/m, [0, 1e6]
  double knee_velocity = 0.1;        ///< v_k in m/s (bilinear, digressive), (0, 5]
  double bump_knee_force = 0.0;      ///< F_k in bump (digressive), N, (0, 1e5]
  double rebound_knee_force = 0.0;   ///< F_k in rebound (digressive), N, (0, 1e5]
  double exponent = 0.6;             ///< e (digressive), (0, 1]
  LinearTable table;                 ///< v in m/s -> F in N (table), increasing v, F(0) = 0
};

/// Damper force in N at velocity v (m/s, compression positive).
/// @throws chassis::InputError when the damper's parameters are outside their ranges or v is not finite
double DamperForce(const Damper& d, double velocity);

/// Mean of the bump and rebound coefficients at low speed (the slope through the origin), N s/m.
/// @throws chassis::InputError as DamperForce
double LowSpeedCoefficient(const Damper& d);

/// zeta = c MR^2 / (2 sqrt(k m)).
/// @param coefficient  c at the damper, N s/m, > 0;  @param motion_ratio  MR, (0, 3];
/// @param rate  k the ride rate at the wheel, N/m, > 0;  @param mass  m of the sprung corner, kg, > 0
/// @throws chassis::InputError when a parameter is outside its range
double CornerDampingRatio(double coefficient, double motion_ratio, double rate, double mass);

/// Skyhook force in N on the body (up positive; the wheel gets the reaction): -c_sky v_body when
/// v_body (v_body - v_wheel) > 0, else -c_min (v_body - v_wheel); velocities up positive.
/// @param sky  c_sky in N s/m, >= 0;  @param minimum  c_min in N s/m, >= 0
/// @throws chassis::InputError for negative coefficients
double SkyhookForce(double sky, double minimum, double body_velocity, double wheel_velocity);

}  // namespace chassis::suspension
