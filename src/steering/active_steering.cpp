#include "chassis/steering/active_steering.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/steering/aligning_moments.hpp"
#include "chassis/steering/steering_ratio.hpp"

namespace chassis::steering {
namespace {
constexpr double g = kStandardGravity;
}  // namespace

ActiveSteeringResult AnalyseActiveSteering(const SteeringLayout& l, const BicycleParameters& p,
                                           const ActiveSteeringOptions& o, Explanation* explain) {
  if (!(o.yaw_rate_feedback >= 0.0 && o.yaw_rate_feedback <= 10.0))
    throw InputError("the yaw-rate feedback gain must lie in [0, 10] s");
  if (o.points < 2 || o.points > 10000) throw InputError("the active-steering curve needs 2 to 10000 points");
  if (!(o.max_speed > 5.0 * kKilometrePerHour))
    throw InputError("the active-steering speed range must exceed 5 km/h");
  if (!(o.mu_high > 0.0 && o.mu_high <= 2.0) || !(o.mu_low >= 0.0 && o.mu_low <= o.mu_high))
    throw InputError("split mu needs 0 <= mu_low <= mu_high <= 2 and mu_high > 0");
  ActiveSteeringResult r;
  r.yaw_rate_feedback = o.yaw_rate_feedback;
  const auto critical = CriticalSpeed(UndersteerGradient(p), p.wheelbase);
  const double v_end = critical ? std::fmin(o.max_speed, 0.95 * *critical) : o.max_speed;
  for (int i = 0; i < o.points; ++i) {
    YawDampingPoint q;
    q.speed = 5.0 * kKilometrePerHour + (v_end - 5.0 * kKilometrePerHour) * i / (o.points - 1);
    const YawPlaneInput passive{q.speed, 0.0, 0.0}, active{q.speed, 0.0, o.yaw_rate_feedback};
    q.yaw_gain_passive = SteadyResponse(p, passive).yaw_rate_gain;
    q.yaw_gain_active = SteadyResponse(p, active).yaw_rate_gain;
    const auto mp = Modes(p, passive), ma = Modes(p, active);
    q.damping_passive = mp.damping_ratio;
    q.damping_active = ma.damping_ratio;
    q.frequency_passive = mp.natural_frequency;
    q.frequency_active = ma.natural_frequency;
    r.yaw_damping.push_back(q);
  }

  // Split-mu braking, left side on mu_high.
  SplitMuResult s;
  s.mu_high = o.mu_high;
  s.mu_low = o.mu_low;
  s.deceleration = 0.5 * (o.mu_high + o.mu_low) * g;
  const double t_mean = 0.5 * (l.track_front + l.track_rear);
  s.yaw_moment = (o.mu_high - o.mu_low) * l.mass * g / 2.0 * t_mean / 2.0;
  const auto [delta, beta] = StraightLineCounterSteer(p, s.yaw_moment);
  s.counter_steer = delta;
  s.sideslip = beta;
  s.counter_steering_wheel = delta * AnalyseRatios(l, 2).overall_ratio;
  // Front wheels: dynamic axle load at the deceleration, each side braking at its own friction.
  const double front = l.mass * (g * l.cg_to_rear_axle + s.deceleration * l.cg_height) / l.wheelbase;
  WheelLoading left, right;
  left.load = right.load = front / 2.0;
  left.ground_force = -o.mu_high * left.load;
  right.ground_force = -o.mu_low * right.load;
  // The front side force holding the straight line: F_yf = C_f alpha_f = -M_z / L, shared equally.
  left.lateral_force = right.lateral_force = -s.yaw_moment / l.wheelbase / 2.0;
  left.pneumatic_trail = right.pneumatic_trail = l.pneumatic_trail;
  left.steer = right.steer = delta;
  s.kingpin_moment_left = MomentsAboutKingpin(l, true, left).total;
  s.kingpin_moment_right = MomentsAboutKingpin(l, false, right).total;
  const LinkageState c = l.linkage.AtInput(0.0);
  const LinkageForces f = SteeringLinkage::Forces(c, s.kingpin_moment_left, s.kingpin_moment_right);
  s.steering_wheel_torque = f.input_force / SteeringWheelRate(l, 0.0) / l.params.efficiency_forward;
  r.split_mu = s;

  if (explain) {
    explain->Section("Active torque dynamics (book section 2.10)");
    const auto& q = r.yaw_damping.back();
    explain->Add({"Yaw gain with yaw-rate feedback",
                  "book section 2.10.1",
                  "r/delta = G / (1 + k_r G)",
                  {Shown("V", q.speed, units::Dimension::kSpeed, "km/h"),
                   {"G", q.yaw_gain_passive, "1/s"},
                   {"k_r", o.yaw_rate_feedback, "s"}},
                  {"r/delta", q.yaw_gain_active, "1/s"},
                  ""});
    explain->Add({"Split-mu yaw moment",
                  "book section 2.10.2",
                  "M_z = (mu_h - mu_l) (m g / 2) (t / 2)",
                  {{"mu_h", o.mu_high, ""}, {"mu_l", o.mu_low, ""}, {"m", l.mass, "kg"}, {"t", t_mean, "m"}},
                  {"M_z", s.yaw_moment, "N m"},
                  ""});
    explain->Add({"Counter-steer for a straight line",
                  "steady 2-DOF model, r = 0",
                  "delta_f = -(M_z / L)(1 / C_f + 1 / C_r)",
                  {{"M_z", s.yaw_moment, "N m"},
                   {"L", p.wheelbase, "m"},
                   {"C_f", p.cornering_stiffness_front, "N/rad"},
                   {"C_r", p.cornering_stiffness_rear, "N/rad"}},
                  Shown("delta_f", s.counter_steer, units::Dimension::kAngle, "deg"),
                  ""});
    explain->Add({"Torque to hold the counter-steer",
                  "book sections 2.8.3 and 2.10.2",
                  "T = -(M_L d delta_L/dx + M_R d delta_R/dx)(dx/d theta)/eta_f",
                  {{"M_L", s.kingpin_moment_left, "N m"}, {"M_R", s.kingpin_moment_right, "N m"}},
                  {"T", s.steering_wheel_torque, "N m"},
                  ""});
  }
  return r;
}

}  // namespace chassis::steering
