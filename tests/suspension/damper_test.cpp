#include "chassis/suspension/damper.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/error.hpp"

namespace chassis::suspension {
namespace {

Damper Linear() {
  Damper d;
  d.bump_coefficient = 1500.0;
  d.rebound_coefficient = 4500.0;
  return d;
}

// Definitions of the characteristics (closed forms, 1e-9 N).
TEST(Damper, LinearAndBilinearCharacteristics) {
  const Damper lin = Linear();
  EXPECT_NEAR(DamperForce(lin, 0.2), 300.0, 1e-9);
  EXPECT_NEAR(DamperForce(lin, -0.2), -900.0, 1e-9);
  EXPECT_NEAR(LowSpeedCoefficient(lin), 3000.0, 1e-9);
  Damper bi = lin;
  bi.type = DamperType::kBilinear;
  bi.knee_velocity = 0.1;
  bi.bump_high = 500.0;
  bi.rebound_high = 1500.0;
  EXPECT_NEAR(DamperForce(bi, 0.05), 75.0, 1e-9);
  EXPECT_NEAR(DamperForce(bi, 0.3), 150.0 + 500.0 * 0.2, 1e-9);
  EXPECT_NEAR(DamperForce(bi, -0.3), -(450.0 + 1500.0 * 0.2), 1e-9);
  // Continuous at the knee.
  EXPECT_NEAR(DamperForce(bi, 0.1 - 1e-9), DamperForce(bi, 0.1 + 1e-9), 1e-5);
}

// Property: every characteristic resists the motion (F v >= 0) and is odd-signed; the digressive one passes
// through its knee force at the knee velocity and grows more slowly than linearly beyond it.
TEST(Damper, DigressiveAndTableResistTheMotion) {
  Damper dig;
  dig.type = DamperType::kDigressive;
  dig.knee_velocity = 0.1;
  dig.bump_knee_force = 400.0;
  dig.rebound_knee_force = 1000.0;
  dig.exponent = 0.5;
  EXPECT_NEAR(DamperForce(dig, 0.1), 400.0, 1e-9);
  EXPECT_NEAR(DamperForce(dig, -0.4), -1000.0 * 2.0, 1e-9);  // (0.4/0.1)^0.5 = 2
  Damper table;
  table.type = DamperType::kTable;
  table.table = LinearTable({-1.0, 0.0, 1.0}, {-3000.0, 0.0, 1200.0});
  for (const Damper& d : {Linear(), dig, table})
    for (double v = -1.0; v <= 1.0; v += 0.05) EXPECT_GE(DamperForce(d, v) * v, 0.0) << v;
  EXPECT_NEAR(DamperForce(table, 0.5), 600.0, 1e-9);
  EXPECT_NEAR(LowSpeedCoefficient(table), (60.0 + 150.0) / 0.1, 1e-9);
}

// zeta = c MR^2 / (2 sqrt(k m)): 3000 N s/m through 0.9 on 22 N/mm and 350 kg gives 2430 / (2 * 2774.9) =
// 0.4379.
TEST(Damper, CornerDampingRatio) {
  EXPECT_NEAR(CornerDampingRatio(3000.0, 0.9, 22000.0, 350.0),
              3000.0 * 0.81 / (2.0 * std::sqrt(22000.0 * 350.0)), 1e-12);
  EXPECT_NEAR(CornerDampingRatio(3000.0, 0.9, 22000.0, 350.0), 0.4379, 0.0001);
  EXPECT_THROW(CornerDampingRatio(0.0, 0.9, 22000.0, 350.0), InputError);
}

// Skyhook (Karnopp): the ideal force -c_sky v_b when a damper can make it, else the minimum setting.
TEST(Damper, SkyhookSwitchesWhereAPassiveDamperCannotFollow) {
  EXPECT_NEAR(SkyhookForce(2000.0, 300.0, 0.2, -0.1), -400.0, 1e-12);  // body up, separating: can
  EXPECT_NEAR(SkyhookForce(2000.0, 300.0, 0.2, 0.5), -300.0 * (0.2 - 0.5),
              1e-12);  // body up, closing: cannot
  // A passive damper never pushes with its relative velocity: F (v_b - v_w) <= 0 always.
  for (double vb : {-0.3, -0.1, 0.0, 0.2})
    for (double vw : {-0.5, 0.0, 0.1, 0.4}) EXPECT_LE(SkyhookForce(2000.0, 300.0, vb, vw) * (vb - vw), 1e-12);
  EXPECT_THROW(SkyhookForce(-1.0, 0.0, 0.1, 0.0), InputError);
}

TEST(Damper, BadParametersAreInputErrors) {
  Damper d = Linear();
  d.rebound_coefficient = -1.0;
  EXPECT_THROW(DamperForce(d, 0.1), InputError);
  EXPECT_THROW(DamperForce(Linear(), std::nan("")), InputError);
  Damper dig;
  dig.type = DamperType::kDigressive;
  dig.bump_knee_force = 400.0;
  dig.rebound_knee_force = 1000.0;
  dig.exponent = 1.5;
  EXPECT_THROW(DamperForce(dig, 0.1), InputError);
}

}  // namespace
}  // namespace chassis::suspension
