#include "chassis/mechanics/towing.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/mechanics/axle_loads.hpp"
#include "chassis/mechanics/parking_brake.hpp"
#include "test_vehicles.hpp"
#include "towing_test_data.hpp"

namespace chassis::mechanics {
namespace {

constexpr double g = kStandardGravity;
using ::testing::HasSubstr;

// Gaussian elimination with partial pivoting for the 6 x 6 check below.
std::array<double, 6> Solve6(std::array<std::array<double, 7>, 6> m) {
  for (int c = 0; c < 6; ++c) {
    int p = c;
    for (int r = c + 1; r < 6; ++r)
      if (std::abs(m[r][c]) > std::abs(m[p][c])) p = r;
    std::swap(m[c], m[p]);
    for (int r = 0; r < 6; ++r) {
      if (r == c) continue;
      const double f = m[r][c] / m[c][c];
      for (int k = c; k < 7; ++k) m[r][k] -= f * m[c][k];
    }
  }
  std::array<double, 6> x{};
  for (int r = 0; r < 6; ++r) x[r] = m[r][6] / m[r][r];
  return x;
}

// Second method: the Newtonian equations of both bodies about their own centres of gravity (book
// section 1.1), six equations in N_1, N_2, F, N_3, N_h, T solved together, against SolveTowingLoads (the
// trailer first, then the car, by moments about contact lines). The hatchback has a rotating-mass factor, so
// m_c = m. 1e-9 of the weight: elimination rounding.
TEST(Towing, AgreesWithBothBodiesSolvedTogetherByNewton) {
  Vehicle car = testing::Hatchback();
  car.aero.centre_of_pressure_height = 0.7;
  const Trailer t = testing::Caravan();
  const double m = car.mass.total, mt = t.mass, L = car.dimensions.wheelbase;
  const double a_cg = car.mass.cg_to_front_axle, b = L - a_cg, h = car.mass.cg_height;
  const double e = t.hitch_behind_rear_axle, hh = t.hitch_height, ht = t.cg_height, xg = t.cg_behind_hitch;
  const double lt = t.axle_behind_hitch, ct = t.centre_of_pressure_height;
  for (double grade : {-0.05, 0.0, 0.12})
    for (double acc : {0.0, 1.0, 2.5})
      for (double speed : {5.0, 25.0}) {
        TowingCase c;
        c.acceleration = acc;
        c.speed = speed;
        c.road.grade = grade;
        const TowingLoads s = SolveTowingLoads(car, t, c);
        ASSERT_EQ(s.trailer_brake_force, 0.0);  // no overrun brake: "off", or "unbraked" when it pushes
        const double cs = std::cos(grade), sn = std::sin(grade);
        const double q = 0.5 * 1.225 * speed * speed;
        const double D = q * 0.31 * 2.2, Dt = q * 0.40 * 5.0, Lf = q * 0.05 * 2.2, Lr = q * 0.08 * 2.2;
        const double cr = 0.012, crt = 0.012, ha = 0.7;
        // Columns: N_1, N_2, F, N_3, N_h, T | right-hand side.
        const std::array<std::array<double, 7>, 6> eq = {{
            {-cr, -cr, 1.0, 0.0, 0.0, -1.0, m * acc + D + m * g * sn},  // car sum F_x = m a
            {1.0, 1.0, 0.0, 0.0, -1.0, 0.0, m * g * cs - Lf - Lr},      // car sum F_z = 0
            {a_cg - h * cr, -b - h * cr, h, 0.0, b + e, hh - h,         // car sum M_G = 0
             -(ha - h) * D - a_cg * Lf + b * Lr},
            {0.0, 0.0, 0.0, -crt, 0.0, 1.0, mt * acc + Dt + mt * g * sn},  // trailer sum F_x = m_t a
            {0.0, 0.0, 0.0, 1.0, 1.0, 0.0, mt * g * cs},                   // trailer sum F_z = 0
            {0.0, 0.0, 0.0, (xg - lt) - ht * crt, xg, -(hh - ht), -(ct - ht) * Dt},  // trailer sum M_G = 0
        }};
        const auto x = Solve6(eq);
        const double tol = 1e-9 * (m + mt) * g;
        EXPECT_NEAR(s.front, x[0], tol) << grade << " " << acc << " " << speed;
        EXPECT_NEAR(s.rear, x[1], tol);
        EXPECT_NEAR(s.ground_force, x[2], tol);
        EXPECT_NEAR(s.trailer_axle, x[3], tol);
        EXPECT_NEAR(s.hitch_load, x[4], tol);
        EXPECT_NEAR(s.drawbar_pull, x[5], tol);
      }
}

// Book section 1.5.4: parked on the level the drawbar pull is zero and the hitch carries the nose weight
// m_t g (l_t - x_g) / l_t = 1400 x 0.25 / 4 = 87.5 kg (exact).
TEST(Towing, StaticNoseWeightAndNoDrawbarPullWhenParked) {
  const Vehicle car = testing::Hatchback();
  const Trailer t = testing::Caravan();
  TowingCase parked;
  parked.rolling = false;
  const TowingLoads l = SolveTowingLoads(car, t, parked);
  EXPECT_DOUBLE_EQ(StaticNoseWeight(t), 87.5);
  EXPECT_NEAR(l.hitch_load, 87.5 * g, 1e-9);
  EXPECT_NEAR(l.drawbar_pull, 0.0, 1e-9);
  // The nose weight loads the rear axle by N_h (L + e) / L and unloads the front by N_h e / L (lever about
  // the rear axle), closed form.
  const AxleLoads alone = DynamicAxleLoads(car, 0.0, 0.0);
  EXPECT_NEAR(l.front, alone.front - 87.5 * g * 1.0 / 2.60, 1e-9);
  EXPECT_NEAR(l.rear, alone.rear + 87.5 * g * 3.60 / 2.60, 1e-9);
}

// Property: the three axles carry the whole weight's normal component less the car's lift, at any
// acceleration, grade and speed, braking included (1e-9 of the weight).
TEST(Towing, AxleLoadsSumToTheWeightNormalComponent) {
  const Vehicle car = testing::Hatchback();
  Trailer t = testing::Caravan();
  t.overrun_brake = OverrunBrake{9.0};
  for (double grade : {-0.2, 0.0, 0.15})
    for (double acc : {-6.0, -1.0, 0.0, 2.0})
      for (double speed : {0.0, 30.0}) {
        TowingCase c;
        c.acceleration = acc;
        c.speed = speed;
        c.road.grade = grade;
        const TowingLoads l = SolveTowingLoads(car, t, c);
        const double lift = 0.5 * 1.225 * 0.13 * 2.2 * speed * speed;
        EXPECT_NEAR(l.front + l.rear + l.trailer_axle, (1450.0 + 1400.0) * g * std::cos(grade) - lift,
                    1e-9 * 3e4);
      }
}

// The overrun brake: while the trailer pushes, B_t = k (-T) and the trailer's force balance holds with it; an
// unbraked trailer pushes with the whole of its braking; with little grip the trailer's wheels lock at mu
// N_3.
TEST(Towing, OverrunBrakeSharesTheTrailersBraking) {
  const Vehicle car = testing::Hatchback();
  Trailer t = testing::Caravan();
  TowingCase c;
  c.acceleration = -4.0;
  c.speed = 20.0;
  const TowingLoads unbraked = SolveTowingLoads(car, t, c);
  EXPECT_EQ(unbraked.trailer_brake, "unbraked");
  EXPECT_LT(unbraked.drawbar_pull, 0.0);
  t.overrun_brake = OverrunBrake{9.0};
  const TowingLoads braked = SolveTowingLoads(car, t, c);
  EXPECT_EQ(braked.trailer_brake, "overrun");
  EXPECT_NEAR(braked.trailer_brake_force, -9.0 * braked.drawbar_pull, 1e-9);
  const double balance =
      braked.drawbar_pull - braked.trailer_rolling - braked.trailer_drag - braked.trailer_brake_force;
  EXPECT_NEAR(balance, 1400.0 * -4.0, 1e-8);              // T - R_3 - D_t - B_t = m_t a on the level
  EXPECT_GT(braked.drawbar_pull, unbraked.drawbar_pull);  // the car pushes less
  c.friction = 0.1;
  const TowingLoads locked = SolveTowingLoads(car, t, c);
  EXPECT_EQ(locked.trailer_brake, "overrun, wheels locked");
  EXPECT_NEAR(locked.trailer_brake_force, 0.1 * locked.trailer_axle, 1e-9);
}

// Limit: a trailer of negligible mass and drag leaves the car's loads as DynamicAxleLoads gives them (1e-6
// N).
TEST(Towing, ANegligibleTrailerLeavesTheCarAlone) {
  const Vehicle car = testing::Hatchback();
  Trailer t = testing::Caravan();
  t.mass = 1e-9;
  t.frontal_area = 0.0;
  RoadConditions road;
  road.grade = 0.1;
  TowingCase c;
  c.acceleration = 2.0;
  c.speed = 20.0;
  c.road = road;
  const TowingLoads l = SolveTowingLoads(car, t, c);
  const AxleLoads alone = DynamicAxleLoads(car, 2.0, 20.0, road);
  EXPECT_NEAR(l.front, alone.front, 1e-6);
  EXPECT_NEAR(l.rear, alone.rear, 1e-6);
  // And its parking brake limits are the car's own (bisection against the closed form, 1e-7 rad).
  const auto alone_slopes = SteepestParkingSlopes(car, ParkingBrakeAxle::kRear, 0.8);
  const ParkingBrakeResult towed = TowingParkingBrakeHold(car, t, 0.0, 0.8);
  EXPECT_NEAR(towed.steepest.facing_uphill, alone_slopes.facing_uphill, 1e-7);
  EXPECT_NEAR(towed.steepest.facing_downhill, alone_slopes.facing_downhill, 1e-7);
}

// The towing rules: nose weight against its limits, the 85 % mass guideline, the front axle's share.
TEST(Towing, ChecksWarnWhenTheOutfitBreaksTheRules) {
  const Vehicle car = testing::Hatchback();
  Trailer t = testing::Caravan();
  TowingCase parked;
  parked.rolling = false;
  // Without towing.car_kerb_mass the car's mass.total stands for it: 1400 / 1450 = 96.6 %, above 85 %.
  const TowingCheck heavy_for_car = CheckTowing(car, t, SolveTowingLoads(car, t, parked));
  EXPECT_NEAR(heavy_for_car.mass_ratio, 1400.0 / 1450.0, 1e-12);
  ASSERT_EQ(heavy_for_car.warnings.size(), 1u);
  t.car_kerb_mass = 1700.0;  // 82 %: inside the guideline
  TowingCheck ok = CheckTowing(car, t, SolveTowingLoads(car, t, parked));
  EXPECT_TRUE(ok.warnings.empty()) << ok.warnings.front();
  t.car_kerb_mass = 1500.0;  // 93 % of 1500 kg: above 85 %
  t.cg_behind_hitch = 3.95;  // nose weight 17.5 kg: below the 56 kg minimum
  const TowingCheck bad = CheckTowing(car, t, SolveTowingLoads(car, t, parked));
  ASSERT_EQ(bad.warnings.size(), 2u);
  EXPECT_THAT(bad.warnings[0],
              HasSubstr("static nose weight 17.5 kg is below hitch.nose_weight_min = 56 kg"));
  EXPECT_THAT(bad.warnings[1], HasSubstr("93.3 % of the car's kerb mass 1500 kg, above the 85 % guideline"));
  t = testing::Caravan();
  t.car_kerb_mass = 1700.0;
  t.cg_behind_hitch =
      1.0;  // 1050 kg on the coupling, 1.5 m behind the axle: above the limit, the front unloads
  t.hitch_behind_rear_axle = 1.5;
  const TowingCheck heavy = CheckTowing(car, t, SolveTowingLoads(car, t, parked));
  EXPECT_THAT(heavy.warnings.front(), HasSubstr("above hitch.nose_weight_max = 100 kg"));
  TowingCase hard;
  hard.acceleration = 3.0;
  const TowingCheck unloaded = CheckTowing(car, t, SolveTowingLoads(car, t, hard));
  EXPECT_THAT(unloaded.warnings.back(), HasSubstr("below the 20 % a steered axle should keep"));
}

TEST(Towing, BadTrailersAndCasesAreInputErrors) {
  Trailer t = testing::Caravan();
  EXPECT_TRUE(CheckTrailer(t).empty());
  t.mass = -5.0;
  ASSERT_FALSE(CheckTrailer(t).empty());
  EXPECT_EQ(CheckTrailer(t).front().key, "mass.total");
  EXPECT_THROW(ValidateTrailer(t), InputError);
  t = testing::Caravan();
  t.cg_behind_hitch = 6.0;  // 2 m behind the axle
  EXPECT_THAT(CheckTrailer(t).front().message, HasSubstr("lies ahead of its axle"));
  t = testing::Caravan();
  t.nose_weight_min = 120.0;
  EXPECT_THAT(CheckTrailer(t).front().message, HasSubstr("is above hitch.nose_weight_max"));
  t = testing::Caravan();
  t.overrun_brake = OverrunBrake{0.0};
  EXPECT_EQ(CheckTrailer(t).front().key, "overrun_brake.force_ratio");
  TowingCase c;
  c.speed = -1.0;
  EXPECT_THROW(SolveTowingLoads(testing::Hatchback(), testing::Caravan(), c), InputError);
}

}  // namespace
}  // namespace chassis::mechanics
