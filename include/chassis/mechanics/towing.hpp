#pragma once
/// @file
/// A car towing a trailer or caravan (book section 1.5.4, Fig. 1.22): the car and the trailer solved
/// together. The coupling carries two extra forces, the drawbar pull T along the road and the vertical hitch
/// load N_h (the nose weight), so the car has four unknowns (N_1, N_2, T, N_h; the tyre force F follows from
/// the acceleration) and the trailer three (N_3, T, N_h).
///
/// Signs: T > 0 when the car pulls the trailer (tension), T < 0 when the trailer pushes (braking, downhill);
/// N_h > 0 when the trailer presses down on the coupling. Forces in N, along or normal to the road.

#include <string>
#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/mechanics/parking_brake.hpp"
#include "chassis/mechanics/resistance.hpp"
#include "chassis/mechanics/trailer.hpp"
#include "chassis/mechanics/vehicle.hpp"

namespace chassis::mechanics {

/// What the combination is doing (the same for car and trailer: a rigid coupling).
struct TowingCase {
  double acceleration = 0.0;  ///< a in m/s^2 along the road, positive forwards (braking negative), |a| <= 30
  double speed = 0.0;         ///< road speed in m/s, [0, 150], for drag and lift
  RoadConditions road;        ///< grade theta (positive uphill) and headwind
  bool rolling = true;        ///< false: parked, no rolling resistance, the car's parking brake holds both
  double friction = 0.0;      ///< mu for the trailer's overrun brake lock limit; 0: the car's tyres.friction
};

struct TowingLoads {
  double front = 0.0;         ///< N_1, the car's front axle load
  double rear = 0.0;          ///< N_2, the car's rear axle load
  double trailer_axle = 0.0;  ///< N_3, the trailer's axle load
  double hitch_load = 0.0;    ///< N_h, the trailer's vertical load on the coupling (nose weight), N
  double drawbar_pull = 0.0;  ///< T along the road, N
  /// F, the car's tyres' total longitudinal force: m_c a + TR_car + T (parked: what the parking brake holds)
  double ground_force = 0.0;
  double trailer_brake_force = 0.0;  ///< B_t of the overrun brake at the trailer's tyres, >= 0
  std::string trailer_brake;         ///< "off", "overrun", "overrun, wheels locked" or "unbraked"
  double car_drag = 0.0;             ///< D
  double trailer_drag = 0.0;         ///< D_t = 1/2 rho C_Dt A_t (v + v_w)^2
  double car_rolling = 0.0;          ///< C_R (N_1 + N_2)
  double trailer_rolling = 0.0;      ///< C_Rt N_3
  double car_static_front = 0.0;     ///< m g b / L, the car's own front load parked on the level
  double transfer = 0.0;  ///< car_static_front - N_1: load taken off the car's front axle (positive)
};

/// Solves the combination. The trailer first (its three equations; moments about its axle contact):
///   N_3 + N_h = m_t g cos(theta)
///   T - C_Rt N_3 - D_t - m_t g sin(theta) - B_t = m_t a
///   N_h l_t - T h_h - m_t g cos(theta) (l_t - x_g) + m_t (g sin(theta) + a) h_t + D_t c_t = 0
/// with the overrun brake B_t = k (-T) while the trailer pushes (T < 0), at most mu N_3; then the car, with
/// the coupling loads at e behind its rear axle and at height h_h (moments about its rear contact,
/// d'Alembert):
///   N_1 = [m g cos(theta) b - (m g sin(theta) + m a) h - D h_a - N_h e - T h_h] / L - L_f
///   N_2 = m g cos(theta) - L_f - L_r + N_h - N_1
/// Parked and on the level, N_h = m_t g (l_t - x_g) / l_t, the nose weight.
/// @param car      a validated vehicle
/// @param trailer  a validated trailer
/// @throws chassis::InputError when the case is out of range
TowingLoads SolveTowingLoads(const Vehicle& car, const Trailer& trailer, const TowingCase& c,
                             Explanation* explain = nullptr);

/// The parking-brake case of the combination (book sections 1.5.1 and 1.5.4): the car's parking brake holds
/// car and trailer (the trailer's own hand brake is not counted), F_pb = |m g sin(theta) + T| with T = m_t g
/// sin(theta), against mu times the braked axle's load with the coupling loads. The steepest slopes are found
/// by bisection.
/// @param grade     theta in rad, positive with the car's front uphill, |theta| < pi/2
/// @param friction  mu, (0, 2]
/// @param axle      the braked axle; absent: the car's [brakes] parking_brake_axle, else the rear
/// @throws chassis::InputError when a parameter is out of range
ParkingBrakeResult TowingParkingBrakeHold(const Vehicle& car, const Trailer& trailer, double grade,
                                          double friction,
                                          std::optional<ParkingBrakeAxle> axle = std::nullopt);

/// The static nose weight on the level in kg, m_t (l_t - x_g) / l_t.
double StaticNoseWeight(const Trailer& trailer);

/// The usual towing rules, as thresholds.
struct TowingGuidelines {
  /// Laden trailer mass / car kerb mass: 85 % is the caravan clubs' recommended limit for a stable outfit
  /// (the Camping and Caravanning Club and the Caravan and Motorhome Club), 100 % the most for experienced
  /// drivers.
  double max_mass_ratio = 0.85;
  /// Front (steering) axle load / car weight: EU Regulation 1230/2012 Annex I asks that with the coupling
  /// loaded the front steering axle keeps at least 20 % of the vehicle's mass.
  double min_front_axle_share = 0.20;
};

/// What the rules say about a combination, with the numbers they were judged on.
struct TowingCheck {
  double nose_weight_kg = 0.0;        ///< static, level
  double mass_ratio = 0.0;            ///< m_t / kerb mass of the car
  double kerb_mass = 0.0;             ///< kg used: towing.car_kerb_mass, else the car's mass.total
  double front_axle_share = 0.0;      ///< N_1 / (m g) in the case checked
  std::vector<std::string> warnings;  ///< one sentence each, with the numbers and the limit
};

/// Checks the static level outfit (nose weight against the trailer's limits, the mass ratio) and the front
/// axle's share in `loads` (any case: the static one, or the acceleration/grade asked for).
TowingCheck CheckTowing(const Vehicle& car, const Trailer& trailer, const TowingLoads& loads,
                        const TowingGuidelines& guidelines = {});

}  // namespace chassis::mechanics
