#pragma once
/// @file
/// Responses of the single-degree-of-freedom system of the book's appendix (Summary of Vibration Fundamentals),
/// built on the one SDOF model of the library, chassis::ride::SdofParameters (chassis/ride/single_dof.hpp: natural
/// and damped frequency, damping ratio, log decrement, magnification, transmissibility). This file adds what the
/// vibration chapter (book sections 5.8-5.9) needs beside it:
///   - the harmonic response to a force F0 sin(w t) and to a base motion Y sin(w t), with amplitude and phase;
///   - the response from rest: complementary function (the free transient) plus particular integral;
///   - hysteretic (structural) damping, loss factor eta: m x'' + k (1 + i eta) x = F, the equivalent viscous
///     damping ratio zeta_eq = eta / (2 r);
///   - the half-power (-3 dB) points and bandwidth, and the damping ratio estimated from them.
/// r = w / w_n is the frequency ratio, zeta = c / (2 sqrt(k m)).

#include "chassis/ride/single_dof.hpp"

namespace chassis::nvh {

/// Steady harmonic response of the SDOF system.
struct HarmonicResponse {
  double frequency_ratio = 0.0;  ///< r = w / w_n
  double amplitude = 0.0;        ///< X in m: of the mass (absolute motion for base excitation)
  double phase_lag = 0.0;        ///< rad in [0, pi], of x behind the excitation
  double relative_amplitude = 0.0;  ///< Z in m, of x - y (base excitation; = X for a force)
  double transmitted_force = 0.0;   ///< amplitude in N of the spring-and-damper force on the base
  double transmissibility = 0.0;    ///< |F_T / F0| (force) or |X / Y| (base motion)
};

/// Response to F(t) = F0 sin(w t): X = (F0 / k) / sqrt((1 - r^2)^2 + (2 zeta r)^2), phi = atan2(2 zeta r, 1 - r^2),
/// F_T = X k sqrt(1 + (2 zeta r)^2) (book appendix; Eq. 5.33 for the transmissibility).
/// @param force_amplitude  F0 in N, >= 0, finite
/// @param frequency        f = w / (2 pi) in Hz, [0, 1e6]
/// @throws chassis::InputError for a parameter out of range (ride::CheckSdof for the system)
HarmonicResponse ForceResponse(const ride::SdofParameters& p, double force_amplitude, double frequency);

/// Response to a base motion y(t) = Y sin(w t) through the spring and damper:
/// X / Y = sqrt(1 + (2 zeta r)^2) / sqrt((1 - r^2)^2 + (2 zeta r)^2) (motion transmissibility),
/// phase of x behind y: atan2(2 zeta r^3, 1 - r^2 + (2 zeta r)^2), relative motion Z / Y = r^2 / sqrt(...).
/// @param base_amplitude  Y in m, >= 0, finite
/// @param frequency       Hz, [0, 1e6]
/// @throws chassis::InputError for a parameter out of range
HarmonicResponse BaseMotionResponse(const ride::SdofParameters& p, double base_amplitude, double frequency);

/// Displacement at time t >= 0 under F0 sin(w t) applied from rest (x(0) = x'(0) = 0): the particular integral
/// X sin(w t - phi) plus the complementary function, the free response (ride::FreeResponse) from
/// x(0) = X sin(phi), x'(0) = -X w cos(phi) (book appendix).
/// @param time  t in s, [0, 1e6]
/// @throws chassis::InputError for a parameter out of range
double ForcedResponseFromRest(const ride::SdofParameters& p, double force_amplitude, double frequency, double time);

/// Dynamic magnification with hysteretic damping: X k / F0 = 1 / sqrt((1 - r^2)^2 + eta^2).
/// @param frequency_ratio  r, [0, 1e6]
/// @param loss_factor      eta, [0, 2] (rubber 0.05-0.3)
/// @throws chassis::InputError for a parameter out of range
double HystereticMagnification(double frequency_ratio, double loss_factor);

/// Transmissibility with hysteretic damping: sqrt(1 + eta^2) / sqrt((1 - r^2)^2 + eta^2). Unlike viscous damping,
/// it tends to sqrt(1 + eta^2) / r^2 at high r (no loss of isolation at high frequency).
/// @throws chassis::InputError as HystereticMagnification
double HystereticTransmissibility(double frequency_ratio, double loss_factor);

/// Half-power points of the displacement response, where X falls to peak / sqrt(2):
/// r_1,2^2 = 1 - 2 zeta^2 -+ 2 zeta sqrt(1 - zeta^2) (exact for viscous damping; r_2 - r_1 -> 2 zeta, Q = 1 / (2 zeta)).
struct HalfPowerPoints {
  double lower_ratio = 0.0;   ///< r_1; 0 when the lower point does not exist (zeta too large)
  double upper_ratio = 0.0;   ///< r_2
  double bandwidth = 0.0;     ///< r_2 - r_1 (in units of w_n)
  double quality_factor = 0.0;  ///< Q = 1 / (2 zeta)
};

/// @param damping_ratio  zeta, (0, 0.38]: above about 0.383 the lower half-power point does not exist
/// @throws chassis::InputError for zeta out of range
HalfPowerPoints HalfPower(double damping_ratio);

/// The damping ratio from measured half-power frequencies f1 < f2 of a displacement response, exactly inverting
/// HalfPower: q = (f2^2 - f1^2) / (f1^2 + f2^2), zeta^2 = (1 - 1 / sqrt(1 + q^2)) / 2; the natural frequency
/// f_n = sqrt((f1^2 + f2^2) / (2 (1 - 2 zeta^2))). For light damping zeta ~ (f2 - f1) / (2 f_n).
struct HalfPowerEstimate {
  double damping_ratio = 0.0;
  double natural_frequency = 0.0;  ///< Hz
};
/// @param lower_frequency, upper_frequency  f1 < f2 in Hz, > 0
/// @throws chassis::InputError when f1 >= f2 or either is not positive
HalfPowerEstimate DampingFromHalfPower(double lower_frequency, double upper_frequency);

}  // namespace chassis::nvh
