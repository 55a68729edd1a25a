#include "chassis/mechanics/towing_traction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/mechanics/towing.hpp"
#include "chassis/mechanics/traction_analysis.hpp"
#include "test_vehicles.hpp"
#include "towing_test_data.hpp"

namespace chassis::mechanics {
namespace {

const DriveDistribution kLayouts[] = {
    DriveDistribution::FrontWheelDrive(), DriveDistribution::RearWheelDrive(),
    DriveDistribution::FourWheelDrive(0.5), DriveDistribution::IdealFourWheelDrive()};

// Limit: a trailer of negligible mass and drag gives the car's own limits (1e-6 m/s^2 and 1e-7 rad).
TEST(TowingTraction, ANegligibleTrailerGivesTheCarsOwnLimits) {
  const Vehicle car = testing::Hatchback();
  Trailer t = testing::Caravan();
  t.mass = 1e-9;
  t.frontal_area = 0.0;
  RoadConditions road;
  road.grade = 0.08;
  for (const DriveDistribution& d : kLayouts) {
    EXPECT_NEAR(TowingMaxAcceleration(car, t, d, 0.8, 15.0, road).max_acceleration,
                MaxTractionAcceleration(car, d, 0.8, 15.0, road).max_acceleration, 1e-6)
        << d.Name();
    EXPECT_NEAR(TowingMaxStartGrade(car, t, d, 0.8).grade, MaxStartGrade(car, d, 0.8).grade, 1e-7)
        << d.Name();
  }
}

// At the combination's limits the limiting axle uses exactly mu (1e-9), accelerating and starting.
TEST(TowingTraction, AtTheLimitTheLimitingAxleUsesAllItsGrip) {
  const Vehicle car = testing::Hatchback();
  const Trailer t = testing::Caravan();
  RoadConditions road;
  road.grade = 0.05;
  for (const DriveDistribution& d : kLayouts) {
    const TractionCapability a = TowingMaxAcceleration(car, t, d, 0.7, 10.0, road);
    EXPECT_NEAR(TowingFrictionDemand(car, t, d, a.max_acceleration, 10.0, road).Max(), 0.7, 1e-9) << d.Name();
    const StartGrade s = TowingMaxStartGrade(car, t, d, 0.7);
    RoadConditions hill;
    hill.grade = s.grade;
    EXPECT_NEAR(TowingFrictionDemand(car, t, d, 0.0, 0.0, hill).Max(), 0.7, 1e-9) << d.Name();
  }
}

// The book's point (section 1.5.3): a trailer's mass and nose weight can change which layout is best. Alone,
// the front-heavy hatchback starts steeper grades with FWD (60 % of its weight on the front); towing a
// caravan with a heavy nose (350 kg), RWD does better, because the coupling moves load onto the rear axle.
TEST(TowingTraction, ATrailerCanMakeRearWheelDriveTheBetterLayout) {
  const Vehicle car = testing::Hatchback();
  Trailer t = testing::Caravan();
  t.cg_behind_hitch = 3.0;  // nose weight 1400 x 1 / 4 = 350 kg
  const double fwd_alone = MaxStartGrade(car, DriveDistribution::FrontWheelDrive(), 0.8).grade;
  const double rwd_alone = MaxStartGrade(car, DriveDistribution::RearWheelDrive(), 0.8).grade;
  EXPECT_GT(fwd_alone, rwd_alone);
  const double fwd_towing = TowingMaxStartGrade(car, t, DriveDistribution::FrontWheelDrive(), 0.8).grade;
  const double rwd_towing = TowingMaxStartGrade(car, t, DriveDistribution::RearWheelDrive(), 0.8).grade;
  EXPECT_GT(rwd_towing, fwd_towing);
  EXPECT_LT(fwd_towing, fwd_alone);  // towing always costs grade
}

// The analysis: limited by traction for a strong engine, by power for a weak one, and the layouts table holds
// the vehicle's own layout once.
TEST(TowingTraction, AnalysisReportsWhatLimits) {
  Vehicle car = testing::Hatchback();
  TractionOptions o;
  o.friction = 0.9;
  const TractionAnalysis strong = AnalyseTraction(car, o);
  EXPECT_EQ(strong.limited_by, "traction");
  EXPECT_DOUBLE_EQ(strong.max_acceleration, strong.traction.max_acceleration);
  int own = 0;
  for (const auto& l : strong.layouts) own += l.vehicle_layout ? 1 : 0;
  EXPECT_EQ(own, 1);
  car.powertrain.gear_ratios = {1.0, 0.8};  // a tall first gear: the engine cannot spin the tyres
  const TractionAnalysis weak = AnalyseTraction(car, o);
  EXPECT_EQ(weak.limited_by, "power");
  EXPECT_EQ(weak.start_limited_by, "power");
  EXPECT_LT(weak.max_start_grade, strong.max_start_grade);
  o.trailer = testing::Caravan();
  const TractionAnalysis towing = AnalyseTraction(testing::Hatchback(), o);
  EXPECT_LT(towing.max_acceleration, strong.max_acceleration);
  EXPECT_LT(towing.max_start_grade, strong.max_start_grade);
}

}  // namespace
}  // namespace chassis::mechanics
