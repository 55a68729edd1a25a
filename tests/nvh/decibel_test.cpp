#include "chassis/nvh/decibel.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/nvh/sound_field.hpp"

namespace chassis::nvh {
namespace {

// Definitions (book Eqs. 5.11-5.13): 1 Pa rms is 93.98 dB; 1 W is 120 dB re 1 pW; identities to rounding.
TEST(Decibel, DefinitionsAndInverses) {
  EXPECT_NEAR(PressureLevel(1.0), 20.0 * std::log10(5e4), 1e-12);
  EXPECT_NEAR(PressureLevel(1.0), 93.98, 0.005);
  EXPECT_NEAR(PressureFromLevel(PressureLevel(0.2)), 0.2, 1e-15);
  EXPECT_NEAR(PowerLevel(1.0), 120.0, 1e-12);
  EXPECT_NEAR(PowerFromLevel(120.0), 1.0, 1e-12);
  EXPECT_NEAR(IntensityLevel(1e-2), 100.0, 1e-12);
}

// Book Eq. 5.14: LI = Lp - 0.16 dB for rho c = 415 rayl (the book's air); the actual rho c at 20 degC, 101.325 kPa
// (413.3 rayl) gives -0.14 dB. The relation is checked against the definitions through I = p^2/(rho c).
TEST(Decibel, IntensityLevelFromPressureLevelEq514) {
  EXPECT_NEAR(IntensityMinusPressureLevel(415.0), -0.16, 0.005);
  const double rho_c = CharacteristicImpedance(AirState{});
  EXPECT_NEAR(IntensityMinusPressureLevel(rho_c), -0.14, 0.005);
  const double p = 0.5;
  EXPECT_NEAR(IntensityLevel(IntensityFromPressure(p, rho_c)) - PressureLevel(p),
              IntensityMinusPressureLevel(rho_c), 1e-12);
}

// Incoherent sums: 80 + 80 = 83.01 dB, 80 + 83 = 84.76 dB, ten equal sources +10 dB (closed forms of
// 10 log10 sum 10^(L/10)); coherent: in phase +6.02 dB, antiphase cancels to the floor, 90 deg +3.01 dB.
TEST(Decibel, IncoherentAndCoherentAddition) {
  EXPECT_NEAR(AddLevels({80.0, 80.0}), 80.0 + 10.0 * std::log10(2.0), 1e-12);
  EXPECT_NEAR(AddLevels({80.0, 83.0}), 84.76, 0.005);
  EXPECT_NEAR(AddLevels(std::vector<double>(10, 70.0)), 80.0, 1e-12);
  EXPECT_NEAR(AddCoherent({{80.0, 0.0}, {80.0, 0.0}}), 80.0 + 20.0 * std::log10(2.0), 1e-12);
  EXPECT_NEAR(AddCoherent({{80.0, 0.0}, {80.0, kPi}}), -100.0, 1e-9);
  EXPECT_NEAR(AddCoherent({{80.0, 0.0}, {80.0, kPi / 2}}), 80.0 + 10.0 * std::log10(2.0), 1e-12);
}

// Background: 90 dB total over 85 dB background leaves 88.35 dB (correction 1.65 dB, the ISO 3744 table value for
// a 5 dB difference is 1.65); 10 dB difference corrects by 0.46 dB. Valid from 6 dB (ISO 3744:2010, 8.2.3).
TEST(Decibel, BackgroundSubtraction) {
  const BackgroundCorrection c = SubtractBackground(90.0, 85.0);
  EXPECT_NEAR(c.source_level, 10.0 * std::log10(std::pow(10.0, 9.0) - std::pow(10.0, 8.5)), 1e-9);
  EXPECT_NEAR(c.correction, 1.65, 0.005);
  EXPECT_FALSE(c.valid);
  const BackgroundCorrection d = SubtractBackground(70.0, 60.0);
  EXPECT_NEAR(d.correction, 0.46, 0.005);
  EXPECT_TRUE(d.valid);
  // The sum of the corrected source and the background is the total again (identity).
  EXPECT_NEAR(AddLevels({d.source_level, 60.0}), 70.0, 1e-12);
  try {
    SubtractBackground(80.0, 80.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "background level 80 dB is not below the total level 80 dB: nothing is left of the source");
  }
}

// Energy average of 80 and 90 dB: 10 log10((10^8 + 10^9)/2) = 87.40 dB, not the arithmetic 85.
TEST(Decibel, EnergyAverage) {
  EXPECT_NEAR(AverageLevel({80.0, 90.0}), 10.0 * std::log10((1e8 + 1e9) / 2.0), 1e-12);
  EXPECT_NEAR(AverageLevel({73.0, 73.0, 73.0}), 73.0, 1e-12);
}

// Inverse square: -6.02 dB per doubling of distance; DI of Q = 2 is 3.01 dB.
TEST(Decibel, InverseSquareAndDirectivity) {
  EXPECT_NEAR(InverseSquareLaw(90.0, 1.0, 2.0), 90.0 - 20.0 * std::log10(2.0), 1e-12);
  EXPECT_NEAR(InverseSquareLaw(90.0, 1.0, 10.0), 70.0, 1e-12);
  EXPECT_NEAR(DirectivityIndex(1.0), 0.0, 1e-15);
  EXPECT_NEAR(DirectivityIndex(8.0), 9.03, 0.005);
}

// Book Eq. 5.18 with 400 rayl: LW = Lp + 20 log r + 11 - DI (10 log10 4 pi = 10.99). A source on a reflecting
// plane (Q = 2) reading 80 dB at 5 m: LW = 80 + 13.98 + 10.99 - 3.01 = 101.96 dB. The inverse returns Lp.
TEST(Decibel, PowerLevelFromPressureLevelEq518) {
  const double lw = PowerLevelFromPressureLevel(80.0, 5.0, 2.0, 400.0);
  EXPECT_NEAR(lw, 80.0 + 20.0 * std::log10(5.0) + 10.0 * std::log10(4.0 * kPi) - 10.0 * std::log10(2.0), 1e-12);
  EXPECT_NEAR(lw, 101.96, 0.005);
  EXPECT_NEAR(PressureLevelFromPowerLevel(lw, 5.0, 2.0, 400.0), 80.0, 1e-12);
  // With rho c = 413.3 rayl a pressure carries less intensity (I = p^2/(rho c)): LW is 10 log10(413.3/400) lower.
  EXPECT_NEAR(PowerLevelFromPressureLevel(80.0, 5.0, 2.0, 413.3) - lw, -10.0 * std::log10(413.3 / 400.0), 1e-12);
  // Through power and intensity (second method): W = I 4 pi r^2 / Q with I = p^2/(rho c).
  const double p = PressureFromLevel(80.0);
  const double w = IntensityFromPressure(p, 413.3) * 4.0 * kPi * 25.0 / 2.0;
  EXPECT_NEAR(PowerLevel(w), PowerLevelFromPressureLevel(80.0, 5.0, 2.0, 413.3), 1e-12);
}

// Book Eq. 5.19, discrete: 1 h at 90 dB and 7 h at 70 dB give 10 log10((1e9 + 7e7)/8) = 81.27 dB; SEL of 10 s at
// 80 dB is 90 dB.
TEST(Decibel, EquivalentLevelAndExposure) {
  EXPECT_NEAR(EquivalentLevel({90.0, 70.0}, {3600.0, 7 * 3600.0}), 10.0 * std::log10((1e9 + 7e7) / 8.0), 1e-12);
  EXPECT_NEAR(SoundExposureLevel(80.0, 10.0), 90.0, 1e-12);
  EXPECT_THROW(EquivalentLevel({90.0}, {}), InputError);
  EXPECT_THROW(EquivalentLevel({90.0}, {0.0}), InputError);
}

TEST(Decibel, BadInput) {
  EXPECT_THROW(PressureLevel(0.0), InputError);
  EXPECT_THROW(AddLevels({}), InputError);
  EXPECT_THROW(AddLevels({80.0, std::nan("")}), InputError);
  EXPECT_THROW(DirectivityIndex(0.5), InputError);
  try {
    PressureFromLevel(300.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "sound pressure level = 300 dB is outside the allowed range [-100, 250] dB");
  }
}

}  // namespace
}  // namespace chassis::nvh
