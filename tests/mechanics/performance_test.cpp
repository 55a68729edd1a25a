#include "chassis/mechanics/performance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/mechanics/axle_loads.hpp"
#include "chassis/mechanics/tractive_effort.hpp"
#include "test_vehicles.hpp"

namespace chassis::mechanics {
namespace {

TEST(Performance, TopSpeedIsWhereDriveForceMeetsResistance) {
  const Vehicle v = testing::Hatchback();
  PerformanceOptions o;
  o.simulate_run = false;
  const auto r = AnalysePerformance(v, o);
  const auto& ts = r.top_speed;
  ASSERT_GT(ts.speed, 0.0);
  ASSERT_FALSE(ts.redline_limited);
  // Fig. 1.9: at v_max, TE = TR. Bisection to 60 halvings leaves far less than 1e-6 of the force.
  const double te = FullLoadTractiveEffort(v, static_cast<std::size_t>(ts.gear - 1), ts.speed);
  const double tr = TractiveResistance(v, ts.speed).total;
  EXPECT_NEAR(te, tr, 1e-6 * tr);
  // No gear holds a higher speed.
  for (std::size_t g = 0; g < v.powertrain.gear_ratios.size(); ++g)
    EXPECT_LE(TopSpeedInGear(v, g, o).speed, ts.speed + 1e-9);
}

TEST(Performance, PowerfulCarIsRedlineLimited) {
  Vehicle v = testing::Hatchback();
  v.powertrain.torque_curve.table = LinearTable({1000 * testing::kRpm, 6500 * testing::kRpm}, {2000.0, 2000.0});
  v.tyres.friction = 2.0;
  PerformanceOptions o;
  o.simulate_run = false;
  const auto r = AnalysePerformance(v, o);
  EXPECT_TRUE(r.top_speed.redline_limited);
  EXPECT_EQ(r.top_speed.gear, 5);
  EXPECT_NEAR(r.top_speed.speed, RoadSpeed(6500 * testing::kRpm, 0.85 * 3.9, 0.30), 1e-9);
}

TEST(Performance, PowerLimitedGradeholdsTractiveEffortEqualToResistance) {
  const Vehicle v = testing::Hatchback();
  PerformanceOptions o;
  o.simulate_run = false;
  const auto r = AnalysePerformance(v, o);
  const GearPerformance& top = r.gears.back();
  ASSERT_EQ(top.gradeability_limited_by, "power");
  // On the reported grade at the reported speed, TE = TR (Eq. 1.7 with a = 0): the closed-form asin solution.
  RoadConditions road;
  road.grade = std::atan(top.max_gradeability);
  const double te = FullLoadTractiveEffort(v, 4, top.max_gradeability_speed);
  EXPECT_NEAR(te, TractiveResistance(v, top.max_gradeability_speed, road).total, 1e-6 * te);
}

TEST(Performance, TractionLimitedGradeIsWhereTheFrontTyresSaturate) {
  const Vehicle v = testing::Hatchback();
  PerformanceOptions o;
  o.simulate_run = false;
  const auto r = AnalysePerformance(v, o);
  const GearPerformance& first = r.gears.front();
  ASSERT_EQ(first.gradeability_limited_by, "traction");
  // Second method: at a = 0 on that grade, mu N_1 (moment balance) equals TR. Bisection tolerance 1e-6 relative.
  RoadConditions road;
  road.grade = std::atan(first.max_gradeability);
  const double s = first.max_gradeability_speed;
  const double grip = 0.9 * DynamicAxleLoads(v, 0.0, s, road).front;
  EXPECT_NEAR(grip, TractiveResistance(v, s, road).total, 1e-6 * grip);
  // Without the traction limit the engine alone would climb more steeply.
  o.traction_limited = false;
  EXPECT_GT(AnalysePerformance(v, o).gears.front().max_gradeability, first.max_gradeability);
}

TEST(Performance, MaxTractiveEffortPerGearIsPeakTorqueThroughTheGearing) {
  const Vehicle v = testing::Hatchback();
  PerformanceOptions o;
  o.simulate_run = false;
  o.points_per_gear = 400;
  const auto r = AnalysePerformance(v, o);
  for (const auto& g : r.gears)  // Eq. 1.1 at the peak of 200 N m (4000 rpm lies on each gear's grid to 0.1 %)
    EXPECT_NEAR(g.max_tractive_effort, 200.0 * g.overall_ratio * 0.9 / 0.30, 2e-3 * g.max_tractive_effort);
}

TEST(Performance, HeadwindAndGradeLowerTheTopSpeed) {
  const Vehicle v = testing::Hatchback();
  PerformanceOptions o;
  o.simulate_run = false;
  const double calm = AnalysePerformance(v, o).top_speed.speed;
  o.road.headwind = 20.0 / 3.6;
  const double windy = AnalysePerformance(v, o).top_speed.speed;
  o.road.headwind = 0.0;
  o.road.grade = std::atan(0.03);
  const double uphill = AnalysePerformance(v, o).top_speed.speed;
  EXPECT_LT(windy, calm);
  EXPECT_LT(uphill, calm);
}

TEST(Performance, ExplanationCoversTheWholeAnalysis) {
  PerformanceOptions o;
  o.explain = true;
  const auto r = AnalysePerformance(testing::Hatchback(), o);
  std::vector<std::string> sections;
  for (const auto& g : r.explanation.groups()) sections.push_back(g.title);
  ASSERT_GE(sections.size(), 4u);
  EXPECT_NE(sections[0].find("1.3.1"), std::string::npos);
  // The top-speed step reports the same number as the result.
  bool found = false;
  for (const auto& g : r.explanation.groups())
    for (const auto& s : g.steps)
      if (s.title == "Top speed") {
        found = true;
        EXPECT_NEAR(s.result.value, r.top_speed.speed * 3.6, 1e-9);
      }
  EXPECT_TRUE(found);
}

TEST(Performance, InvalidVehicleIsRejectedWithTheKey) {
  Vehicle v = testing::Hatchback();
  v.mass.cg_to_front_axle = 3.0;  // behind the rear axle
  try {
    AnalysePerformance(v);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "mass.cg_to_front_axle = 3 m is outside the allowed range [0.13, 2.47] m");
  }
}

}  // namespace
}  // namespace chassis::mechanics
