// chassis steering: mechanisms, stationary and moving steering forces (book sections 2.4, 2.7, 2.8).

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "chassis/core/constants.hpp"
#include "chassis/steering/aligning_moments.hpp"
#include "chassis/steering/power_assist.hpp"
#include "chassis/steering/rack_and_pinion.hpp"
#include "chassis/steering/steer_by_wire.hpp"
#include "chassis/steering/steering_box.hpp"
#include "chassis/steering/steering_ratio.hpp"
#include "steering_report.hpp"

namespace chassis::cli::steering_report {
namespace {

constexpr double kG = kStandardGravity;

nlohmann::json WheelJson(const steering::StaticWheel& w) {
  return {{"steer_angle_deg", Deg(w.steer_angle)}, {"load_N", w.load},
          {"scrub_moment_Nm", w.scrub_moment},     {"jacking_moment_Nm", w.jacking_moment},
          {"total_moment_Nm", w.total_moment},     {"track_rod_force_N", w.track_rod_force}};
}

// N m at the steering wheel per N at the rack at the parking position, without assistance.
double TorquePerForce(const Context& c) {
  return 1.0 / steering::SteeringWheelRate(c.layout, c.parking.position.x) /
         c.layout.params.efficiency_forward;
}

void AddHpas(Context& c, const steering::HpasParameters& h, nlohmann::json& j) {
  const double k = TorquePerForce(c);
  if (c.explain) c.explain->Section("Hydraulic power assistance at parking (book section 2.4.4)");
  const auto parked = steering::SolveHpas(h, c.parking.steering_wheel_torque, k, c.explain);
  Curve curve{"hpas-boost",
              "HPAS valve boost characteristic",
              {"valve_torque_Nm", "pressure_bar", "assist_force_N"},
              {},
              0,
              {1},
              "pressure (bar)"};
  nlohmann::json jc = nlohmann::json::array();
  for (int i = 0; i <= 30; ++i) {
    const double t = 1.2 * h.full_torque * i / 30.0, p = steering::BoostPressure(h, t);
    curve.rows.push_back({t, p / 1e5, p * h.piston_area});
    jc.push_back({{"valve_torque_Nm", t}, {"pressure_bar", p / 1e5}, {"assist_force_N", p * h.piston_area}});
  }
  c.report.curves.push_back(std::move(curve));
  AddSummary(c.report, "Parking torque with HPAS", parked.driver_torque, "N m");
  c.report.summary.back().second += " (" + Cell(parked.pressure / 1e5, 3) + " bar)";
  j["hpas"] = {{"boost_curve", jc},
               {"parking_driver_torque_Nm", parked.driver_torque},
               {"parking_pressure_bar", parked.pressure / 1e5},
               {"parking_assist_force_N", parked.assist_force}};
}

void AddEpas(Context& c, const steering::EpasParameters& e, const steering::RatioResult& ratios,
             nlohmann::json& j) {
  const double k = TorquePerForce(c);
  if (c.explain) c.explain->Section("Electric power assistance at parking (book sections 2.4.5 and 2.7)");
  const auto parked = steering::SolveEpas(e, c.parking.steering_wheel_torque, k, 0.0, c.explain);
  const auto motor =
      steering::SizeEpasMotor(e, parked.assist_torque, ratios.turns_lock_to_lock, c.parking.input_force,
                              ratios.input_travel_lock_to_lock, c.explain);
  const std::vector<double> speeds = {0.0, 30.0, 60.0, 90.0, 120.0};
  TextTable t{"EPAS assist map: assist torque N m at the column", {"driver torque N m"}, {}};
  Curve curve{"epas-map",
              "EPAS assist torque against driver torque at several speeds",
              {"driver_torque_Nm"},
              {},
              0,
              {},
              "assist torque (N m)"};
  for (double v : speeds) {
    t.header.push_back(Cell(v) + " km/h");
    curve.columns.push_back("assist_" + Cell(v) + "kmh_Nm");
  }
  nlohmann::json jm = nlohmann::json::array();
  for (int i = 0; i <= 16; ++i) {
    const double td = 0.5 * i;
    std::vector<std::string> row{Cell(td)};
    std::vector<double> crow{td};
    nlohmann::json jrow = {{"driver_torque_Nm", td}};
    for (double v : speeds) {
      const double ta = steering::AssistTorque(e, td, v / 3.6);
      row.push_back(Cell(ta, 3));
      crow.push_back(ta);
      jrow["assist_" + Cell(v) + "kmh_Nm"] = ta;
    }
    if (i % 2 == 0) t.rows.push_back(std::move(row));
    curve.rows.push_back(std::move(crow));
    jm.push_back(jrow);
  }
  c.report.tables.push_back(std::move(t));
  c.report.curves.push_back(std::move(curve));
  AddSummary(c.report, "Parking torque with EPAS", parked.driver_torque, "N m");
  c.report.summary.back().second += " (assist " + Cell(parked.assist_torque, 3) + " N m, motor " +
                                    Cell(motor.electrical_power, 3) + " W, " + Cell(motor.current, 3) + " A)";
  if (!motor.within_map)
    c.report.warnings.push_back("EPAS: parking needs more assist than the map's maximum");
  j["epas"] = {{"assist_map", jm},
               {"parking_driver_torque_Nm", parked.driver_torque},
               {"parking_assist_torque_Nm", parked.assist_torque},
               {"motor_torque_Nm", motor.motor_torque},
               {"motor_speed_rpm", motor.motor_speed * 60.0 / (2.0 * kPi)},
               {"motor_mechanical_power_W", motor.mechanical_power},
               {"motor_electrical_power_W", motor.electrical_power},
               {"motor_current_A", motor.current},
               {"rack_power_W", motor.rack_power},
               {"lock_to_lock_time_s", e.lock_to_lock_time},
               {"within_map", motor.within_map}};
}

}  // namespace

void AddMechanism(Context& c) {
  const auto& l = c.layout;
  const auto& p = l.params;
  auto& rep = c.report;
  const auto ratios = steering::AnalyseRatios(l, 2);
  nlohmann::json j = {{"type", steering::GearTypeName(p.type)},
                      {"assist", steering::AssistTypeName(p.assist)}};
  if (p.type == steering::GearType::kRackAndPinion) {
    const auto f = steering::AnalyseRack(l, c.explain);
    TextTable t{"Rack and pinion (book section 2.4.2)", {"quantity", "value"}, {}};
    t.rows = {{"pinion PCD", Cell(f.pcd * 1000.0) + " mm"},
              {"rack gain", Cell(f.rack_gain * 1000.0) + " mm/rev"},
              {"rack travel lock to lock", Cell(f.travel * 1000.0) + " mm"},
              {"pinion revolutions lock to lock", Cell(f.revolutions)},
              {"torque per kN of rack force", Cell(f.torque_per_kN) + " N m"}};
    rep.tables.push_back(std::move(t));
    j["pinion_pcd_mm"] = f.pcd * 1000.0;
    j["rack_gain_mm_per_rev"] = f.rack_gain * 1000.0;
    j["revolutions_lock_to_lock"] = f.revolutions;
    j["torque_per_kN_Nm"] = f.torque_per_kN;
  } else {
    // The box and its replacement by a rack with the same travel (the book's worked example, section 2.7.3).
    steering::BoxToRackInput in;
    in.box_torque = c.parking.steering_wheel_torque;
    in.box_efficiency = p.efficiency_forward;
    in.box_turns = ratios.turns_lock_to_lock;
    in.pitman_arm_length = p.pitman_arm_length;
    in.pitman_half_sweep = *ratios.pitman_sweep;
    in.rack_efficiency = c.options.rack_efficiency;
    in.pinion_teeth = c.options.pinion_teeth;
    in.pinion_module = c.options.pinion_module;
    const auto b = steering::ConvertBoxToRack(in, c.explain);
    TextTable t{"Steering box (book section 2.4.3) and its replacement by a rack (book section 2.7.3)",
                {"quantity", "value"},
                {}};
    t.rows = {
        {"box ratio", Cell(p.box_ratio)},
        {"Pitman arm, swing either side",
         Cell(p.pitman_arm_length * 1000.0) + " mm, " + Cell(Deg(*ratios.pitman_sweep)) + " deg"},
        {"Pitman travel lock to lock", Cell(b.travel * 1000.0) + " mm"},
        {"box torque at parking", Cell(in.box_torque, 4) + " N m"},
        {"trial pinion", std::to_string(in.pinion_teeth) + " x " + Cell(in.pinion_module * 1000.0) +
                             " mm: PCD " + Cell(b.pcd * 1000.0) + " mm, " + Cell(b.revolutions, 3) +
                             " rev, " + Cell(b.torque, 4) + " N m (" + Cell(b.torque_change_pct, 3) + " %)"},
        {"turns for equal torque", Cell(b.turns_for_equal_torque, 3) + " rev: PCD " +
                                       Cell(b.pcd_for_equal_torque * 1000.0) + " mm, module " +
                                       Cell(b.module_exact * 1000.0, 3) + " mm"},
        {"standard module", Cell(b.module_standard * 1000.0) + " mm: " + Cell(b.revolutions_standard, 3) +
                                " rev, " + Cell(b.torque_standard, 4) + " N m (" +
                                Cell(b.torque_change_standard_pct, 3) + " %)"}};
    rep.tables.push_back(std::move(t));
    j["box_ratio"] = p.box_ratio;
    j["pitman_travel_mm"] = b.travel * 1000.0;
    j["box_to_rack"] = {{"box_torque_Nm", in.box_torque},
                        {"box_efficiency", in.box_efficiency},
                        {"box_turns", in.box_turns},
                        {"rack_efficiency", in.rack_efficiency},
                        {"travel_mm", b.travel * 1000.0},
                        {"trial_pcd_mm", b.pcd * 1000.0},
                        {"trial_revolutions", b.revolutions},
                        {"trial_torque_Nm", b.torque},
                        {"trial_torque_change_pct", b.torque_change_pct},
                        {"turns_for_equal_torque", b.turns_for_equal_torque},
                        {"pcd_for_equal_torque_mm", b.pcd_for_equal_torque * 1000.0},
                        {"module_exact_mm", b.module_exact * 1000.0},
                        {"module_standard_mm", b.module_standard * 1000.0},
                        {"revolutions_standard", b.revolutions_standard},
                        {"torque_standard_Nm", b.torque_standard},
                        {"torque_change_standard_pct", b.torque_change_standard_pct}};
  }
  if (p.assist == steering::AssistType::kHpas && p.hpas) AddHpas(c, *p.hpas, j);
  if (p.assist == steering::AssistType::kEpas && p.epas) AddEpas(c, *p.epas, ratios, j);
  if (p.steer_by_wire) {
    const steering::LinkageState lock = l.linkage.AtInput(l.lock_input);
    std::optional<double> K;
    if (c.bicycle) K = steering::UndersteerGradient(*c.bicycle);
    const auto s = steering::SteerByWireSchedule(*p.steer_by_wire, 0.5 * (lock.steer_left + lock.steer_right),
                                                 160.0 / 3.6, 17, K, l.wheelbase);
    Curve curve{"sbw",
                "Steer-by-wire ratio against speed",
                {"speed_kmh", "ratio", "turns_lock_to_lock", "yaw_gain_per_sw_1_s"},
                {},
                0,
                {1},
                "ratio"};
    nlohmann::json js = nlohmann::json::array();
    for (const auto& q : s) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      curve.rows.push_back(
          {q.speed * 3.6, q.ratio, q.turns_lock_to_lock, q.yaw_gain_per_steering_wheel.value_or(nan)});
      js.push_back({{"speed_kmh", q.speed * 3.6},
                    {"ratio", q.ratio},
                    {"turns_lock_to_lock", q.turns_lock_to_lock},
                    {"yaw_gain_per_sw_1_s", q.yaw_gain_per_steering_wheel
                                                ? nlohmann::json(*q.yaw_gain_per_steering_wheel)
                                                : nlohmann::json(nullptr)}});
    }
    rep.curves.push_back(std::move(curve));
    j["steer_by_wire"] = js;
  }
  rep.json["mechanism"] = j;
}

