#pragma once
/// @file
/// Steering ratios (book section 2.2.2): the overall ratio of steering-wheel angle to road-wheel angle, the
/// turns from lock to lock, the rack gain, and the rim force at the steering wheel for a torque.

#include <optional>
#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/steering/steering_layout.hpp"

namespace chassis::steering {

struct RatioPoint {
  double steering_wheel = 0.0;  ///< theta in rad
  double inner = 0.0;           ///< inner-wheel angle in rad (left turn)
  double outer = 0.0;           ///< outer-wheel angle in rad
  double local_ratio = 0.0;     ///< d theta / d delta_mean at this position
};

struct RatioResult {
  double overall_ratio = 0.0;              ///< on centre, i = d theta / d delta_mean at straight ahead
  double mean_ratio_to_lock = 0.0;         ///< theta_lock / delta_mean,lock
  double steering_wheel_at_lock = 0.0;     ///< theta in rad from straight ahead to the lock
  double turns_lock_to_lock = 0.0;         ///< revolutions of the steering wheel, lock to lock
  double rack_gain = 0.0;                  ///< c in m per pinion revolution (rack and pinion), else 0
  std::optional<double> pinion_pcd;        ///< z m in m when the pinion is given
  double input_travel_lock_to_lock = 0.0;  ///< m of rack (or link) travel between the locks
  std::optional<double> pitman_sweep;      ///< box: Pitman-arm angle in rad from straight ahead to the lock
  double rim_force_per_torque = 0.0;       ///< N at the rim per N m at the steering wheel, 2 / D
  std::vector<RatioPoint> curve;           ///< from straight ahead to the lock
};

/// Rim force in N for a steering-wheel torque: F = T / (D / 2).
/// @param torque  T in N m
/// @param wheel_diameter  D in m, > 0
double RimForce(double torque, double wheel_diameter);

/// The rack-and-pinion figures of a layout (book section 2.4.2).
struct RackFigures {
  double pcd = 0.0;            ///< m, c / pi
  double rack_gain = 0.0;      ///< c in m per revolution
  double travel = 0.0;         ///< m lock to lock
  double revolutions = 0.0;    ///< pinion revolutions lock to lock
  double torque_per_kN = 0.0;  ///< N m at the steering wheel per kN of rack force, forward efficiency
};
/// @throws chassis::InputError when the layout is not a rack and pinion
RackFigures AnalyseRack(const SteeringLayout& layout, Explanation* explain = nullptr);

/// @param points  samples of the ratio curve, [2, 10000]
RatioResult AnalyseRatios(const SteeringLayout& layout, int points = 41, Explanation* explain = nullptr);

}  // namespace chassis::steering
