#include "chassis/nvh/octave_bands.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

// IEC 61260-1:2014 clause 5 and Annex E: the 31 third-octave bands of 20 Hz .. 20 kHz with their nominal
// frequencies; exact mid-bands 1000 10^(x/10) (e.g. 19.953 Hz, 1258.9 Hz, 19953 Hz) and edges fm G^(+/-1/6).
TEST(OctaveBands, ThirdOctavesFrom20HzTo20kHz) {
  const std::vector<OctaveBand> b = FractionalOctaveBands(3, 20.0, 20000.0);
  ASSERT_EQ(b.size(), 31u);
  const double nominal[] = {20,   25,   31.5, 40,   50,   63,   80,    100,   125,   160,   200,
                            250,  315,  400,  500,  630,  800,  1000,  1250,  1600,  2000,  2500,
                            3150, 4000, 5000, 6300, 8000, 10000, 12500, 16000, 20000};
  for (std::size_t i = 0; i < b.size(); ++i) {
    EXPECT_NEAR(b[i].nominal, nominal[i], 1e-9 * nominal[i]) << i;
    EXPECT_NEAR(b[i].mid, 1000.0 * std::pow(10.0, (static_cast<double>(i) - 17.0) / 10.0), 1e-9 * b[i].mid);
    EXPECT_NEAR(b[i].upper / b[i].lower, std::pow(10.0, 0.1), 1e-12);
    EXPECT_NEAR(b[i].lower * b[i].upper, b[i].mid * b[i].mid, 1e-9 * b[i].mid * b[i].mid);
  }
  EXPECT_NEAR(b[17].mid, 1000.0, 1e-9);
  EXPECT_NEAR(b[18].mid, 1258.925, 0.001);
  EXPECT_NEAR(b[17].lower, 891.251, 0.001);
  EXPECT_NEAR(b[17].upper, 1122.018, 0.001);
}

// Octaves 31.5 Hz .. 16 kHz: ten bands, mid-bands 1000 G^x with G = 10^0.3 (31.62 Hz for 31.5 Hz), edges G^(+/-1/2).
TEST(OctaveBands, Octaves) {
  const std::vector<OctaveBand> b = FractionalOctaveBands(1, 31.5, 16000.0);
  ASSERT_EQ(b.size(), 10u);
  EXPECT_DOUBLE_EQ(b.front().nominal, 31.5);
  EXPECT_NEAR(b.front().mid, 31.623, 0.001);
  EXPECT_DOUBLE_EQ(b.back().nominal, 16000.0);
  EXPECT_NEAR(b[5].upper / b[5].lower, std::pow(10.0, 0.3), 1e-12);
}

// Even fractions: mid-bands at G^((2x + 1)/(2b)) straddle 1 kHz (IEC 61260-1, Eq. 3).
TEST(OctaveBands, EvenFractionStraddlesTheReference) {
  const OctaveBand b = FractionalOctaveBand(2, 0);
  EXPECT_NEAR(b.mid, 1000.0 * std::pow(10.0, 0.3 / 4.0), 1e-9);
  EXPECT_NEAR(b.lower, 1000.0, 1e-9);
}

// The mask's third-octave breakpoints by the 1/b formula: 1.0267, 1.0558, 1.0875, the edge G^(1/6) = 1.1220, and
// 1.2944, 1.8817, 3.0537, 5.3920 (the Omega values of IEC 61260:1995 Table 1 for b = 3, printed to 5 digits
// there for base 2; base 10 differs by under 1e-4).
TEST(OctaveBands, ClassOneMaskBreakpoints) {
  const std::vector<MaskPoint> m = ClassOneMask(3);
  ASSERT_EQ(m.size(), 17u);
  const double expected[] = {1.0, 1.02667, 1.05575, 1.08746, 1.12202, 1.29437, 1.88173, 3.05365, 5.39195};
  for (int k = 0; k < 9; ++k) {
    EXPECT_NEAR(m[8 + k].omega, expected[k], 2e-4 * expected[k]) << k;
    if (k > 0) {
      EXPECT_NEAR(m[8 - k].omega, 1.0 / m[8 + k].omega, 1e-15);
    }
  }
  EXPECT_NEAR(m[8 + 4].omega, std::pow(10.0, 0.05), 1e-12);  // the band edge exactly
  EXPECT_EQ(m[8 + 4].min_attenuation, 2.0);
  EXPECT_EQ(m[8 + 8].min_attenuation, 70.0);
}

TEST(OctaveBands, BadInput) {
  EXPECT_THROW(FractionalOctaveBands(0, 20.0, 20000.0), InputError);
  EXPECT_THROW(FractionalOctaveBands(3, 2000.0, 20.0), InputError);
  EXPECT_THROW(FractionalOctaveBands(24, 1e-3, 1e6), InputError);  // too many bands
}

}  // namespace
}  // namespace chassis::nvh
