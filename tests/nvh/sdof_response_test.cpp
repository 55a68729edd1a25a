#include "chassis/nvh/sdof_response.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

// k = 4 pi^2 m: f_n = 1 Hz, so the forcing frequency in Hz is the frequency ratio.
ride::SdofParameters Unit(double zeta) {
  const double m = 2.0, k = 4.0 * kPi * kPi * m;
  return {m, k, zeta * 2.0 * std::sqrt(k * m)};
}

TEST(SdofResponse, ForceResponseMatchesTheClosedForm) {
  // Book appendix: X = (F0/k) / sqrt((1 - r^2)^2 + (2 zeta r)^2); at r = 1, X = F0 / (2 zeta k) and phi = pi/2;
  // F_T = F0 T. Identities to rounding (1e-12 relative).
  const auto p = Unit(0.1);
  const HarmonicResponse h = ForceResponse(p, 100.0, 1.0);
  EXPECT_NEAR(h.frequency_ratio, 1.0, 1e-14);
  EXPECT_NEAR(h.amplitude, 100.0 / (0.2 * p.stiffness), 1e-12 * h.amplitude);
  EXPECT_NEAR(h.phase_lag, kPi / 2, 1e-12);
  EXPECT_NEAR(h.transmitted_force, 100.0 * std::sqrt(1.0 + 0.04) / 0.2, 1e-10);
  const HarmonicResponse low = ForceResponse(p, 100.0, 0.0);
  EXPECT_NEAR(low.amplitude, 100.0 / p.stiffness, 1e-15);  // static deflection
  EXPECT_NEAR(low.phase_lag, 0.0, 1e-15);
}

TEST(SdofResponse, BaseMotionResponseTransmitsAndLags) {
  // Closed forms: X/Y = T(r, zeta); Z/Y = r^2 DMF; the force on the base equals m w^2 X (Newton's law on the mass).
  const auto p = Unit(0.2);
  const double y = 0.01;
  for (double f : {0.3, 1.0, 1.4142135623730951, 3.0}) {
    const HarmonicResponse h = BaseMotionResponse(p, y, f);
    EXPECT_NEAR(h.amplitude, y * ride::Transmissibility(f, 0.2), 1e-15);
    EXPECT_NEAR(h.relative_amplitude, y * f * f * ride::DynamicMagnification(f, 0.2), 1e-15);
    const double w = 2 * kPi * f;
    EXPECT_NEAR(h.transmitted_force, p.mass * w * w * h.amplitude, 1e-10 * h.transmitted_force);
  }
  EXPECT_NEAR(BaseMotionResponse(p, y, std::sqrt(2.0)).amplitude, y, 1e-15);  // T = 1 at r = sqrt 2
  // Phase of x behind y (closed form tan phi = 2 zeta r^3 / (1 - r^2 + (2 zeta r)^2)): undamped it jumps to pi
  // above resonance; with viscous damping it tends back to pi/2 (the damper alone carries the motion at high r).
  EXPECT_NEAR(BaseMotionResponse(Unit(0.0), y, 3.0).phase_lag, kPi, 1e-15);
  EXPECT_NEAR(BaseMotionResponse(p, y, 20.0).phase_lag, std::atan2(0.4 * 8000.0, 1.0 - 400.0 + 64.0), 1e-12);
  EXPECT_NEAR(BaseMotionResponse(p, y, 1e4).phase_lag, kPi / 2, 1e-3);
}

