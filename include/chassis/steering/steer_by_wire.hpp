#pragma once
/// @file
/// Steer-by-wire with a speed-dependent ratio (book section 2.4.6): without a mechanical column, the
/// controller sets the road-wheel angle delta = theta / i(v) from the steering-wheel angle theta with a ratio
/// scheduled on speed, quick when parking and slow at speed. With the linear bicycle model the yaw-rate gain
/// per steering-wheel angle becomes (r / delta)(v) / i(v).

#include <optional>
#include <vector>

#include "chassis/steering/steering_parameters.hpp"

namespace chassis::steering {

struct SteerByWirePoint {
  double speed = 0.0;  ///< m/s
  double ratio = 0.0;  ///< i(v)
  double turns_lock_to_lock =
      0.0;  ///< steering-wheel turns for the road wheels' lock-to-lock travel at this ratio
  std::optional<double>
      yaw_gain_per_steering_wheel;  ///< 1/s per rad of steering-wheel angle, when K is known
};

/// The ratio i(v) from the table (held beyond its ends).
double SteerByWireRatio(const SteerByWireParameters& p, double speed);

/// The schedule from 0 to `max_speed` (m/s, > 0) in `points` samples ([2, 10000]).
/// @param lock_mean_angle  mean road-wheel angle at the lock in rad, > 0
/// @param understeer_gradient  K in rad per g for the yaw gain, with @param wheelbase L in m
std::vector<SteerByWirePoint> SteerByWireSchedule(const SteerByWireParameters& p, double lock_mean_angle,
                                                  double max_speed, int points,
                                                  std::optional<double> understeer_gradient,
                                                  double wheelbase);

}  // namespace chassis::steering
