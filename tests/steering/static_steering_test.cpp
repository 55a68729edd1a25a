#include "chassis/steering/static_steering.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "steering/test_layouts.hpp"

namespace chassis::steering {
namespace {

using testing::kDeg;

// Book example E2.1 part 1 (section 2.7): W = 1200 kg per wheel, lambda = 12 deg, a = 250 mm, d = 25 mm,
// mu_e = 0.58, steer 28 deg (left) and 45 deg (right). The book prints h = 87 mm, M_S = 594 N m,
// M_J = 28 and 42 N m, M_T = 622 and 636 N m (with g = 9.81; Chassis uses 9.80665, 0.04 % less: inside the
// printed digits). Tolerances: half the last printed digit.
TEST(StaticSteering, BookExampleE21ScrubAndJackingMoments) {
  const double W = 1200.0 * 9.81, d = 0.025, a = 0.250, lambda = 12.0 * kDeg;
  const double h = EffectiveScrubRadius(d, a);
  EXPECT_NEAR(h * 1000.0, 87.0, 0.5);
  EXPECT_NEAR(ScrubMoment(0.58, W, h), 594.0, 0.5);
  EXPECT_NEAR(JackingMoment(W, d, lambda, 28.0 * kDeg), 28.0, 0.5);
  EXPECT_NEAR(JackingMoment(W, d, lambda, 45.0 * kDeg), 42.0, 0.5);
  EXPECT_NEAR(ScrubMoment(0.58, W, h) + JackingMoment(W, d, lambda, 28.0 * kDeg), 622.0, 0.5);
  EXPECT_NEAR(ScrubMoment(0.58, W, h) + JackingMoment(W, d, lambda, 45.0 * kDeg), 636.0, 0.5);
}

// The same example through the whole analysis of the book's van, with the options the CLI passes.
TEST(StaticSteering, BookExampleThroughTheAnalysis) {
  const auto layout = ResolveLayout(testing::BookVan(), testing::BookVanSteering());
  EXPECT_NEAR(FrontWheelLoad(layout), 1200.0 * kStandardGravity, 1e-9);
  StaticSteeringOptions o;
  o.steer_left = 28.0 * kDeg;
  o.steer_right = 45.0 * kDeg;
  o.scrub_friction = 0.58;
  o.contact_patch_diameter = 0.250;
  const auto r = AnalyseStaticSteering(layout, o);
  EXPECT_TRUE(r.right_turn);
  EXPECT_NEAR(r.d_over_a, 0.1, 1e-12);  // the book's d/a
  EXPECT_NEAR(r.left.scrub_moment, 594.0, 0.5);
  EXPECT_NEAR(r.left.total_moment, 622.0, 0.5);
  EXPECT_NEAR(r.right.total_moment, 636.0, 0.5);
  EXPECT_EQ(r.scrub_friction_source, "option");
  // Steering-wheel torque of the box: T_SW = M_SB / (n eta) (book section 2.7.3), and the rim force.
  EXPECT_NEAR(r.steering_wheel_torque, r.steering_box_moment / (17.0 * 0.8), 1e-9);
  EXPECT_NEAR(r.rim_force, r.steering_wheel_torque / 0.2, 1e-9);
  // Kerb feedback: M = F r_a, reduced by the reverse efficiency.
  EXPECT_NEAR(r.kerb_moment, 5000.0 * layout.hub_lever, 1e-9);
  EXPECT_GT(r.kerb_feedback_torque, 0.0);
}

// The default mu_e curve passes through the book's one point (0.58 at d/a = 0.1) and falls with d/a.
TEST(StaticSteering, DefaultScrubFrictionCurve) {
  const auto& c = DefaultScrubFrictionCurve();
  EXPECT_NEAR(c(0.1), 0.58, 1e-15);
  for (double x = 0.0; x < 1.2; x += 0.05) EXPECT_GE(c(x), c(x + 0.05));
  const auto layout = ResolveLayout(testing::BookVan(), testing::BookVanSteering());
  const auto r = AnalyseStaticSteering(layout);
  EXPECT_NEAR(r.scrub_friction, 0.58, 1e-12);  // d/a = 25 / 250 = 0.1 again
  EXPECT_EQ(r.scrub_friction_source, "default curve of d/a");
}

// Virtual work, second method for the force chain: the steering-wheel torque times a small steering-wheel
// rotation equals the kingpin moments' work divided by the efficiency.
TEST(StaticSteering, SteeringWheelTorqueByVirtualWork) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  const auto r = AnalyseStaticSteering(layout);
  const double h = 1e-7;                                                      // m of rack
  const auto s0 = r.position, s1 = layout.linkage.AtInput(r.position.x - h);  // further into the right turn
  const double work = r.left.total_moment * std::abs(s1.steer_left - s0.steer_left) +
                      r.right.total_moment * std::abs(s1.steer_right - s0.steer_right);
  const double dtheta = std::abs(SteeringWheelAngle(layout, s1.x) - SteeringWheelAngle(layout, s0.x));
  EXPECT_NEAR(r.steering_wheel_torque * dtheta * 0.9, work, 1e-5 * work);
}

// A symmetric vehicle needs the same torque at full lock either way.
TEST(StaticSteering, LeftAndRightLockNeedTheSameTorque) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  const auto right = AnalyseStaticSteering(layout);
  StaticSteeringOptions o;
  o.steer_left = right.right.steer_angle;  // mirror: left inner
  o.steer_right = right.left.steer_angle;
  const auto left = AnalyseStaticSteering(layout, o);
  EXPECT_FALSE(left.right_turn);
  EXPECT_NEAR(left.steering_wheel_torque, right.steering_wheel_torque, 1e-9 * right.steering_wheel_torque);
}

TEST(StaticSteering, BadOptionsAreErrorsNamingThem) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  StaticSteeringOptions o;
  o.steer_left = 10.0 * kDeg;  // only one angle
  EXPECT_THROW(AnalyseStaticSteering(layout, o), InputError);
  o = {};
  o.scrub_friction = -0.2;
  try {
    AnalyseStaticSteering(layout, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scrub friction mu_e = -0.2 is outside (0, 1.5]"), std::string::npos) << e.what();
  }
  o = {};
  o.contact_patch_diameter = 0.01;
  EXPECT_THROW(AnalyseStaticSteering(layout, o), InputError);
  // No tyre size and no contact patch: the error says which key to give.
  auto v = testing::Hatchback();
  v.tyres.size.clear();
  const auto bare = ResolveLayout(v, testing::RackSteering());
  try {
    AnalyseStaticSteering(bare);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("steering.contact_patch_diameter"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chassis::steering
