#include "chassis/steering/four_wheel_steer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"

namespace chassis::steering {
namespace {

BicycleParameters Car() {
  BicycleParameters p;
  p.mass = 1450.0;
  p.wheelbase = 2.6;
  p.cg_to_front_axle = 1.04;
  p.cornering_stiffness_front = 120000.0;
  p.cornering_stiffness_rear = 130000.0;
  p.yaw_inertia = 1450.0 * 1.04 * 1.56;
  return p;
}

// Limits of k(V): -b / a at rest (opposite phase, the rear wheels tracking the kinematic turn), and
// a C_f / (b C_r) at high speed (same phase).
TEST(FourWheelSteer, RatioLimits) {
  const auto p = Car();
  EXPECT_NEAR(ZeroSideslipRearRatio(p, 0.0), -1.56 / 1.04, 1e-15);
  EXPECT_NEAR(ZeroSideslipRearRatio(p, 1e5), 1.04 * 120000.0 / (1.56 * 130000.0), 1e-6);
  EXPECT_NEAR(ZeroSideslipRearRatio(p, RearRatioPhaseChangeSpeed(p)), 0.0, 1e-12);
}

// Second method: with delta_r = k(V) delta_f the 2-DOF model's steady sideslip vanishes (1e-12 rad/rad).
TEST(FourWheelSteer, ZeroSideslipInTheTwoDofModel) {
  const auto p = Car();
  for (double v : {3.0, 15.0, 30.0, 45.0}) {
    const auto s = SteadyResponse(p, {v, ZeroSideslipRearRatio(p, v), 0.0});
    EXPECT_NEAR(s.sideslip_gain, 0.0, 1e-12) << v;
  }
}

// At speed, same-phase rear steer lowers the steady yaw gain against 2WS (more stable); at low speed opposite
// phase raises it (more agile).
TEST(FourWheelSteer, FourWheelSteerAgainstTwoWheelSteer) {
  const auto r = AnalyseFourWheelSteer(Car());
  ASSERT_FALSE(r.curve.empty());
  EXPECT_GT(r.curve.front().yaw_gain_4ws, r.curve.front().yaw_gain_2ws);
  EXPECT_LT(r.curve.back().yaw_gain_4ws, r.curve.back().yaw_gain_2ws);
  for (const auto& q : r.curve) EXPECT_NEAR(q.sideslip_gain_4ws, 0.0, 1e-12);
  ASSERT_TRUE(r.yaw_rise_time_2ws && r.yaw_rise_time_4ws);
  EXPECT_GT(*r.yaw_rise_time_2ws, 0.0);
  EXPECT_FALSE(r.step_2ws.empty());
}

}  // namespace
}  // namespace chassis::steering
