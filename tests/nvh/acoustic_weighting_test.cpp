#include "chassis/nvh/acoustic_weighting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// IEC 61672-1:2013 Table 3: nominal frequency, A and C weightings in dB (computed by the standard at the exact
// base-10 frequency 1000 10^(x/10) and rounded to 0.1 dB), and the class 1 acceptance limits (upper, lower).
struct Row {
  double nominal, a, c, upper, lower;
};
const Row kTable3[] = {
    {10, -70.4, -14.3, 3.5, -kInf},   {12.5, -63.4, -11.2, 3.0, -kInf}, {16, -56.7, -8.5, 2.5, -4.5},
    {20, -50.5, -6.2, 2.5, -2.5},     {25, -44.7, -4.4, 2.5, -2.0},     {31.5, -39.4, -3.0, 2.0, -1.5},
    {40, -34.6, -2.0, 1.5, -1.5},     {50, -30.2, -1.3, 1.5, -1.5},     {63, -26.2, -0.8, 1.5, -1.5},
    {80, -22.5, -0.5, 1.5, -1.5},     {100, -19.1, -0.3, 1.5, -1.5},    {125, -16.1, -0.2, 1.5, -1.5},
    {160, -13.4, -0.1, 1.5, -1.5},    {200, -10.9, 0.0, 1.5, -1.5},     {250, -8.6, 0.0, 1.4, -1.4},
    {315, -6.6, 0.0, 1.4, -1.4},      {400, -4.8, 0.0, 1.4, -1.4},      {500, -3.2, 0.0, 1.4, -1.4},
    {630, -1.9, 0.0, 1.4, -1.4},      {800, -0.8, 0.0, 1.4, -1.4},      {1000, 0.0, 0.0, 1.1, -1.1},
    {1250, 0.6, 0.0, 1.4, -1.4},      {1600, 1.0, -0.1, 1.6, -1.6},     {2000, 1.2, -0.2, 1.6, -1.6},
    {2500, 1.3, -0.3, 1.6, -1.6},     {3150, 1.2, -0.5, 1.6, -1.6},     {4000, 1.0, -0.8, 1.6, -1.6},
    {5000, 0.5, -1.3, 2.1, -2.1},     {6300, -0.1, -2.0, 2.1, -2.6},    {8000, -1.1, -3.0, 2.1, -3.1},
    {10000, -2.5, -4.4, 2.6, -3.6},   {12500, -4.3, -6.2, 3.0, -6.0},   {16000, -6.6, -8.5, 3.5, -17.0},
    {20000, -9.3, -11.2, 4.0, -kInf},
};
// The limits above are the wider ones of the 2002 edition for 25 Hz .. 20 kHz; the 2013 edition narrowed them (e.g.
// +/-1.0 dB for 63 Hz .. 630 Hz, +/-0.7 dB at 1 kHz, +1.5/-2.5 dB at 8 kHz, +2.0/-3.0 dB at 10 kHz). The digital
// test below holds the filters to the narrower 2013 values where they differ.
const double kLimits2013[][3] = {  // nominal, upper, lower
    {31.5, 1.5, -1.5}, {40, 1.0, -1.0}, {50, 1.0, -1.0},    {63, 1.0, -1.0},    {80, 1.0, -1.0},  {100, 1.0, -1.0},
    {125, 1.0, -1.0},  {160, 1.0, -1.0}, {200, 1.0, -1.0},  {250, 1.0, -1.0},   {315, 1.0, -1.0}, {400, 1.0, -1.0},
    {500, 1.0, -1.0},  {630, 1.0, -1.0}, {800, 1.0, -1.0},  {1000, 0.7, -0.7},  {1250, 1.0, -1.0}, {1600, 1.0, -1.0},
    {2000, 1.0, -1.0}, {2500, 1.0, -1.0}, {3150, 1.0, -1.0}, {4000, 1.0, -1.0}, {5000, 1.5, -1.5}, {6300, 1.5, -2.0},
    {8000, 1.5, -2.5}, {10000, 2.0, -3.0},
};

double Exact(double nominal) { return 1000.0 * std::pow(10.0, std::round(10.0 * std::log10(nominal / 1000.0)) / 10.0); }

// The pole frequencies the standard prints (Annex E.4.1: 20.60, 107.7, 737.9, 12194 Hz, rounded).
TEST(AcousticWeighting, PoleFrequenciesOfAnnexE) {
  const WeightingPoles p = Iec61672Poles();
  EXPECT_NEAR(p.f1, 20.598997, 5e-6);
  EXPECT_NEAR(p.f2, 107.65265, 5e-5);
  EXPECT_NEAR(p.f3, 737.86223, 5e-5);
  EXPECT_NEAR(p.f4, 12194.217, 5e-3);
  // The 1 kHz constants of Eqs. E.1 and E.6: C1000 = -0.062 dB and A1000 = -2.000 dB, printed to 0.001 dB. The
  // analogue responses are 0 dB at 1 kHz by construction.
  EXPECT_NEAR(AnalogueWeightingDb(FrequencyWeighting::kA, 1000.0), 0.0, 1e-12);
}

