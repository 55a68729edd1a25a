#pragma once
/// @file
/// Frequency response of the quarter car (book section 3.13.1) and its r.m.s. response on a random road by spectral
/// integration. With z = Z e^(st), s = i 2 pi f, the equations of quarter_car.hpp give
///   [M_s s^2 + C_s s + K_s      -(C_s s + K_s)                    ] [Z_s]   [        0       ]
///   [-(C_s s + K_s)             M_u s^2 + (C_s + C_t) s + K_s + K_t] [Z_u] = [(C_t s + K_t) Z_r]
/// and, per unit road displacement Z_r: body acceleration s^2 Z_s, suspension working space (compression)
/// Z_u - Z_s, dynamic tyre load (K_t + C_t s)(Z_r - Z_u). On a road of spatial PSD G_d(n) at speed v the input PSD is
/// G_r(f) = G_d(f / v) / v, and each output has the variance
///   sigma^2 = integral |H(f)|^2 G_r(f) df      (Gillespie, Fundamentals of Vehicle Dynamics, ch. 5; Wong ch. 7),
/// integrated here with Simpson's rule on a logarithmic frequency grid fine enough for the sharpest resonance.

#include <complex>
#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/ride/frequency_weighting.hpp"
#include "chassis/ride/quarter_car.hpp"
#include "chassis/ride/road_roughness.hpp"

namespace chassis::ride {

/// Responses per unit road displacement at one frequency.
struct QuarterCarFrf {
  double frequency = 0.0;                   ///< Hz
  std::complex<double> body_displacement;   ///< Z_s / Z_r (tends to 1 as f -> 0)
  std::complex<double> wheel_displacement;  ///< Z_u / Z_r
  std::complex<double> body_acceleration;   ///< s^2 Z_s / Z_r, (m/s^2) / m
  std::complex<double> suspension_travel;   ///< (Z_u - Z_s) / Z_r, positive in bump
  std::complex<double> tyre_load;           ///< dynamic tyre load / Z_r, N/m, positive compressing the tyre
};

/// Ideal active damping (book section 3.5.2; Karnopp's skyhook): an actuator between body and wheel makes the force
/// -C_sky z_s' on the body (a damper to the sky; the wheel feels +C_sky z_s') and -C_gnd z_u' on the wheel (a damper
/// to the ground, "groundhook"; the body feels +C_gnd z_u'), besides the passive C_s. They change the matrix to
///   [M_s s^2 + (C_s + C_sky) s + K_s     -(C_s + C_gnd) s - K_s                  ]
///   [-(C_s + C_sky) s - K_s              M_u s^2 + (C_s + C_t + C_gnd) s + K_s + K_t]
/// Skyhook damps the body resonance without passing road velocity through a damper at high frequency; groundhook
/// damps wheel hop and so the tyre load. (Semi-active realisations, which can only dissipate, are in
/// quarter_car_simulation.hpp.)
struct HookDamping {
  double skyhook = 0.0;     ///< C_sky in N s/m, [0, 1e6]
  double groundhook = 0.0;  ///< C_gnd in N s/m, [0, 1e6]
};

/// @param frequency  Hz, >= 0
/// @throws chassis::InputError via CheckQuarterCar, on a negative frequency or hook rate
QuarterCarFrf FrequencyResponse(const QuarterCarParameters& p, double frequency, const HookDamping& hooks = {});

/// The responses on a log-spaced grid from f1 to f2 (points >= 2).
std::vector<QuarterCarFrf> FrequencyResponse(const QuarterCarParameters& p, double f1, double f2, int points);

struct SpectralOptions {
  double speed = 80.0 / 3.6;    ///< v in m/s, > 0
  double n_min = kIsoBandLow;   ///< cycles/m, lowest road spatial frequency, > 0
  double n_max = kIsoBandHigh;  ///< cycles/m, highest, > n_min
  Weighting weighting = Weighting::kWk;  ///< for the weighted body acceleration
  int curve_points = 200;       ///< points of the PSD curves returned (the integration uses its own, finer grid)
  HookDamping hooks;            ///< ideal skyhook / groundhook damping (none by default: the passive car)
};

/// One point of the response spectra.
struct ResponsePsdPoint {
  double frequency = 0.0;           ///< Hz
  double road = 0.0;                ///< G_r(f), m^2/Hz
  double body_acceleration = 0.0;   ///< (m/s^2)^2/Hz
  double weighted_acceleration = 0.0;  ///< (m/s^2)^2/Hz after the weighting
  double suspension_travel = 0.0;   ///< m^2/Hz
  double tyre_load = 0.0;           ///< N^2/Hz
};

struct QuarterCarRms {
  double speed = 0.0;                  ///< m/s
  double road_elevation = 0.0;         ///< m, r.m.s. of the road in the band
  double body_displacement = 0.0;      ///< m
  double body_acceleration = 0.0;      ///< m/s^2
  double weighted_acceleration = 0.0;  ///< m/s^2, a_w by the chosen weighting (ISO 2631-1 Wk by default)
  double suspension_travel = 0.0;      ///< m
  double dynamic_tyre_load = 0.0;      ///< N
  double static_tyre_load = 0.0;       ///< N, (M_s + M_u) g
  double tyre_load_ratio = 0.0;        ///< dynamic r.m.s. / static load
  double lift_off_probability = 0.0;   ///< P(dynamic load < -static) for a Gaussian response, 1/2 erfc(1 / (ratio sqrt 2))
  int integration_points = 0;          ///< of the Simpson grid
  std::vector<ResponsePsdPoint> psd;   ///< curves for reports
};

/// R.m.s. responses on a road of spectrum `road` at `o.speed` by spectral integration over [n_min v, n_max v].
/// @throws chassis::InputError when the suspension is undamped (the response is infinite at resonance: give a
///         damping > 0, or both hook rates > 0), the speed is not positive, or a parameter is out of range
QuarterCarRms SpectralRms(const QuarterCarParameters& p, const RoadSpectrum& road, const SpectralOptions& o = {},
                          Explanation* explain = nullptr);

/// Second, exact method for the ISO waviness w = 2 over an unlimited band: the road velocity is then white,
/// G_v = (2 pi)^2 G_d(n0) n0^2 v, and the stationary covariance P of the state [z_s - z_u, z_u - z_r, z_s', z_u']
/// solves the Lyapunov equation A P + P A^T + (G_v / 2) B B^T = 0 (solved by Eigen). Only body acceleration,
/// suspension travel and dynamic tyre load are filled (and the static load).
/// @throws chassis::InputError when w != 2, C_t != 0 (white velocity through tyre damping has infinite power),
///         C_s = 0, or the speed is not positive
QuarterCarRms WhiteVelocityRms(const QuarterCarParameters& p, const RoadSpectrum& road, double speed);

}  // namespace chassis::ride
