#include "chassis/steering/four_wheel_steer.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"

namespace chassis::steering {
namespace {

std::optional<double> RiseTime(const std::vector<StepPoint>& s, double final_value) {
  if (!(std::abs(final_value) > 0.0)) return std::nullopt;
  for (const auto& q : s)
    if (q.yaw_rate / final_value >= 0.9) return q.time;
  return std::nullopt;
}

}  // namespace

double ZeroSideslipRearRatio(const BicycleParameters& p, double V) {
  UndersteerGradient(p);
  const double m = p.mass, L = p.wheelbase, a = p.cg_to_front_axle, b = p.cg_to_rear_axle();
  return (a * m * V * V / (p.cornering_stiffness_rear * L) - b) /
         (b * m * V * V / (p.cornering_stiffness_front * L) + a);
}

double RearRatioPhaseChangeSpeed(const BicycleParameters& p) {
  UndersteerGradient(p);
  return std::sqrt(p.cg_to_rear_axle() * p.wheelbase * p.cornering_stiffness_rear /
                   (p.cg_to_front_axle * p.mass));
}

FourWheelSteerResult AnalyseFourWheelSteer(const BicycleParameters& p, const FourWheelSteerOptions& o,
                                           Explanation* explain) {
  if (o.points < 2 || o.points > 10000) throw InputError("the 4WS curve needs 2 to 10000 points");
  if (!(o.max_speed > 5.0 * kKilometrePerHour) || !(o.step_speed > 0.0))
    throw InputError("the 4WS speeds must be > 5 km/h");
  FourWheelSteerResult r;
  r.phase_change_speed = RearRatioPhaseChangeSpeed(p);
  const double v0 = 5.0 * kKilometrePerHour;
  const double K = UndersteerGradient(p);
  const auto critical = CriticalSpeed(K, p.wheelbase);
  const double v_end = critical ? std::fmin(o.max_speed, 0.95 * *critical) : o.max_speed;
  for (int i = 0; i < o.points; ++i) {
    FourWheelSteerPoint q;
    q.speed = v0 + (v_end - v0) * i / (o.points - 1);
    q.rear_ratio = ZeroSideslipRearRatio(p, q.speed);
    const auto s2 = SteadyResponse(p, {q.speed, 0.0, 0.0});
    const auto s4 = SteadyResponse(p, {q.speed, q.rear_ratio, 0.0});
    q.yaw_gain_2ws = s2.yaw_rate_gain;
    q.yaw_gain_4ws = s4.yaw_rate_gain;
    q.sideslip_gain_2ws = s2.sideslip_gain;
    q.sideslip_gain_4ws = s4.sideslip_gain;
    r.curve.push_back(q);
  }
  r.step_speed = critical ? std::fmin(o.step_speed, 0.95 * *critical) : o.step_speed;
  const double k = ZeroSideslipRearRatio(p, r.step_speed);
  r.modes = Modes(p, {r.step_speed, 0.0, 0.0});
  r.step_2ws = StepResponse(p, {r.step_speed, 0.0, 0.0}, o.step_duration);
  r.step_4ws = StepResponse(p, {r.step_speed, k, 0.0}, o.step_duration);
  r.yaw_rise_time_2ws = RiseTime(r.step_2ws, SteadyResponse(p, {r.step_speed, 0.0, 0.0}).yaw_rate_gain);
  r.yaw_rise_time_4ws = RiseTime(r.step_4ws, SteadyResponse(p, {r.step_speed, k, 0.0}).yaw_rate_gain);
  if (explain) {
    explain->Section("Four-wheel steering (book section 2.9)");
    explain->Add({"Rear/front ratio for zero sideslip",
                  "steady 2-DOF model with beta = 0",
                  "k = (a m V^2 / (C_r L) - b) / (b m V^2 / (C_f L) + a)",
                  {Shown("V", r.step_speed, units::Dimension::kSpeed, "km/h"),
                   {"m", p.mass, "kg"},
                   {"a", p.cg_to_front_axle, "m"},
                   {"b", p.cg_to_rear_axle(), "m"},
                   {"C_f", p.cornering_stiffness_front, "N/rad"},
                   {"C_r", p.cornering_stiffness_rear, "N/rad"}},
                  {"k", k, ""},
                  "negative: opposite phase"});
    explain->Add({"Phase-change speed",
                  "k = 0",
                  "V_0 = sqrt(b L C_r / (a m))",
                  {{"b", p.cg_to_rear_axle(), "m"},
                   {"L", p.wheelbase, "m"},
                   {"C_r", p.cornering_stiffness_rear, "N/rad"},
                   {"a", p.cg_to_front_axle, "m"},
                   {"m", p.mass, "kg"}},
                  Shown("V_0", r.phase_change_speed, units::Dimension::kSpeed, "km/h"),
                  ""});
  }
  return r;
}

}  // namespace chassis::steering
