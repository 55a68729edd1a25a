#include "chassis/nvh/sound_field.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

// c = 331.3 sqrt(1 + theta / 273.15) m/s is the textbook form (Kinsler et al., Fundamentals of Acoustics, Eq. 5.6.8)
// of c = sqrt(gamma R T); 343.2 m/s at 20 degC. The printed 0.1 m/s is the tolerance.
TEST(SoundField, SpeedOfSoundAt0And20Celsius) {
  EXPECT_NEAR(SpeedOfSound(273.15), 331.3, 0.05);
  EXPECT_NEAR(SpeedOfSound(293.15), 343.2, 0.05);
  EXPECT_NEAR(SpeedOfSound(293.15) / SpeedOfSound(273.15), std::sqrt(293.15 / 273.15), 1e-15);
}

// rho = p / (R T): 1.2041 kg/m^3 at 20 degC and 101.325 kPa (ISO 2533 tables give 1.2041 for dry air); rho c 413.3
// rayl. The density scales with pressure, the speed of sound does not (ideal gas).
TEST(SoundField, DensityAndImpedanceOfAirAt20Celsius) {
  const AirState air{293.15, 101325.0};
  EXPECT_NEAR(AirDensity(air), 1.2041, 5e-5);
  EXPECT_NEAR(CharacteristicImpedance(air), 413.3, 0.05);
  const AirState high{293.15, 1.5 * 101325.0};
  EXPECT_NEAR(CharacteristicImpedance(high) / CharacteristicImpedance(air), 1.5, 1e-14);
}

// lambda = c / f and k = 2 pi / lambda: 1 kHz at 343 m/s is 0.343 m (identities).
TEST(SoundField, WavelengthAndWavenumber) {
  EXPECT_NEAR(Wavelength(1000.0, 343.0), 0.343, 1e-15);
  EXPECT_NEAR(Wavenumber(1000.0, 343.0) * Wavelength(1000.0, 343.0), 2.0 * kPi, 1e-13);
}

// I = p^2 / (rho c): 1 Pa rms in 400 rayl is 2.5 mW/m^2; and back (identity).
TEST(SoundField, IntensityFromPressureAndBack) {
  EXPECT_DOUBLE_EQ(IntensityFromPressure(1.0, 400.0), 2.5e-3);
  EXPECT_NEAR(PressureFromIntensity(IntensityFromPressure(0.37, 413.3), 413.3), 0.37, 1e-15);
}

// The monopole's impedance jkr/(1+jkr): at kr = 1 its magnitude is 1/sqrt 2 (3.01 dB velocity excess) and the
// phase 45 deg; at one wavelength (kr = 2 pi) the excess is 10 log10(1 + 1/(2 pi)^2) = 0.109 dB (closed forms).
TEST(SoundField, NearAndFarFieldOfAPointSource) {
  const double c = 343.0, f = 1000.0;
  const double r1 = 1.0 / Wavenumber(f, c);
  const SphericalWaveField near = PointSourceField(f, r1, c);
  EXPECT_NEAR(near.kr, 1.0, 1e-14);
  EXPECT_NEAR(near.impedance_ratio, 1.0 / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(near.phase, kPi / 4.0, 1e-14);
  EXPECT_NEAR(near.velocity_excess_db, 10.0 * std::log10(2.0), 1e-12);
  EXPECT_FALSE(near.far_field);
  const SphericalWaveField far = PointSourceField(f, Wavelength(f, c), c);
  EXPECT_NEAR(far.velocity_excess_db, 10.0 * std::log10(1.0 + 1.0 / (4.0 * kPi * kPi)), 1e-12);
  EXPECT_TRUE(far.far_field);
}

TEST(SoundField, BadInputNamesTheQuantityAndRange) {
  try {
    SpeedOfSound(500.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "air.temperature = 500 K is outside the allowed range [173.15, 373.15] K");
  }
  EXPECT_THROW(Wavelength(0.0, 343.0), InputError);
  EXPECT_THROW(PointSourceField(1000.0, -1.0, 343.0), InputError);
  EXPECT_THROW(IntensityFromPressure(std::nan(""), 400.0), InputError);
  EXPECT_THROW(AirDensity(AirState{293.15, 0.0}), InputError);
}

}  // namespace
}  // namespace chassis::nvh
