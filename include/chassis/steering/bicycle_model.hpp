#pragma once
/// @file
/// The linear bicycle (single-track) model of steady cornering (book section 2.5.1; Gillespie, Fundamentals
/// of Vehicle Dynamics, 1992, chapter 6). Each axle is one wheel with the cornering stiffness of both its
/// tyres, Fy = C alpha (C > 0 here, a magnitude). In a steady turn of radius R at speed V:
///   delta = L / R + K a_y / g,        K = W_f / C_f - W_r / C_r       (understeer gradient, rad per g)
///   characteristic speed (K > 0): V_ch = sqrt(g L / K); critical speed (K < 0): V_crit = sqrt(-g L / K)
///   yaw-rate gain      r / delta = (V / L) / (1 + K V^2 / (g L))
///   lateral-acc. gain  a_y / delta = (V^2 / L) / (1 + K V^2 / (g L))
///   slip angles        alpha_f = W_f a_y / (g C_f), alpha_r = W_r a_y / (g C_r)
///   body sideslip at the CG   beta = b / R - alpha_r
/// with W_f, W_r the static axle loads and a_y = V^2 / R. The model has no tyre saturation: it holds for
/// small slip angles (lateral acceleration up to about 0.3-0.4 g on a dry road).

#include <optional>
#include <string>
#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/steering/steering_layout.hpp"

namespace chassis::steering {

struct BicycleParameters {
  double mass = 0.0;                       ///< m in kg, > 0
  double wheelbase = 0.0;                  ///< L in m, > 0
  double cg_to_front_axle = 0.0;           ///< a in m, (0, L)
  double cornering_stiffness_front = 0.0;  ///< C_f in N/rad for the axle (both tyres), > 0
  double cornering_stiffness_rear = 0.0;   ///< C_r in N/rad for the axle, > 0
  double yaw_inertia = 0.0;                ///< I_z in kg m^2, > 0 (for the dynamics)
  double cg_to_rear_axle() const { return wheelbase - cg_to_front_axle; }
};

/// The bicycle of a layout (axle stiffness = 2 x the tyre's), or empty without tyres.cornering_stiffness.
std::optional<BicycleParameters> BicycleFromLayout(const SteeringLayout& layout);

/// K = W_f / C_f - W_r / C_r in rad per g (positive: understeer).
/// @throws chassis::InputError when a parameter is outside its range
double UndersteerGradient(const BicycleParameters& p);

/// sqrt(g L / K) in m/s for K > 0; empty otherwise.
std::optional<double> CharacteristicSpeed(double understeer_gradient, double wheelbase);
/// sqrt(-g L / K) in m/s for K < 0; empty otherwise.
std::optional<double> CriticalSpeed(double understeer_gradient, double wheelbase);

/// r / delta in 1/s at speed V (m/s, >= 0); empty at or beyond the critical speed.
std::optional<double> YawRateGain(const BicycleParameters& p, double speed);
/// a_y / delta in (m/s^2)/rad at speed V; empty at or beyond the critical speed.
std::optional<double> LateralAccelerationGain(const BicycleParameters& p, double speed);

struct SteadyTurn {
  double speed = 0.0;                 ///< V in m/s
  double radius = 0.0;                ///< R in m
  double lateral_acceleration = 0.0;  ///< a_y = V^2 / R in m/s^2
  double steer = 0.0;                 ///< delta in rad (mean front road-wheel angle)
  double alpha_front = 0.0;           ///< rad
  double alpha_rear = 0.0;            ///< rad
  double sideslip = 0.0;              ///< beta in rad at the CG
  double yaw_rate = 0.0;              ///< r = V / R in rad/s
};

/// The steady turn at speed V (m/s, >= 0) on radius R (m, > 0).
SteadyTurn SteadyTurnAt(const BicycleParameters& p, double speed, double radius);

struct BicycleOptions {
  double handling_radius = 40.0;  ///< R in m of the constant-radius test for the handling diagram, > 0
  double max_lateral_acceleration = 0.0;  ///< m/s^2 for the diagram, > 0; 0: 0.9 mu g of the vehicle
  double max_speed = 200.0 / 3.6;         ///< m/s of the gain curves, > 0 (stopped short of a critical speed)
  int points = 41;                        ///< [2, 10000]
};

struct GainPoint {
  double speed = 0.0;                      ///< m/s
  double yaw_rate_gain = 0.0;              ///< 1/s per rad of road-wheel angle
  double lateral_acceleration_gain = 0.0;  ///< (m/s^2) per rad
};

struct BicycleResult {
  BicycleParameters params;
  double understeer_gradient = 0.0;            ///< K in rad per g
  std::string character;                       ///< "understeer", "neutral steer" or "oversteer"
  std::optional<double> characteristic_speed;  ///< m/s
  std::optional<double> critical_speed;        ///< m/s
  std::vector<GainPoint> gains;
  std::vector<SteadyTurn>
      handling;  ///< constant-radius test: steer against a_y (the handling diagram's data)
};

BicycleResult AnalyseBicycle(const BicycleParameters& p, const BicycleOptions& o, double friction,
                             Explanation* explain = nullptr);

}  // namespace chassis::steering
