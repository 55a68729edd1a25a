#include "chassis/nvh/isolation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/ride/single_dof.hpp"

namespace chassis::nvh {
namespace {

TEST(Isolation, EfficiencyIsOneMinusTransmissibility) {
  // Book Eq. 5.34, E = 1 - T; no isolation at r = sqrt 2 (T = 1); undamped at r = 3: T = 1/8, E = 87.5 %.
  EXPECT_NEAR(IsolationEfficiency(std::sqrt(2.0), 0.1), 0.0, 1e-12);
  EXPECT_NEAR(IsolationEfficiency(3.0, 0.0), 0.875, 1e-12);
  EXPECT_LT(IsolationEfficiency(1.0, 0.1), 0.0);  // amplification at resonance
  EXPECT_THROW(IsolationEfficiency(1.0, 0.0), InputError);
}

TEST(Isolation, FrequencyRatioInvertsTheTransmissibility) {
  // Undamped closed form: T = 1 / (r^2 - 1), so 90 % needs r^2 = 11. Damped: the root reproduces T to rounding.
  EXPECT_NEAR(FrequencyRatioForTransmissibility(0.1, 0.0), std::sqrt(11.0), 1e-12);
  for (double z : {0.02, 0.1, 0.3, 1.0})
    for (double t : {0.5, 0.1, 0.02}) {
      const double r = FrequencyRatioForTransmissibility(t, z);
      EXPECT_GT(r, std::sqrt(2.0));
      EXPECT_NEAR(ride::Transmissibility(r, z), t, 1e-12) << z << " " << t;
    }
  // Damping costs isolation above sqrt 2: a damped mount needs a higher ratio for the same T.
  EXPECT_GT(FrequencyRatioForTransmissibility(0.1, 0.2), FrequencyRatioForTransmissibility(0.1, 0.0));
}

TEST(Isolation, NinetyPercentAtIdle) {
  // Book section 5.9.2: 90 % isolation at idle. A four-cylinder four-stroke at 750 rpm fires at 25 Hz
  // (2 x 12.5 rev/s). Undamped, f_n = 25 / sqrt 11 = 7.54 Hz; a 150 kg powertrain on 4 mounts needs
  // k = m (2 pi f_n)^2 = 336.5 kN/m in all (84.1 kN/m each), static deflection g / (2 pi f_n)^2 = 4.37 mm.
  const IsolatorDesign d = DesignIsolator(150.0, 25.0, 0.9, 0.0, 4);
  EXPECT_NEAR(d.natural_frequency, 25.0 / std::sqrt(11.0), 1e-12);
  const double wn = 2 * kPi * 25.0 / std::sqrt(11.0);
  EXPECT_NEAR(d.total_stiffness, 150.0 * wn * wn, 1e-6);
  EXPECT_NEAR(d.stiffness_per_mount, d.total_stiffness / 4, 1e-9);
  EXPECT_NEAR(d.static_deflection, kStandardGravity / (wn * wn), 1e-15);
  EXPECT_NEAR(d.total_stiffness, 336.5e3, 0.05e3);  // the printed digits above
  // With the damped mounts the achieved efficiency is the target (identity through the transmissibility).
  const IsolatorDesign damped = DesignIsolator(150.0, 25.0, 0.9, 0.1, 4);
  EXPECT_NEAR(IsolationEfficiency(25.0 / damped.natural_frequency, 0.1), 0.9, 1e-12);
  EXPECT_NEAR(damped.damping_per_mount * 4, 0.2 * std::sqrt(damped.total_stiffness * 150.0), 1e-9);
}

TEST(Isolation, TwoStageReducesToOneStageAndFallsFaster) {
  // Limit: a very stiff second mount pins m2 to the base; the chain is then m1 on k1 (closed form of one stage).
  TwoStageIsolator s{10.0, 1e4, 20.0, 5.0, 1e10, 0.0};
  const double fn1 = std::sqrt(1e4 / 10.0) / (2 * kPi), z1 = 20.0 / (2 * std::sqrt(1e4 * 10.0));
  // The second mount's compliance shifts the result by k1 / k2 = 1e-6, more near the resonance (5 Hz, f_n = 5.03 Hz,
  // where T = 15.6), and m2's inertia by m2 w^2 / k2 = 1.8e-5 at 30 Hz: tolerance 1e-4 relative.
  for (double f : {1.0, 5.0, 30.0}) {
    const double one_stage = ride::Transmissibility(f / fn1, z1);
    EXPECT_NEAR(TwoStageTransmissibility(s, f), one_stage, 1e-4 * one_stage) << f;
  }
  // Undamped: the transmissibility is k1 k2 / |det| and the natural frequencies are the roots of det (checked by
  // a change of sign), and at high frequency T -> k1 k2 / (m1 m2 w^4): a decade costs 80 dB (one stage: 40 dB).
  const TwoStageIsolator u{10.0, 1e4, 0.0, 5.0, 2e4, 0.0};
  const auto fn = TwoStageNaturalFrequencies(u);
  ASSERT_EQ(fn.size(), 2u);
  const double w = 2 * kPi * 200.0;
  // The next terms of det are w^2 (m1 (k1 + k2) + m2 k1), 0.44 % of m1 m2 w^4 at 200 Hz: tolerance 1 %.
  const double asymptote = 1e4 * 2e4 / (10.0 * 5.0 * std::pow(w, 4));
  EXPECT_NEAR(TwoStageTransmissibility(u, 200.0), asymptote, 1e-2 * asymptote);
  for (double f : fn) {
    EXPECT_GT(TwoStageTransmissibility(u, f * (1 + 1e-6)), 1e4);
    EXPECT_THROW(TwoStageTransmissibility(u, f), InputError);
  }
}

TEST(Isolation, BadInput) {
  try {
    DesignIsolator(150.0, 25.0, 1.2, 0.0, 4);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "efficiency = 1.2 is outside the allowed range (0, 1)");
  }
  EXPECT_THROW(DesignIsolator(150.0, 25.0, 0.9, 0.0, 0), InputError);
  EXPECT_THROW(DesignIsolator(-1.0, 25.0, 0.9, 0.0, 4), InputError);
  EXPECT_THROW(FrequencyRatioForTransmissibility(1.0, 0.0), InputError);
  EXPECT_THROW(TwoStageTransmissibility({10.0, -1.0, 0.0, 5.0, 1.0, 0.0}, 1.0), InputError);
}

}  // namespace
}  // namespace chassis::nvh
