#include "chassis/nvh/sound_level_meter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/nvh/decibel.hpp"

namespace chassis::nvh {
namespace {

constexpr double kFs = 48000.0;

std::vector<double> Tone(double f, double level, double seconds, double start = 0.0, double length = 1e9,
                         double ramp = 0.0) {
  const double amplitude = std::sqrt(2.0) * PressureFromLevel(level);
  std::vector<double> x(static_cast<std::size_t>(seconds * kFs));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) / kFs;
    const double fade = t < ramp ? 0.5 * (1.0 - std::cos(kPi * t / ramp)) : 1.0;  // raised-cosine onset
    x[i] = t >= start && t < start + length ? fade * amplitude * std::sin(2.0 * kPi * f * t) : 0.0;
  }
  return x;
}

// Time weighting of a step in mean square: 1 - e^(-t/tau) after t (closed form of the exponential mean); the decay
// of F is 10 log10(e) / 0.125 s = 34.7 dB/s and of S 4.3 dB/s (IEC 61672-1:2013, 5.8.3).
TEST(TimeWeighting, StepResponseAndDecayRates) {
  std::vector<double> p(static_cast<std::size_t>(3 * kFs), 0.0);
  for (std::size_t i = 0; i < p.size() / 2; ++i) p[i] = 1.0;  // 1 Pa^2 for 1.5 s, then silence
  for (const TimeWeighting w : {TimeWeighting::kFast, TimeWeighting::kSlow}) {
    const double tau = TimeConstant(w);
    const std::vector<double> y = TimeWeightedMeanSquare(p, kFs, w);
    const std::size_t at_tau = static_cast<std::size_t>(tau * kFs) - 1;
    EXPECT_NEAR(y[at_tau], 1.0 - std::exp(-1.0), 1e-9);
    const std::size_t off = p.size() / 2 - 1, later = off + static_cast<std::size_t>(0.1 * kFs);
    const double rate = 10.0 * std::log10(y[off] / y[later]) / 0.1;
    EXPECT_NEAR(rate, 10.0 * std::log10(std::exp(1.0)) / tau, 1e-6);
  }
  // I: 2.9 dB/s decay after the burst (peak detector with 1.5 s).
  const std::vector<double> yi = TimeWeightedMeanSquare(p, kFs, TimeWeighting::kImpulse);
  const std::size_t off = p.size() / 2 + static_cast<std::size_t>(0.2 * kFs);
  EXPECT_NEAR(10.0 * std::log10(yi[off] / yi[off + 48000]), 2.9, 0.05);
}

// A 1 kHz tone of 94 dB (a 50 ms raised-cosine onset, so that the C filter's step transient does not add to the
// peak): every weighting reads 94 dB (0 dB at 1 kHz), the peak is 3.01 dB above the rms level, SEL of 2 s is
// 94 + 3.01; L10 = L50 = L90 = LAFmax = 94 dB after settling (the F meter ripples at twice the tone frequency by
// 1/(2 w tau): 0.003 dB). The onset carries 3/8 of the energy of its 50 ms (the mean of the squared raised
// cosine), which lowers Leq by 10 log10(1 - 0.625 0.05 s / 2 s) = 0.068 dB.
TEST(SoundLevelMeter, CalibrationToneReads94dB) {
  const SoundLevels l = MeasureSoundLevels(Tone(1000.0, 94.0, 2.0, 0.0, 1e9, 0.05), kFs);
  const double onset = 10.0 * std::log10(1.0 - 0.625 * 0.05 / 2.0);
  EXPECT_NEAR(l.leq, 94.0 + onset, 0.02);
  EXPECT_NEAR(l.leq_z, 94.0 + onset, 0.02);
  EXPECT_NEAR(l.leq_c, 94.0 + onset, 0.02);
  EXPECT_NEAR(l.peak, 94.0 + 20.0 * std::log10(std::sqrt(2.0)), 0.02);
  EXPECT_NEAR(l.sel, 94.0 + onset + 10.0 * std::log10(2.0), 0.02);
  for (double v : {l.max, l.min, l.l10, l.l50, l.l90}) EXPECT_NEAR(v, 94.0, 0.02);
  EXPECT_EQ(l.time.size(), 20u);
  EXPECT_NEAR(l.level.back(), 94.0, 0.02);
}

