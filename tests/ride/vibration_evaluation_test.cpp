#include "chassis/ride/vibration_evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::ride {
namespace {

std::vector<double> Sine(double amplitude, double f, double fs, double seconds) {
  std::vector<double> x(static_cast<std::size_t>(seconds * fs));
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = amplitude * std::sin(2 * kPi * f * static_cast<double>(i) / fs);
  return x;
}

TEST(VibrationEvaluation, SineHasItsClosedForms) {
  // Closed forms for a_w = A sin(2 pi f t) over whole periods: r.m.s. A / sqrt 2, crest factor sqrt 2, MTVV = r.m.s.
  // (whole periods in every 1 s window at f = 4 Hz), VDV = A (3 T / 8)^1/4 since the mean of sin^4 is 3/8.
  // Rectangle-rule sums of a sampled sine over whole periods are exact to rounding (1e-12 relative).
  const double a = 0.8, fs = 1000.0, t = 60.0;
  const auto r = EvaluateWeighted(Sine(a, 4.0, fs, t), fs);
  EXPECT_NEAR(r.weighted_rms, a / std::sqrt(2.0), 1e-12);
  // The sample nearest the crest is half a sample off it at 4 Hz / 1 kHz: peak = A cos(pi / 250) = 0.99992 A.
  EXPECT_NEAR(r.crest_factor, std::sqrt(2.0) * std::cos(kPi / 250.0), 1e-9);
  EXPECT_NEAR(r.mtvv, a / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.vdv, a * std::pow(3.0 * t / 8.0, 0.25), 1e-10);
  EXPECT_NEAR(r.vdv_ratio, std::pow(3.0 / 8.0, 0.25) * std::sqrt(2.0), 1e-10);  // 1.107: below 1.75
  EXPECT_FALSE(r.additional_methods);
  EXPECT_EQ(r.duration, t);
  EXPECT_EQ(r.running_rms.size(), 60000u);
}

TEST(VibrationEvaluation, ShockCallsForTheAdditionalMethods) {
  // A 1 s burst of 10 m/s^2 in 60 s of 0.1 m/s^2: crest factor and MTVV / a_w exceed ISO 2631-1's limits (9, 1.5).
  auto x = Sine(0.1 * std::sqrt(2.0), 4.0, 1000.0, 60.0);
  for (std::size_t i = 30000; i < 31000; ++i) x[i] = 10.0 * std::sin(2 * kPi * 4.0 * static_cast<double>(i) / 1000.0);
  const auto r = EvaluateWeighted(x, 1000.0);
  EXPECT_TRUE(r.additional_methods);
  EXPECT_GT(r.crest_factor, 9.0);
  EXPECT_GT(r.mtvv_ratio, 1.5);
  // The 1 s window that holds the burst exactly has the burst's r.m.s.: 10 / sqrt 2.
  EXPECT_NEAR(r.mtvv, 10.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(r.mtvv_time, 30.999, 1e-9);
}

TEST(VibrationEvaluation, WeightingIsAppliedFirst) {
  // A 1 m/s^2 amplitude sine at 5 Hz through Wk: a_w = W(5 Hz) / sqrt 2 (digital filter within 0.5 %, see the
  // weighting tests), after 10 s settling of the 0.4 Hz high pass.
  VibrationOptions o;
  o.settle_time = 10.0;
  const auto r = EvaluateVibration(Sine(1.0, 5.0, 1000.0, 70.0), 1000.0, Weighting::kWk, o);
  EXPECT_NEAR(r.weighted_rms, WeightingFactor(Weighting::kWk, 5.0) / std::sqrt(2.0), 0.005);
}

TEST(VibrationEvaluation, ComfortReactionsOfAnnexC) {
  using V = std::vector<std::string>;
  EXPECT_EQ(ComfortReactions(0.2), V{"not uncomfortable"});
  EXPECT_EQ(ComfortReactions(0.4), V{"a little uncomfortable"});
  EXPECT_EQ(ComfortReactions(0.55), (V{"a little uncomfortable", "fairly uncomfortable"}));
  EXPECT_EQ(ComfortReactions(1.0), V{"uncomfortable"});
  EXPECT_EQ(ComfortReactions(1.5), (V{"uncomfortable", "very uncomfortable"}));
  EXPECT_EQ(ComfortReactions(3.0), V{"extremely uncomfortable"});
  EXPECT_THROW(ComfortReactions(-1.0), InputError);
}

TEST(VibrationEvaluation, BadInput) {
  EXPECT_THROW(EvaluateWeighted(std::vector<double>(100, 0.0), 1000.0), InputError);  // shorter than 1 s
  VibrationOptions o;
  o.integration_time = 0.0;
  EXPECT_THROW(EvaluateWeighted(std::vector<double>(2000, 0.0), 1000.0, o), InputError);
  EXPECT_THROW(EvaluateWeighted(std::vector<double>(2000, 0.0), 0.0), InputError);
  std::vector<double> bad(2000, 0.0);
  bad[5] = std::nan("");
  EXPECT_THROW(EvaluateWeighted(bad, 1000.0), InputError);
}

}  // namespace
}  // namespace chassis::ride
