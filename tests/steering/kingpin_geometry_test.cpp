#include "chassis/steering/kingpin_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/steering/steer_by_wire.hpp"
#include "steering/test_layouts.hpp"

namespace chassis::steering {
namespace {

using testing::kDeg;

TEST(KingpinGeometry, OffsetsClosedForm) {
  const auto l = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  const auto g = AnalyseGeometry(l);
  EXPECT_NEAR(g.hub_offset, 0.020 + 0.30 * std::tan(12 * kDeg), 1e-15);
  EXPECT_NEAR(g.hub_lever, g.hub_offset * std::cos(12 * kDeg), 1e-15);
  EXPECT_NEAR(g.castor_offset_at_hub, 0.0,
              1e-15);  // the default trail puts the axis through the wheel centre
  ASSERT_FALSE(g.returning.empty());
  // The centring torque grows with the steer angle (KPI lift and lateral force both grow).
  EXPECT_GT(g.returning.back().return_torque, g.returning.front().return_torque);
}

// Torque steer: equal driveshaft angles cancel; unequal ones leave T (sin(theta_R + lambda) - sin(theta_L +
// lambda)) about the kingpins (the model in the header).
TEST(KingpinGeometry, TorqueSteerCancelsForEqualShaftAngles) {
  auto s = testing::RackSteering();
  s.driveshaft_angle_left = s.driveshaft_angle_right = 4 * kDeg;
  auto g = AnalyseGeometry(ResolveLayout(testing::Hatchback(), s));
  ASSERT_TRUE(g.torque_steer.has_value());
  EXPECT_NEAR(g.torque_steer->steering_wheel_torque, 0.0, 1e-9);
  s.driveshaft_angle_right = 8 * kDeg;
  g = AnalyseGeometry(ResolveLayout(testing::Hatchback(), s));
  const auto& t = *g.torque_steer;
  const double T = 150.0 * 3.6 * 3.9 * 0.9 / 2.0;
  EXPECT_NEAR(t.moment_left + t.moment_right, T * (std::sin(20 * kDeg) - std::sin(16 * kDeg)), 1e-9);
  EXPECT_GT(t.steering_wheel_torque, 0.0);  // the net moment is anticlockwise: the car pulls left
  EXPECT_FALSE(AnalyseGeometry(ResolveLayout(testing::BookVan(), testing::BookVanSteering())).torque_steer);
}

TEST(SteerByWire, ScheduleFollowsTheTable) {
  SteerByWireParameters p{LinearTable({0.0, 60 / 3.6, 120 / 3.6}, {10.0, 14.0, 18.0})};
  const auto s = SteerByWireSchedule(p, 35 * kDeg, 120 / 3.6, 5, 0.02, 2.6);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_NEAR(s[2].ratio, 14.0, 1e-12);
  EXPECT_NEAR(s[0].turns_lock_to_lock, 2 * 35 * kDeg * 10.0 / (2 * kPi), 1e-12);
  ASSERT_TRUE(s[4].yaw_gain_per_steering_wheel.has_value());
  const double v = 120 / 3.6;
  EXPECT_NEAR(*s[4].yaw_gain_per_steering_wheel,
              v / (2.6 * (1 + 0.02 * v * v / (kStandardGravity * 2.6))) / 18.0, 1e-12);
  EXPECT_THROW(SteerByWireSchedule(p, 0.0, 10.0, 5, std::nullopt, 2.6), InputError);
}

}  // namespace
}  // namespace chassis::steering
