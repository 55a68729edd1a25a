#include "chassis/steering/steer_by_wire.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::steering {

double SteerByWireRatio(const SteerByWireParameters& p, double speed) { return p.ratio(speed); }

std::vector<SteerByWirePoint> SteerByWireSchedule(const SteerByWireParameters& p, double lock_mean_angle,
                                                  double max_speed, int points, std::optional<double> K,
                                                  double wheelbase) {
  if (points < 2 || points > 10000) throw InputError("the steer-by-wire schedule needs 2 to 10000 points");
  if (!(max_speed > 0.0) || !(lock_mean_angle > 0.0) || !(wheelbase > 0.0))
    throw InputError("the steer-by-wire schedule needs a speed, a lock angle and a wheelbase > 0");
  std::vector<SteerByWirePoint> out;
  for (int i = 0; i < points; ++i) {
    SteerByWirePoint q;
    q.speed = max_speed * i / (points - 1);
    q.ratio = SteerByWireRatio(p, q.speed);
    q.turns_lock_to_lock = 2.0 * lock_mean_angle * q.ratio / (2.0 * kPi);
    if (K) {
      const double denominator = wheelbase * (1.0 + *K * q.speed * q.speed / (kStandardGravity * wheelbase));
      if (denominator > 0.0) q.yaw_gain_per_steering_wheel = q.speed / denominator / q.ratio;
    }
    out.push_back(q);
  }
  return out;
}

}  // namespace chassis::steering
