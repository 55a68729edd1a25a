// chassis steering: steering "errors" (bicycle model, compliance, bump and roll steer), four-wheel steer and
// active torque dynamics (book sections 2.5, 2.9, 2.10).

#include <limits>
#include <nlohmann/json.hpp>

#include "chassis/core/constants.hpp"
#include "chassis/steering/active_steering.hpp"
#include "chassis/steering/bump_steer.hpp"
#include "chassis/steering/compliance_steer.hpp"
#include "chassis/steering/four_wheel_steer.hpp"
#include "chassis/steering/steering_ratio.hpp"
#include "steering_report.hpp"

namespace chassis::cli::steering_report {
namespace {

constexpr double kG = kStandardGravity;
constexpr double kKmh = 3.6;

nlohmann::json Opt(const std::optional<double>& v, double scale = 1.0) {
  return v ? nlohmann::json(*v * scale) : nlohmann::json(nullptr);
}

const char* kNoTyre =
    "no tyres.cornering_stiffness: the bicycle model, 4WS and active yaw damping need it "
    "(e.g. cornering_stiffness = \"60 kN/rad\" in [tyres])";

}  // namespace

void AddErrors(Context& c) {
  const auto& l = c.layout;
  auto& rep = c.report;
  auto& j = rep.json;
  const double ratio = steering::AnalyseRatios(l, 2).overall_ratio;
  if (c.bicycle) {
    steering::BicycleOptions o;
    o.handling_radius = c.options.radius;
    o.points = c.options.points;
    const auto r = steering::AnalyseBicycle(*c.bicycle, o, l.friction, c.explain);
    AddSummary(rep, "Understeer gradient", Deg(r.understeer_gradient), "deg/g", 3);
    rep.summary.back().second += " (" + r.character + ")";
    if (r.characteristic_speed)
      AddSummary(rep, "Characteristic speed", *r.characteristic_speed * kKmh, "km/h");
    if (r.critical_speed) AddSummary(rep, "Critical speed", *r.critical_speed * kKmh, "km/h");
    j["understeer_gradient_deg_g"] = Deg(r.understeer_gradient);
    j["characteristic_speed_kmh"] = Opt(r.characteristic_speed, kKmh);
    j["critical_speed_kmh"] = Opt(r.critical_speed, kKmh);
    Curve gains{"gains",
                "Steady-state yaw-rate and lateral-acceleration gains against speed",
                {"speed_kmh", "yaw_rate_gain_1_s", "ay_gain_g_per_deg", "yaw_rate_gain_per_sw_1_s"},
                {},
                0,
                {1},
                "gain"};
    nlohmann::json jg = nlohmann::json::array();
    for (const auto& q : r.gains) {
      const double ay = q.lateral_acceleration_gain / kG / 57.29577951308232;
      gains.rows.push_back({q.speed * kKmh, q.yaw_rate_gain, ay, q.yaw_rate_gain / ratio});
      jg.push_back({{"speed_kmh", q.speed * kKmh},
                    {"yaw_rate_gain_1_s", q.yaw_rate_gain},
                    {"ay_gain_g_per_deg", ay},
                    {"yaw_rate_gain_per_sw_1_s", q.yaw_rate_gain / ratio}});
    }
    Curve handling{"handling",
                   "Constant-radius handling data: road-wheel and steering-wheel angle against a_y",
                   {"ay_g", "speed_kmh", "steer_deg", "steering_wheel_deg", "alpha_front_deg",
                    "alpha_rear_deg", "sideslip_deg", "ackermann_steer_deg"},
                   {},
                   0,
                   {2},
                   "steer (deg)"};
    nlohmann::json jh = nlohmann::json::array();
    for (const auto& q : r.handling) {
      handling.rows.push_back({q.lateral_acceleration / kG, q.speed * kKmh, Deg(q.steer),
                               Deg(q.steer) * ratio, Deg(q.alpha_front), Deg(q.alpha_rear), Deg(q.sideslip),
                               Deg(l.wheelbase / q.radius)});
      jh.push_back({{"ay_g", q.lateral_acceleration / kG},
                    {"speed_kmh", q.speed * kKmh},
                    {"steer_deg", Deg(q.steer)},
                    {"alpha_front_deg", Deg(q.alpha_front)},
                    {"alpha_rear_deg", Deg(q.alpha_rear)},
                    {"sideslip_deg", Deg(q.sideslip)}});
    }
    rep.curves.push_back(std::move(gains));
    rep.curves.push_back(std::move(handling));
    j["bicycle"] = {{"understeer_gradient_deg_g", Deg(r.understeer_gradient)},
                    {"character", r.character},
                    {"front_axle_cornering_stiffness_N_per_rad", c.bicycle->cornering_stiffness_front},
                    {"rear_axle_cornering_stiffness_N_per_rad", c.bicycle->cornering_stiffness_rear},
                    {"characteristic_speed_kmh", Opt(r.characteristic_speed, kKmh)},
                    {"critical_speed_kmh", Opt(r.critical_speed, kKmh)},
                    {"handling_radius_m", c.options.radius},
                    {"gains", jg},
                    {"handling", jh}};
  } else {
    j["understeer_gradient_deg_g"] = nullptr;
    j["characteristic_speed_kmh"] = nullptr;
    j["critical_speed_kmh"] = nullptr;
    rep.warnings.push_back(kNoTyre);
  }

  const auto comp = steering::AnalyseComplianceSteer(l, c.options.braking, c.explain);
  if (comp) {
    AddSummary(rep, "Compliance understeer", Deg(comp->understeer_contribution), "deg/g", 3);
    j["compliance"] = {{"lateral_steer_kingpin_deg_per_kN", Opt(comp->lateral_kingpin, 57295.77951308232)},
                       {"lateral_steer_bushes_deg_per_kN", Opt(comp->lateral_bushes, 57295.77951308232)},
                       {"lateral_steer_total_deg_per_kN", Deg(comp->lateral_total) * 1000.0},
                       {"understeer_contribution_deg_g", Deg(comp->understeer_contribution)},
                       {"braking_deceleration_g", comp->braking_deceleration / kG},
                       {"braking_force_per_wheel_N", comp->braking_force_per_wheel},
                       {"braking_toe_out_deg", Deg(comp->braking_toe_out)}};
  } else {
    j["compliance"] = nullptr;
  }

  const auto bump = steering::AnalyseBumpSteer(l, c.options.bump_travel, 17, c.explain);
  if (bump) {
    AddSummary(rep, "Bump steer", Deg(bump->bump_steer_gradient) / 1000.0, "deg toe-in/mm", 3);
    AddSummary(rep, "Roll steer", bump->roll_steer, "deg/deg", 3);
    Curve curve{"bump-steer",
                "Toe-in of a front wheel against wheel travel",
                {"travel_mm", "toe_in_deg"},
                {},
                0,
                {1},
                "toe-in (deg)"};
    nlohmann::json jb = nlohmann::json::array();
    for (const auto& q : bump->curve) {
      curve.rows.push_back({q.travel * 1000.0, Deg(q.toe_in)});
      jb.push_back({{"travel_mm", q.travel * 1000.0}, {"toe_in_deg", Deg(q.toe_in)}});
    }
    rep.curves.push_back(std::move(curve));
    j["bump_steer"] = {{"gradient_deg_per_mm", Deg(bump->bump_steer_gradient) / 1000.0},
                       {"roll_steer_deg_per_deg", bump->roll_steer},
                       {"curve", jb}};
  } else {
    j["bump_steer"] = nullptr;
  }
}

void AddFourWheelSteer(Context& c) {
  auto& rep = c.report;
  if (!c.bicycle) {
    rep.json["four_wheel_steer"] = nullptr;
    rep.warnings.push_back(kNoTyre);
    return;
  }
  const auto r = steering::AnalyseFourWheelSteer(*c.bicycle, {}, c.explain);
  AddSummary(rep, "4WS phase-change speed", r.phase_change_speed * kKmh, "km/h");
  Curve curve{"4ws",
              "Rear/front steer ratio for zero sideslip, and the yaw gains of 4WS and 2WS",
              {"speed_kmh", "rear_ratio", "yaw_gain_2ws_1_s", "yaw_gain_4ws_1_s", "sideslip_gain_2ws"},
              {},
              0,
              {1},
              "ratio"};
  nlohmann::json jc = nlohmann::json::array();
  for (const auto& q : r.curve) {
    curve.rows.push_back({q.speed * kKmh, q.rear_ratio, q.yaw_gain_2ws, q.yaw_gain_4ws, q.sideslip_gain_2ws});
    jc.push_back({{"speed_kmh", q.speed * kKmh},
                  {"rear_ratio", q.rear_ratio},
                  {"yaw_gain_2ws_1_s", q.yaw_gain_2ws},
                  {"yaw_gain_4ws_1_s", q.yaw_gain_4ws},
                  {"sideslip_gain_2ws", q.sideslip_gain_2ws},
                  {"sideslip_gain_4ws", q.sideslip_gain_4ws}});
  }
  Curve step{"yaw-step",
             "Yaw rate after a unit step of front steer, 2WS and 4WS",
             {"time_s", "yaw_rate_2ws_1_s", "yaw_rate_4ws_1_s", "sideslip_2ws", "sideslip_4ws"},
             {},
             0,
             {1, 2},
             "yaw rate per rad (1/s)"};
  for (std::size_t i = 0; i < r.step_2ws.size() && i < r.step_4ws.size(); ++i)
    step.rows.push_back({r.step_2ws[i].time, r.step_2ws[i].yaw_rate, r.step_4ws[i].yaw_rate,
                         r.step_2ws[i].sideslip, r.step_4ws[i].sideslip});
  rep.curves.push_back(std::move(curve));
  rep.curves.push_back(std::move(step));
  rep.json["four_wheel_steer"] = {
      {"phase_change_speed_kmh", r.phase_change_speed * kKmh},
      {"step_speed_kmh", r.step_speed * kKmh},
      {"yaw_natural_frequency_Hz", Opt(r.modes.natural_frequency, 1.0 / (2.0 * kPi))},
      {"yaw_damping_ratio", Opt(r.modes.damping_ratio)},
      {"yaw_rise_time_2ws_s", Opt(r.yaw_rise_time_2ws)},
      {"yaw_rise_time_4ws_s", Opt(r.yaw_rise_time_4ws)},
      {"curve", jc}};
}

void AddActive(Context& c) {
  auto& rep = c.report;
  if (!c.bicycle) {
    rep.json["active"] = nullptr;
    rep.warnings.push_back(kNoTyre);
    return;
  }
  steering::ActiveSteeringOptions o;
  o.yaw_rate_feedback = c.options.yaw_rate_feedback;
  o.mu_high = c.options.mu_high;
  o.mu_low = c.options.mu_low;
  const auto r = steering::AnalyseActiveSteering(c.layout, *c.bicycle, o, c.explain);
  Curve curve{
      "yaw-damping",
      "Active yaw damping: yaw gain and damping ratio, passive and active",
      {"speed_kmh", "yaw_gain_passive_1_s", "yaw_gain_active_1_s", "damping_passive", "damping_active"},
      {},
      0,
      {3, 4},
      "damping ratio"};
  nlohmann::json jc = nlohmann::json::array();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& q : r.yaw_damping) {
    curve.rows.push_back({q.speed * kKmh, q.yaw_gain_passive, q.yaw_gain_active,
                          q.damping_passive.value_or(nan), q.damping_active.value_or(nan)});
    jc.push_back({{"speed_kmh", q.speed * kKmh},
                  {"yaw_gain_passive_1_s", q.yaw_gain_passive},
                  {"yaw_gain_active_1_s", q.yaw_gain_active},
                  {"damping_passive", Opt(q.damping_passive)},
                  {"damping_active", Opt(q.damping_active)}});
  }
  rep.curves.push_back(std::move(curve));
  const auto& s = *r.split_mu;
  AddSummary(rep, "Split-mu counter-steer", Deg(s.counter_steering_wheel), "deg at the wheel");
  rep.summary.back().second += ", holding torque " + Cell(s.steering_wheel_torque, 3) + " N m";
  rep.json["active"] = {{"yaw_rate_feedback_s", r.yaw_rate_feedback},
                        {"yaw_damping", jc},
                        {"split_mu",
                         {{"mu_high", s.mu_high},
                          {"mu_low", s.mu_low},
                          {"deceleration_g", s.deceleration / kG},
                          {"yaw_moment_Nm", s.yaw_moment},
                          {"counter_steer_deg", Deg(s.counter_steer)},
                          {"counter_steering_wheel_deg", Deg(s.counter_steering_wheel)},
                          {"sideslip_deg", Deg(s.sideslip)},
                          {"kingpin_moment_left_Nm", s.kingpin_moment_left},
                          {"kingpin_moment_right_Nm", s.kingpin_moment_right},
                          {"steering_wheel_torque_Nm", s.steering_wheel_torque}}}};
}

}  // namespace chassis::cli::steering_report
