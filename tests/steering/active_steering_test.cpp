#include "chassis/steering/active_steering.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "steering/test_layouts.hpp"

namespace chassis::steering {
namespace {

// Yaw-rate feedback delta_f = delta - k_r r: the steady gain becomes G / (1 + k_r G) (closed loop of a static
// gain; 1e-9 relative) and the yaw mode decays faster: -trace/2 = zeta omega_n rises (zeta itself may fall a
// little where the passive mode is already about critically damped, because omega_n rises too).
TEST(ActiveSteering, YawDampingLowersTheGainAndRaisesTheDamping) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  const auto p = *BicycleFromLayout(layout);
  ActiveSteeringOptions o;
  o.yaw_rate_feedback = 0.05;
  const auto r = AnalyseActiveSteering(layout, p, o);
  for (const auto& q : r.yaw_damping) {
    const double G = q.yaw_gain_passive;
    EXPECT_NEAR(q.yaw_gain_active, G / (1.0 + 0.05 * G), 1e-9 * G);
    if (q.damping_passive && q.damping_active) {
      EXPECT_GT(*q.damping_active * *q.frequency_active, *q.damping_passive * *q.frequency_passive);
    }
  }
}

// Split mu: the counter-steer satisfies the straight-line equilibrium of the 2-DOF model with the brake yaw
// moment (second method: the forces from the slip angles): F_f + F_r = 0 and a F_f - b F_r + M_z = 0.
TEST(ActiveSteering, SplitMuCounterSteerBalancesTheYawMoment) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  const auto p = *BicycleFromLayout(layout);
  ActiveSteeringOptions o;
  o.mu_high = 0.9;
  o.mu_low = 0.2;
  const auto r = AnalyseActiveSteering(layout, p, o);
  const auto& s = *r.split_mu;
  const double ff = p.cornering_stiffness_front * (s.counter_steer - s.sideslip);
  const double fr = p.cornering_stiffness_rear * (-s.sideslip);
  EXPECT_NEAR(ff + fr, 0.0, 1e-9);
  EXPECT_NEAR(p.cg_to_front_axle * ff - p.cg_to_rear_axle() * fr + s.yaw_moment, 0.0, 1e-8);
  EXPECT_GT(s.yaw_moment, 0.0);     // towards the high-mu (left) side
  EXPECT_LT(s.counter_steer, 0.0);  // steer to the right to hold the line
  EXPECT_NEAR(s.deceleration, 0.55 * kStandardGravity, 1e-12);
  // Positive scrub radius: the high-mu wheel's brake force pulls the steering towards the high side.
  EXPECT_GT(s.kingpin_moment_left + s.kingpin_moment_right, 0.0);
}

TEST(ActiveSteering, BadOptionsAreErrors) {
  const auto layout = ResolveLayout(testing::Hatchback(), testing::RackSteering());
  const auto p = *BicycleFromLayout(layout);
  ActiveSteeringOptions o;
  o.mu_low = 1.0;  // above mu_high
  EXPECT_THROW(AnalyseActiveSteering(layout, p, o), InputError);
  o = {};
  o.yaw_rate_feedback = -1.0;
  EXPECT_THROW(AnalyseActiveSteering(layout, p, o), InputError);
}

}  // namespace
}  // namespace chassis::steering
