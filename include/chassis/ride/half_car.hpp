#pragma once
/// @file
/// The half car in pitch and bounce (book section 3.13; Gillespie, Fundamentals of Vehicle Dynamics, ch. 5): the
/// body of mass M and pitch inertia I = M k^2 on front and rear ride rates K_f, K_r (suspension and tyre in series,
/// per axle) at a ahead of and b behind the centre of gravity. With z the heave at the CG (up) and theta the pitch
/// (front up), the point x ahead of the CG moves z + x theta and
///   z'' + alpha z + beta theta = 0,   theta'' + (beta / k^2) z + gamma theta = 0,
///   alpha = (K_f + K_r) / M,  beta = (K_f a - K_r b) / M,  gamma = (K_f a^2 + K_r b^2) / (M k^2),
///   w^2 = (alpha + gamma) / 2 +- sqrt((alpha - gamma)^2 / 4 + beta^2 / k^2).
/// Each mode is a rotation about a node (oscillation centre) at x = beta / (alpha - w^2) from the CG: outside the
/// wheelbase for the bounce mode, inside for the pitch mode. The dynamic index DI = k^2 / (a b) = 1 decouples the
/// front and rear (the nodes fall on the axles).
///
/// Olley's flat-ride criteria (as given by Gillespie ch. 5): (1) the front ride rate about 30 % lower than the rear,
/// or the spring centre at least 6.5 % of the wheelbase behind the CG; (2) the bounce frequency below 1.2 times the
/// pitch frequency; (3) neither frequency above 1.3 Hz; (4) the roll frequency close to the pitch and bounce ones.

#include <optional>
#include <string>
#include <vector>

#include "chassis/core/explain.hpp"

namespace chassis::ride {

/// Per axle (both wheels together). Distances in m, positive.
struct HalfCarParameters {
  double sprung_mass = 1200.0;          ///< M in kg, (0, 50000]
  double pitch_inertia = 1800.0;        ///< I about the CG in kg m^2, > 0
  double cg_to_front = 1.2;             ///< a in m, > 0
  double cg_to_rear = 1.4;              ///< b in m, > 0
  double front_spring = 40e3;           ///< K_s front axle at the wheels, N/m, > 0
  double rear_spring = 45e3;            ///< N/m, > 0
  double front_tyre = 400e3;            ///< K_t front axle, N/m, > 0
  double rear_tyre = 400e3;             ///< N/m, > 0
  double front_damping = 3000.0;        ///< C_s front axle, N s/m, >= 0
  double rear_damping = 3000.0;         ///< N s/m, >= 0
  double front_unsprung_mass = 80.0;    ///< M_u front axle, kg, > 0
  double rear_unsprung_mass = 80.0;     ///< kg, > 0
};

/// @throws chassis::InputError naming the parameter and its allowed range
void CheckHalfCar(const HalfCarParameters& p);

struct PitchBounceMode {
  std::string name;          ///< "bounce" (node outside the wheelbase) or "pitch" (node inside)
  double frequency = 0.0;    ///< Hz
  double node = 0.0;         ///< m ahead of the CG (negative: behind); +-infinity for pure heave
  bool node_in_wheelbase = false;
};

struct OlleyCheck {
  std::string criterion;
  bool pass = false;
  std::string detail;
};

struct PitchBounce {
  double front_ride_rate = 0.0, rear_ride_rate = 0.0;  ///< N/m, K_s K_t / (K_s + K_t)
  double front_frequency = 0.0, rear_frequency = 0.0;  ///< Hz, uncoupled: sqrt(K / (M b / L)) and sqrt(K / (M a / L))
  double dynamic_index = 0.0;                          ///< k^2 / (a b)
  double spring_centre = 0.0;                          ///< m ahead of the CG, (K_f a - K_r b) / (K_f + K_r)
  PitchBounceMode lower, upper;                        ///< the two modes, lower frequency first
  double bounce_frequency = 0.0, pitch_frequency = 0.0;  ///< Hz
  std::vector<OlleyCheck> olley;
};

/// Pitch and bounce of the body on its ride rates.
/// @param roll_frequency  Hz of the body's roll mode when known, for Olley's fourth criterion
/// @throws chassis::InputError via CheckHalfCar
PitchBounce AnalysePitchBounce(const HalfCarParameters& p, std::optional<double> roll_frequency = std::nullopt,
                               Explanation* explain = nullptr);

}  // namespace chassis::ride
