#include "chassis/nvh/vibration_absorber.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

TEST(VibrationAbsorber, TunedUndampedAbsorberStopsTheMainMass) {
  // Book section 5.9.3: tuned to the forcing (w = w_a), the main mass stands still and the absorber's spring
  // force balances the force: X2 = F0 / k2 (closed form), here through the dimensional solve.
  const AbsorberSystem s{100.0, 1e5, 0.0, 5.0, 5.0 * 1e5 / 100.0, 0.0};
  const double f = std::sqrt(1e5 / 100.0) / (2 * kPi);
  const AbsorberResponse r = AbsorberSystemResponse(s, 200.0, f);
  EXPECT_NEAR(r.main_amplitude, 0.0, 1e-15);
  EXPECT_NEAR(r.absorber_amplitude, 200.0 / s.absorber_stiffness, 1e-12);
  // The same in Den Hartog's dimensionless form: X1 = 0 at g = f.
  EXPECT_NEAR(AbsorberMagnification({0.05, 1.0, 0.0}, 1.0), 0.0, 1e-15);
  EXPECT_NEAR(AbsorberMassMagnification({0.05, 1.0, 0.0}, 1.0), 1.0 / 0.05, 1e-12);  // X2 / X_st = k1 / k2
}

TEST(VibrationAbsorber, UndampedNaturalFrequenciesSplitTheResonance) {
  // Closed form for f = 1: g^2 = 1 + mu/2 -+ sqrt(mu + mu^2/4); mu = 0.2 gives g = 0.8050 and 1.2422.
  const auto g = UndampedAbsorberFrequencies({0.2, 1.0, 0.0});
  EXPECT_NEAR(g[0] * g[0], 1.1 - std::sqrt(0.21), 1e-12);
  EXPECT_NEAR(g[1] * g[1], 1.1 + std::sqrt(0.21), 1e-12);
  EXPECT_NEAR(g[0] * g[1], 1.0, 1e-12);  // product of the roots = f^2
  EXPECT_THROW(AbsorberMagnification({0.2, 1.0, 0.0}, g[0]), InputError);
}

TEST(VibrationAbsorber, DimensionlessAndDimensionalFormsAgree) {
  // Second method: Den Hartog's closed form against the complex 2x2 solve of the dimensional system
  // (m1 = 50 kg, k1 = 2e5 N/m, mu = 0.1, f = 0.9, zeta = 0.12): identities to rounding (1e-10 relative).
  const double m1 = 50.0, k1 = 2e5, wn = std::sqrt(k1 / m1);
  const AbsorberTuning t{0.1, 0.9, 0.12};
  const double m2 = t.mass_ratio * m1, k2 = m2 * std::pow(t.tuning_ratio * wn, 2), c2 = 2 * t.damping_ratio * m2 * wn;
  const AbsorberSystem s{m1, k1, 0.0, m2, k2, c2};
  for (double g : {0.2, 0.8, 0.95, 1.1, 2.5}) {
    const AbsorberResponse r = AbsorberSystemResponse(s, k1, g * wn / (2 * kPi));  // X_st = 1 m
    EXPECT_NEAR(r.main_amplitude, AbsorberMagnification(t, g), 1e-10 * r.main_amplitude) << g;
    EXPECT_NEAR(r.absorber_amplitude, AbsorberMassMagnification(t, g), 1e-10 * r.absorber_amplitude) << g;
  }
}

TEST(VibrationAbsorber, DenHartogFixedPointsAndOptimum) {
  // Den Hartog (Mechanical Vibrations 1956, section 3.3): with f = 1/(1 + mu) every damping gives the same X1 at
  // the fixed points, sqrt(1 + 2/mu); mu = 0.25: f = 0.8, zeta = sqrt(3 0.25 / (8 1.25^3)) = 0.2191, peak 3.
  const OptimumAbsorber o = DenHartogOptimum(0.25);
  EXPECT_NEAR(o.tuning.tuning_ratio, 0.8, 1e-15);
  EXPECT_NEAR(o.tuning.damping_ratio, std::sqrt(0.75 / (8 * std::pow(1.25, 3))), 1e-15);
  EXPECT_NEAR(o.peak_magnification, 3.0, 1e-14);
  for (double z : {0.0, 0.05, 0.2191, 1.0, 5.0}) {
    AbsorberTuning t = o.tuning;
    t.damping_ratio = z;
    EXPECT_NEAR(AbsorberMagnification(t, o.fixed_point_lower), 3.0, 1e-10) << z;
    EXPECT_NEAR(AbsorberMagnification(t, o.fixed_point_upper), 3.0, 1e-10) << z;
  }
  // At the optimum the curve's maximum is close to the fixed-point height: Den Hartog's damping is the average
  // of the two that put a peak on each fixed point, so the maximum exceeds sqrt(1 + 2/mu) by a little (under 2 %
  // for mu <= 0.25, Brock 1946); it never falls below it.
  for (double mu : {0.02, 0.1, 0.25}) {
    const OptimumAbsorber opt = DenHartogOptimum(mu);
    const AbsorberPeak p = AbsorberPeakMagnification(opt.tuning, 0.5, 1.5, 4000);
    EXPECT_GE(p.magnification, opt.peak_magnification * (1 - 1e-9)) << mu;
    EXPECT_LT(p.magnification, 1.02 * opt.peak_magnification) << mu;
  }
}

TEST(VibrationAbsorber, DetuningRaisesThePeak) {
  // Property: any tuning away from Den Hartog's raises the higher fixed point, so the worst-case response rises
  // on either side of the optimum (5 % detuning, mu = 0.1).
  const OptimumAbsorber o = DenHartogOptimum(0.1);
  const double best = AbsorberPeakMagnification(o.tuning, 0.5, 1.5).magnification;
  for (double detune : {0.95, 1.05}) {
    AbsorberTuning t = o.tuning;
    t.tuning_ratio *= detune;
    EXPECT_GT(AbsorberPeakMagnification(t, 0.5, 1.5).magnification, 1.1 * best) << detune;
  }
}

TEST(VibrationAbsorber, BadInput) {
  try {
    DenHartogOptimum(0.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "mass_ratio = 0 is outside the allowed range (0, 10]");
  }
  EXPECT_THROW(AbsorberMagnification({0.1, -1.0, 0.1}, 1.0), InputError);
  EXPECT_THROW(AbsorberPeakMagnification({0.1, 1.0, 0.0}, 0.5, 1.5), InputError);
  EXPECT_THROW(AbsorberPeakMagnification({0.1, 1.0, 0.1}, 1.5, 0.5), InputError);
  EXPECT_THROW(AbsorberSystemResponse({1.0, 1.0, 0.0, 1.0, 1.0, 0.0}, 1.0, -1.0), InputError);
}

}  // namespace
}  // namespace chassis::nvh
