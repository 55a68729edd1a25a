#include "chassis/ride/road_synthesis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/ride/road_classification.hpp"

namespace chassis::ride {
namespace {

double Variance(const RoadProfile& p) {
  // One period: the closing sample repeats the first.
  double mean = 0.0;
  const std::size_t n = p.heights.size() - 1;
  for (std::size_t i = 0; i < n; ++i) mean += p.heights[i];
  mean /= static_cast<double>(n);
  double v = 0.0;
  for (std::size_t i = 0; i < n; ++i) v += (p.heights[i] - mean) * (p.heights[i] - mean);
  return v / static_cast<double>(n);
}

TEST(RoadSynthesis, VarianceIsTheIntegralOfThePsd) {
  // Parseval: with exact amplitudes the profile variance is sum G(n_k) dn exactly (to rounding, 1e-10), and that sum
  // is the closed-form integral of G over the band to within the rectangle-rule error, about dn / n_min = 1 %.
  const RoadSpectrum s = IsoRoadSpectrum(RoadClass::kC);
  SynthesisOptions o;
  o.length = 10000.0;
  const RoadProfile p = GenerateProfile(s, o);
  EXPECT_EQ(p.heights.size(), 200001u);
  EXPECT_DOUBLE_EQ(p.heights.front(), p.heights.back());
  const double var = SynthesisVariance(s, o);
  EXPECT_NEAR(Variance(p), var, 1e-10 * var);
  EXPECT_NEAR(var, ElevationVariance(s, o.n_min, o.n_max), 0.02 * var);
}

TEST(RoadSynthesis, SeedGivesTheSameProfile) {
  const RoadSpectrum s = IsoRoadSpectrum(RoadClass::kB);
  SynthesisOptions o;
  o.length = 200.0;
  const RoadProfile a = GenerateProfile(s, o), b = GenerateProfile(s, o);
  EXPECT_EQ(a.heights, b.heights);
  o.seed = 2;
  EXPECT_NE(GenerateProfile(s, o).heights, a.heights);
}

TEST(RoadSynthesis, GeneratedProfileMatchesItsClass) {
  // Source: the class definitions of ISO 8608 (G_d(n0) geometric means, w = 2), recovered by the independent
  // Welch estimate and one-third-octave band fit of ClassifyProfile. Statistical tolerance: a 10 km profile at
  // 0.05 m has K = 96 Welch segments of 204.8 m. Over 40 seeds (class C) the fitted G_d(n0) was 1.1 % high on
  // average (leakage of the Hann window on the steep n^-2 slope) with a scatter of 0.4 %, the waviness within
  // 0.014 of 2, and single bands within 17 %. The tolerances, 4 % on G_d(n0), 0.05 on w and 25 % per band, allow
  // the bias and several standard deviations.
  SynthesisOptions o;
  o.length = 10000.0;
  for (const auto& c : RoadClassTable()) {
    o.seed = 100 + static_cast<std::uint64_t>(c.road_class);
    const RoadClassification r = ClassifyProfile(GenerateProfile(IsoRoadSpectrum(c.road_class), o));
    EXPECT_EQ(r.road_class, c.road_class) << c.letter;
    EXPECT_NEAR(r.gd_n0, c.geometric_mean, 0.04 * c.geometric_mean) << c.letter;
    EXPECT_NEAR(r.fitted_waviness, 2.0, 0.05) << c.letter;
    for (const auto& b : r.bands)
      EXPECT_NEAR(b.psd, SpatialPsd(IsoRoadSpectrum(c.road_class), b.centre), 0.25 * b.psd)
          << c.letter << " at " << b.centre << " cycles/m";
  }
}

TEST(RoadSynthesis, RandomAmplitudesAlsoMatchTheClass) {
  // Rayleigh amplitudes: each harmonic's power is exponential, which adds its own chi-square(2) scatter. Over 40
  // seeds the fit of a 10 km class C profile scattered by 1.6 % (maximum 4.9 %); 10 % is six standard deviations.
  SynthesisOptions o;
  o.length = 10000.0;
  o.random_amplitudes = true;
  o.seed = 7;
  const RoadClassification r = ClassifyProfile(GenerateProfile(IsoRoadSpectrum(RoadClass::kD), o));
  EXPECT_EQ(r.road_class, RoadClass::kD);
  EXPECT_NEAR(r.gd_n0, 1024e-6, 0.10 * 1024e-6);
}

TEST(RoadSynthesis, BookPowerLawHasItsWaviness) {
  // The book's Eq. 3.72 spectrum, kappa n^-2.5: the free fit recovers w = 2.5 (tolerance as above).
  SynthesisOptions o;
  o.length = 10000.0;
  const RoadClassification r = ClassifyProfile(GenerateProfile(BookRoadSpectrum(5e-7), o));
  EXPECT_NEAR(r.fitted_waviness, 2.5, 0.05);
  EXPECT_NEAR(r.fitted_gd_n0, 5e-7 * std::pow(0.1, -2.5), 0.06 * 5e-7 * std::pow(0.1, -2.5));
}

TEST(RoadSynthesis, IsotropicCoherency) {
  // rho(n) = nu K_1(nu), nu = 2 pi n B: 1 at nu = 0; K_1(1) = 0.601907230197 (Abramowitz & Stegun Table 9.8).
  EXPECT_DOUBLE_EQ(IsotropicCoherency(0.0, 1.5), 1.0);
  EXPECT_NEAR(IsotropicCoherency(1.0 / (2.0 * kPi * 1.5), 1.5), 0.601907230197, 1e-11);
  double last = 1.0;
  for (double n = 0.01; n < 5.0; n *= 1.5) {
    const double rho = IsotropicCoherency(n, 1.5);
    EXPECT_LT(rho, last);
    EXPECT_GT(rho, 0.0);
    last = rho;
  }
  EXPECT_EQ(IsotropicCoherency(1000.0, 2.0), 0.0);
}

TEST(RoadSynthesis, TwoTracksHaveTheCoherenceModel) {
  const RoadSpectrum s = IsoRoadSpectrum(RoadClass::kC);
  SynthesisOptions o;
  o.length = 5000.0;
  o.seed = 3;
  const double width = 1.5;
  const TwoTrackProfile t = GenerateTwoTracks(s, width, o);
  EXPECT_EQ(t.left.heights, GenerateProfile(s, o).heights);
  // Both tracks have the class variance (same statistical tolerance reasoning: 5 %), and the difference has
  // E[Var(L - R)] = sum G dn (2 - 2 rho(n)) by construction of the cross-spectrum rho G.
  const double var = SynthesisVariance(s, o);
  EXPECT_NEAR(Variance(t.right), var, 0.05 * var);
  RoadProfile diff = t.left;
  for (std::size_t i = 0; i < diff.heights.size(); ++i) diff.heights[i] -= t.right.heights[i];
  const std::size_t n = t.left.heights.size() - 1;
  const double dn = 1.0 / (static_cast<double>(n) * o.spacing);
  double expected = 0.0;
  for (std::size_t k = 1; k < n / 2; ++k) {
    const double nk = static_cast<double>(k) * dn;
    if (nk >= o.n_min && nk <= o.n_max) expected += SpatialPsd(s, nk) * dn * (2.0 - 2.0 * IsotropicCoherency(nk, width));
  }
  EXPECT_NEAR(Variance(diff), expected, 0.05 * expected);
  EXPECT_LT(Variance(diff), var);  // the long waves are common: less roll than two independent tracks
  EXPECT_EQ(GenerateTwoTracks(s, width, o, TrackCoherence::kIdentical).right.heights, t.left.heights);
  const auto independent = GenerateTwoTracks(s, width, o, TrackCoherence::kIndependent);
  RoadProfile d2 = independent.left;
  for (std::size_t i = 0; i < d2.heights.size(); ++i) d2.heights[i] -= independent.right.heights[i];
  EXPECT_NEAR(Variance(d2), 2.0 * var, 0.1 * var);
}

TEST(RoadSynthesis, BadOptionsAreInputErrors) {
  const RoadSpectrum s = IsoRoadSpectrum(RoadClass::kC);
  SynthesisOptions o;
  o.spacing = 0.5;  // Nyquist 1 cycle/m < 2.83
  try {
    GenerateProfile(s, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("above the Nyquist frequency"), std::string::npos) << e.what();
  }
  o = {};
  o.length = -5.0;
  EXPECT_THROW(GenerateProfile(s, o), InputError);
  o = {};
  o.n_min = 3.0;
  EXPECT_THROW(GenerateProfile(s, o), InputError);
  o = {};
  o.length = 0.2;
  o.n_max = 2.0;
  EXPECT_THROW(GenerateProfile(s, o), InputError);
  EXPECT_THROW(GenerateTwoTracks(s, -1.0, SynthesisOptions{}), InputError);
}

}  // namespace
}  // namespace chassis::ride