// The analogue responses reproduce every entry of Table 3 to its printed 0.1 dB (half a unit: 0.05 dB).
TEST(AcousticWeighting, AnalogueResponsesMatchTable3) {
  for (const Row& r : kTable3) {
    const double f = Exact(r.nominal);
    EXPECT_NEAR(AnalogueWeightingDb(FrequencyWeighting::kA, f), r.a, 0.05 + 1e-9) << r.nominal;
    EXPECT_NEAR(AnalogueWeightingDb(FrequencyWeighting::kC, f), r.c, 0.05 + 1e-9) << r.nominal;
    EXPECT_EQ(AnalogueWeightingDb(FrequencyWeighting::kZ, f), 0.0);
  }
}

// The digital filters at 48 kHz are within the class 1 limits of the nominal values (2013 limits where given,
// else Table 3's) at every frequency of the table up to 10 kHz, and within 0.25 dB of the analogue response there
// (the minimax placement of the high pole leaves 0.23 dB at 10 kHz and 6.3 kHz).
TEST(AcousticWeighting, DigitalFiltersAt48kHzAreClass1To10kHz) {
  const double fs = 48000.0;
  for (FrequencyWeighting w : {FrequencyWeighting::kA, FrequencyWeighting::kC}) {
    const std::vector<Biquad> q = DigitalWeighting(w, fs);
    for (const Row& r : kTable3) {
      if (r.nominal > 10000.0) continue;
      double upper = r.upper, lower = r.lower;
      for (const auto& l : kLimits2013)
        if (l[0] == r.nominal) upper = l[1], lower = l[2];
      const double f = Exact(r.nominal);
      const double g = ResponseDb(q, f, fs);
      const double nominal = w == FrequencyWeighting::kA ? r.a : r.c;
      EXPECT_LE(g, nominal + upper) << WeightingName(w) << " " << r.nominal;
      EXPECT_GE(g, nominal + lower) << WeightingName(w) << " " << r.nominal;
      EXPECT_NEAR(g, AnalogueWeightingDb(w, f), 0.25) << WeightingName(w) << " " << r.nominal;
    }
    EXPECT_NEAR(ResponseDb(q, 1000.0, fs), 0.0, 1e-12);
  }
}

// At 44.1 kHz the same holds to 10 kHz within the class 1 limits (a second sampling rate).
TEST(AcousticWeighting, DigitalFilterAt44100IsClass1To10kHz) {
  const std::vector<Biquad> q = DigitalWeighting(FrequencyWeighting::kA, 44100.0);
  for (const auto& l : kLimits2013) {
    double nominal = 0.0;
    for (const Row& r : kTable3)
      if (r.nominal == l[0]) nominal = r.a;
    const double g = ResponseDb(q, Exact(l[0]), 44100.0);
    EXPECT_LE(g, nominal + l[1]) << l[0];
    EXPECT_GE(g, nominal + l[2]) << l[0];
  }
}

// A sampled 1 kHz tone passes unchanged in level and a 100 Hz tone is attenuated by A(100 Hz) = -19.1 dB
// (second method: the time-domain filter against the table).
TEST(AcousticWeighting, SampledTonesAreWeighted) {
  const double fs = 48000.0;
  for (const double f : {1000.0, 100.0}) {
    std::vector<double> x(96000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2.0 * kPi * f * static_cast<double>(i) / fs);
    const std::vector<double> y = ApplyWeighting(FrequencyWeighting::kA, x, fs);
    double sx = 0.0, sy = 0.0;
    for (std::size_t i = 48000; i < x.size(); ++i) sx += x[i] * x[i], sy += y[i] * y[i];  // after the transient
    EXPECT_NEAR(10.0 * std::log10(sy / sx), AnalogueWeightingDb(FrequencyWeighting::kA, f), 0.02) << f;
  }
}

TEST(AcousticWeighting, BadInput) {
  EXPECT_THROW(ParseFrequencyWeighting("B"), InputError);
  EXPECT_EQ(ParseFrequencyWeighting("c"), FrequencyWeighting::kC);
  EXPECT_THROW(AnalogueWeightingDb(FrequencyWeighting::kA, 0.0), InputError);
  try {
    DigitalWeighting(FrequencyWeighting::kA, 1000.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "sample rate = 1000 Hz is outside the allowed range [8000, 1e+06] Hz");
  }
}

}  // namespace
}  // namespace chassis::nvh
