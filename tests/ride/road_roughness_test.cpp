#include "chassis/ride/road_roughness.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/error.hpp"

namespace chassis::ride {
namespace {

TEST(RoadRoughness, IsoClassTableValues) {
  // ISO 8608 classification, G_d(n0) in 10^-6 m^3 at n0 = 0.1 cycles/m: geometric means 16 (A) ... 262144 (H),
  // each class a factor 4 above the last; limits at the geometric mean of neighbours (exact table values).
  const double means[] = {16, 64, 256, 1024, 4096, 16384, 65536, 262144};
  for (std::size_t i = 0; i < 8; ++i) {
    const auto& c = RoadClassTable()[i];
    EXPECT_DOUBLE_EQ(c.geometric_mean, means[i] * 1e-6) << c.letter;
    if (i > 0) {
      EXPECT_DOUBLE_EQ(c.lower, std::sqrt(means[i] * means[i - 1]) * 1e-6) << c.letter;
    }
    if (i < 7) {
      EXPECT_DOUBLE_EQ(c.upper, std::sqrt(means[i] * means[i + 1]) * 1e-6) << c.letter;
    }
    EXPECT_EQ(c.letter, static_cast<char>('A' + i));
  }
  EXPECT_EQ(Limits(RoadClass::kA).lower, 0.0);
  EXPECT_TRUE(std::isinf(Limits(RoadClass::kH).upper));
}

TEST(RoadRoughness, ParseAndClassify) {
  EXPECT_EQ(ParseRoadClass("C"), RoadClass::kC);
  EXPECT_EQ(ParseRoadClass("c"), RoadClass::kC);
  EXPECT_EQ(ParseRoadClass("ISO H"), RoadClass::kH);
  EXPECT_EQ(ParseRoadClass("class a"), RoadClass::kA);
  try {
    ParseRoadClass("Q");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown road class 'Q': give an ISO 8608 class, one of A, B, C, D, E, F, G, H");
  }
  EXPECT_THROW(ParseRoadClass(""), InputError);
  EXPECT_THROW(ParseRoadClass("CD"), InputError);
  // Class means classify as their own class; the limits belong to the class above (lower <= Gd < upper).
  for (const auto& c : RoadClassTable()) EXPECT_EQ(ClassifyRoughness(c.geometric_mean), c.road_class);
  EXPECT_EQ(ClassifyRoughness(128e-6), RoadClass::kC);
  EXPECT_EQ(ClassifyRoughness(127.9e-6), RoadClass::kB);
  EXPECT_EQ(ClassifyRoughness(1e-9), RoadClass::kA);
  EXPECT_EQ(ClassifyRoughness(1.0), RoadClass::kH);
  EXPECT_THROW(ClassifyRoughness(0.0), InputError);
  EXPECT_THROW(ClassifyRoughness(std::nan("")), InputError);
}

TEST(RoadRoughness, SpatialPsdIsThePowerLaw) {
  const RoadSpectrum c = IsoRoadSpectrum(RoadClass::kC);
  EXPECT_DOUBLE_EQ(SpatialPsd(c, 0.1), 256e-6);
  // w = 2: a decade up in n is a factor 100 down (identity to rounding).
  EXPECT_NEAR(SpatialPsd(c, 1.0), 2.56e-6, 1e-18);
  EXPECT_NEAR(SpatialPsd(c, 0.01), 25.6e-3, 1e-15);
  EXPECT_THROW(SpatialPsd(c, 0.0), InputError);
}

TEST(RoadRoughness, BookPowerLawEq372) {
  // S(n) = kappa n^-2.5 (book Eq. 3.72): at n = 1 cycle/m S = kappa, and doubling n divides S by 2^2.5.
  const RoadSpectrum s = BookRoadSpectrum(5e-7);
  EXPECT_NEAR(SpatialPsd(s, 1.0), 5e-7, 1e-20);
  EXPECT_NEAR(SpatialPsd(s, 0.4) / SpatialPsd(s, 0.8), std::pow(2.0, 2.5), 1e-12);
  EXPECT_DOUBLE_EQ(s.waviness, 2.5);
  EXPECT_THROW(BookRoadSpectrum(-1.0), InputError);
}

TEST(RoadRoughness, TemporalPsdConservesVariance) {
  // G(f) df = G(n) dn with f = n v: the variance between f1 and f2 equals the variance between f1/v and f2/v.
  const RoadSpectrum s = IsoRoadSpectrum(RoadClass::kD);
  const double v = 80.0 / 3.6;
  double var_f = 0.0;
  const double f1 = 0.5, f2 = 30.0;
  const int steps = 200000;
  const double df = (f2 - f1) / steps;
  for (int i = 0; i < steps; ++i) var_f += TemporalPsd(s, f1 + (i + 0.5) * df, v) * df;
  // Midpoint rule on a smooth integrand with 2e5 steps: error ~1e-9 relative.
  EXPECT_NEAR(var_f, ElevationVariance(s, f1 / v, f2 / v), 1e-7 * var_f);
  EXPECT_DOUBLE_EQ(TemporalPsd(s, 0.1 * v, v), 1024e-6 / v);
  try {
    TemporalPsd(s, 1.0, 0.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs a speed > 0"), std::string::npos) << e.what();
  }
}

TEST(RoadRoughness, ElevationVarianceClosedForm) {
  // w = 2: integral of G0 n0^2 n^-2 = G0 n0^2 (1/n1 - 1/n2).
  const RoadSpectrum s = IsoRoadSpectrum(RoadClass::kC);
  EXPECT_NEAR(ElevationVariance(s, 0.011, 2.83), 256e-6 * 0.01 * (1 / 0.011 - 1 / 2.83), 1e-18);
  // Class C in the ISO band: sigma_z = sqrt(256e-6 0.01 (1/0.011 - 1/2.83)) = 15.23 mm.
  EXPECT_NEAR(std::sqrt(ElevationVariance(s, 0.011, 2.83)) * 1e3, 15.23, 0.01);
  const RoadSpectrum w1{1e-4, 0.1, 1.0};
  EXPECT_NEAR(ElevationVariance(w1, 0.1, 1.0), 1e-5 * std::log(10.0), 1e-18);
  EXPECT_THROW(ElevationVariance(s, 1.0, 0.5), InputError);
}

TEST(RoadRoughness, CheckRejectsBadSpectra) {
  EXPECT_NO_THROW(CheckRoadSpectrum(IsoRoadSpectrum(RoadClass::kH)));
  EXPECT_THROW(CheckRoadSpectrum(RoadSpectrum{-1e-6, 0.1, 2.0}), InputError);
  EXPECT_THROW(CheckRoadSpectrum(RoadSpectrum{1e-6, 0.0, 2.0}), InputError);
  EXPECT_THROW(CheckRoadSpectrum(RoadSpectrum{1e-6, 0.1, 9.0}), InputError);
}

TEST(RoadRoughness, ExplanationNamesTheClass) {
  Explanation e;
  ExplainRoadSpectrum(IsoRoadSpectrum(RoadClass::kC), 80 / 3.6, e);
  ASSERT_EQ(e.groups().size(), 1u);
  ASSERT_EQ(e.groups()[0].steps.size(), 3u);
  EXPECT_NE(e.groups()[0].steps[0].note.find("class C"), std::string::npos);
}

}  // namespace
}  // namespace chassis::ride
