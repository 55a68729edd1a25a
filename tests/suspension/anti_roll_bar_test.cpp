#include "chassis/suspension/anti_roll_bar.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::suspension {
namespace {

// Anti-roll bar (book Sect. 3.4.2): a solid 22 mm bar, G = 79.3 GPa, L_a = 0.9 m: J = pi 0.022^4 / 32 =
// 2.29980e-8 m^4, k_t = 79.3e9 J / 0.9 = 2026.38 N m/rad. On 0.2 m arms with MR = 0.6 and t = 1.5 m:
// K_bar = k_t (0.6 * 1.5 / 0.2)^2 = 20.25 k_t. Closed forms, 1e-9 relative.
TEST(AntiRollBar, RatesFromTheBarGeometry) {
  AntiRollBar bar;
  bar.diameter = 0.022;
  bar.arm_length = 0.2;
  bar.active_length = 0.9;
  const double j = kPi * std::pow(0.022, 4) / 32.0;
  EXPECT_NEAR(BarTorsionalStiffness(bar), 79.3e9 * j / 0.9, 1e-9 * 2026.4);
  EXPECT_NEAR(BarTorsionalStiffness(bar), 2026.38, 0.005);  // the hand value, 6 digits
  EXPECT_NEAR(BarEndRate(bar), BarTorsionalStiffness(bar) / 0.04, 1e-9);
  EXPECT_NEAR(BarRollStiffness(bar, 1.5, 0.6), 20.25 * BarTorsionalStiffness(bar), 1e-9);
  // A tube of bore 11 mm keeps 1 - (1/2)^4 = 93.75 % of the solid bar's stiffness.
  AntiRollBar tube = bar;
  tube.inner_diameter = 0.011;
  EXPECT_NEAR(BarTorsionalStiffness(tube) / BarTorsionalStiffness(bar), 0.9375, 1e-12);
  Explanation e;
  ExplainBarRollStiffness(bar, 1.5, 0.6, "front", e);
  ASSERT_EQ(e.groups().size(), 1u);
  EXPECT_EQ(e.groups()[0].steps[1].equation, "K_bar = k_t (MR t / a)^2");
}

TEST(AntiRollBar, BadBarsAreInputErrors) {
  AntiRollBar bar;
  bar.diameter = 0.022;
  bar.arm_length = 0.2;
  bar.active_length = 0.9;
  bar.inner_diameter = 0.022;  // no wall
  EXPECT_THROW(BarTorsionalStiffness(bar), InputError);
  bar.inner_diameter = 0.0;
  EXPECT_THROW(BarRollStiffness(bar, 1.5, 0.0), InputError);
  bar.active_length = 0.0;
  EXPECT_THROW(BarTorsionalStiffness(bar), InputError);
}

}  // namespace
}  // namespace chassis::suspension
