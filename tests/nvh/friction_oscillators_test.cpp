#include "chassis/nvh/friction_oscillators.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

TEST(SpragSlip, ForceGrowsTowardsTheSpragCondition) {
  // Book Eqs. 5.55-5.58: F = mu L / (1 - mu tan theta); mu = 0.5, theta = 45 deg: F = 0.5 L / 0.5 = L. The
  // critical angle atan(1/mu) = 63.43 deg locks the strut.
  const SpragSlip s = AnalyseSpragSlip(0.5, 1000.0, kPi / 4);
  EXPECT_NEAR(s.friction_force, 1000.0, 1e-9);
  EXPECT_NEAR(s.normal_force, 2000.0, 1e-9);
  EXPECT_NEAR(s.critical_angle, std::atan(2.0), 1e-15);
  EXPECT_FALSE(s.locked);
  EXPECT_TRUE(AnalyseSpragSlip(0.5, 1000.0, std::atan(2.0) + 1e-6).locked);
  EXPECT_NEAR(AnalyseSpragSlip(0.5, 1000.0, 0.0).friction_force, 500.0, 1e-12);  // Coulomb at theta = 0
  EXPECT_GT(AnalyseSpragSlip(0.5, 1000.0, std::atan(2.0) - 1e-3).friction_force, 1e5);
}

TEST(StickSlip, CriticalSpeedMakesTheEffectiveDampingVanish) {
  // Closed form (file header): v* = v_c ln(N (mu_s - mu_k) / (c v_c)); below it c + N mu'(v) < 0 (stick-slip
  // grows), above it > 0 (steady sliding with x = N mu(v) / k).
  StickSlipOscillator o;
  o.mass = 2.0;
  o.stiffness = 5e3;
  o.damping = 10.0;
  const double n = 2.0 * kStandardGravity, v_star = 0.1 * std::log(n * 0.2 / (10.0 * 0.1));
  const StickSlipResult r = AnalyseStickSlip(o, 1.0);
  ASSERT_TRUE(r.critical_speed.has_value());
  EXPECT_NEAR(*r.critical_speed, v_star, 1e-15);
  EXPECT_NEAR(AnalyseStickSlip(o, v_star).effective_damping, 0.0, 1e-12);
  EXPECT_FALSE(AnalyseStickSlip(o, 0.9 * v_star).steady);
  EXPECT_TRUE(AnalyseStickSlip(o, 1.1 * v_star).steady);
  EXPECT_NEAR(r.spring_deflection, n * r.friction / 5e3, 1e-15);
  o.damping = 0.0;
  EXPECT_FALSE(AnalyseStickSlip(o, 1.0).critical_speed.has_value());  // never steady without damping
}

TEST(FrictionOscillators, BadInput) {
  try {
    AnalyseSpragSlip(0.5, 1.0, kPi / 2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "angle = 90 deg is outside the allowed range [0, 90) deg");
  }
  StickSlipOscillator o;
  o.kinetic_friction = 0.6;  // above mu_s
  EXPECT_THROW(AnalyseStickSlip(o, 1.0), InputError);
}

}  // namespace
}  // namespace chassis::nvh
