#include "chassis/nvh/sound_transmission.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

// Mass law: 10 kg/m^2 at 500 Hz in 415 rayl: pi 500 10 / 415 = 37.85, TL0 = 31.56 dB; the high-frequency form
// 20 log10(f m) - 20 log10(rho c / pi) = 73.98 - 42.42 = 31.56 dB (closed forms); +6.02 dB per doubling.
TEST(SoundTransmission, MassLawNormalAndField) {
  EXPECT_NEAR(MassLawNormal(10.0, 500.0, 415.0), 10.0 * std::log10(1.0 + std::pow(kPi * 5000.0 / 415.0, 2)), 1e-12);
  EXPECT_NEAR(MassLawNormal(10.0, 500.0, 415.0), 31.56, 0.01);
  EXPECT_NEAR(MassLawNormal(20.0, 500.0, 415.0) - MassLawNormal(10.0, 500.0, 415.0), 6.02, 0.01);
  EXPECT_NEAR(MassLawField(10.0, 500.0, 415.0), 26.56, 0.01);
  EXPECT_EQ(MassLawField(0.01, 10.0, 415.0), 0.0);
}

// Critical frequency of 1 mm steel (E 210 GPa, 7850 kg/m^3, nu 0.3) at c = 343 m/s: c^2/(2 pi h) sqrt(12 rho
// (1 - nu^2) / E) = 11.96 kHz (closed form); handbooks tabulate f_c h = 12.4 m/s for steel (their E and c differ
// slightly), within 4 %. 1/h scaling; oblique coincidence f_c / sin^2 theta.
TEST(SoundTransmission, CriticalFrequencyOfSteel) {
  const Plate steel{1e-3, 7850.0, 210e9, 0.3};
  const double fc = CriticalFrequency(steel, 343.0);
  EXPECT_NEAR(fc, 343.0 * 343.0 / (2.0 * kPi * 1e-3) * std::sqrt(12.0 * 7850.0 * 0.91 / 210e9), 1e-9 * fc);
  EXPECT_NEAR(fc, 12.4e3, 0.04 * 12.4e3);
  Plate thick = steel;
  thick.thickness = 2e-3;
  EXPECT_NEAR(CriticalFrequency(thick, 343.0), fc / 2.0, 1e-9 * fc);
  EXPECT_NEAR(CoincidenceFrequency(steel, 343.0, kPi / 6.0), 4.0 * fc, 1e-6 * fc);
}

// Double wall: two 10 kg/m^2 leaves 100 mm apart: f0 = 1/(2 pi) sqrt(1.2 343^2 20 / (0.1 100)) = 84.1 Hz, the
// "60 sqrt((m1 + m2)/(d m1 m2))" rule of thumb gives 84.9 Hz.
TEST(SoundTransmission, MassAirMassResonance) {
  const double f0 = MassAirMassResonance(10.0, 10.0, 0.1, 1.2, 343.0);
  EXPECT_NEAR(f0, std::sqrt(1.2 * 343.0 * 343.0 * 20.0 / (0.1 * 100.0)) / (2.0 * kPi), 1e-9);
  EXPECT_NEAR(f0, 60.0 * std::sqrt(20.0 / (0.1 * 100.0)), 1.0);
}

// Composite wall: 10 m^2 at 40 dB with a 0.01 m^2 leak: tau = (10 1e-4 + 0.01) / 10.01 = 1.099e-3, TL = 29.6 dB;
// without the leak 40 dB; a leak of 0.1 % of the area caps the wall near 30 dB (closed forms).
TEST(SoundTransmission, CompositeWallWithALeak) {
  EXPECT_NEAR(CompositeTransmissionLoss({{10.0, 40.0}}), 40.0, 1e-12);
  const double tl = CompositeTransmissionLoss({{10.0, 40.0}, {0.01, 0.0}});
  EXPECT_NEAR(tl, -10.0 * std::log10((10.0 * 1e-4 + 0.01) / 10.01), 1e-12);
  EXPECT_NEAR(tl, 29.6, 0.05);
  EXPECT_THROW(CompositeTransmissionLoss({}), InputError);
}

// NRC: (0.25 + 0.45 + 0.7 + 0.8) / 4 = 0.55 (ASTM C423's rounding to 0.05).
TEST(SoundTransmission, NoiseReductionCoefficient) {
  EXPECT_NEAR(NoiseReductionCoefficient(0.25, 0.45, 0.7, 0.8), 0.55, 1e-12);
  EXPECT_NEAR(NoiseReductionCoefficient(0.1, 0.2, 0.3, 0.33), 0.25, 1e-12);  // 0.2325 -> 0.25
  EXPECT_THROW(NoiseReductionCoefficient(-0.1, 0.2, 0.3, 0.4), InputError);
}

}  // namespace
}  // namespace chassis::nvh
