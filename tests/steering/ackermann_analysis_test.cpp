#include "chassis/steering/ackermann_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "steering/test_layouts.hpp"

namespace chassis::steering {
namespace {

using testing::kDeg;

// A four-bar (one-piece track rod) on the hatchback: type box without rack_length.
SteeringLayout FourBarLayout(double beta) {
  auto s = testing::BookVanSteering();
  s.steering_arm_angle = beta;
  return ResolveLayout(testing::Hatchback(), s);
}

// On centre the four-bar gives delta_i - delta_o = (t tan(beta) / r) delta^2 (derivation in the header); with
// tan(beta) = r / L, r = t - 2 l sin(beta), it matches the ideal t delta^2 / L: zero Ackermann error to
// second order. Both the linkage and the ideal relation are their own mirror images (inverse(f)(x) = -f(-x):
// the right turn is the left turn mirrored), which ties the cubic coefficient to the quadratic one (b = a^2
// for f(x) = x - a x^2 + b x^3 + ...), so matching the second order matches the third: the error is quartic.
// Checked at delta = 0.01 and 0.005 rad: the error falls by 16 between them (within 1 for the next order),
// and error / delta^2 is below 2 % of t / L.
TEST(AckermannAnalysis, FourBarIsIdealOnCentreWhenTanBetaIsTrackRodOverWheelbase) {
  const double t = 1.53 - 2 * 0.025, L = 2.6, l = 0.15;
  // Solve tan(beta) = (t - 2 l sin(beta)) / L by fixed-point iteration (a contraction: |d/dbeta| ~ 2 l / L <
  // 1).
  double beta = 0.3;
  for (int i = 0; i < 100; ++i) beta = std::atan((t - 2 * l * std::sin(beta)) / L);
  const auto layout = FourBarLayout(beta);
  ASSERT_NEAR(layout.kingpin_track, t, 1e-12);
  auto error = [&](double d) {
    const auto s = layout.linkage.AtInnerAngle(d, true);
    return s.steer_right - IdealOuterAngle(d, t, L);
  };
  const double e1 = error(0.01), e2 = error(0.005);
  EXPECT_LT(std::abs(e1) / (0.01 * 0.01), 0.02 * t / L);
  EXPECT_NEAR(e1 / e2, 16.0, 1.0);  // quartic: halving delta divides the error by 16

  // The rule of thumb tan(beta) = t / (2 L) (arm lines meeting at the rear axle centre) gives L tan(beta) / r
  // of the ideal second-order difference: about half.
  const double beta_rule = std::atan(t / (2 * L));
  const auto rule = FourBarLayout(beta_rule);
  const double d = 0.005;
  const auto s = rule.linkage.AtInnerAngle(d, true);
  const double fraction = (d - s.steer_right) / (d - IdealOuterAngle(d, t, L));
  const double r = t - 2 * l * std::sin(beta_rule);
  EXPECT_NEAR(fraction, L * std::tan(beta_rule) / r, 0.01);
}

TEST(AckermannAnalysis, CurveAndLockFiguresAreConsistent) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  const auto r = AnalyseAckermann(layout);
  ASSERT_EQ(r.curve.size(), 41u);
  EXPECT_EQ(r.curve.front().inner, 0.0);
  EXPECT_EQ(r.curve.front().outer_actual, 0.0);
  EXPECT_NEAR(r.curve.back().inner, 40.0 * kDeg, 1e-12);
  for (const auto& p : r.curve) {
    EXPECT_NEAR(p.error, p.outer_actual - p.outer_ideal, 1e-15);
    EXPECT_LE(std::abs(p.error), r.max_abs_error);
  }
  EXPECT_NEAR(r.ackermann_pct,
              100 * (r.lock_inner - r.lock_outer_actual) / (r.lock_inner - r.lock_outer_ideal), 1e-9);
  // The kerb-to-kerb circle from the linkage's outer angle (SAE J695 form).
  EXPECT_NEAR(r.turning_circle.kerb_to_kerb, 2 * (2.6 / std::sin(r.lock_outer_actual) + 0.02), 1e-12);
  // Less than ideal Ackermann at the lock turns the outer wheel more, which gives a tighter circle.
  EXPECT_LT(r.turning_circle.kerb_to_kerb, r.turning_circle_ideal.kerb_to_kerb);
  EXPECT_GT(r.max_inner_reach, r.lock_inner);
  EXPECT_GT(r.min_transmission_angle, 0.0);
}

// The optimiser: the RMS error at its arm angle is no larger than at neighbours 0.5 deg either side, and
// smaller than the vehicle's.
TEST(AckermannAnalysis, OptimumArmAngleIsALocalMinimumOfTheRmsError) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  AckermannOptions o;
  o.optimise_range = 30.0 * kDeg;
  const auto r = AnalyseAckermann(layout, o);
  ASSERT_TRUE(r.optimum.has_value());
  const auto& best = *r.optimum;
  EXPECT_NEAR(best.range, 30.0 * kDeg, 1e-15);
  for (double delta : {-0.5 * kDeg, 0.5 * kDeg}) {
    const auto e = RmsAckermannError(layout, best.arm_angle + delta, best.range);
    ASSERT_TRUE(e.has_value());
    EXPECT_LE(best.rms_error, *e + 1e-12);
  }
  EXPECT_LT(best.rms_error, best.current_rms_error);
  EXPECT_NEAR(*RmsAckermannError(layout, best.arm_angle, best.range), best.rms_error, 1e-12);
  EXPECT_GT(best.evaluations, 50);
}

TEST(AckermannAnalysis, BadOptionsAreErrors) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  AckermannOptions o;
  o.points = 1;
  EXPECT_THROW(AnalyseAckermann(layout, o), InputError);
  o.points = 11;
  o.optimise_range = 60.0 * kDeg;  // beyond the 40 deg lock
  EXPECT_THROW(AnalyseAckermann(layout, o), InputError);
}

TEST(AckermannAnalysis, ExplanationCarriesTheNumbersUsed) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  Explanation e;
  const auto r = AnalyseAckermann(layout, {}, &e);
  ASSERT_FALSE(e.empty());
  const auto& steps = e.groups().front().steps;
  EXPECT_EQ(steps.front().reference, "book section 2.3.2");
  EXPECT_NEAR(steps.front().result.value, r.lock_outer_ideal / kDeg, 1e-9);
}

}  // namespace
}  // namespace chassis::steering
