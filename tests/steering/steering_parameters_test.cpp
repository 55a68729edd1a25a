#include "chassis/steering/steering_parameters.hpp"

#include <gtest/gtest.h>

#include "steering/test_layouts.hpp"

namespace chassis::steering {
namespace {

std::string First(const SteeringParameters& s) {
  const auto issues = CheckSteering(s);
  return issues.empty() ? std::string() : issues.front().message;
}

TEST(SteeringParameters, ValidSystemsHaveNoIssues) {
  EXPECT_TRUE(CheckSteering(testing::RackSteering()).empty());
  EXPECT_TRUE(CheckSteering(testing::BookVanSteering()).empty());
}

TEST(SteeringParameters, RangeIssuesNameKeyValueAndRange) {
  auto s = testing::RackSteering();
  s.kingpin_inclination = 40.0 * testing::kDeg;
  EXPECT_EQ(First(s), "steering.kingpin_inclination = 40 deg is outside the allowed range [0, 25] deg");
  s = testing::RackSteering();
  s.efficiency_forward = 1.2;
  EXPECT_NE(First(s).find("steering.efficiency_forward = 1.2"), std::string::npos) << First(s);
  s = testing::RackSteering();
  s.vehicle_category = "M11";
  EXPECT_NE(First(s).find("did you mean 'M1'"), std::string::npos) << First(s);
  s = testing::RackSteering();
  s.steering_wheel_diameter = 38.0;  // 38 m: a unit slip
  EXPECT_NE(First(s).find("steering.steering_wheel_diameter = 38000 mm"), std::string::npos) << First(s);
}

TEST(SteeringParameters, BoxAndRackKeysDoNotMix) {
  auto b = testing::BookVanSteering();
  b.rack_travel = 0.15;
  EXPECT_NE(First(b).find("belongs to type = \"rack_and_pinion\""), std::string::npos) << First(b);
  b = testing::BookVanSteering();
  b.box_ratio = 2.0;
  EXPECT_NE(First(b).find("steering.box_ratio = 2"), std::string::npos) << First(b);
}

TEST(SteeringParameters, AssistAndSubTablesAreChecked) {
  auto s = testing::RackSteering();
  s.assist = AssistType::kEpas;
  EXPECT_NE(First(s).find("EPAS needs"), std::string::npos);
  EpasParameters e;
  e.gain = 8.0;
  e.max_assist_torque = 60.0;
  e.motor_reduction = 16.5;
  e.speed_factor = LinearTable({0.0, 30.0}, {1.0, 1.5});  // a factor above 1
  s.epas = e;
  EXPECT_NE(First(s).find("steering.assist.speed_factors point 2"), std::string::npos) << First(s);
  s = testing::RackSteering();
  s.assist = AssistType::kHpas;
  s.hpas = HpasParameters{1e-3, 90e5, 3.0, 2.0};  // full-open torque below the threshold
  EXPECT_NE(First(s).find("steering.assist.full_torque"), std::string::npos) << First(s);
  s = testing::RackSteering();
  ComplianceParameters c;
  c.bush_front = Bush{0.1, -0.3, 5e6};
  s.compliance = c;
  EXPECT_NE(First(s).find("give both bushes"), std::string::npos) << First(s);
  EXPECT_EQ(GearTypeName(GearType::kBox), "box");
  EXPECT_EQ(AssistTypeName(AssistType::kHpas), "HPAS");
}

}  // namespace
}  // namespace chassis::steering
