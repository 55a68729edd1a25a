#include "chassis/steering/regulation.hpp"

#include <gtest/gtest.h>

#include "chassis/steering/static_steering.hpp"
#include "steering/test_layouts.hpp"

namespace chassis::steering {
namespace {

// The UN R79 table as recorded in regulation.hpp.
TEST(Regulation, R79LimitsTable) {
  const auto m1 = R79EffortLimits("M1");
  EXPECT_EQ(m1.intact_effort, 150.0);
  EXPECT_EQ(m1.intact_radius, 12.0);
  EXPECT_EQ(m1.failed_effort, 300.0);
  EXPECT_EQ(m1.failed_radius, 20.0);
  EXPECT_FALSE(m1.max_outer_turning_radius.has_value());
  const auto n2 = R79EffortLimits("N2");
  EXPECT_EQ(n2.intact_effort, 250.0);
  EXPECT_EQ(n2.failed_effort, 400.0);
  EXPECT_EQ(*n2.max_outer_turning_radius, 12.5);
  EXPECT_EQ(R79EffortLimits("M3").failed_time, 6.0);
  try {
    R79EffortLimits("M4");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not one of M1, M2, M3, N1, N2, N3"), std::string::npos) << e.what();
  }
}

TEST(Regulation, CheckUsesTheAssistAndTheRimRadius) {
  auto s = testing::BookVanSteering();
  s.vehicle_category = "N2";
  const auto layout = ResolveLayout(testing::BookVan(), s);
  const auto parking = AnalyseStaticSteering(layout);
  const auto c = CheckSteeringRegulations(layout, parking.steering_wheel_torque);
  EXPECT_NEAR(c.parking_rim_force, parking.steering_wheel_torque / 0.2, 1e-9);
  EXPECT_GT(c.failed_rim_force, 0.0);
  EXPECT_EQ(c.intact_ok, c.intact_rim_force <= 250.0);
  ASSERT_TRUE(c.turning_circle_ok.has_value());
  EXPECT_EQ(*c.turning_circle_ok, c.outer_turning_radius <= 12.5);
  // With HPAS the intact (assisted) effort drops; the failure case is unassisted and does not change.
  s.assist = AssistType::kHpas;
  s.hpas = HpasParameters{1.2e-3, 90e5, 0.2, 4.0};
  const auto assisted =
      CheckSteeringRegulations(ResolveLayout(testing::BookVan(), s), parking.steering_wheel_torque);
  EXPECT_LT(assisted.intact_rim_force, c.intact_rim_force);
  EXPECT_NEAR(assisted.failed_rim_force, c.failed_rim_force, 1e-12);
}

}  // namespace
}  // namespace chassis::steering