void AddStatic(Context& c) {
  const auto& l = c.layout;
  auto& rep = c.report;
  steering::StaticSteeringOptions so;
  so.steer_left = c.options.steer_left;
  so.steer_right = c.options.steer_right;
  so.scrub_friction = c.options.scrub_friction;
  so.contact_patch_diameter = c.options.contact_patch_diameter;
  so.kerb_force = c.options.kerb_force;
  if (l.params.epas) so.lock_to_lock_time = l.params.epas->lock_to_lock_time;
  const auto r = steering::AnalyseStaticSteering(l, so, c.explain);
  TextTable t{"Steering a stationary vehicle (book section 2.7): h = " +
                  Cell(r.effective_radius * 1000.0, 3) + " mm, d/a = " + Cell(r.d_over_a, 3) +
                  ", mu_e = " + Cell(r.scrub_friction, 3) + " (" + r.scrub_friction_source + ")",
              {"wheel", "steer deg", "W N", "M_S N m", "M_J N m", "M_T N m", "rod force N"},
              {}};
  for (const auto* w : {&r.left, &r.right})
    t.rows.push_back({w == &r.left ? "left" : "right", Cell(Deg(w->steer_angle)), Cell(w->load),
                      Cell(w->scrub_moment), Cell(w->jacking_moment), Cell(w->total_moment),
                      Cell(w->track_rod_force)});
  rep.tables.push_back(std::move(t));
  AddSummary(rep, "Static steering-wheel torque", r.steering_wheel_torque, "N m");
  rep.summary.back().second +=
      " (rim force " + Cell(r.rim_force, 4) + " N, rack force " + Cell(r.input_force, 4) + " N)";
  auto& j = rep.json;
  j["static_steering"] = {{"turn", r.right_turn ? "right" : "left"},
                          {"contact_patch_diameter_mm", r.contact_patch_diameter * 1000.0},
                          {"contact_patch_source", r.contact_patch_source},
                          {"effective_radius_mm", r.effective_radius * 1000.0},
                          {"d_over_a", r.d_over_a},
                          {"scrub_friction", r.scrub_friction},
                          {"scrub_friction_source", r.scrub_friction_source},
                          {"left", WheelJson(r.left)},
                          {"right", WheelJson(r.right)},
                          {"track_rod_force_N", r.input_force},
                          {"steering_box_moment_Nm", r.steering_box_moment},
                          {"steering_wheel_torque_Nm", r.steering_wheel_torque},
                          {"rim_force_N", r.rim_force},
                          {"kerb_force_N", c.options.kerb_force},
                          {"kerb_moment_Nm", r.kerb_moment},
                          {"kerb_feedback_torque_Nm", r.kerb_feedback_torque},
                          {"rack_power_W", r.rack_power},
                          {"lock_to_lock_time_s", so.lock_to_lock_time}};
  j["track_rod_force_N"] = r.input_force;
  j["steering_wheel_torque_Nm"] = r.steering_wheel_torque;
}