TEST(SdofResponse, ResponseFromRestSatisfiesTheEquationAndStartsAtRest) {
  // Second method: m x'' + c x' + k x = F0 sin(w t) by central differences (h = 1e-5 s: truncation of order
  // h^2 x'''' / 12 ~ 1e-9 of the static deflection); x(0) = 0 and x'(0) = 0 from the complementary function.
  const auto p = Unit(0.05);
  const double f0 = 50.0, f = 1.3, w = 2 * kPi * f, h = 1e-5;
  auto x = [&](double t) { return ForcedResponseFromRest(p, f0, f, t); };
  EXPECT_NEAR(x(0.0), 0.0, 1e-15);
  EXPECT_NEAR((x(h) - x(0.0)) / h, 0.0, 1e-5);
  for (double t = 0.1; t < 5.0; t += 0.37) {
    const double a = (x(t + h) - 2 * x(t) + x(t - h)) / (h * h), v = (x(t + h) - x(t - h)) / (2 * h);
    EXPECT_NEAR(p.mass * a + p.damping * v + p.stiffness * x(t), f0 * std::sin(w * t), 1e-4 * f0) << t;
  }
  // After many time constants the transient has died: the steady amplitude remains.
  const HarmonicResponse steady = ForceResponse(p, f0, f);
  const double t = 200.0;  // zeta w_n t = 63
  EXPECT_NEAR(x(t), steady.amplitude * std::sin(w * t - steady.phase_lag), 1e-12);
}

TEST(SdofResponse, HystereticDamping) {
  // Closed forms: at r = 1 the magnification is 1/eta; at high r the transmissibility is sqrt(1 + eta^2)/r^2
  // (the neglected 2 / r^2 is 2e-6 relative at r = 1000); the viscous curve with zeta = eta / 2 agrees at r = 1.
  EXPECT_NEAR(HystereticMagnification(1.0, 0.2), 5.0, 1e-12);
  EXPECT_NEAR(HystereticMagnification(0.0, 0.2), 1.0 / std::sqrt(1.04), 1e-12);
  EXPECT_NEAR(HystereticTransmissibility(1000.0, 0.2) * 1e6, std::sqrt(1.04), 1e-5);
  EXPECT_NEAR(HystereticMagnification(1.0, 0.2), ride::DynamicMagnification(1.0, 0.1), 1e-12);
  EXPECT_THROW(HystereticMagnification(1.0, 0.0), InputError);
  try {
    HystereticMagnification(1.0, 3.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "loss_factor = 3 is outside the allowed range [0, 2]");
  }
}

TEST(SdofResponse, HalfPowerPointsAndTheirInverse) {
  // At the half-power points the magnification is the peak / sqrt 2 (closed form of the peak:
  // 1 / (2 zeta sqrt(1 - zeta^2))); the bandwidth tends to 2 zeta; the estimate inverts the points exactly.
  for (double z : {0.01, 0.05, 0.2, 0.35}) {
    const HalfPowerPoints hp = HalfPower(z);
    const double peak = 1.0 / (2 * z * std::sqrt(1 - z * z));
    EXPECT_NEAR(ride::DynamicMagnification(hp.lower_ratio, z), peak / std::sqrt(2.0), 1e-10 * peak);
    EXPECT_NEAR(ride::DynamicMagnification(hp.upper_ratio, z), peak / std::sqrt(2.0), 1e-10 * peak);
    EXPECT_NEAR(hp.quality_factor, 1 / (2 * z), 1e-12);
    const HalfPowerEstimate e = DampingFromHalfPower(7.0 * hp.lower_ratio, 7.0 * hp.upper_ratio);
    EXPECT_NEAR(e.damping_ratio, z, 1e-12);
    EXPECT_NEAR(e.natural_frequency, 7.0, 1e-11);
  }
  EXPECT_NEAR(HalfPower(0.01).bandwidth, 0.02, 1e-5);  // 2 zeta to O(zeta^3)
  EXPECT_THROW(HalfPower(0.5), InputError);
  try {
    DampingFromHalfPower(10.0, 9.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "upper_frequency = 9 Hz must be above lower_frequency = 10 Hz");
  }
}

TEST(SdofResponse, BadInput) {
  const auto p = Unit(0.1);
  try {
    ForceResponse(p, 1.0, -2.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "frequency = -2 Hz is outside the allowed range [0, 1e+06] Hz");
  }
  EXPECT_THROW(ForceResponse({-1.0, 1.0, 0.0}, 1.0, 1.0), InputError);
  EXPECT_THROW(BaseMotionResponse(p, std::nan(""), 1.0), InputError);
  EXPECT_THROW(ForcedResponseFromRest(p, 1.0, 1.0, -1.0), InputError);
}

}  // namespace
}  // namespace chassis::nvh
