#pragma once
/// @file
/// Four-wheel steering (book section 2.9): the rear/front steer ratio that keeps the body sideslip at the CG
/// zero in a steady turn, and the yaw response of 4WS against 2WS. From the steady two-degree-of-freedom
/// model (yaw_plane_model.hpp) with beta = 0:
///   k(V) = delta_r / delta_f = (a m V^2 / (C_r L) - b) / (b m V^2 / (C_f L) + a)
/// (derived from the two steady equations with beta = 0 in docs/background/steering.md):
/// k = -b / a (opposite phase) at walking pace, changing sign at V_0 = sqrt(b L C_r / (a m)), and tending to
/// a C_f / (b C_r) (same phase) at high speed.

#include <optional>
#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/steering/yaw_plane_model.hpp"

namespace chassis::steering {

/// k(V) for zero steady sideslip; V in m/s, >= 0.
double ZeroSideslipRearRatio(const BicycleParameters& p, double speed);

/// V_0 = sqrt(b L C_r / (a m)) in m/s, where the zero-sideslip ratio changes from opposite to same phase.
double RearRatioPhaseChangeSpeed(const BicycleParameters& p);

struct FourWheelSteerPoint {
  double speed = 0.0;              ///< m/s
  double rear_ratio = 0.0;         ///< k for zero sideslip
  double yaw_gain_2ws = 0.0;       ///< r / delta_f in 1/s (empty beyond a critical speed: 0 and flagged)
  double yaw_gain_4ws = 0.0;       ///< with delta_r = k delta_f
  double sideslip_gain_2ws = 0.0;  ///< beta / delta_f
  double sideslip_gain_4ws = 0.0;  ///< 0 by construction
};

struct FourWheelSteerOptions {
  double max_speed = 160.0 / 3.6;   ///< m/s, > 0
  int points = 33;                  ///< [2, 10000], from 5 km/h
  double step_speed = 100.0 / 3.6;  ///< m/s of the step-response comparison, > 0
  double step_duration = 2.0;       ///< s
};

struct FourWheelSteerResult {
  double phase_change_speed = 0.0;  ///< V_0 in m/s
  std::vector<FourWheelSteerPoint> curve;
  double step_speed = 0.0;
  YawPlaneModes modes;  ///< the same for 2WS and 4WS (rear steer is a feed-forward)
  std::vector<StepPoint> step_2ws, step_4ws;
  std::optional<double> yaw_rise_time_2ws, yaw_rise_time_4ws;  ///< s to 90 % of the final yaw rate
};

FourWheelSteerResult AnalyseFourWheelSteer(const BicycleParameters& p, const FourWheelSteerOptions& o = {},
                                           Explanation* explain = nullptr);

}  // namespace chassis::steering
