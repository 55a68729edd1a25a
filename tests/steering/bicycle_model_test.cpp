#include "chassis/steering/bicycle_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/steering/yaw_plane_model.hpp"

namespace chassis::steering {
namespace {

constexpr double g = kStandardGravity;

BicycleParameters Car(double cf = 120000.0, double cr = 130000.0) {
  BicycleParameters p;
  p.mass = 1450.0;
  p.wheelbase = 2.6;
  p.cg_to_front_axle = 1.04;
  p.cornering_stiffness_front = cf;
  p.cornering_stiffness_rear = cr;
  p.yaw_inertia = 1450.0 * 1.04 * 1.56;
  return p;
}

// K = W_f / C_f - W_r / C_r (Gillespie, ch. 6) by hand for the test car.
TEST(BicycleModel, UndersteerGradientClosedForm) {
  const auto p = Car();
  const double wf = 1450.0 * g * 1.56 / 2.6, wr = 1450.0 * g * 1.04 / 2.6;
  EXPECT_NEAR(UndersteerGradient(p), wf / 120000.0 - wr / 130000.0, 1e-15);
}

// Textbook limits: at walking pace the steer is the Ackermann L / R and the CG sideslip b / R; a neutral car
// has the kinematic yaw gain V / L at every speed.
TEST(BicycleModel, LowSpeedAndNeutralSteerLimits) {
  const auto p = Car();
  const auto s = SteadyTurnAt(p, 0.05, 20.0);  // a_y = 1.25e-4 m/s^2: the slip terms are below 1e-6 rad
  EXPECT_NEAR(s.steer, 2.6 / 20.0, 1e-6);
  EXPECT_NEAR(s.sideslip, 1.56 / 20.0, 1e-6);
  // Neutral: W_f / C_f = W_r / C_r, i.e. C_r = C_f W_r / W_f.
  const auto n = Car(120000.0, 120000.0 * 1.04 / 1.56);
  EXPECT_NEAR(UndersteerGradient(n), 0.0, 1e-15);
  for (double v : {10.0, 30.0, 60.0}) EXPECT_NEAR(*YawRateGain(n, v), v / 2.6, 1e-12);
  EXPECT_FALSE(CharacteristicSpeed(0.0, 2.6).has_value());
  EXPECT_FALSE(CriticalSpeed(0.0, 2.6).has_value());
}

// An understeering car's yaw gain peaks at the characteristic speed, where the steer for a turn is twice L /
// R (Gillespie section 6). Peak located by a scan at 0.01 m/s.
TEST(BicycleModel, YawGainPeaksAtTheCharacteristicSpeed) {
  const auto p = Car();
  const double K = UndersteerGradient(p);
  const double vch = *CharacteristicSpeed(K, p.wheelbase);
  EXPECT_NEAR(vch, std::sqrt(g * 2.6 / K), 1e-12);
  double best_v = 0.0, best = 0.0;
  for (double v = 1.0; v < 100.0; v += 0.01)
    if (*YawRateGain(p, v) > best) best = *YawRateGain(p, v), best_v = v;
  EXPECT_NEAR(best_v, vch, 0.01);
  const auto s = SteadyTurnAt(p, vch, 100.0);
  EXPECT_NEAR(s.steer, 2.0 * 2.6 / 100.0, 1e-12);
}

// An oversteering car: the gains grow without bound as the speed approaches the critical speed.
TEST(BicycleModel, OversteerGainsDivergeAtTheCriticalSpeed) {
  const auto p = Car(130000.0, 60000.0);
  const double K = UndersteerGradient(p);
  ASSERT_LT(K, 0.0);
  const double vc = *CriticalSpeed(K, p.wheelbase);
  EXPECT_NEAR(vc, std::sqrt(-g * 2.6 / K), 1e-12);
  EXPECT_GT(*YawRateGain(p, 0.999 * vc), 100.0 * *YawRateGain(p, 0.1 * vc));
  EXPECT_FALSE(YawRateGain(p, 1.01 * vc).has_value());
  EXPECT_FALSE(LateralAccelerationGain(p, 1.001 * vc).has_value());
  const auto r = AnalyseBicycle(p, {}, 0.9);
  EXPECT_EQ(r.character, "oversteer");
  EXPECT_TRUE(r.critical_speed.has_value());
  EXPECT_LT(r.gains.back().speed, vc);
}

// The yaw-plane (2-DOF) model's steady state, solved as a linear system, against the closed-form gains: a
// second, independent method (agreement to rounding, 1e-9 relative).
TEST(BicycleModel, YawPlaneSteadyStateMatchesClosedForm) {
  const auto p = Car();
  for (double v : {5.0, 20.0, 40.0}) {
    const auto s = SteadyResponse(p, {v, 0.0, 0.0});
    EXPECT_NEAR(s.yaw_rate_gain, *YawRateGain(p, v), 1e-9 * *YawRateGain(p, v));
    EXPECT_NEAR(s.lateral_acceleration_gain, *LateralAccelerationGain(p, v),
                1e-9 * *LateralAccelerationGain(p, v));
  }
  const auto m = Modes(p, {20.0, 0.0, 0.0});
  EXPECT_TRUE(m.stable);
  ASSERT_TRUE(m.damping_ratio.has_value());
  EXPECT_GT(*m.damping_ratio, 0.0);
  // The step response settles on the steady gain (RK4 at 2 ms; after 3 s the transient is below 1e-4).
  const auto step = StepResponse(p, {20.0, 0.0, 0.0}, 3.0);
  EXPECT_NEAR(step.back().yaw_rate, SteadyResponse(p, {20.0, 0.0, 0.0}).yaw_rate_gain, 1e-4);
}

TEST(BicycleModel, HandlingDiagramIsLinearWithSlopeK) {
  const auto p = Car();
  BicycleOptions o;
  o.handling_radius = 40.0;
  const auto r = AnalyseBicycle(p, o, 0.9);
  ASSERT_GE(r.handling.size(), 3u);
  for (const auto& s : r.handling)
    EXPECT_NEAR(s.steer - 2.6 / 40.0, r.understeer_gradient * s.lateral_acceleration / g, 1e-12);
  EXPECT_NEAR(r.handling.back().lateral_acceleration, 0.9 * 0.9 * g, 1e-9);
}

TEST(BicycleModel, BadParametersAreErrors) {
  auto p = Car();
  p.cornering_stiffness_rear = 0.0;
  EXPECT_THROW(UndersteerGradient(p), InputError);
  p = Car();
  p.cg_to_front_axle = 3.0;
  EXPECT_THROW(UndersteerGradient(p), InputError);
  EXPECT_THROW(SteadyTurnAt(Car(), 10.0, -5.0), InputError);
  EXPECT_THROW(SteadyResponse(Car(), {0.0, 0.0, 0.0}), InputError);
}

}  // namespace
}  // namespace chassis::steering
