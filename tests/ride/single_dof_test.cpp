#include "chassis/ride/single_dof.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::ride {
namespace {

TEST(SingleDof, NaturalFrequencyAndDampingRatio) {
  // Closed forms: k = 4 pi^2 m gives f_n = 1 Hz; c = 0.2 sqrt(k m) gives zeta = 0.1, f_d = sqrt(0.99) Hz.
  const SdofParameters p{2.0, 8.0 * kPi * kPi, 0.2 * std::sqrt(8.0 * kPi * kPi * 2.0)};
  const SdofProperties r = AnalyseSdof(p);
  EXPECT_NEAR(r.natural_frequency, 1.0, 1e-14);
  EXPECT_NEAR(r.damping_ratio, 0.1, 1e-14);
  EXPECT_NEAR(r.damped_frequency, std::sqrt(0.99), 1e-14);
  EXPECT_NEAR(r.log_decrement, 2 * kPi * 0.1 / std::sqrt(0.99), 1e-13);
  EXPECT_NEAR(r.resonance_ratio, std::sqrt(0.98), 1e-14);
  EXPECT_NEAR(r.peak_magnification, 1.0 / (0.2 * std::sqrt(0.99)), 1e-12);
}

TEST(SingleDof, FreeResponseSatisfiesTheEquationOfMotion) {
  // Second method: m x'' + c x' + k x = 0 checked with central differences (step h = 1e-4 s), for under-,
  // critically and over-damped systems, and the initial conditions. The truncation h^2 x''' / 6 of the velocity
  // reaches 4e-6 m/s for the fast over-damped root (-96 1/s); tolerance 1e-5 m/s.
  for (double zeta : {0.05, 0.5, 1.0, 2.5}) {
    const double m = 3.0, k = 1200.0, c = zeta * 2.0 * std::sqrt(k * m);
    const SdofParameters p{m, k, c};
    const double x0 = 0.02, v0 = -0.3;
    EXPECT_NEAR(FreeResponse(p, x0, v0, 0.0), x0, 1e-15);
    const double h = 1e-4;
    EXPECT_NEAR((FreeResponse(p, x0, v0, h) - FreeResponse(p, x0, v0, -h)) / (2 * h), v0, 1e-5) << zeta;
    for (double t = 0.05; t < 1.0; t += 0.11) {
      const double x = FreeResponse(p, x0, v0, t), xp = FreeResponse(p, x0, v0, t + h),
                   xm = FreeResponse(p, x0, v0, t - h);
      const double residual = m * (xp - 2 * x + xm) / (h * h) + c * (xp - xm) / (2 * h) + k * x;
      EXPECT_NEAR(residual, 0.0, 1e-5 * k * x0) << "zeta " << zeta << " t " << t;
    }
  }
}

TEST(SingleDof, SuccessivePeaksDecayByTheLogDecrement) {
  const SdofParameters p{1.0, 4 * kPi * kPi, 0.3};
  const SdofProperties r = AnalyseSdof(p);
  const double td = 1.0 / r.damped_frequency;
  // Any two points one damped period apart have the ratio e^delta (identity of the closed form).
  EXPECT_NEAR(FreeResponse(p, 0.01, 0.0, 0.1) / FreeResponse(p, 0.01, 0.0, 0.1 + td), std::exp(r.log_decrement),
              1e-10);
}

TEST(SingleDof, MagnificationAndTransmissibilityLaws) {
  // At resonance DMF = 1/(2 zeta); every transmissibility curve passes through 1 at r = sqrt 2; DMF -> 1 as r -> 0;
  // the phase is pi/2 at r = 1.
  for (double z : {0.05, 0.2, 0.7}) {
    EXPECT_NEAR(DynamicMagnification(1.0, z), 1.0 / (2 * z), 1e-12);
    EXPECT_NEAR(Transmissibility(std::sqrt(2.0), z), 1.0, 1e-12);
    EXPECT_NEAR(DynamicMagnification(1e-6, z), 1.0, 1e-9);
    EXPECT_NEAR(PhaseLag(1.0, z), kPi / 2, 1e-12);
    EXPECT_LT(Transmissibility(3.0, z), 1.0);  // isolation above sqrt 2
  }
  // The numerical maximum of the DMF over r equals the closed-form peak (grid step 1e-5 in r: 1e-6 relative).
  const double z = 0.15;
  double best = 0.0;
  for (double r = 0.5; r < 1.5; r += 1e-5) best = std::max(best, DynamicMagnification(r, z));
  EXPECT_NEAR(best, 1.0 / (2 * z * std::sqrt(1 - z * z)), 1e-6 * best);
  const SdofParameters p{10.0, 1000.0, 20.0};
  EXPECT_NEAR(ForcedAmplitude(p, 50.0, 0.0), 0.05, 1e-15);  // static deflection F0 / k
}

TEST(SingleDof, BadInput) {
  try {
    AnalyseSdof({1.0, -5.0, 0.0});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "stiffness = -5 N/m is outside the allowed range (0, 1e+10] N/m");
  }
  EXPECT_THROW(AnalyseSdof({0.0, 5.0, 0.0}), InputError);
  EXPECT_THROW(AnalyseSdof({1.0, 5.0, -1.0}), InputError);
  EXPECT_THROW(ForcedAmplitude({1.0, 5.0, 0.0}, 1.0, -2.0), InputError);
}

}  // namespace
}  // namespace chassis::ride