// A 100 Hz tone: LAeq is 94 - 19.1 dB (IEC 61672-1 Table 3, printed to 0.1 dB: 0.05 dB, plus the digital filter's
// 0.025 dB below 1 kHz and the start transient), LCeq 94 - 0.3 dB.
TEST(SoundLevelMeter, WeightedLevelsOfA100HzTone) {
  const SoundLevels l = MeasureSoundLevels(Tone(100.0, 94.0, 2.0), kFs);
  EXPECT_NEAR(l.leq, 94.0 + AnalogueWeightingDb(FrequencyWeighting::kA, 100.0), 0.05);
  EXPECT_NEAR(l.leq, 94.0 - 19.1, 0.1);
  EXPECT_NEAR(l.leq_c, 94.0 - 0.3, 0.1);
}

// Tone-burst response (IEC 61672-1:2013 Table 4, reference responses delta_ref = 10 log10(1 - e^(-Tb/tau)) for
// LAFmax - LA and 10 log10(Tb / 1 s) for SEL - LA): a 4 kHz burst of 200 ms reads -1.0 dB (F), -7.4 dB (S);
// of 2 ms -18.0 dB (F). Class 1 allows +/-0.5 dB at 200 ms and +1.0/-1.5 dB at 2 ms; the meter here is held to
// 0.1 dB of the formula.
TEST(SoundLevelMeter, ToneBurstResponsesOfTable4) {
  const double steady = MeasureSoundLevels(Tone(4000.0, 90.0, 2.0), kFs).leq;
  const struct {
    double tb;
    TimeWeighting w;
    double table;
  } cases[] = {{0.2, TimeWeighting::kFast, -1.0}, {0.2, TimeWeighting::kSlow, -7.4}, {0.002, TimeWeighting::kFast, -18.0}};
  for (const auto& c : cases) {
    SoundLevelOptions o;
    o.time = c.w;
    const SoundLevels l = MeasureSoundLevels(Tone(4000.0, 90.0, 3.0, 1.0, c.tb), kFs, o);
    const double formula = 10.0 * std::log10(1.0 - std::exp(-c.tb / TimeConstant(c.w)));
    EXPECT_NEAR(formula, c.table, 0.05);
    EXPECT_NEAR(l.max - steady, formula, 0.1) << c.tb;
    EXPECT_NEAR(l.sel - steady, 10.0 * std::log10(c.tb), 0.1) << c.tb;
  }
}

// Percentiles of a signal at 70 dB for 8 s and 90 dB for 2 s: L10 is 90 dB (exceeded 20 % of the time), L50 and L90
// 70 dB; LAeq = 10 log10((8 10^7 + 2 10^9)/10) = 83.2 dB (Eq. 5.19), the same as EquivalentLevel's.
TEST(SoundLevelMeter, PercentilesAndEquivalentLevel) {
  std::vector<double> x = Tone(1000.0, 70.0, 10.0);
  const std::vector<double> loud = Tone(1000.0, 90.0, 10.0);
  for (std::size_t i = 8 * 48000; i < x.size(); ++i) x[i] = loud[i];
  const SoundLevels l = MeasureSoundLevels(x, kFs);
  EXPECT_NEAR(l.l10, 90.0, 0.05);
  EXPECT_NEAR(l.l50, 70.0, 0.05);
  EXPECT_NEAR(l.l90, 70.0, 0.05);
  EXPECT_NEAR(l.leq, EquivalentLevel({70.0, 90.0}, {8.0, 2.0}), 0.02);
}

TEST(SoundLevelMeter, BadInput) {
  EXPECT_THROW(MeasureSoundLevels(std::vector<double>(100, 0.0), kFs), InputError);
  std::vector<double> x(4800, 0.0);
  x[10] = std::nan("");
  try {
    MeasureSoundLevels(x, kFs);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "pressure sample 10 is not a finite number");
  }
  EXPECT_THROW(ParseTimeWeighting("X"), InputError);
  // Silence reads the -100 dB floor, never -inf.
  EXPECT_EQ(MeasureSoundLevels(std::vector<double>(4800, 0.0), kFs).leq, -100.0);
}

}  // namespace
}  // namespace chassis::nvh
