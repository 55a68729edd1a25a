#include "chassis/steering/ackermann.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::steering {
namespace {

constexpr double kDeg = kPi / 180.0;

// The defining relation cot(delta_o) - cot(delta_i) = t / L (book section 2.3.2) holds to rounding (1e-12).
TEST(Ackermann, IdealOuterAngleSatisfiesTheAckermannRelation) {
  const double t = 1.49, L = 2.6;
  for (double inner = 1.0; inner < 60.0; inner += 7.0) {
    const double o = IdealOuterAngle(inner * kDeg, t, L);
    EXPECT_NEAR(1.0 / std::tan(o) - 1.0 / std::tan(inner * kDeg), t / L, 1e-12);
    EXPECT_NEAR(IdealInnerAngle(o, t, L), inner * kDeg, 1e-12);  // inverse
    EXPECT_LT(o, inner * kDeg);
  }
  EXPECT_EQ(IdealOuterAngle(0.0, t, L), 0.0);
  EXPECT_EQ(IdealInnerAngle(0.0, t, L), 0.0);
}

// Small angles: delta_i - delta_o = (t / L) delta^2 to second order (expansion of the relation).
TEST(Ackermann, SmallAngleDifferenceIsTOverLDeltaSquared) {
  const double t = 1.5, L = 2.5, d = 1e-3;
  EXPECT_NEAR((d - IdealOuterAngle(d, t, L)) / (d * d), t / L, 1e-3 * t / L);
}

TEST(Ackermann, PercentageIsHundredForIdealAndZeroForParallel) {
  const double t = 1.49, L = 2.6, i = 35.0 * kDeg;
  EXPECT_NEAR(AckermannPercentage(i, IdealOuterAngle(i, t, L), t, L), 100.0, 1e-10);
  EXPECT_NEAR(AckermannPercentage(i, i, t, L), 0.0, 1e-12);
  EXPECT_LT(AckermannPercentage(i, i + 0.01, t, L), 0.0);
  EXPECT_THROW(AckermannPercentage(0.0, 0.0, t, L), InputError);
}

// Closed form with round numbers: delta_o = 30 deg, L = 2.5 m: the outer kingpin is L / sin(30) = 5 m from
// the centre, the contact centre d = 20 mm further: D = 2 (5 + 0.02) = 10.04 m. Wall to wall with f = 0.8 m,
// w = 1.8 m, t = 1.5 m: lateral = L / tan(30) - 0.75 + 0.9, D = 2 hypot(3.3, that).
TEST(Ackermann, TurningCircleClosedForm) {
  const auto c = TurningCircleFor(30.0 * kDeg, 1.5, 2.5, 0.02, 0.8, 1.8);
  EXPECT_NEAR(c.kerb_to_kerb, 10.04, 1e-12);
  const double lateral = 2.5 / std::tan(30.0 * kDeg) - 0.75 + 0.9;
  ASSERT_TRUE(c.wall_to_wall.has_value());
  EXPECT_NEAR(*c.wall_to_wall, 2.0 * std::hypot(3.3, lateral), 1e-12);
  EXPECT_GT(*c.wall_to_wall, c.kerb_to_kerb);
  EXPECT_FALSE(TurningCircleFor(30.0 * kDeg, 1.5, 2.5, 0.02).wall_to_wall.has_value());
}

TEST(Ackermann, BadInputsAreErrors) {
  EXPECT_THROW(IdealOuterAngle(95.0 * kDeg, 1.5, 2.5), InputError);
  EXPECT_THROW(IdealOuterAngle(10.0 * kDeg, -1.5, 2.5), InputError);
  EXPECT_THROW(IdealInnerAngle(80.0 * kDeg, 1.5, 2.5),
               InputError);  // the ideal inner wheel would pass 90 deg
  EXPECT_THROW(TurningCircleFor(0.0, 1.5, 2.5, 0.0), InputError);
}

}  // namespace
}  // namespace chassis::steering
