#pragma once
/// @file
/// The four-degree-of-freedom half car (heave z and pitch theta of the body, front and rear wheels z_uf, z_ur) on
/// one wheel track, in the frequency domain. Both axles run over the same profile, the rear one a wheelbase later:
/// Z_r,rear = Z_r,front e^(-i w L / v). This *wheelbase filtering* removes heave input where the wavelength is
/// 2 L / (2 j + 1) (f = (2 j + 1) v / (2 L)) and pitch input where it is L / j: the geometric filters are
/// |cos(pi f L / v)| on heave and |sin(pi f L / v)| on pitch (Gillespie ch. 5).
/// The suspension deflections are d_f = z_uf - z - a theta and d_r = z_ur - z + b theta (positive in bump); with
/// q = [z, theta, z_uf, z_ur]: (-w^2 M + i w C + K) Q = [0, 0, K_tf, K_tr e^(-i w L / v)]^T Z_r.

#include <complex>
#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/ride/frequency_weighting.hpp"
#include "chassis/ride/half_car.hpp"
#include "chassis/ride/road_roughness.hpp"

namespace chassis::ride {

/// Responses per unit road displacement under the front wheel at one frequency and speed.
struct HalfCarFrf {
  double frequency = 0.0;                 ///< Hz
  std::complex<double> heave;             ///< Z / Z_r at the CG
  std::complex<double> pitch;             ///< Theta / Z_r, rad/m
  std::complex<double> front_travel, rear_travel;        ///< D_f / Z_r, D_r / Z_r
  std::complex<double> front_tyre_load, rear_tyre_load;  ///< N/m per axle
  double heave_filter = 0.0;              ///< |cos(pi f L / v)|, the geometric wheelbase filter on heave
  double pitch_filter = 0.0;              ///< |sin(pi f L / v)|, on pitch
};

/// @param speed  v in m/s, > 0 (it sets the delay L / v)
/// @throws chassis::InputError via CheckHalfCar, or a speed that is not positive
HalfCarFrf HalfCarResponse(const HalfCarParameters& p, double speed, double frequency);

/// One damped mode of the 8x8 state matrix.
struct HalfCarMode {
  double natural_frequency = 0.0;  ///< Hz
  double damping_ratio = 0.0;
  std::string dominant;            ///< "heave", "pitch", "front wheel hop" or "rear wheel hop" (largest kinetic share)
};

/// The damped modes, by natural frequency.
std::vector<HalfCarMode> HalfCarModes(const HalfCarParameters& p);

struct HalfCarRmsOptions {
  double speed = 80.0 / 3.6;               ///< m/s, > 0
  double n_min = kIsoBandLow, n_max = kIsoBandHigh;  ///< cycles/m
  double front_seat = 0.0;                 ///< m ahead of the CG of the front passenger (accelerations there)
  double rear_seat = -0.8;                 ///< m ahead of the CG of the rear passenger (negative: behind)
  int curve_points = 200;                  ///< of the returned response curve
};

struct HalfCarRms {
  double heave_acceleration = 0.0;          ///< m/s^2 at the CG
  double pitch_acceleration = 0.0;          ///< rad/s^2
  double front_seat_acceleration = 0.0;     ///< m/s^2 vertical
  double rear_seat_acceleration = 0.0;
  double front_seat_weighted = 0.0;         ///< m/s^2, Wk
  double rear_seat_weighted = 0.0;
  double front_travel = 0.0, rear_travel = 0.0;          ///< m
  double front_tyre_load = 0.0, rear_tyre_load = 0.0;    ///< N per axle, dynamic
  std::vector<HalfCarFrf> curve;            ///< log-spaced over the band
};

/// R.m.s. responses on a single-track road (both axles on the same profile) by spectral integration.
/// @throws chassis::InputError on bad parameters, an undamped car, or a speed that is not positive
HalfCarRms HalfCarSpectralRms(const HalfCarParameters& p, const RoadSpectrum& road, const HalfCarRmsOptions& o = {},
                              Explanation* explain = nullptr);

}  // namespace chassis::ride
