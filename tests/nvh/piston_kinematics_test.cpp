#include "chassis/nvh/piston_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

TEST(PistonKinematics, ExactKinematicsAtTheDeadCentres) {
  // Closed forms: x(0) = 0, x(pi) = 2 r (the stroke); a(0) = r w^2 (1 + lambda), a(pi) = -r w^2 (1 - lambda).
  const SliderCrank g{0.043, 0.143};
  const double w = 600.0, lambda = 0.043 / 0.143;
  EXPECT_NEAR(PistonKinematics(g, 0.0, w).displacement, 0.0, 1e-15);
  EXPECT_NEAR(PistonKinematics(g, kPi, w).displacement, 0.086, 1e-15);
  EXPECT_NEAR(PistonKinematics(g, 0.0, w).acceleration, 0.043 * w * w * (1 + lambda), 1e-9);
  EXPECT_NEAR(PistonKinematics(g, kPi, w).acceleration, -0.043 * w * w * (1 - lambda), 1e-9);
}

TEST(PistonKinematics, VelocityAndAccelerationAreDerivatives) {
  // Second method: central differences of x(theta) in theta (h = 1e-4 rad; truncation h^2 x''' / 6 ~ 1e-10 m/rad).
  const SliderCrank g{0.04, 0.13};
  const double w = 1.0, h = 1e-4;
  for (double t = 0.1; t < 6.3; t += 0.5) {
    const double xp = PistonKinematics(g, t + h, w).displacement, xm = PistonKinematics(g, t - h, w).displacement,
                 x = PistonKinematics(g, t, w).displacement;
    const PistonState s = PistonKinematics(g, t, w);
    EXPECT_NEAR(s.dx_dtheta, (xp - xm) / (2 * h), 1e-9) << t;
    EXPECT_NEAR(s.acceleration, (xp - 2 * x + xm) / (h * h), 1e-6) << t;
  }
}

TEST(PistonKinematics, HarmonicsMatchTheSeries) {
  // The classical series in lambda (e.g. Taylor, The Internal-Combustion Engine in Theory and Practice, vol. 2,
  // ch. 8): C_2 = lambda + lambda^3/4 + 15 lambda^5/128, C_4 = -(lambda^3/4 + 3 lambda^5/16), C_6 = 9 lambda^5/128,
  // each truncated after lambda^5: the lambda^7 terms have coefficients below 0.15, under 3.3e-5 for lambda = 0.3;
  // tolerance 1e-4 (and the odd orders vanish to rounding).
  const SliderCrank g{0.045, 0.15};
  const double l = 0.3;
  const auto c = AccelerationHarmonics(g, 8);
  EXPECT_NEAR(c[0], 0.0, 1e-14);
  EXPECT_NEAR(c[1], 1.0, 1e-14);
  EXPECT_NEAR(c[2], l + std::pow(l, 3) / 4 + 15 * std::pow(l, 5) / 128, 1e-4);
  EXPECT_NEAR(c[4], -(std::pow(l, 3) / 4 + 3 * std::pow(l, 5) / 16), 1e-4);
  EXPECT_NEAR(c[6], 9 * std::pow(l, 5) / 128, 1e-4);
  for (int k : {3, 5, 7}) EXPECT_NEAR(c[k], 0.0, 1e-14) << k;
  // The series sums back to the exact acceleration (orders to 24: the tail is below 1e-12).
  const auto all = AccelerationHarmonics(g, 24);
  for (double t = 0.0; t < 6.3; t += 0.7) {
    double sum = 0.0;
    for (int k = 0; k <= 24; ++k) sum += all[k] * std::cos(k * t);
    EXPECT_NEAR(sum, PistonKinematics(g, t, 1.0).acceleration / 0.045, 1e-12) << t;
  }
}

TEST(PistonKinematics, BadInput) {
  try {
    CheckSliderCrank({0.05, 0.05});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "rod_length = 50 mm is too short for crank_radius = 50 mm: the rod ratio r / l must be "
                           "below 0.9 (engines: 0.25-0.35)");
  }
  EXPECT_THROW(PistonKinematics({-0.01, 0.1}, 0.0, 1.0), InputError);
  EXPECT_THROW(AccelerationHarmonics({0.04, 0.13}, 25), InputError);
}

}  // namespace
}  // namespace chassis::nvh
