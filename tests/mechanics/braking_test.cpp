#include "chassis/mechanics/braking.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "test_vehicles.hpp"

namespace chassis::mechanics {
namespace {

constexpr double g = kStandardGravity;
const double a = 1.04, b = 1.56, L = 2.60, h = 0.55;  // the hatchback

BrakingCase NoResistances() {
  BrakingCase c;
  c.resistances = false;
  return c;
}

// Level, no resistances: N_1 = m g (b + z h) / L at z = d / g, so the ideal front share is (b + z h) / L and
// the friction demand is z at both axles (book section 1.5.3 with Eqs. 1.29, 1.31). Identities: 1e-12.
TEST(Braking, IdealDistributionFollowsTheAxleLoads) {
  const Vehicle v = testing::Hatchback();
  for (double z : {0.0, 0.3, 0.7, 1.0}) {
    const IdealBrakeForces f = IdealBrakeDistribution(v, z * g, NoResistances());
    EXPECT_NEAR(f.front_share, (b + z * h) / L, 1e-12) << z;
    EXPECT_NEAR(f.friction_demand, z, 1e-12);
    EXPECT_NEAR(f.front_force + f.rear_force, 1450.0 * z * g, 1e-9);
  }
}

// Closed forms of the lock decelerations (level, no resistances): d_f / g = mu b / (beta L - mu h),
// d_r / g = mu a / ((1 - beta) L + mu h); the critical friction mu_c = (beta L - b) / h separates front-first
// (stable) from rear-first. beta = 0.75: mu_c = (1.95 - 1.56) / 0.55 = 0.70909.
TEST(Braking, LockDecelerationsAndCriticalFriction) {
  const Vehicle v = testing::Hatchback();
  const double beta = 0.75;
  for (double mu : {0.3, 0.6, 0.9, 1.1}) {
    const BrakeLockLimits l = BrakeLockDecelerations(v, beta, mu, NoResistances());
    ASSERT_TRUE(l.front_lock.has_value());
    EXPECT_NEAR(*l.front_lock / g, mu * b / (beta * L - mu * h), 1e-12) << mu;
    EXPECT_NEAR(l.rear_lock / g, mu * a / ((1.0 - beta) * L + mu * h), 1e-12) << mu;
    EXPECT_EQ(l.first_to_lock, mu < 0.70909 ? "front" : "rear") << mu;
    EXPECT_EQ(l.stable, mu < 0.70909);
    EXPECT_NEAR(l.ideal_deceleration / g, mu, 1e-12);
    ASSERT_TRUE(l.critical_friction.has_value());
    EXPECT_NEAR(*l.critical_friction, (beta * L - b) / h, 1e-12);
    // Stable: the pedal can rise until both axles are at mu; unstable: the rear lock is the end.
    EXPECT_NEAR(l.max_stable_deceleration, l.stable ? mu * g : l.rear_lock, 1e-9);
    EXPECT_LE(l.braking_efficiency, 1.0 + 1e-12);
  }
}

// At the ideal balance for mu both axles lock together: efficiency 1 (1e-9).
TEST(Braking, IdealBalanceLocksBothAxlesTogether) {
  const Vehicle v = testing::Hatchback();
  const double mu = 0.8;
  const BrakeLockLimits l = BrakeLockDecelerations(v, (b + mu * h) / L, mu, NoResistances());
  EXPECT_EQ(l.first_to_lock, "both");
  EXPECT_NEAR(l.braking_efficiency, 1.0, 1e-9);
  EXPECT_NEAR(l.ideal_front_share_at_mu, (b + mu * h) / L, 1e-12);
}

// Adhesion utilisation at the front lock deceleration equals mu at the front (1e-9), with resistances and on
// a grade too (the closed forms include TR).
TEST(Braking, UtilisationReachesMuWhereTheAxleLocks) {
  const Vehicle v = testing::Hatchback();
  BrakingCase c;
  c.speed = 30.0;
  c.road.grade = -0.08;  // downhill: the grade works against the brakes
  const double beta = 0.68, mu = 0.5;
  const BrakeLockLimits l = BrakeLockDecelerations(v, beta, mu, c);
  ASSERT_TRUE(l.front_lock.has_value());
  EXPECT_NEAR(BrakeAdhesionUtilisation(v, beta, *l.front_lock, c).front, mu, 1e-9);
  EXPECT_NEAR(BrakeAdhesionUtilisation(v, beta, l.rear_lock, c).rear, mu, 1e-9);
  // B = m d - TR: drag and rolling resistance help, the downhill grade opposes.
  const AdhesionUtilisation u = BrakeAdhesionUtilisation(v, beta, 5.0, c);
  const double drag = 0.5 * 1.225 * 0.31 * 2.2 * 30.0 * 30.0;
  const double lift = 0.5 * 1.225 * 0.13 * 2.2 * 30.0 * 30.0;
  const double tr = 1450.0 * g * std::sin(-0.08) + drag + (1450.0 * g * std::cos(-0.08) - lift) * 0.012;
  EXPECT_NEAR(u.brake_force, 1450.0 * 5.0 - tr, 1e-8);
}

TEST(Braking, AnalysisUsesTheVehicleBalanceWhenItHasOne) {
  Vehicle v = testing::Hatchback();
  const BrakingAnalysis none = AnalyseBraking(v, 0.9);
  EXPECT_FALSE(none.locks.has_value());
  EXPECT_EQ(none.ideal_curve.size(), 41u);
  v.brakes = BrakeParameters{0.72, ParkingBrakeAxle::kRear};
  const BrakingAnalysis with = AnalyseBraking(v, 0.9);
  ASSERT_TRUE(with.locks.has_value());
  EXPECT_DOUBLE_EQ(with.locks->front_share, 0.72);
  EXPECT_EQ(with.utilisation.size(), 41u);
}

TEST(Braking, BadParametersAreInputErrors) {
  const Vehicle v = testing::Hatchback();
  EXPECT_THROW(BrakeLockDecelerations(v, 1.0, 0.8), InputError);
  EXPECT_THROW(BrakeLockDecelerations(v, 0.7, 0.0), InputError);
  EXPECT_THROW(IdealBrakeDistribution(v, -1.0), InputError);
  EXPECT_THROW(IdealBrakeDistribution(v, 31.0), InputError);
  BrakingCase c;
  c.speed = 200.0;
  EXPECT_THROW(AnalyseBraking(v, 0.8, c), InputError);
}

}  // namespace
}  // namespace chassis::mechanics
