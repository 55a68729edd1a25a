// chassis steering: mechanisms, stationary and moving steering forces (book sections 2.4, 2.7, 2.8).

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/text.hpp"
#include "chassis/steering/aligning_moments.hpp"
#include "chassis/steering/power_assist.hpp"
#include "chassis/steering/rack_and_pinion.hpp"
#include "chassis/steering/steer_by_wire.hpp"
#include "chassis/steering/steering_box.hpp"
#include "chassis/steering/steering_ratio.hpp"
#include "steering_report.hpp"

namespace chassis::cli::steering_report {
namespace {

using D = units::Dimension;
using report::Object;

// N m at the steering wheel per N at the rack at the parking position, without assistance.
double TorquePerForce(const Context& c) {
  return 1.0 / steering::SteeringWheelRate(c.layout, c.parking.position.x) /
         c.layout.params.efficiency_forward;
}

// The moments about one kingpin of a stationary vehicle (book Sect. 2.7, Eqs. 2.17-2.21).
void AddWheel(Object& o, const steering::StaticWheel& w) {
  o.Add("steer_angle", w.steer_angle, D::kAngle, "deg")
      .Add("load", w.load, D::kForce, "N")
      .Add("scrub_moment", w.scrub_moment, D::kTorque, "N m")
      .Add("jacking_moment", w.jacking_moment, D::kTorque, "N m")
      .Add("total_moment", w.total_moment, D::kTorque, "N m")
      .Add("track_rod_force", w.track_rod_force, D::kForce, "N");
}

void AddHpas(Context& c, const steering::HpasParameters& h, Object& j) {
  const double k = TorquePerForce(c);
  if (c.explain) c.explain->Section("Hydraulic power assistance at parking (book section 2.4.4)");
  const auto parked = steering::SolveHpas(h, c.parking.steering_wheel_torque, k, c.explain);
  auto& hpas = j.Child("hpas");
  auto& boost = hpas.Rows("boost_curve");
  for (int i = 0; i <= 30; ++i) {
    const double t = 1.2 * h.full_torque * i / 30.0, p = steering::BoostPressure(h, t);
    boost.Row()
        .Add("valve_torque", t, D::kTorque, "N m")
        .Add("pressure", p, D::kPressure, "bar")
        .Add("assist_force", p * h.piston_area, D::kForce, "N");
  }
  hpas.Add("parking_driver_torque", parked.driver_torque, D::kTorque, "N m")
      .Add("parking_pressure", parked.pressure, D::kPressure, "bar", 3)
      .Add("parking_assist_force", parked.assist_force, D::kForce, "N");
  c.report.curves.push_back({"hpas-boost", "HPAS valve boost characteristic", "mechanism.hpas.boost_curve",
                             "valve_torque", {"pressure"}, "pressure (bar)", {}, {}});
  c.report.AddHeadline("Parking torque with HPAS",
                       {"mechanism.hpas.parking_driver_torque", "mechanism.hpas.parking_pressure"}, "{0} ({1})");
}

void AddEpas(Context& c, const steering::EpasParameters& e, const steering::RatioResult& ratios, Object& j) {
  const double k = TorquePerForce(c);
  if (c.explain) c.explain->Section("Electric power assistance at parking (book sections 2.4.5 and 2.7)");
  const auto parked = steering::SolveEpas(e, c.parking.steering_wheel_torque, k, 0.0, c.explain);
  const auto motor =
      steering::SizeEpasMotor(e, parked.assist_torque, ratios.turns_lock_to_lock, c.parking.input_force,
                              ratios.input_travel_lock_to_lock, c.explain);
  // The assist map at these speeds (km/h), one field per speed: assist_<v>kmh_Nm.
  const std::vector<double> speeds = {0.0, 30.0, 60.0, 90.0, 120.0};
  const double kmh = units::ToSiFactor("km/h", D::kSpeed);
  auto& epas = j.Child("epas");
  auto& map = epas.Rows("assist_map");
  std::vector<report::Column> columns{{"driver_torque", "driver torque N m"}};
  std::vector<std::string> y;
  for (double v : speeds) {
    const std::string stem = "assist_" + text::FormatNumber(v) + "kmh";
    columns.push_back({stem, text::FormatNumber(v) + " km/h"});
    y.push_back(stem);
  }
  for (int i = 0; i <= 16; ++i) {
    const double td = 0.5 * i;
    auto& row = map.Row().Add("driver_torque", td, D::kTorque, "N m");
    for (std::size_t s = 0; s < speeds.size(); ++s)
      row.Add(y[s], steering::AssistTorque(e, td, speeds[s] * kmh), D::kTorque, "N m", 3);
  }
  epas.Add("parking_driver_torque", parked.driver_torque, D::kTorque, "N m")
      .Add("parking_assist_torque", parked.assist_torque, D::kTorque, "N m", 3)
      .Add("motor_torque", motor.motor_torque, D::kTorque, "N m")
      .Add("motor_speed", motor.motor_speed, D::kAngularSpeed, "rpm")
      .Add("motor_mechanical_power", motor.mechanical_power, D::kPower, "W")
      .Add("motor_electrical_power", motor.electrical_power, D::kPower, "W", 3)
      .Add("motor_current", motor.current, D::kCurrent, "A", 3)
      .Add("rack_power", motor.rack_power, D::kPower, "W")
      .Add("lock_to_lock_time", e.lock_to_lock_time, D::kTime, "s")
      .Flag("within_map", motor.within_map);
  c.report.tables.push_back(
      {"EPAS assist map: assist torque N m at the column", "mechanism.epas.assist_map", columns, 2});
  c.report.curves.push_back({"epas-map", "EPAS assist torque against driver torque at several speeds",
                             "mechanism.epas.assist_map", "driver_torque", y, "assist torque (N m)", {}, {}});
  c.report.AddHeadline("Parking torque with EPAS",
                       {"mechanism.epas.parking_driver_torque", "mechanism.epas.parking_assist_torque",
                        "mechanism.epas.motor_electrical_power", "mechanism.epas.motor_current"},
                       "{0} (assist {1}, motor {2}, {3})");
  if (!motor.within_map) c.report.warnings.push_back("EPAS: parking needs more assist than the map's maximum");
}

void AddRack(Context& c, Object& j) {
  const auto f = steering::AnalyseRack(c.layout, c.explain);
  // Rack travel per pinion revolution: a length (per revolution).
  j.Add("pinion_pcd", f.pcd, D::kLength, "mm")
      .Add("rack_gain", f.rack_gain, D::kLength, "mm")
      .LegacyKey("rack_gain_mm_per_rev")
      .Number("revolutions_lock_to_lock", f.revolutions)
      .Add("torque_per_kN", f.torque_per_kN, D::kTorque, "N m")
      .Add("rack_travel_lock_to_lock", f.travel, D::kLength, "mm");
  report::Table t{"Rack and pinion (book section 2.4.2)", "", {}};
  t.entries = {{"pinion PCD", {"mechanism.pinion_pcd"}, ""},
               {"rack gain", {"mechanism.rack_gain"}, "per revolution"},
               {"rack travel lock to lock", {"mechanism.rack_travel_lock_to_lock"}, ""},
               {"pinion revolutions lock to lock", {"mechanism.revolutions_lock_to_lock"}, ""},
               {"torque per kN of rack force", {"mechanism.torque_per_kN"}, ""}};
  c.report.tables.push_back(std::move(t));
}

// The box and its replacement by a rack with the same travel (the book's worked example, section 2.7.3).
void AddBox(Context& c, const steering::RatioResult& ratios, Object& j) {
  const auto& p = c.layout.params;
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
  j.Number("box_ratio", p.box_ratio)
      .Add("pitman_arm_length", p.pitman_arm_length, D::kLength, "mm")
      .Add("pitman_half_sweep", in.pitman_half_sweep, D::kAngle, "deg")
      .Add("pitman_travel", b.travel, D::kLength, "mm");
  j.Child("box_to_rack")
      .Add("box_torque", in.box_torque, D::kTorque, "N m")
      .Number("box_efficiency", in.box_efficiency)
      .Number("box_turns", in.box_turns)
      .Number("rack_efficiency", in.rack_efficiency)
      .Integer("pinion_teeth", in.pinion_teeth)
      .Add("pinion_module", in.pinion_module, D::kLength, "mm")
      .Add("travel", b.travel, D::kLength, "mm")
      .Add("trial_pcd", b.pcd, D::kLength, "mm")
      .Number("trial_revolutions", b.revolutions, 3)
      .Add("trial_torque", b.torque, D::kTorque, "N m")
      .Number("trial_torque_change_pct", b.torque_change_pct, 3)
      .Number("turns_for_equal_torque", b.turns_for_equal_torque, 3)
      .Add("pcd_for_equal_torque", b.pcd_for_equal_torque, D::kLength, "mm")
      .Add("module_exact", b.module_exact, D::kLength, "mm", 3)
      .Add("module_standard", b.module_standard, D::kLength, "mm")
      .Number("revolutions_standard", b.revolutions_standard, 3)
      .Add("torque_standard", b.torque_standard, D::kTorque, "N m")
      .Number("torque_change_standard_pct", b.torque_change_standard_pct, 3);
  const std::string m = "mechanism.", r = "mechanism.box_to_rack.";
  report::Table t{"Steering box (book section 2.4.3) and its replacement by a rack (book section 2.7.3)", "", {}};
  t.entries = {
      {"box ratio", {m + "box_ratio"}, ""},
      {"Pitman arm, swing either side", {m + "pitman_arm_length", m + "pitman_half_sweep"}, ""},
      {"Pitman travel lock to lock", {m + "pitman_travel"}, ""},
      {"box torque at parking", {r + "box_torque"}, ""},
      {"trial pinion",
       {r + "pinion_teeth", r + "pinion_module", r + "trial_pcd", r + "trial_revolutions", r + "trial_torque",
        r + "trial_torque_change_pct"},
       "{0} x {1}: PCD {2}, {3} rev, {4} ({5} %)"},
      {"turns for equal torque",
       {r + "turns_for_equal_torque", r + "pcd_for_equal_torque", r + "module_exact"},
       "{0} rev: PCD {1}, module {2}"},
      {"standard module",
       {r + "module_standard", r + "revolutions_standard", r + "torque_standard", r + "torque_change_standard_pct"},
       "{0}: {1} rev, {2} ({3} %)"}};
  c.report.tables.push_back(std::move(t));
}

void AddSteerByWire(Context& c, const steering::SteerByWireParameters& sbw, Object& j) {
  const auto& l = c.layout;
  const steering::LinkageState lock = l.linkage.AtInput(l.lock_input);
  std::optional<double> understeer;
  if (c.bicycle) understeer = steering::UndersteerGradient(*c.bicycle);
  const double top = 160.0 * units::ToSiFactor("km/h", D::kSpeed);
  const auto s = steering::SteerByWireSchedule(sbw, 0.5 * (lock.steer_left + lock.steer_right), top, 17,
                                               understeer, l.wheelbase);
  auto& rows = j.Rows("steer_by_wire");
  for (const auto& q : s)
    rows.Row()
        .Add("speed", q.speed, D::kSpeed, "km/h")
        .Number("ratio", q.ratio)
        .Number("turns_lock_to_lock", q.turns_lock_to_lock)
        .Add("yaw_gain_per_sw", q.yaw_gain_per_steering_wheel, D::kInverseTime, "1/s")
        .LegacyKey("yaw_gain_per_sw_1_s");
  c.report.curves.push_back({"sbw", "Steer-by-wire ratio against speed", "mechanism.steer_by_wire", "speed",
                             {"ratio"}, "ratio", {}, {}});
}

}  // namespace

void AddMechanism(Context& c) {
  const auto& p = c.layout.params;
  const auto ratios = steering::AnalyseRatios(c.layout, 2);
  auto& j = c.report.data.Child("mechanism");
  j.Text("type", steering::GearTypeName(p.type)).Text("assist", steering::AssistTypeName(p.assist));
  if (p.type == steering::GearType::kRackAndPinion)
    AddRack(c, j);
  else
    AddBox(c, ratios, j);
  if (p.assist == steering::AssistType::kHpas && p.hpas) AddHpas(c, *p.hpas, j);
  if (p.assist == steering::AssistType::kEpas && p.epas) AddEpas(c, *p.epas, ratios, j);
  if (p.steer_by_wire) AddSteerByWire(c, *p.steer_by_wire, j);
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
  auto r = steering::AnalyseStaticSteering(l, so, c.explain);
  if (r.scrub_friction_source == "option") r.scrub_friction_source = "--scrub-friction";
  auto& s = rep.data.Child("static_steering");
  s.Text("turn", r.right_turn ? "right" : "left")
      .Add("contact_patch_diameter", r.contact_patch_diameter, D::kLength, "mm")
      .Text("contact_patch_source", r.contact_patch_source == "option" ? "--contact-patch-diameter"
                                                                        : r.contact_patch_source)
      .Add("effective_radius", r.effective_radius, D::kLength, "mm", 3)
      .Number("d_over_a", r.d_over_a, 3)
      .Number("scrub_friction", r.scrub_friction, 3)
      .Text("scrub_friction_source", r.scrub_friction_source);
  AddWheel(s.Child("left"), r.left);
  AddWheel(s.Child("right"), r.right);
  s.Add("track_rod_force", r.input_force, D::kForce, "N")
      .Add("steering_box_moment", r.steering_box_moment, D::kTorque, "N m")
      .Add("steering_wheel_torque", r.steering_wheel_torque, D::kTorque, "N m")
      .Add("rim_force", r.rim_force, D::kForce, "N")
      .Add("kerb_force", c.options.kerb_force, D::kForce, "N")
      .Add("kerb_moment", r.kerb_moment, D::kTorque, "N m")
      .Add("kerb_feedback_torque", r.kerb_feedback_torque, D::kTorque, "N m")
      .Add("rack_power", r.rack_power, D::kPower, "W")
      .Add("lock_to_lock_time", so.lock_to_lock_time, D::kTime, "s");
  // The two headline results at the top level too, where scripts of the first release read them.
  rep.data.Add("track_rod_force", r.input_force, D::kForce, "N")
      .Add("steering_wheel_torque", r.steering_wheel_torque, D::kTorque, "N m");
  const report::Quantity h{r.effective_radius, D::kLength, "mm", 3};
  rep.tables.push_back({"Steering a stationary vehicle (book section 2.7): h = " + h.Text() +
                            ", d/a = " + text::FormatNumber(r.d_over_a, 3) + ", mu_e = " +
                            text::FormatNumber(r.scrub_friction, 3) + " (" + r.scrub_friction_source + ")",
                        "static_steering",
                        {{"@key", "wheel"},
                         {"steer_angle", "steer deg"},
                         {"load", "W N"},
                         {"scrub_moment", "M_S N m"},
                         {"jacking_moment", "M_J N m"},
                         {"total_moment", "M_T N m"},
                         {"track_rod_force", "rod force N"}}});
  rep.AddHeadline("Static steering-wheel torque",
                  {"static_steering.steering_wheel_torque", "static_steering.rim_force",
                   "static_steering.track_rod_force"},
                  "{0} (rim force {1}, rack force {2})");
}

void AddMoving(Context& c) {
  const auto& l = c.layout;
  auto& rep = c.report;
  steering::MovingOptions o;
  o.speed = c.options.speed;
  o.points = std::min(c.options.points, 41);
  const auto r = steering::AnalyseMovingSteering(l, o, c.explain);
  const auto& p = l.params;
  // The driver's share with the assist at this speed (EPAS speed factor, HPAS valve); the manual torque without.
  auto assisted = [&](const steering::MovingPoint& q) {
    const double k = 1.0 / steering::SteeringWheelRate(l, q.input) / p.efficiency_forward;
    const double t = std::abs(q.steering_wheel_torque);
    double d = t;
    if (p.assist == steering::AssistType::kEpas && p.epas) d = steering::SolveEpas(*p.epas, t, k, r.speed).driver_torque;
    if (p.assist == steering::AssistType::kHpas && p.hpas) d = steering::SolveHpas(*p.hpas, t, k).driver_torque;
    return std::copysign(d, q.steering_wheel_torque);
  };
  auto& j = rep.data.Child("moving");
  j.Add("speed", r.speed, D::kSpeed, "km/h")
      .Text("trail_model", r.trail_model)
      .Add("torque_gradient", r.torque_gradient / kStandardGravity, D::kTorquePerAcceleration, "N m/g")
      .Add("front_saturation", r.front_saturation, D::kAcceleration, "g");
  auto& curve = j.Rows("curve");
  for (const auto& q : r.curve) {
    const auto& a = q.moments_left;
    const auto& b = q.moments_right;
    curve.Row()
        .Add("ay", q.lateral_acceleration, D::kAcceleration, "g", 3)
        .Add("radius", q.radius, D::kLength, "m")
        .Add("steer", q.steer, D::kAngle, "deg", 3)
        .Add("steering_wheel", q.steering_wheel, D::kAngle, "deg")
        .Add("moment_lateral", a.lateral + b.lateral, D::kTorque, "N m")
        .Add("moment_kpi_lift", a.kpi_lift + b.kpi_lift, D::kTorque, "N m", 3)
        .Add("moment_castor_load", a.castor_load + b.castor_load, D::kTorque, "N m", 3)
        .Add("moment_longitudinal", a.longitudinal + b.longitudinal, D::kTorque, "N m")
        .Add("rack_force", q.input_force, D::kForce, "N")
        .Add("steering_wheel_torque", q.steering_wheel_torque, D::kTorque, "N m", 3)
        .Add("driver_torque_assisted", assisted(q), D::kTorque, "N m", 3)
        .Add("pneumatic_trail_right", q.right.pneumatic_trail, D::kLength, "mm")
        .Add("slip_angle", q.slip_angle, D::kAngle, "deg");
  }
  rep.AddHeadline("Steering-torque gradient on centre", {"moving.torque_gradient", "moving.speed"}, "{0} at {1}");
  rep.tables.push_back({"Steering a moving vehicle at " + report::Quantity{r.speed, D::kSpeed, "km/h", 4}.Text() +
                            " (book section 2.8; trail: " + r.trail_model + ")",
                        "moving.curve",
                        {{"ay", "a_y g"},
                         {"steer", "steer deg"},
                         {"moment_lateral", "lateral N m"},
                         {"moment_kpi_lift", "KPI lift N m"},
                         {"moment_castor_load", "castor load N m"},
                         {"steering_wheel_torque", "wheel torque N m"},
                         {"driver_torque_assisted", "assisted N m"}},
                        std::max<std::size_t>(1, r.curve.size() / 6)});
  rep.curves.push_back({"moving", "Steering-wheel torque against lateral acceleration (steady left turn)",
                        "moving.curve", "ay", {"steering_wheel_torque", "driver_torque_assisted"}, "torque (N m)",
                        {"ay", "steer", "steering_wheel", "moment_lateral", "moment_kpi_lift", "moment_castor_load",
                         "moment_longitudinal", "rack_force", "steering_wheel_torque", "driver_torque_assisted",
                         "pneumatic_trail_right"},
                        {"ay_g", "steer_deg", "steering_wheel_deg", "lateral_Nm", "kpi_lift_Nm", "castor_load_Nm",
                         "longitudinal_Nm", "rack_force_N", "steering_wheel_torque_Nm", "driver_torque_assisted_Nm",
                         "trail_right_mm"}});
}

}  // namespace chassis::cli::steering_report
