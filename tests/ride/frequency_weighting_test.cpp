#include "chassis/ride/frequency_weighting.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::ride {
namespace {

// Half a unit of the last digit printed with three significant figures (four at 1000 and above), widened to 0.1 %
// for the standard's own rounding of intermediate values (one entry, Wk at 16 Hz, is 768 where the filters give
// 768.7).
double PrintedTolerance(double printed) {
  const double unit = printed >= 1000.0 ? 1.0 : std::pow(10.0, std::floor(std::log10(printed)) - 2.0);
  return std::max(0.6 * unit, 1e-3 * printed);
}

struct TableRow {
  double f;       // nominal one-third-octave band frequency, Hz
  double factor;  // weighting factor x 1000
};

void ExpectTable(Weighting w, const std::vector<TableRow>& rows) {
  for (const auto& r : rows)
    EXPECT_NEAR(1000.0 * WeightingFactor(w, r.f), r.factor, PrintedTolerance(r.factor))
        << WeightingName(w) << " at " << r.f << " Hz";
}

TEST(FrequencyWeighting, WkMatchesIsoTable3) {
  // ISO 2631-1:1997 Table 3, principal weighting Wk (factors x 1000 at the nominal band frequencies; the table is
  // computed from the Table A.2 filters at the nominal frequencies, e.g. 768 at 16 Hz where 15.85 Hz would give 774).
  ExpectTable(Weighting::kWk,
              {{0.1, 31.2},   {0.125, 48.6}, {0.16, 79.0}, {0.2, 121},  {0.25, 182},  {0.315, 263}, {0.4, 352},
               {0.5, 418},    {0.63, 459},   {0.8, 477},   {1.0, 482},  {1.25, 484},  {1.6, 494},   {2.0, 531},
               {2.5, 631},    {3.15, 804},   {4.0, 967},   {5.0, 1039}, {6.3, 1054},  {8.0, 1036},  {10, 988},
               {12.5, 902},   {16, 768},     {20, 636},    {25, 513},   {31.5, 405},  {40, 314},    {50, 246},
               {63, 186},     {80, 132},     {100, 88.7},  {125, 54.0}, {160, 28.5},  {200, 15.2},  {250, 7.90},
               {315, 3.98},   {400, 1.95}});
}

TEST(FrequencyWeighting, WdMatchesIsoTable3) {
  // ISO 2631-1:1997 Table 3, Wd.
  ExpectTable(Weighting::kWd,
              {{0.1, 62.4},  {0.125, 97.3}, {0.16, 158},  {0.2, 243},   {0.25, 365},  {0.315, 530}, {0.4, 713},
               {0.5, 853},   {0.63, 944},   {0.8, 992},   {1.0, 1011},  {1.25, 1008}, {1.6, 968},   {2.0, 890},
               {2.5, 776},   {3.15, 642},   {4.0, 512},   {5.0, 409},   {6.3, 323},   {8.0, 253},   {12.5, 161},
               {16, 125},    {20, 100},     {25, 80.0},   {31.5, 63.2}, {40, 49.4},   {50, 38.8},   {63, 29.5},
               {80, 21.1},   {100, 14.1},   {125, 8.63},  {160, 4.55},  {200, 2.43},  {250, 1.26}});
}

TEST(FrequencyWeighting, WfMatchesIsoTable3) {
  // ISO 2631-1:1997 Table 3, Wf (motion sickness).
  ExpectTable(Weighting::kWf,
              {{0.02, 24.2}, {0.025, 37.7}, {0.0315, 59.7}, {0.04, 97.1}, {0.05, 157}, {0.063, 267}, {0.08, 461},
               {0.1, 695},   {0.125, 895},  {0.16, 1006},   {0.2, 992},   {0.25, 854}, {0.315, 619}, {0.4, 384},
               {0.5, 224},   {0.63, 116},   {0.8, 53.0},    {1.0, 23.5},  {1.25, 9.98}, {1.6, 3.77}, {2.0, 1.55}});
}

TEST(FrequencyWeighting, AsymptotesFollowTheFilterDefinitions) {
  // Closed forms of the products far from every corner: Wd ~ f4^2 / (f3 f) above f4 (velocity-proportional),
  // Wk -> (f5/f6)^2 on the plateau below the step, Wj -> 1 between its step and the low pass, Wc -> 1 below f4.
  EXPECT_NEAR(WeightingFactor(Weighting::kWd, 30.0), 2.0 * 2.0 / (2.0 * 30.0), 0.03 * 0.0667);
  EXPECT_NEAR(WeightingFactor(Weighting::kWk, 1.2), (2.37 / 3.35) * (2.37 / 3.35), 0.03);
  EXPECT_NEAR(WeightingFactor(Weighting::kWj, 20.0), 1.0, 0.02);
  EXPECT_NEAR(WeightingFactor(Weighting::kWc, 2.0), 1.0, 0.02);
  // BS 6841 Wb: K (f6/f5)^2 = 0.4 x 2.56 = 1.024 above its step (about 6 Hz, before the transition at 16 Hz).
  EXPECT_NEAR(WeightingFactor(Weighting::kWb, 6.3), 1.024, 0.04);
  EXPECT_NEAR(WeightingFactor(Weighting::kWb, 1.0), 0.4, 0.02);  // K below the step
  for (Weighting w : AllWeightings()) EXPECT_EQ(WeightingFactor(w, 0.0), 0.0) << WeightingName(w);
}

TEST(FrequencyWeighting, DigitalFilterMatchesTheAnalogueResponse) {
  // Second method: a sine through the bilinear biquads at fs = 1 kHz, amplitude measured after 20 s of settling.
  // Pre-warping makes each factor exact at its own corner; elsewhere the warped frequency shifts by
  // (fs/pi f) tan(pi f/fs) - 1, below 0.4 % up to 20 Hz (so 0.5 % here) and about 2 % at 50 Hz.
  const double fs = 1000.0;
  for (Weighting w : {Weighting::kWk, Weighting::kWd, Weighting::kWc, Weighting::kWj})
    for (double f : {0.8, 2.0, 5.0, 12.5, 20.0, 50.0}) {
      WeightingFilter filter(w, fs);
      double peak = 0.0;
      for (int i = 0; i < static_cast<int>(30 * fs); ++i) {
        const double y = filter.Step(std::sin(2 * kPi * f * i / fs));
        if (i > 20 * fs) peak = std::max(peak, std::abs(y));
      }
      const double expected = WeightingFactor(w, f);
      EXPECT_NEAR(peak, expected, (f > 30 ? 0.03 : 0.005) * expected) << WeightingName(w) << " at " << f << " Hz";
    }
}

TEST(FrequencyWeighting, NamesAndBadInput) {
  EXPECT_EQ(ParseWeighting("Wk"), Weighting::kWk);
  EXPECT_EQ(ParseWeighting("wd"), Weighting::kWd);
  EXPECT_EQ(ParseWeighting("f"), Weighting::kWf);
  EXPECT_EQ(ParseWeighting("Wb"), Weighting::kWb);
  try {
    ParseWeighting("Wz");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown frequency weighting 'Wz': give one of Wk, Wd, Wf, Wc, We, Wj, Wb, Wg (ISO 2631-1; Wb and Wg "
                 "from BS 6841)");
  }
  EXPECT_THROW(WeightingFactor(Weighting::kWk, -1.0), InputError);
  try {
    WeightingFilter(Weighting::kWk, 100.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too low for weighting Wk"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(WeightingFilter(Weighting::kWf, 10.0));  // Wf reaches 0.63 Hz only
  EXPECT_THROW(ApplyWeighting({0.0, std::nan("")}, 1000.0, Weighting::kWk), InputError);
}

TEST(FrequencyWeighting, ExplanationListsTheParameters) {
  Explanation e;
  ExplainWeighting(Weighting::kWk, {1.0, 8.0}, e);
  ASSERT_EQ(e.groups().size(), 1u);
  ASSERT_EQ(e.groups()[0].steps.size(), 5u);
  EXPECT_NEAR(e.groups()[0].steps[4].result.value, WeightingFactor(Weighting::kWk, 8.0), 1e-15);
}

}  // namespace
}  // namespace chassis::ride
