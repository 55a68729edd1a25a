#include "chassis/mechanics/drive_traction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/mechanics/axle_loads.hpp"
#include "chassis/mechanics/traction_limit.hpp"
#include "test_vehicles.hpp"

namespace chassis::mechanics {
namespace {

constexpr double g = kStandardGravity;

// The hatchback without lift, so that the closed forms below (which have none) hold exactly.
Vehicle Car() {
  Vehicle v = testing::Hatchback();
  v.aero.lift_coefficient_front = v.aero.lift_coefficient_rear = 0.0;
  return v;
}

// Book Eq. 1.32 (RWD): mu_r = F (a + b) / (m g a + D c + m a_x h), and Eq. 1.33 (FWD): mu_f = F (a + b) /
// (m g b - D c - m a_x h), with F = m_c a_x + TR. Level, 20 m/s, a_x = 2 m/s^2. 1e-12 relative: the same
// arithmetic in another order.
TEST(DriveTraction, FrictionDemandIsBookEquations1_32And1_33) {
  const Vehicle v = Car();
  const double m = 1450.0, a = 1.04, b = 1.56, L = 2.60, h = 0.55, c = 0.55, ax = 2.0, speed = 20.0;
  const double drag = 0.5 * 1.225 * 0.31 * 2.2 * speed * speed;
  const double f = ContactPatchMass(v) * ax + TractiveResistance(v, speed).total;
  const FrictionDemand rwd = DriveFrictionDemand(v, DriveDistribution::RearWheelDrive(), ax, speed);
  EXPECT_NEAR(rwd.rear, f * L / (m * g * a + drag * c + m * ax * h), 1e-12 * rwd.rear);
  EXPECT_DOUBLE_EQ(rwd.front, 0.0);
  const FrictionDemand fwd = DriveFrictionDemand(v, DriveDistribution::FrontWheelDrive(), ax, speed);
  EXPECT_NEAR(fwd.front, f * L / (m * g * b - drag * c - m * ax * h), 1e-12 * fwd.front);
  EXPECT_DOUBLE_EQ(fwd.rear, 0.0);
  // 4WD ideal: mu_all = F / (N_1 + N_2) (book section 1.5.3.3) at both axles.
  const FrictionDemand ideal = DriveFrictionDemand(v, DriveDistribution::IdealFourWheelDrive(), ax, speed);
  EXPECT_NEAR(ideal.front, f / (m * g), 1e-12);
  EXPECT_DOUBLE_EQ(ideal.front, ideal.rear);
  // 4WD fixed split: mu_f = s F / N_1, mu_r = (1 - s) F / N_2.
  const FrictionDemand split = DriveFrictionDemand(v, DriveDistribution::FourWheelDrive(0.4), ax, speed);
  EXPECT_NEAR(split.front, 0.4 * fwd.front, 1e-12);
  EXPECT_NEAR(split.rear, 0.6 * rwd.rear, 1e-12);
}

// Second method: the lead's closed-form DriveTractionLimit (traction_limit.hpp) for the same contact-patch
// mass. 1e-9 m/s^2: both are closed forms of the same linear problem.
TEST(DriveTraction, MaxAccelerationAgreesWithDriveTractionLimit) {
  for (DriveLayout layout :
       {DriveLayout::kFrontWheelDrive, DriveLayout::kRearWheelDrive, DriveLayout::kFourWheelDrive}) {
    Vehicle v = Car();
    v.powertrain.drive = layout;
    v.powertrain.front_torque_share = layout == DriveLayout::kFourWheelDrive ? 0.35 : 1.0;
    for (double grade : {0.0, 0.1, 0.25})
      for (double speed : {0.0, 25.0})
        for (double mu : {0.3, 0.9}) {
          RoadConditions road;
          road.grade = grade;
          const TractionCapability mine = MaxTractionAcceleration(v, DriveDistributionOf(v), mu, speed, road);
          const TractionLimit lead = DriveTractionLimit(v, ContactPatchMass(v), speed, road, mu);
          EXPECT_NEAR(mine.max_acceleration, lead.acceleration, 1e-9)
              << DriveLayoutName(layout) << " grade " << grade << " speed " << speed << " mu " << mu;
        }
  }
}

// At the limit the limiting axle uses exactly mu (1e-9), and a little more acceleration would need more.
TEST(DriveTraction, AtTheLimitTheLimitingAxleUsesAllItsGrip) {
  const Vehicle v = Car();
  RoadConditions road;
  road.grade = 0.12;
  for (const DriveDistribution& d :
       {DriveDistribution::FrontWheelDrive(), DriveDistribution::RearWheelDrive(),
        DriveDistribution::FourWheelDrive(0.5), DriveDistribution::IdealFourWheelDrive()}) {
    const TractionCapability t = MaxTractionAcceleration(v, d, 0.8, 10.0, road);
    EXPECT_NEAR(t.demand.Max(), 0.8, 1e-9) << d.Name();
    EXPECT_GT(DriveFrictionDemand(v, d, t.max_acceleration + 0.01, 10.0, road).Max(), 0.8) << d.Name();
  }
  // The 50/50 car's front axle carries 60 % of the weight and loses load under acceleration: the front
  // limits.
  EXPECT_EQ(MaxTractionAcceleration(v, DriveDistribution::FourWheelDrive(0.5), 0.8, 10.0, road).limited_by,
            "front");
  EXPECT_EQ(MaxTractionAcceleration(v, DriveDistribution::IdealFourWheelDrive(), 0.8, 10.0, road).limited_by,
            "both");
}

// Closed forms of the start grade (a = 0, v = 0, starting resistance C_Rs = 0.020), book section 1.5.3:
//   RWD tan = (mu a/L - C) / (1 - mu h/L), FWD tan = (mu b/L - C) / (1 + mu h/L), 4WD ideal tan = mu - C.
// 1e-9 in tan: the bisection's resolution on the grade.
TEST(DriveTraction, StartGradeClosedForms) {
  const Vehicle v = Car();
  const double a = 1.04, b = 1.56, L = 2.60, h = 0.55, c = 0.020;
  for (double mu : {0.2, 0.5, 0.9}) {
    EXPECT_NEAR(std::tan(MaxStartGrade(v, DriveDistribution::RearWheelDrive(), mu).grade),
                (mu * a / L - c) / (1.0 - mu * h / L), 1e-9);
    EXPECT_NEAR(std::tan(MaxStartGrade(v, DriveDistribution::FrontWheelDrive(), mu).grade),
                (mu * b / L - c) / (1.0 + mu * h / L), 1e-9);
    EXPECT_NEAR(std::tan(MaxStartGrade(v, DriveDistribution::IdealFourWheelDrive(), mu).grade), mu - c, 1e-9);
  }
}

// Property: the ideal distribution uses the whole weight, so no fixed split starts on a steeper grade (book
// section 1.5.3.3), and the best fixed split is the static load share.
TEST(DriveTraction, IdealFourWheelDriveIsTheBestSplit) {
  const Vehicle v = Car();
  const double ideal = MaxStartGrade(v, DriveDistribution::IdealFourWheelDrive(), 0.7).grade;
  for (double s = 0.0; s <= 1.0; s += 0.05)
    EXPECT_LE(MaxStartGrade(v, DriveDistribution::FourWheelDrive(s), 0.7).grade, ideal + 1e-12) << s;
}

// A rear-driven car with a high CG and grippy tyres lifts its front wheels before the rears slip: the limit
// is a = N_10 / k = g b / h (level, at rest; closed form), and it is reported as a front lift.
TEST(DriveTraction, WheelieLimitsARearDrivenCar) {
  Vehicle v = Car();
  v.mass.cg_height = 1.2;
  v.tyres.starting_resistance = v.tyres.rolling_resistance = 0.0;
  const TractionCapability t = MaxTractionAcceleration(v, DriveDistribution::RearWheelDrive(), 1.9);
  EXPECT_EQ(t.limited_by, "front lift");
  EXPECT_NEAR(t.max_acceleration, g * 1.56 / 1.2, 1e-9);
}

TEST(DriveTraction, BadParametersAreInputErrors) {
  const Vehicle v = Car();
  EXPECT_THROW(MaxTractionAcceleration(v, DriveDistribution::FrontWheelDrive(), 0.0), InputError);
  EXPECT_THROW(MaxTractionAcceleration(v, DriveDistribution::FrontWheelDrive(), 2.5), InputError);
  EXPECT_THROW(MaxStartGrade(v, DriveDistribution::FourWheelDrive(1.2), 0.8), InputError);
  EXPECT_THROW(DriveFrictionDemand(v, DriveDistribution::FrontWheelDrive(), 45.0, 0.0), InputError);
  EXPECT_THROW(DriveFrictionDemand(v, DriveDistribution::FrontWheelDrive(), 1.0, -3.0), InputError);
  EXPECT_EQ(DriveDistribution::FourWheelDrive(0.4).Name(), "4WD 40/60");
}

}  // namespace
}  // namespace chassis::mechanics
