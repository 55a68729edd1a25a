#include "chassis/steering/aligning_moments.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "steering/test_layouts.hpp"

namespace chassis::steering {
namespace {

// Each term of the kingpin moments against its closed form (book section 2.8 terms as in the header).
TEST(AligningMoments, TermsClosedForm) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  WheelLoading w;
  w.load = 4000.0;
  w.lateral_force = 1500.0;
  w.ground_force = -300.0;
  w.hub_force = 200.0;
  w.steer = 3.0 * testing::kDeg;
  w.pneumatic_trail = 0.03;
  const auto m = MomentsAboutKingpin(layout, true, w);
  const double n = layout.castor_trail, d = 0.020, l = 12 * testing::kDeg, nu = 4 * testing::kDeg;
  EXPECT_NEAR(m.lateral, -(n + 0.03) * 1500.0, 1e-12);
  EXPECT_NEAR(m.kpi_lift, -4000.0 * d * std::sin(l) * std::cos(l) * std::sin(w.steer), 1e-12);
  EXPECT_NEAR(m.castor_load, -4000.0 * (d * std::sin(nu) + n * std::sin(l)) * std::cos(w.steer), 1e-12);
  EXPECT_NEAR(m.longitudinal, -layout.hub_lever * 200.0 + d * 300.0, 1e-12);
  EXPECT_NEAR(m.total, m.lateral + m.kpi_lift + m.castor_load + m.longitudinal, 1e-12);
  // The right wheel's load and longitudinal terms are mirrored.
  const auto r = MomentsAboutKingpin(layout, false, w);
  EXPECT_NEAR(r.castor_load, -m.castor_load, 1e-12);
  EXPECT_NEAR(r.longitudinal, -m.longitudinal, 1e-12);
  EXPECT_NEAR(r.lateral, m.lateral, 1e-12);
}

// In a steady left turn the moments return the wheels (negative, clockwise), and the rack must push to hold
// the turn; the torque rises with lateral acceleration at small a_y and the curve ends before the tyres
// saturate.
TEST(AligningMoments, SteadyTurnTorqueRisesWithLateralAcceleration) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  const auto r = AnalyseMovingSteering(layout);
  ASSERT_GE(r.curve.size(), 5u);
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_GT(r.curve[i].steering_wheel_torque, r.curve[i - 1].steering_wheel_torque);
    EXPECT_LT(r.curve[i].moments_left.lateral + r.curve[i].moments_right.lateral, 0.0);
  }
  EXPECT_GT(r.torque_gradient, 0.0);
  const auto& q = r.curve.front();
  EXPECT_NEAR(q.left.lateral_force + q.right.lateral_force, 1450.0 * q.lateral_acceleration * 1.56 / 2.6,
              1e-9);
  EXPECT_NEAR(q.left.load + q.right.load, 2.0 * FrontWheelLoad(layout), 1e-9);
  // The brush tyre's trail falls with slip from a0 / 3.
  EXPECT_LT(r.curve.back().right.pneumatic_trail, layout.pneumatic_trail);
  ASSERT_TRUE(q.slip_angle.has_value());
}

// Without a cornering stiffness the trail is the layout's constant and the steer the Ackermann L / R.
TEST(AligningMoments, ConstantTrailWithoutATyreModel) {
  auto v = testing::Hatchback();
  v.tyres.cornering_stiffness.reset();
  v.tyres.cornering_stiffness_rear.reset();
  const auto layout = ResolveLayout(v, testing::RackSteering());
  const auto q = SteadyTurnSteering(layout, 10.0, 50.0);
  EXPECT_NEAR(q.steer, 2.6 / 50.0, 1e-12);
  EXPECT_EQ(q.right.pneumatic_trail, layout.pneumatic_trail);
  EXPECT_FALSE(q.slip_angle.has_value());
  EXPECT_THROW(SteadyTurnSteering(layout, 10.0, 1.0), InputError);  // tighter than the lock
}

}  // namespace
}  // namespace chassis::steering
