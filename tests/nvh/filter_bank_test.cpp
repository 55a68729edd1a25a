#include "chassis/nvh/filter_bank.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chassis/core/error.hpp"
#include "chassis/nvh/band_spectrum.hpp"

namespace chassis::nvh {
namespace {

constexpr double kFs = 48000.0;

// Every third-octave filter of 20 Hz .. 10 kHz at 48 kHz meets the class 1 mask (octave_bands.hpp) at every
// breakpoint below 0.45 fs, and is -3.01 dB at its edges (pre-warped design: exact to rounding, 1e-7 dB for the
// poles close to z = 1 of the lowest bands). Order 3, raised to 4 for the 10 kHz band by the design.
TEST(FilterBank, ThirdOctaveFiltersMeetTheClass1Mask) {
  const FilterBank bank = DesignFilterBank(kFs, {3, 20.0, 10000.0, 3});
  ASSERT_EQ(bank.bands.size(), 28u);
  const std::vector<MaskPoint> mask = ClassOneMask(3);
  for (std::size_t i = 0; i < bank.bands.size(); ++i) {
    const OctaveBand& b = bank.bands[i];
    EXPECT_EQ(bank.filters[i].size(), b.nominal < 10000.0 ? 3u : 4u) << b.nominal;
    for (const MaskPoint& m : mask) {
      const double f = b.mid * m.omega;
      if (f > 0.45 * kFs) continue;
      const double attenuation = -BandResponseDb(bank, i, f);
      EXPECT_GE(attenuation, m.min_attenuation) << b.nominal << " Hz at Omega " << m.omega;
      EXPECT_LE(attenuation, m.max_attenuation) << b.nominal << " Hz at Omega " << m.omega;
    }
    EXPECT_NEAR(BandResponseDb(bank, i, b.lower), -10.0 * std::log10(2.0), 0.03) << b.nominal;
    EXPECT_NEAR(BandResponseDb(bank, i, b.upper), -10.0 * std::log10(2.0), 0.03) << b.nominal;
  }
}

// Octave filters (b = 1) meet the octave mask too.
TEST(FilterBank, OctaveFiltersMeetTheClass1Mask) {
  const FilterBank bank = DesignFilterBank(kFs, {1, 31.5, 8000.0, 3});
  const std::vector<MaskPoint> mask = ClassOneMask(1);
  for (std::size_t i = 0; i < bank.bands.size(); ++i)
    for (const MaskPoint& m : mask) {
      const double f = bank.bands[i].mid * m.omega;
      if (f > 0.45 * kFs) continue;
      const double attenuation = -BandResponseDb(bank, i, f);
      EXPECT_GE(attenuation, m.min_attenuation) << bank.bands[i].nominal << " " << m.omega;
      EXPECT_LE(attenuation, m.max_attenuation) << bank.bands[i].nominal << " " << m.omega;
    }
}

std::vector<double> WhiteNoise(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(n);
  for (double& v : x) v = g(rng);
  return x;
}

// Pink noise: independent white noises through first-order low-passes with cut-offs u_k spaced 1/6 decade from
// 2 Hz to 20 kHz, weighted 1/sqrt(u_k): the sum of 1/(1 + (f/u)^2) / u over log-spaced u is proportional to 1/f
// (the integral of 1/(1 + t^2)), so the bands carry equal energy up to where the missing poles above 20 kHz tell.
std::vector<double> PinkNoise(std::size_t n, unsigned seed) {
  std::vector<double> x(n, 0.0);
  for (int k = 0; k <= 24; ++k) {
    const double u = 2.0 * std::pow(10.0, k / 6.0);
    const double a = std::exp(-2.0 * 3.14159265358979 * u / kFs);
    const std::vector<double> w = WhiteNoise(n, seed + static_cast<unsigned>(k));
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      s = a * s + (1.0 - a) * w[i];
      x[i] += s / std::sqrt(u);
    }
  }
  return x;
}

// White noise of unit variance: band mean square sigma^2 (f2 - f1) / (fs / 2) for an ideal band (closed form).
// The FFT method (an ideal band) agrees with it within the estimate's scatter, 4/sqrt(B T) in relative terms
// (four standard deviations of a chi-square with 2 B T degrees of freedom); the filter bank (a second method,
// Butterworth order 3 with its noise bandwidth 1.047 B: +0.20 dB; order 4, 1.026 B: +0.11 dB) agrees with the FFT within 0.15 dB of that
// offset on the same signal from 100 Hz up (they share the signal's randomness; below, the bank's slower
// transients and the few segments widen it to 0.5 dB).
TEST(FilterBank, WhiteNoiseByTheBankAndByTheFft) {
  const std::vector<double> x = WhiteNoise(static_cast<std::size_t>(20 * kFs), 7);
  const FilterBank bank = DesignFilterBank(kFs, {3, 20.0, 20000.0, 3});
  ASSERT_EQ(bank.bands.size(), 31u);
  const std::vector<double> time_domain = BandMeanSquares(bank, x);
  const BandSpectrum fft = FftBandLevels(x, kFs, bank.bands);
  for (std::size_t i = 0; i < bank.bands.size(); ++i) {
    const OctaveBand& b = bank.bands[i];
    const double ideal = (b.upper - b.lower) / (kFs / 2.0);
    const double bt = (b.upper - b.lower) * 20.0;
    EXPECT_NEAR(fft.mean_square[i] / ideal, 1.0, 4.0 / std::sqrt(bt)) << b.nominal;
    const double diff = 10.0 * std::log10(time_domain[i] / fft.mean_square[i]);
    if (b.nominal <= 16000.0) {
      EXPECT_NEAR(diff, 0.20, b.nominal >= 100.0 ? 0.15 : 0.5) << b.nominal;
    }
  }
}

// Pink noise: the two methods agree the same way; and the band levels are flat within 1.5 dB of the 1 kHz band from
// 31.5 Hz to 5 kHz (the generator's -3 dB per octave, to its ripple and the scatter of the low bands).
TEST(FilterBank, PinkNoiseByTheBankAndByTheFft) {
  const std::vector<double> x = PinkNoise(static_cast<std::size_t>(20 * kFs), 11);
  const FilterBank bank = DesignFilterBank(kFs, {3, 20.0, 20000.0, 3});
  const std::vector<double> time_domain = BandMeanSquares(bank, x);
  const BandSpectrum fft = FftBandLevels(x, kFs, bank.bands);
  for (std::size_t i = 0; i < bank.bands.size(); ++i) {
    const double diff = 10.0 * std::log10(time_domain[i] / fft.mean_square[i]);
    const double nominal = bank.bands[i].nominal;
    if (nominal <= 16000.0) {
      EXPECT_NEAR(diff, 0.20, nominal >= 100.0 ? 0.15 : 0.5) << nominal;
    }
    if (nominal >= 31.5 && nominal <= 5000.0) {
      EXPECT_NEAR(10.0 * std::log10(fft.mean_square[i] / fft.mean_square[17]), 0.0, 1.5) << nominal;
    }
  }
}

TEST(FilterBank, BadInput) {
  try {
    DesignFilterBank(44100.0, {3, 20.0, 20000.0, 3});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the band at 20000 Hz reaches 22387.2 Hz, above 0.49 times the sample rate"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(DesignFilterBank(kFs, {3, 20.0, 20000.0, 0}), InputError);
  EXPECT_THROW(FftBandLevels(std::vector<double>(10, 0.0), kFs, FractionalOctaveBands(3, 100, 1000)), InputError);
}

}  // namespace
}  // namespace chassis::nvh
