#include "chassis/steering/steering_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/steering/steering_ratio.hpp"
#include "steering/test_layouts.hpp"

namespace chassis::steering {
namespace {

using testing::kDeg;

std::string FirstIssue(const mechanics::Vehicle& v, const SteeringParameters& s) {
  const auto issues = CheckSteeringOnVehicle(v, s);
  return issues.empty() ? std::string() : issues.front().key + " | " + issues.front().message;
}

TEST(SteeringLayout, ResolvesDefaultsFromTheVehicle) {
  const auto l = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  EXPECT_NEAR(l.kingpin_track, 1.53 - 2 * 0.020, 1e-15);
  EXPECT_NEAR(l.castor_trail, 0.30 * std::tan(4 * kDeg), 1e-15);
  EXPECT_NEAR(l.hub_lever, (0.020 + 0.30 * std::tan(12 * kDeg)) * std::cos(12 * kDeg), 1e-15);
  EXPECT_NEAR(*l.contact_patch_diameter, 0.205, 1e-15);  // the tyre width, as the book's example takes it
  EXPECT_NEAR(l.pneumatic_trail, 0.205 / 6.0, 1e-15);
  EXPECT_NEAR(l.rack_gain, kPi * 7 * 2.5e-3, 1e-15);
  EXPECT_NEAR(l.front_axle_load, 1450.0 * kStandardGravity * 1.56 / 2.6, 1e-9);
  EXPECT_NEAR(l.yaw_inertia, 1450.0 * 1.04 * 1.56, 1e-9);
  EXPECT_NEAR(*l.front_drive_torque_per_wheel, 150.0 * 3.6 * 3.9 * 0.9 / 2.0, 1e-9);
  EXPECT_FALSE(l.notes.empty());
}

// An overall ratio given instead of a pinion comes back out of the ratio analysis (1e-12 relative).
TEST(SteeringLayout, GivenOverallRatioIsReproduced) {
  auto s = testing::RackSteering();
  s.pinion_teeth.reset();
  s.pinion_module.reset();
  s.overall_ratio = 16.0;
  const auto l = ResolveLayout(testing::Hatchback(), s);
  EXPECT_NEAR(AnalyseRatios(l).overall_ratio, 16.0, 1e-12);
  // On centre the ratio of a rack is (2 pi / c) / (d delta_mean / dx).
  const auto r = AnalyseRatios(ResolveLayout(testing::Hatchback(), testing::RackSteering()));
  EXPECT_GT(r.overall_ratio, 10.0);
  EXPECT_LT(r.overall_ratio, 20.0);
  EXPECT_GT(r.mean_ratio_to_lock, 0.0);
}

TEST(SteeringLayout, BoxRatioAndTurns) {
  const auto l = ResolveLayout(testing::BookVan(), testing::BookVanSteering());
  EXPECT_EQ(l.linkage.kind(), LinkageKind::kFourBar);
  const auto r = AnalyseRatios(l);
  // On centre: theta = n asin(x / r_p), x = l sin(delta_L): i = n l / r_p for the drag-link side, and the
  // mean with the right wheel (same rate on centre by symmetry).
  EXPECT_NEAR(r.overall_ratio, 17.0 * 0.15 / 0.14, 1e-9);
  EXPECT_NEAR(r.turns_lock_to_lock, 2.0 * SteeringWheelAngle(l, l.lock_input) / (2 * kPi), 1e-12);
  ASSERT_TRUE(r.pitman_sweep.has_value());
  EXPECT_NEAR(std::sin(*r.pitman_sweep) * 0.14, 0.15 * std::sin(45 * kDeg), 1e-12);
}

// Bad inputs answered with the key, the value and what is allowed.
TEST(SteeringLayout, LockBeyondTheDeadCentreNamesTheKey) {
  auto s = testing::RackSteering();
  s.steering_arm_angle = 25 * kDeg;
  s.max_steer_inner = 64 * kDeg;
  const std::string m = FirstIssue(testing::Hatchback(), s);
  EXPECT_NE(m.find("steering.max_steer_inner | steering.max_steer_inner = 64 deg"), std::string::npos) << m;
  EXPECT_NE(m.find("dead centre"), std::string::npos) << m;
  EXPECT_THROW(ResolveLayout(testing::Hatchback(), s), InputError);
}

TEST(SteeringLayout, NegativeAndInconsistentLengthsNameTheKey) {
  auto s = testing::RackSteering();
  s.steering_arm_length = -0.13;
  EXPECT_NE(FirstIssue(testing::Hatchback(), s).find("steering.steering_arm_length = -130 mm is outside"),
            std::string::npos)
      << FirstIssue(testing::Hatchback(), s);
  s = testing::RackSteering();
  s.rack_length = 1.6;  // wider than the kingpins
  EXPECT_NE(FirstIssue(testing::Hatchback(), s).find("steering.rack_length"), std::string::npos);
  s = testing::RackSteering();
  s.kingpin_track = 1.45;
  EXPECT_EQ(FirstIssue(testing::Hatchback(), s), "");  // inside the front track: allowed
  s.kingpin_track = 2.2;
  EXPECT_NE(FirstIssue(testing::Hatchback(), s).find("does not fit the front track"), std::string::npos);
  auto b = testing::BookVanSteering();
  b.pitman_arm_length = 0.05;  // cannot move the drag link to the lock
  EXPECT_NE(FirstIssue(testing::BookVan(), b).find("steering.pitman_arm_length"), std::string::npos)
      << FirstIssue(testing::BookVan(), b);
}

TEST(SteeringLayout, RackGainSpecificationsAreExclusive) {
  auto s = testing::RackSteering();
  s.rack_gain = 0.045;
  EXPECT_NE(FirstIssue(testing::Hatchback(), s).find("give only one of"), std::string::npos);
  s.pinion_teeth.reset();
  s.pinion_module.reset();
  EXPECT_EQ(FirstIssue(testing::Hatchback(), s), "");
  s.rack_gain.reset();
  EXPECT_NE(FirstIssue(testing::Hatchback(), s).find("the rack gain is missing"), std::string::npos);
  s = testing::RackSteering();
  s.pinion_module.reset();
  EXPECT_NE(FirstIssue(testing::Hatchback(), s).find("go together"), std::string::npos);
}

TEST(SteeringLayout, PitmanArmDeadCentreInTheDrive) {
  const auto l = ResolveLayout(testing::BookVan(), testing::BookVanSteering());
  EXPECT_THROW(SteeringWheelAngle(l, 0.2), InputError);
  EXPECT_NEAR(InputForSteeringWheel(l, SteeringWheelAngle(l, 0.05)), 0.05, 1e-15);
}

}  // namespace
}  // namespace chassis::steering
