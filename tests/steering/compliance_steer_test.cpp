#include "chassis/steering/compliance_steer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "steering/test_layouts.hpp"

namespace chassis::steering {
namespace {

// Two bushes on the x axis at x1, x2 with stiffnesses k1, k2 and a lateral force F at (c, 0): the lateral and
// yaw equations give psi = F (c (k1 + k2) - S1) / ((k1 + k2) S2 - S1^2), S1 = k1 x1 + k2 x2, S2 = k1 x1^2 +
// k2 x2^2 (closed form by hand; 1e-12 relative).
TEST(ComplianceSteer, TwoBushClosedForm) {
  const Bush f{0.2, 0.0, 8e6}, r{-0.3, 0.0, 2e6};
  const double F = 1000.0, c = -0.03;
  const double k = f.stiffness + r.stiffness, s1 = f.stiffness * f.x + r.stiffness * r.x,
               s2 = f.stiffness * f.x * f.x + r.stiffness * r.x * r.x;
  const double psi = F * (c * k - s1) / (k * s2 - s1 * s1);
  EXPECT_NEAR(BushComplianceSteer(f, r, 0.0, F, c, 0.0), psi, 1e-12 * std::abs(psi));
  // A force through the elastic centre (c = S1 / k) does not steer.
  EXPECT_NEAR(BushComplianceSteer(f, r, 0.0, F, s1 / k, 0.0), 0.0, 1e-15);
  EXPECT_THROW(BushComplianceSteer(f, f, 0.0, F, 0.0, 0.0), InputError);
}

// The kingpin part: delta / F_y = -(n + t_p) / k_s; braking: d / k_s (toe-out for a positive scrub radius).
TEST(ComplianceSteer, KingpinStiffnessClosedFormAndUndersteer) {
  auto s = testing::RackSteering();
  ComplianceParameters c;
  c.kingpin_stiffness = 800.0 / testing::kDeg;  // 800 N m/deg
  s.compliance = c;
  const auto layout = ResolveLayout(testing::Hatchback(), s);
  const auto r = AnalyseComplianceSteer(layout);
  ASSERT_TRUE(r.has_value());
  const double arm = layout.castor_trail + layout.pneumatic_trail;
  EXPECT_NEAR(*r->lateral_kingpin, -arm / *c.kingpin_stiffness, 1e-15);
  EXPECT_NEAR(*r->braking_kingpin, 0.020 / *c.kingpin_stiffness, 1e-15);
  EXPECT_FALSE(r->lateral_bushes.has_value());
  // Steering out of the turn under lateral force adds understeer: Delta K = -(delta / F) W_f / 2 > 0.
  EXPECT_NEAR(r->understeer_contribution, -r->lateral_total * FrontWheelLoad(layout), 1e-15);
  EXPECT_GT(r->understeer_contribution, 0.0);
  EXPECT_GT(r->braking_toe_out, 0.0);
  EXPECT_FALSE(
      AnalyseComplianceSteer(ResolveLayout(testing::Hatchback(), testing::RackSteering())).has_value());
}

}  // namespace
}  // namespace chassis::steering
