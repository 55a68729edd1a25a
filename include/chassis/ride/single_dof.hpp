#pragma once
/// @file
/// The single-degree-of-freedom vibrating system of the book's appendix (Summary of Vibration Fundamentals):
/// m x'' + c x' + k x = F(t), or the same mass on a spring and damper whose base moves by y(t).
///   natural frequency   w_n = sqrt(k / m),  f_n = w_n / (2 pi)
///   damping ratio       zeta = c / c_c,  c_c = 2 sqrt(k m) (critical damping)
///   damped frequency    w_d = w_n sqrt(1 - zeta^2) (zeta < 1)
///   log decrement       delta = 2 pi zeta / sqrt(1 - zeta^2)
///   magnification       X / (F0 / k) = 1 / sqrt((1 - r^2)^2 + (2 zeta r)^2),  r = w / w_n,
///                       phase lag phi = atan2(2 zeta r, 1 - r^2)
///   transmissibility    |F_T / F0| = |X / Y| = sqrt(1 + (2 zeta r)^2) / sqrt((1 - r^2)^2 + (2 zeta r)^2)
/// (force transmitted to the base for a force on the mass, and motion transmitted from the base to the mass, have
/// the same modulus).

#include <vector>

#include "chassis/core/explain.hpp"

namespace chassis::ride {

struct SdofParameters {
  double mass = 1.0;       ///< m in kg, > 0
  double stiffness = 1.0;  ///< k in N/m, > 0
  double damping = 0.0;    ///< c in N s/m, >= 0
};

/// @throws chassis::InputError naming the parameter, its value and the allowed range
void CheckSdof(const SdofParameters& p);

struct SdofProperties {
  double natural_angular_frequency = 0.0;  ///< w_n, rad/s
  double natural_frequency = 0.0;          ///< f_n, Hz
  double critical_damping = 0.0;           ///< c_c, N s/m
  double damping_ratio = 0.0;              ///< zeta
  double damped_frequency = 0.0;           ///< f_d in Hz; 0 when zeta >= 1 (no oscillation)
  double log_decrement = 0.0;              ///< delta; infinity when zeta >= 1
  double resonance_ratio = 0.0;            ///< r of the peak displacement response, sqrt(1 - 2 zeta^2); 0 if none
  double peak_magnification = 0.0;         ///< 1 / (2 zeta sqrt(1 - zeta^2)); infinity when zeta = 0
};

/// @throws chassis::InputError via CheckSdof
SdofProperties AnalyseSdof(const SdofParameters& p, Explanation* explain = nullptr);

/// Displacement of the free system at time t from x(0) = x0, x'(0) = v0 (closed forms for under-, critically and
/// over-damped motion), in m.
double FreeResponse(const SdofParameters& p, double x0, double v0, double t);

/// Dynamic magnification X k / F0 at the frequency ratio r = w / w_n (>= 0).
double DynamicMagnification(double frequency_ratio, double damping_ratio);

/// Phase lag of the displacement behind the force, rad in [0, pi].
double PhaseLag(double frequency_ratio, double damping_ratio);

/// Transmissibility (force to the base, or base motion to the mass) at r.
double Transmissibility(double frequency_ratio, double damping_ratio);

/// Steady-state amplitude X in m of x under F0 sin(w t).
/// @param force_amplitude  F0 in N
/// @param frequency        f = w / (2 pi) in Hz, >= 0
double ForcedAmplitude(const SdofParameters& p, double force_amplitude, double frequency);

}  // namespace chassis::ride
