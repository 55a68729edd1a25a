#include "chassis/mechanics/straight_line_loads.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/mechanics/axle_loads.hpp"
#include "chassis/mechanics/dalembert_loads.hpp"
#include "test_vehicles.hpp"

namespace chassis::mechanics {
namespace {

constexpr double g = kStandardGravity;
using ::testing::HasSubstr;

// A car with round numbers for hand calculations: m = 1200 kg, a = 1.1 m, b = 1.4 m (L = 2.5 m), h = 0.55 m,
// drag D = 1/2 x 1.0 x 0.5 x 2.0 x v^2 = 0.5 v^2 N acting at c = 0.6 m, no lift.
Vehicle RoundCar() {
  Vehicle v = testing::Hatchback();
  v.mass.total = 1200.0;
  v.mass.cg_to_front_axle = 1.1;
  v.mass.cg_height = 0.55;
  v.dimensions.wheelbase = 2.5;
  v.aero.air_density = 1.0;
  v.aero.drag_coefficient = 0.5;
  v.aero.frontal_area = 2.0;
  v.aero.centre_of_pressure_height = 0.6;
  v.aero.lift_coefficient_front = v.aero.lift_coefficient_rear = 0.0;
  return v;
}

// Book Eq. 1.13: N_1 (a + b) + D c + m g h sin(phi) - m g b cos(phi) = 0 and Eq. 1.14: N_2 = m g cos(phi) -
// N_1, parked (D = 0) on a 10 % slope: phi = atan(0.1). Worked out: m g = 11767.98 N, cos = 0.995037, sin =
// 0.0995037, N_1 = (16475.172 x 0.995037 - 6472.389 x 0.0995037) / 2.5 = (16393.41 - 644.03) / 2.5 = 6299.75
// N. Tolerance 0.01 N (the digits of the hand value).
TEST(StraightLineLoads, StaticOnSlopeIsBookEquations1_13And1_14) {
  const Vehicle v = RoundCar();
  const double phi = std::atan(0.10);
  const StraightLineLoads l = StaticLoadsOnSlope(v, phi);
  EXPECT_NEAR(l.front, 6299.75, 0.01);
  EXPECT_NEAR(l.front * 2.5 + 0.0 + 1200.0 * g * 0.55 * std::sin(phi) - 1200.0 * g * 1.4 * std::cos(phi), 0.0,
              1e-8);
  EXPECT_NEAR(l.rear, 1200.0 * g * std::cos(phi) - l.front, 1e-8);
  EXPECT_DOUBLE_EQ(l.ground_force, 1200.0 * g * std::sin(phi));  // the parking brake holds m g sin(phi)
  EXPECT_DOUBLE_EQ(l.rolling_front + l.rolling_rear, 0.0);       // parked: no rolling resistance
}

// Book Eqs. 1.29 and 1.31 (d'Alembert, level): N_2 = (m g a + D c + m a_x h) / L. With a_x = 3 m/s^2 and v =
// 20 m/s (D = 200 N): N_2 = (12944.778 + 120 + 1980) / 2.5 = 6017.911 N and N_1 = m g - N_2 = 5750.069 N. The
// Newtonian solution must give the same (1e-3 N: the hand arithmetic's last digit).
TEST(StraightLineLoads, AcceleratingOnTheLevelMatchesBookEquations1_29And1_31) {
  const Vehicle v = RoundCar();
  StraightLineCase c;
  c.acceleration = 3.0;
  c.speed = 20.0;
  const StraightLineLoads l = SolveStraightLineLoads(v, c);
  EXPECT_NEAR(l.drag, 200.0, 1e-12);
  EXPECT_NEAR(l.rear, 6017.911, 1e-3);
  EXPECT_NEAR(l.front, 5750.069, 1e-3);
  // Book Eq. 1.22: m a_x h + N_1 (a + b) - m g b + D c = 0 (identity, 1e-8 N).
  EXPECT_NEAR(1200.0 * 3.0 * 0.55 + l.front * 2.5 - 1200.0 * g * 1.4 + 200.0 * 0.6, 0.0, 1e-8);
}

// Two methods, one answer: the Newtonian 3 x 3 solution against d'Alembert's moments about each contact line,
// on grades, accelerating and braking, at speed with drag, lift and a headwind. 1e-9 of the weight: LU
// rounding.
TEST(StraightLineLoads, NewtonAndDAlembertAgree) {
  Vehicle v = testing::Hatchback();
  v.aero.centre_of_pressure_height = 0.72;  // drag above the CG, so the D (h_a - h) term of Eq. 1.20 matters
  const double weight = v.mass.total * g;
  for (double grade : {-0.25, -0.05, 0.0, 0.1, 0.3})
    for (double a : {-8.0, -2.0, 0.0, 1.5, 4.0})
      for (double speed : {0.0, 15.0, 40.0})
        for (double wind : {-5.0, 0.0, 10.0}) {
          StraightLineCase c;
          c.acceleration = a;
          c.speed = speed;
          c.road.grade = grade;
          c.road.headwind = wind;
          const StraightLineLoads newton = SolveStraightLineLoads(v, c);
          const AxleLoads dalembert = DAlembertAxleLoads(v, a, speed, c.road);
          const AxleLoads existing = DynamicAxleLoads(v, a, speed, c.road);
          EXPECT_NEAR(newton.front, dalembert.front, 1e-9 * weight) << grade << " " << a << " " << speed;
          EXPECT_NEAR(newton.rear, dalembert.rear, 1e-9 * weight);
          EXPECT_NEAR(newton.front, existing.front, 1e-9 * weight);
          EXPECT_NEAR(newton.transfer, dalembert.transfer, 1e-9 * weight);
        }
}

// Newton's second law along the road (book Eq. 1.18 with the grade): F = m a + D + C_R (N_1 + N_2) + m g sin.
TEST(StraightLineLoads, TyreForceIsNewtonsSecondLaw) {
  const Vehicle v = testing::Hatchback();
  StraightLineCase c;
  c.acceleration = 2.0;
  c.speed = 25.0;
  c.road.grade = 0.08;
  const StraightLineLoads l = SolveStraightLineLoads(v, c);
  const double expected = 1450.0 * 2.0 + l.drag + 0.012 * (l.front + l.rear) + 1450.0 * g * std::sin(0.08);
  EXPECT_NEAR(l.ground_force, expected, 1e-9 * expected);
  EXPECT_NEAR(l.rolling_front, 0.012 * l.front, 1e-12 * l.front);
  // At rest but accelerating the starting resistance applies (book section 1.3.2.3).
  c.speed = 0.0;
  const StraightLineLoads start = SolveStraightLineLoads(v, c);
  EXPECT_NEAR(start.rolling_front + start.rolling_rear, 0.020 * (start.front + start.rear), 1e-9);
}

// Property: the parts of the transfer add up to it, and zero acceleration on the level at rest gives the
// static loads m g b / L and m g a / L (1e-9 N).
TEST(StraightLineLoads, TransferPartsAddUpAndZeroAccelerationIsStatic) {
  const Vehicle v = testing::Hatchback();
  StraightLineCase c;
  c.acceleration = -5.0;
  c.speed = 30.0;
  c.road.grade = -0.1;
  const StraightLineLoads l = SolveStraightLineLoads(v, c);
  EXPECT_NEAR(l.transfer, l.transfer_acceleration + l.transfer_grade + l.transfer_drag + l.transfer_lift,
              1e-8);
  EXPECT_LT(l.transfer, 0.0);  // braking downhill moves load forwards
  const StraightLineLoads s = SolveStraightLineLoads(v, {});
  EXPECT_NEAR(s.front, 1450.0 * g * 1.56 / 2.60, 1e-9);
  EXPECT_NEAR(s.rear, 1450.0 * g * 1.04 / 2.60, 1e-9);
  EXPECT_NEAR(s.transfer, 0.0, 1e-9);
}

// A rear-wheel wheelie: N_1 = 0 at a = m g b / (m h) = g b / h = 27.8 m/s^2 for the hatchback (closed form).
TEST(StraightLineLoads, FlagsAnAxleThatLifts) {
  const Vehicle v = testing::Hatchback();
  StraightLineCase c;
  c.acceleration = 29.0;
  EXPECT_TRUE(SolveStraightLineLoads(v, c).front_lifts);
  c.acceleration = 27.0;
  EXPECT_FALSE(SolveStraightLineLoads(v, c).front_lifts);
  c.acceleration = -30.0;  // braking at 3 g lifts the rear: a_x > g a / h = 18.5 m/s^2
  EXPECT_TRUE(SolveStraightLineLoads(v, c).rear_lifts);
}

TEST(StraightLineLoads, OutOfRangeCasesAreInputErrors) {
  const Vehicle v = testing::Hatchback();
  StraightLineCase c;
  c.speed = -1.0;
  try {
    SolveStraightLineLoads(v, c);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("speed = -3.6 km/h is outside the allowed range [0, 540] km/h"));
  }
  c.speed = 0.0;
  c.acceleration = 40.0;
  EXPECT_THROW(SolveStraightLineLoads(v, c), InputError);
  c.acceleration = std::nan("");
  EXPECT_THROW(SolveStraightLineLoads(v, c), InputError);
  c.acceleration = 0.0;
  c.road.grade = kPi / 2.0;
  EXPECT_THROW(SolveStraightLineLoads(v, c), InputError);
}

}  // namespace
}  // namespace chassis::mechanics