void AddMoving(Context& c) {
  const auto& l = c.layout;
  auto& rep = c.report;
  steering::MovingOptions o;
  o.speed = c.options.speed;
  o.points = std::min(c.options.points, 41);
  const auto r = steering::AnalyseMovingSteering(l, o, c.explain);
  AddSummary(rep, "Steering-torque gradient on centre", r.torque_gradient, "N m/g");
  rep.summary.back().second += " at " + Cell(r.speed * 3.6) + " km/h";
  Curve curve{"moving",
              "Steering-wheel torque against lateral acceleration (steady left turn)",
              {"ay_g", "steer_deg", "steering_wheel_deg", "lateral_Nm", "kpi_lift_Nm", "castor_load_Nm",
               "longitudinal_Nm", "rack_force_N", "steering_wheel_torque_Nm", "driver_torque_assisted_Nm",
               "trail_right_mm"},
              {},
              0,
              {8, 9},
              "torque (N m)"};
  const auto& p = l.params;
  // The driver's share with the assist at this speed (EPAS speed factor, HPAS valve); the manual torque
  // without.
  auto assisted = [&](const steering::MovingPoint& q) {
    const double k = 1.0 / steering::SteeringWheelRate(l, q.input) / p.efficiency_forward;
    const double t = std::abs(q.steering_wheel_torque);
    double d = t;
    if (p.assist == steering::AssistType::kEpas && p.epas)
      d = steering::SolveEpas(*p.epas, t, k, r.speed).driver_torque;
    if (p.assist == steering::AssistType::kHpas && p.hpas)
      d = steering::SolveHpas(*p.hpas, t, k).driver_torque;
    return std::copysign(d, q.steering_wheel_torque);
  };
  nlohmann::json jc = nlohmann::json::array();
  for (const auto& q : r.curve) {
    const auto& a = q.moments_left;
    const auto& b = q.moments_right;
    curve.rows.push_back({q.lateral_acceleration / kG, Deg(q.steer), Deg(q.steering_wheel),
                          a.lateral + b.lateral, a.kpi_lift + b.kpi_lift, a.castor_load + b.castor_load,
                          a.longitudinal + b.longitudinal, q.input_force, q.steering_wheel_torque,
                          assisted(q), q.right.pneumatic_trail * 1000.0});
    jc.push_back(
        {{"ay_g", q.lateral_acceleration / kG},
         {"radius_m", q.radius},
         {"steer_deg", Deg(q.steer)},
         {"steering_wheel_deg", Deg(q.steering_wheel)},
         {"moment_lateral_Nm", a.lateral + b.lateral},
         {"moment_kpi_lift_Nm", a.kpi_lift + b.kpi_lift},
         {"moment_castor_load_Nm", a.castor_load + b.castor_load},
         {"moment_longitudinal_Nm", a.longitudinal + b.longitudinal},
         {"rack_force_N", q.input_force},
         {"steering_wheel_torque_Nm", q.steering_wheel_torque},
         {"driver_torque_assisted_Nm", assisted(q)},
         {"pneumatic_trail_right_mm", q.right.pneumatic_trail * 1000.0},
         {"slip_angle_deg", q.slip_angle ? nlohmann::json(Deg(*q.slip_angle)) : nlohmann::json(nullptr)}});
  }
  TextTable t{"Steering a moving vehicle at " + Cell(r.speed * 3.6) +
                  " km/h (book section 2.8; trail: " + r.trail_model + ")",
              {"a_y g", "steer deg", "lateral N m", "KPI lift N m", "castor load N m", "wheel torque N m",
               "assisted N m"},
              {}};
  const std::size_t step = std::max<std::size_t>(1, r.curve.size() / 6);
  for (std::size_t i = 0; i < r.curve.size(); i += step) {
    const auto& q = r.curve[i];
    t.rows.push_back({Cell(q.lateral_acceleration / kG, 3), Cell(Deg(q.steer), 3),
                      Cell(q.moments_left.lateral + q.moments_right.lateral),
                      Cell(q.moments_left.kpi_lift + q.moments_right.kpi_lift, 3),
                      Cell(q.moments_left.castor_load + q.moments_right.castor_load, 3),
                      Cell(q.steering_wheel_torque, 3), Cell(assisted(q), 3)});
  }
  rep.tables.push_back(std::move(t));
  rep.curves.push_back(std::move(curve));
  rep.json["moving"] = {{"speed_kmh", r.speed * 3.6},
                        {"trail_model", r.trail_model},
                        {"torque_gradient_Nm_per_g", r.torque_gradient},
                        {"front_saturation_g", r.front_saturation ? nlohmann::json(*r.front_saturation / kG)
                                                                  : nlohmann::json(nullptr)},
                        {"curve", jc}};
}

}  // namespace chassis::cli::steering_report
