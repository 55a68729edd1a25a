#include "chassis/steering/bump_steer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "steering/test_layouts.hpp"

namespace chassis::steering {
namespace {

SteeringLayout WithBump(const BumpSteerGeometry& b) {
  auto s = testing::RackSteering();
  s.bump_steer = b;
  return ResolveLayout(testing::Hatchback(), s);
}

// With the track rod's inner joint at the carrier's pivot both joints move on the same arc: no bump steer at
// any travel (an identity of the geometry, 1e-12 rad).
TEST(BumpSteer, RodOnTheArcOfTheCarrierGivesNoBumpSteer) {
  const BumpSteerGeometry b{0.38, 0.30, 0.66, 0.29, 0.38, 0.30};
  const auto layout = WithBump(b);
  for (double z = -0.08; z <= 0.08; z += 0.02) EXPECT_NEAR(BumpToeIn(layout, b, z), 0.0, 1e-12);
  const auto r = AnalyseBumpSteer(layout);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->bump_steer_gradient, 0.0, 1e-9);
  EXPECT_NEAR(r->roll_steer, 0.0, 1e-9);
}

// Roll steer from bump steer: opposite travel +/- phi t/2 on the two wheels gives, to first order,
// d delta / d phi = (d toe-in / dz) t / 2 (5e-4 relative for the finite differences).
TEST(BumpSteer, RollSteerFollowsFromTheBumpSteerGradient) {
  const BumpSteerGeometry b{0.38, 0.30, 0.66, 0.29, 0.36, 0.22};
  const auto layout = WithBump(b);
  const auto r = AnalyseBumpSteer(layout);
  ASSERT_TRUE(r.has_value());
  EXPECT_NE(r->bump_steer_gradient, 0.0);
  EXPECT_NEAR(r->roll_steer, r->bump_steer_gradient * 1.53 / 2.0, 5e-4 * std::abs(r->roll_steer));
  EXPECT_EQ(r->curve.size(), 17u);
  EXPECT_NEAR(r->curve[8].toe_in, 0.0, 1e-12);  // static position
}

TEST(BumpSteer, BadInputsAreErrors) {
  const BumpSteerGeometry b{0.38, 0.30, 0.66, 0.29, 0.36, 0.22};
  const auto layout = WithBump(b);
  EXPECT_THROW(AnalyseBumpSteer(layout, 0.5), InputError);
  // A carrier swinging about a far inboard pivot lifts the joint almost with the wheel: 0.4 m of bump lifts
  // it by about 0.34 m, beyond the 0.28 m track rod's reach.
  EXPECT_THROW(BumpToeIn(layout, {0.38, 0.30, 0.66, 0.29, 0.0, 0.29}, 0.4), InputError);
  EXPECT_FALSE(AnalyseBumpSteer(ResolveLayout(testing::Hatchback(), testing::RackSteering())).has_value());
}

}  // namespace
}  // namespace chassis::steering
