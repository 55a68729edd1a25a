#include "chassis/ride/quarter_car_response.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::ride {
namespace {

const QuarterCarParameters kCar{317.5, 45.4, 22e3, 192e3, 1500.0, 0.0};

TEST(QuarterCarResponse, LowFrequencyLimitAndResonancePeak) {
  // As f -> 0 the whole car follows the road: Z_s / Z_r -> 1, travel and tyre load -> 0.
  const QuarterCarFrf low = FrequencyResponse(kCar, 1e-4);
  EXPECT_NEAR(std::abs(low.body_displacement), 1.0, 1e-6);
  EXPECT_NEAR(std::abs(low.wheel_displacement), 1.0, 1e-6);
  EXPECT_LT(std::abs(low.suspension_travel), 1e-6);
  // The body transmissibility peaks near the body natural frequency (1.254 Hz): the damped peak of a base-excited
  // system sits a little below f_n; 15 % covers zeta = 0.3.
  const auto curve = FrequencyResponse(kCar, 0.3, 30.0, 2000);
  double peak = 0.0, f_peak = 0.0;
  for (const auto& p : curve)
    if (f_peak < 5.0 && std::abs(p.body_displacement) > peak) {
      peak = std::abs(p.body_displacement);
      f_peak = p.frequency;
    }
  EXPECT_NEAR(f_peak, 1.254, 0.15 * 1.254);
  EXPECT_GT(peak, 1.0);
  // Light damping: the tyre-load response peaks at wheel hop (10.94 Hz undamped), within 10 %.
  QuarterCarParameters light = kCar;
  light.damping = 300.0;
  double best = 0.0, f_best = 0.0;
  for (const auto& p : FrequencyResponse(light, 5.0, 30.0, 4000))
    if (std::abs(p.tyre_load) > best) {
      best = std::abs(p.tyre_load);
      f_best = p.frequency;
    }
  EXPECT_NEAR(f_best, 10.935, 0.1 * 10.935);
}

TEST(QuarterCarResponse, FrfSatisfiesTheEquationsOfMotion) {
  // Substitution check: the complex amplitudes satisfy both rows of the equations at several frequencies (1e-9).
  QuarterCarParameters p = kCar;
  p.tyre_damping = 100.0;
  for (double f : {0.2, 1.3, 4.0, 11.0, 40.0}) {
    const QuarterCarFrf r = FrequencyResponse(p, f);
    const std::complex<double> s(0.0, 2 * kPi * f);
    const auto zs = r.body_displacement, zu = r.wheel_displacement;
    const auto row1 = p.sprung_mass * s * s * zs + (p.damping * s + p.spring_stiffness) * (zs - zu);
    const auto row2 = p.unsprung_mass * s * s * zu - (p.damping * s + p.spring_stiffness) * (zs - zu) +
                      (p.tyre_damping * s + p.tyre_stiffness) * (zu - 1.0);
    EXPECT_LT(std::abs(row1), 1e-9 * p.tyre_stiffness) << f;
    EXPECT_LT(std::abs(row2), 1e-9 * p.tyre_stiffness) << f;
    EXPECT_NEAR(std::abs(r.body_acceleration), std::norm(s) * std::abs(zs), 1e-9 * std::abs(r.body_acceleration));
  }
}

TEST(QuarterCarResponse, SpectralIntegrationMatchesTheLyapunovSolution) {
  // Second, exact method: on a w = 2 road the input velocity is white and the stationary covariance solves a
  // Lyapunov equation over an unlimited band. The spectral integral over 1e-5 to 1000 cycles/m misses only the
  // tails; the largest is the tyre load's above n_max, K_t^2 G_d(n0) n0^2 / n_max = 94 N^2 (|H_F| -> K_t), 0.03 %
  // of its variance at 30 km/h; Simpson's error on the grid is below 1e-6. Tolerance 0.1 %.
  const RoadSpectrum road = IsoRoadSpectrum(RoadClass::kC);
  SpectralOptions o;
  o.n_min = 1e-5;
  o.n_max = 1000.0;
  for (double v : {30.0 / 3.6, 80.0 / 3.6, 130.0 / 3.6}) {
    o.speed = v;
    const QuarterCarRms s = SpectralRms(kCar, road, o);
    const QuarterCarRms e = WhiteVelocityRms(kCar, road, v);
    EXPECT_NEAR(s.body_acceleration, e.body_acceleration, 1e-3 * e.body_acceleration) << v;
    EXPECT_NEAR(s.suspension_travel, e.suspension_travel, 1e-3 * e.suspension_travel) << v;
    EXPECT_NEAR(s.dynamic_tyre_load, e.dynamic_tyre_load, 1e-3 * e.dynamic_tyre_load) << v;
  }
}

TEST(QuarterCarResponse, ResponsesScaleWithRoughnessAndSpeed) {
  // Laws of the linear model on a w = 2 road: every variance is proportional to G_d(n0) and to v (white velocity
  // input of intensity proportional to G_d(n0) v). Checked on the exact solution to 1e-9.
  const QuarterCarRms c = WhiteVelocityRms(kCar, IsoRoadSpectrum(RoadClass::kC), 20.0);
  const QuarterCarRms d = WhiteVelocityRms(kCar, IsoRoadSpectrum(RoadClass::kD), 20.0);
  const QuarterCarRms c2 = WhiteVelocityRms(kCar, IsoRoadSpectrum(RoadClass::kC), 40.0);
  EXPECT_NEAR(d.body_acceleration / c.body_acceleration, 2.0, 1e-9);  // class D is 4 x class C
  EXPECT_NEAR(c2.dynamic_tyre_load / c.dynamic_tyre_load, std::sqrt(2.0), 1e-9);
  // The weighted r.m.s. is below the unweighted one (W_k <= 1.06 and < 0.5 near the body mode).
  const QuarterCarRms s = SpectralRms(kCar, IsoRoadSpectrum(RoadClass::kC));
  EXPECT_LT(s.weighted_acceleration, s.body_acceleration);
  EXPECT_GT(s.weighted_acceleration, 0.3 * s.body_acceleration);
  EXPECT_NEAR(s.static_tyre_load, 362.9 * kStandardGravity, 1e-9);
  EXPECT_EQ(s.psd.size(), 200u);
}

TEST(QuarterCarResponse, BadInputIsExplained) {
  try {
    SpectralOptions stopped;
    stopped.speed = 0.0;
    SpectralRms(kCar, IsoRoadSpectrum(RoadClass::kC), stopped);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "speed 0 km/h: a spectral analysis of the ride on a road needs a speed in (0, 540] km/h");
  }
  QuarterCarParameters undamped = kCar;
  undamped.damping = 0.0;
  try {
    SpectralRms(undamped, IsoRoadSpectrum(RoadClass::kC));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("give a damper rate > 0 N s/m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(WhiteVelocityRms(kCar, BookRoadSpectrum(5e-7), 20.0), InputError);  // w = 2.5
  EXPECT_THROW(FrequencyResponse(kCar, -1.0), InputError);
  EXPECT_THROW(FrequencyResponse(kCar, 1.0, 0.5, 10), InputError);
}

TEST(QuarterCarResponse, ExplanationHasTheSteps) {
  Explanation e;
  SpectralRms(kCar, IsoRoadSpectrum(RoadClass::kC), {}, &e);
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(e.groups().back().steps.size(), 5u);
}

}  // namespace
}  // namespace chassis::ride
