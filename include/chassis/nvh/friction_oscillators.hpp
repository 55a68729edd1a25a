#pragma once
/// @file
/// The two friction-induced vibration mechanisms of book section 5.11.3 that need no mode coupling.
///
/// Sprag-slip (Spurr 1961; book Eqs. 5.55-5.58): a strut pressed by a load L against a surface moving past it,
/// inclined at theta to the surface normal, carries the friction force F = mu L / (1 - mu tan theta) and the normal
/// force N = L / (1 - mu tan theta). As mu tan theta -> 1 the forces grow without bound: the strut "sprags" (locks)
/// until the structure's flexibility releases it, and the cycle repeats. The critical angle is theta_c = atan(1/mu).
///
/// Stick-slip: a mass m on a belt moving at v, held by a spring k and a damper c, under the normal load N = m g,
/// with a friction coefficient falling with the sliding speed v_r: mu(v_r) = mu_k + (mu_s - mu_k) exp(-v_r / v_c).
/// Steady sliding holds the spring at x = N mu(v) / k (the book's m g mu_dyn = k x). Linearised about it,
/// m x'' + (c + N mu'(v)) x' + k x = 0: the falling slope acts as negative damping, and sliding is steady only where
/// c + N mu'(v) > 0, i.e. above the critical belt speed v* = v_c ln(N (mu_s - mu_k) / (c v_c)).

#include <optional>

namespace chassis::nvh {

struct SpragSlip {
  bool locked = false;          ///< mu tan theta >= 1: the strut sprags; the forces below are then 0
  double friction_force = 0.0;  ///< F = mu L / (1 - mu tan theta) in N
  double normal_force = 0.0;    ///< N = L / (1 - mu tan theta) in N
  double margin = 0.0;          ///< 1 - mu tan theta (<= 0: locked)
  double critical_angle = 0.0;  ///< theta_c = atan(1 / mu) in rad (pi/2 for mu = 0)
};

/// @param friction  mu, [0, 5]
/// @param load      L in N, [0, 1e9]
/// @param angle     theta in rad, [0, pi/2)
/// @throws chassis::InputError for a parameter out of range
SpragSlip AnalyseSpragSlip(double friction, double load, double angle);

struct StickSlipOscillator {
  double mass = 1.0;             ///< m in kg, (0, 1e6]
  double stiffness = 1e4;        ///< k in N/m, (0, 1e10]
  double damping = 0.0;          ///< c in N s/m, [0, 1e8]
  double static_friction = 0.5;  ///< mu_s, (0, 5]
  double kinetic_friction = 0.3;  ///< mu_k, (0, mu_s]
  double decay_speed = 0.1;      ///< v_c in m/s, (0, 100]
  double normal_load = 0.0;      ///< N in N, [0, 1e9]; 0: m g
};

struct StickSlipResult {
  double friction = 0.0;            ///< mu(v) at the belt speed
  double spring_deflection = 0.0;   ///< x = N mu(v) / k in m
  double effective_damping = 0.0;   ///< c + N mu'(v) in N s/m (negative: stick-slip grows)
  bool steady = false;              ///< effective damping > 0
  std::optional<double> critical_speed;  ///< v* in m/s; absent when c = 0 (never steady); 0 when always steady
  double natural_frequency = 0.0;   ///< sqrt(k / m) / (2 pi) in Hz, the frequency the oscillation starts at
};

/// @param belt_speed  v in m/s, (0, 1e3]
/// @throws chassis::InputError for a parameter out of range
StickSlipResult AnalyseStickSlip(const StickSlipOscillator& o, double belt_speed);

}  // namespace chassis::nvh
