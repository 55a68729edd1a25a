#include "chassis/mechanics/towing_equivalent.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/mechanics/axle_loads.hpp"
#include "chassis/mechanics/resistance.hpp"
#include "chassis/mechanics/towing.hpp"
#include "chassis/mechanics/towing_traction.hpp"
#include "chassis/mechanics/traction_limit.hpp"
#include "test_vehicles.hpp"
#include "towing_test_data.hpp"

namespace chassis::mechanics {
namespace {

constexpr double g = kStandardGravity;

Vehicle WithLayout(DriveLayout layout) {
  Vehicle v = testing::Hatchback();
  v.powertrain.drive = layout;
  v.powertrain.front_torque_share = layout == DriveLayout::kFourWheelDrive ? 0.5 : 1.0;
  return v;
}

// The equivalent's driven axle carries what the car's driven axle carries in the combination, at every
// acceleration, grade and speed while the trailer is pulled (the load is linear in g cos, g sin + a and v^2,
// and matched term by term). 1e-9 of the weight: rounding of the three read-off evaluations.
TEST(TowingEquivalent, DrivenAxleLoadMatchesTheCombination) {
  const Trailer t = testing::Caravan();
  for (DriveLayout layout : {DriveLayout::kFrontWheelDrive, DriveLayout::kRearWheelDrive}) {
    const Vehicle car = WithLayout(layout);
    const TowingEquivalent eq = TowingEquivalentVehicle(car, t);
    const bool front = layout == DriveLayout::kFrontWheelDrive;
    EXPECT_EQ(eq.matched_axle, front ? "front" : "rear");
    EXPECT_TRUE(CheckVehicle(eq.vehicle).empty()) << CheckVehicle(eq.vehicle).front().message;
    for (double grade : {0.0, 0.07, 0.2})
      for (double a : {0.0, 0.8, 2.0})
        for (double speed : {5.0, 20.0, 35.0}) {
          RoadConditions road;
          road.grade = grade;
          TowingCase c;
          c.acceleration = a;
          c.speed = speed;
          c.road = road;
          const TowingLoads real = SolveTowingLoads(car, t, c);
          const AxleLoads equivalent = DynamicAxleLoads(eq.vehicle, a, speed, road);
          EXPECT_NEAR(front ? equivalent.front : equivalent.rear, front ? real.front : real.rear, 1e-9 * 3e4)
              << DriveLayoutName(layout) << " grade " << grade << " a " << a << " v " << speed;
        }
  }
}

// Mass and inertia: m_eff' = m_eff + m_t in every gear, with and without a slipping clutch, and m_c' = m_c +
// m_t, for the three ways a vehicle file states rotating inertia (identities, 1e-9 kg).
TEST(TowingEquivalent, EffectiveMassesGainTheTrailersMass) {
  const Trailer t = testing::Caravan();
  Vehicle factor = testing::Hatchback();  // rotating_mass_factor 1.05
  Vehicle inertias = testing::Hatchback();
  inertias.mass.rotating_mass_factor.reset();
  inertias.inertia = RotatingInertia{1.2, 0.15};
  Vehicle wong = inertias;
  wong.inertia.reset();
  for (const Vehicle& car : {factor, inertias, wong}) {
    const Vehicle eq = TowingEquivalentVehicle(car, t).vehicle;
    for (std::size_t gear = 0; gear < car.powertrain.gear_ratios.size(); ++gear)
      for (bool slipping : {false, true})
        EXPECT_NEAR(EffectiveMass(eq, gear, slipping), EffectiveMass(car, gear, slipping) + 1400.0, 1e-9);
    EXPECT_NEAR(ContactPatchMass(eq), ContactPatchMass(car) + 1400.0, 1e-9);
    EXPECT_NEAR(EffectiveMassNeutral(eq), EffectiveMassNeutral(car) + 1400.0, 1e-9);
  }
}

// Resistances: with C_R = C_Rt the equivalent's TR is the car's own plus the drawbar pull at a = 0 (exact;
// 1e-9 relative), so top speed and gradeability follow from TE/TR unchanged.
TEST(TowingEquivalent, TractiveResistanceIsTheCombinations) {
  const Vehicle car = testing::Hatchback();
  const Trailer t = testing::Caravan();  // C_Rt = 0.012 = C_R
  const Vehicle eq = TowingEquivalentVehicle(car, t).vehicle;
  for (double grade : {0.0, 0.1})
    for (double speed : {10.0, 30.0}) {
      RoadConditions road;
      road.grade = grade;
      TowingCase c;
      c.speed = speed;
      c.road = road;
      const TowingLoads l = SolveTowingLoads(car, t, c);
      const double combined = l.ground_force;  // the car's tyres give TR_car + T at a = 0
      EXPECT_NEAR(TractiveResistance(eq, speed, road).total, combined, 1e-9 * combined)
          << grade << " " << speed;
    }
}

// Hence the performance analysis's traction limit (DriveTractionLimit on the equivalent) is the combination's
// exact limit (TowingMaxAcceleration), for FWD and RWD at any mu; for 4WD at the vehicle's own mu (the one
// the performance analysis uses and the match is made for), while elsewhere it is never below the exact limit
// (the unmatched axle carries the trailer's axle load too). 1e-8 m/s^2.
TEST(TowingEquivalent, TractionLimitOfTheEquivalentIsTheCombinations) {
  const Trailer t = testing::Caravan();
  for (DriveLayout layout :
       {DriveLayout::kFrontWheelDrive, DriveLayout::kRearWheelDrive, DriveLayout::kFourWheelDrive}) {
    const Vehicle car = WithLayout(layout);
    const Vehicle eq = TowingEquivalentVehicle(car, t).vehicle;
    for (double grade : {0.0, 0.1})
      for (double mu : {0.4, 0.9}) {  // 0.9 = tyres.friction
        RoadConditions road;
        road.grade = grade;
        const double real =
            TowingMaxAcceleration(car, t, DriveDistributionOf(car), mu, 20.0, road).max_acceleration;
        const double equivalent = DriveTractionLimit(eq, ContactPatchMass(eq), 20.0, road, mu).acceleration;
        if (layout != DriveLayout::kFourWheelDrive || mu == car.tyres.friction)
          EXPECT_NEAR(equivalent, real, 1e-8) << DriveLayoutName(layout) << " " << grade << " " << mu;
        else
          EXPECT_GE(equivalent, real - 1e-8) << grade << " " << mu;
      }
  }
}

// The aggregate numbers: M = m + m_t, C_D' A' = C_D A + C_Dt A_t, C_R' weighted by the static loads.
TEST(TowingEquivalent, AddsMassDragAreaAndRollingResistance) {
  const Vehicle car = testing::Hatchback();
  Trailer t = testing::Caravan();
  t.rolling_resistance = t.starting_resistance = 0.010;
  const Vehicle eq = TowingEquivalentVehicle(car, t).vehicle;
  EXPECT_DOUBLE_EQ(eq.mass.total, 2850.0);
  EXPECT_NEAR(eq.aero.drag_coefficient * eq.aero.frontal_area, 0.31 * 2.2 + 0.40 * 5.0, 1e-12);
  const double nose = 87.5 * g;
  EXPECT_NEAR(eq.tyres.rolling_resistance,
              (0.012 * (1450.0 * g + nose) + 0.010 * (1400.0 * g - nose)) / (2850.0 * g), 1e-15);
  // The lift forces of the car are kept: (C_Lf + C_Lr) A unchanged.
  EXPECT_NEAR((eq.aero.lift_coefficient_front + eq.aero.lift_coefficient_rear) * eq.aero.frontal_area,
              0.13 * 2.2, 1e-12);
}

}  // namespace
}  // namespace chassis::mechanics
