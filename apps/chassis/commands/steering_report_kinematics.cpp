// chassis steering: ratios and regulations, Ackermann geometry, steering-axis geometry (book
// sections 2.2, 2.3, 2.6).

#include "chassis/steering/ackermann_analysis.hpp"
#include "chassis/steering/kingpin_geometry.hpp"
#include "chassis/steering/regulation.hpp"
#include "chassis/steering/steering_ratio.hpp"
#include "steering_report.hpp"

namespace chassis::cli::steering_report {

const std::vector<std::string>& SectionNames() {
  static const std::vector<std::string> names = {"ratios", "ackermann", "mechanism", "errors", "geometry",
                                                 "static", "moving",    "4ws",       "active"};
  return names;
}

namespace {

using D = units::Dimension;

std::string Pass(bool ok) { return ok ? "pass" : "FAIL"; }

// One case of the R79 effort test: its turn radius, the rim force it needs and the limit.
void AddEffortCase(report::Array& rows, const std::string& what, std::optional<double> radius, double force,
                   std::optional<double> limit, const std::string& result) {
  rows.Row()
      .Text("case", what)
      .Add("radius", radius, D::kLength, "m")
      .Add("rim_force", force, D::kForce, "N", 3)
      .Add("limit", limit, D::kForce, "N")
      .Text("result", result);
}

}  // namespace

void AddRatios(Context& c) {
  const auto& l = c.layout;
  auto& rep = c.report;
  auto& j = rep.data;
  const auto r = steering::AnalyseRatios(l, c.options.points, c.explain);
  const bool rack = l.params.type == steering::GearType::kRackAndPinion;
  j.Number("overall_ratio", r.overall_ratio).Number("turns_lock_to_lock", r.turns_lock_to_lock);
  auto& ratios = j.Child("ratios");
  ratios.Number("overall_ratio", r.overall_ratio)
      .Number("mean_ratio_to_lock", r.mean_ratio_to_lock)
      .Add("steering_wheel_at_lock", r.steering_wheel_at_lock, D::kAngle, "deg")
      .Number("turns_lock_to_lock", r.turns_lock_to_lock)
      // Rack travel per pinion revolution: a length (per revolution).
      .Add("rack_gain", rack ? std::optional(r.rack_gain) : std::nullopt, D::kLength, "mm")
      .LegacyKey("rack_gain_mm_per_rev")
      .Add("pinion_pcd", r.pinion_pcd, D::kLength, "mm")
      .Add("travel_lock_to_lock", r.input_travel_lock_to_lock, D::kLength, "mm")
      .Add("pitman_sweep", r.pitman_sweep, D::kAngle, "deg")
      .Number("rim_force_per_torque_N_per_Nm", r.rim_force_per_torque);
  auto& curve = ratios.Rows("curve");
  for (const auto& q : r.curve)
    curve.Row()
        .Add("steering_wheel", q.steering_wheel, D::kAngle, "deg")
        .Add("inner", q.inner, D::kAngle, "deg")
        .Add("outer", q.outer, D::kAngle, "deg")
        .Number("local_ratio", q.local_ratio);
  rep.curves.push_back({"ratio", "Overall ratio against steering-wheel angle", "ratios.curve", "steering_wheel",
                        {"local_ratio"}, "ratio", {}, {}});
  rep.AddHeadline("Overall ratio (on centre)", {"overall_ratio"})
      .AddHeadline("Turns lock to lock", {"turns_lock_to_lock"});
  if (rack) rep.AddHeadline("Rack gain", {"ratios.rack_gain"}, "per revolution");

  // Regulations: R79 efforts from the 10 km/h turn, the turning circle where a limit applies.
  const auto g = steering::CheckSteeringRegulations(l, c.parking.steering_wheel_torque, c.explain);
  auto& reg = j.Child("regulation");
  reg.Text("standard", "UN R79 (steering effort), EU 1230/2012 (turning circle)")
      .Text("vehicle_category", g.limits.category)
      .Add("intact_rim_force", g.intact_rim_force, D::kForce, "N", 3)
      .Add("intact_limit", g.limits.intact_effort, D::kForce, "N")
      .Add("intact_radius", g.limits.intact_radius, D::kLength, "m")
      .Flag("intact_ok", g.intact_ok)
      .Add("failed_rim_force", g.failed_rim_force, D::kForce, "N", 3)
      .Add("failed_limit", g.limits.failed_effort, D::kForce, "N")
      .Add("failed_radius", g.limits.failed_radius, D::kLength, "m")
      .Flag("failed_ok", g.failed_ok)
      .Flag("reaches_intact_radius", g.reaches_intact_radius)
      .Add("parking_rim_force", g.parking_rim_force, D::kForce, "N", 3)
      .Add("outer_turning_radius", g.outer_turning_radius, D::kLength, "m", 3)
      .Add("max_outer_turning_radius", g.limits.max_outer_turning_radius, D::kLength, "m");
  if (g.turning_circle_ok)
    reg.Flag("turning_circle_ok", *g.turning_circle_ok);
  else
    reg.Null("turning_circle_ok");
  auto& cases = reg.Rows("effort_cases");
  AddEffortCase(cases, "intact (assisted), 10 km/h", g.limits.intact_radius, g.intact_rim_force,
                g.limits.intact_effort, Pass(g.intact_ok));
  AddEffortCase(cases, "assistance failed, 10 km/h", g.limits.failed_radius, g.failed_rim_force,
                g.limits.failed_effort, Pass(g.failed_ok));
  AddEffortCase(cases, "parking at full lock (unassisted, informative)", std::nullopt, g.parking_rim_force,
                std::nullopt, "-");
  rep.tables.push_back({"Steering requirements (UN R79 effort, category " + g.limits.category + ")",
                        "regulation.effort_cases",
                        {{"case", "case"},
                         {"radius", "radius m"},
                         {"rim_force", "rim force N"},
                         {"limit", "limit N"},
                         {"result", "result"}}});
  if (g.limits.max_outer_turning_radius)
    rep.AddHeadline("Outer turning radius (EU 1230/2012)",
                    {"regulation.outer_turning_radius", "regulation.max_outer_turning_radius"},
                    "{0} (limit {1}: " + Pass(*g.turning_circle_ok) + ")");
  if (!g.reaches_intact_radius)
    rep.warnings.push_back(
        "the lock cannot reach the R79 test radius of 12 m; the intact test runs at full lock");
}

void AddAckermann(Context& c) {
  const auto& l = c.layout;
  auto& rep = c.report;
  auto& j = rep.data;
  steering::AckermannOptions o;
  o.points = c.options.points;
  o.optimise_range = c.options.optimise_range;
  const auto r = steering::AnalyseAckermann(l, o, c.explain);
  const std::string linkage = l.linkage.kind() == steering::LinkageKind::kFourBar ? "four-bar" : "six-bar";
  j.Add("turning_circle_kerb", r.turning_circle.kerb_to_kerb, D::kLength, "m")
      .Add("turning_circle_wall", r.turning_circle.wall_to_wall, D::kLength, "m")
      .Number("ackermann_pct", r.ackermann_pct, 3);
  auto& curve = j.Rows("ackermann_curve");
  for (const auto& p : r.curve)
    curve.Row()
        .Add("inner", p.inner, D::kAngle, "deg")
        .Add("outer_ideal", p.outer_ideal, D::kAngle, "deg")
        .Add("outer_actual", p.outer_actual, D::kAngle, "deg")
        .Add("error", p.error, D::kAngle, "deg", 3)
        .Add("steering_wheel", p.steering_wheel, D::kAngle, "deg")
        .Add("travel", p.input, D::kLength, "mm");
  auto opt = [&](double v) { return r.optimum ? std::optional(v) : std::nullopt; };
  const steering::ArmAngleOptimum none{};
  const auto& best = r.optimum ? *r.optimum : none;
  j.Child("ackermann")
      .Text("linkage", linkage)
      .Add("kingpin_track", l.kingpin_track, D::kLength, "m")
      .Add("track_rod_length", r.track_rod_length, D::kLength, "mm")
      .Add("lock_inner", r.lock_inner, D::kAngle, "deg")
      .Add("lock_outer_actual", r.lock_outer_actual, D::kAngle, "deg")
      .Add("lock_outer_ideal", r.lock_outer_ideal, D::kAngle, "deg")
      .Number("ackermann_pct", r.ackermann_pct, 3)
      .Add("max_abs_error", r.max_abs_error, D::kAngle, "deg", 3)
      .Add("rms_error", r.rms_error, D::kAngle, "deg", 3)
      .Add("dead_centre_inner", r.max_inner_reach, D::kAngle, "deg")
      .Add("min_transmission_angle", r.min_transmission_angle, D::kAngle, "deg", 3)
      .Add("turning_circle_kerb", r.turning_circle.kerb_to_kerb, D::kLength, "m")
      .Add("turning_circle_kerb_ideal", r.turning_circle_ideal.kerb_to_kerb, D::kLength, "m")
      .Add("turning_circle_wall", r.turning_circle.wall_to_wall, D::kLength, "m")
      .Add("optimum_arm_angle", opt(best.arm_angle), D::kAngle, "deg")
      .Add("optimum_rms_error", opt(best.rms_error), D::kAngle, "deg", 3)
      .Add("current_rms_error", opt(best.current_rms_error), D::kAngle, "deg", 3)
      .Add("optimise_range", opt(best.range), D::kAngle, "deg")
      .Add("steering_arm_angle", l.params.steering_arm_angle, D::kAngle, "deg");
  rep.AddHeadline("Turning circle, kerb to kerb", {"turning_circle_kerb"});
  if (r.turning_circle.wall_to_wall) rep.AddHeadline("Turning circle, wall to wall", {"turning_circle_wall"});
  rep.AddHeadline("Ackermann at lock",
                  {"ackermann_pct", "ackermann.lock_outer_actual", "ackermann.lock_outer_ideal",
                   "ackermann.lock_inner"},
                  "{0} % (outer {1}, ideal {2}, inner {3})");
  if (r.optimum)
    rep.AddHeadline("Arm angle of least error",
                    {"ackermann.optimum_arm_angle", "ackermann.optimum_rms_error", "ackermann.current_rms_error",
                     "ackermann.steering_arm_angle"},
                    "{0} (RMS error {1}, now {2} at {3})");
  rep.tables.push_back({"Ackermann error (" + linkage + " linkage)",
                        "ackermann_curve",
                        {{"inner", "inner deg"},
                         {"outer_ideal", "outer ideal deg"},
                         {"outer_actual", "outer actual deg"},
                         {"error", "error deg"},
                         {"steering_wheel", "steering wheel deg"}},
                        std::max<std::size_t>(1, r.curve.size() / 8)});
  rep.curves.push_back({"ackermann", "Ackermann error over the lock range (inner wheel from straight ahead to lock)",
                        "ackermann_curve", "inner", {"outer_ideal", "outer_actual"}, "outer angle (deg)",
                        {"inner", "outer_ideal", "outer_actual", "error", "steering_wheel", "travel"}, {}});
  const report::Quantity transmission{r.min_transmission_angle, D::kAngle, "deg", 3};
  if (transmission.Display() < 20.0)
    rep.warnings.push_back("the steering linkage's transmission angle falls to " + transmission.Text() +
                           " within the lock: close to a dead centre, the rod forces grow large");
}

void AddGeometry(Context& c) {
  const auto& l = c.layout;
  auto& rep = c.report;
  steering::GeometryOptions o;
  o.friction_torque = c.options.column_friction;
  o.points = std::min(c.options.points, 41);
  const auto g = steering::AnalyseGeometry(l, o, c.explain);
  auto& j = rep.data.Child("geometry");
  j.Add("kingpin_inclination", g.kingpin_inclination, D::kAngle, "deg")
      .Add("castor", g.castor, D::kAngle, "deg")
      .Add("kingpin_offset", g.kingpin_offset, D::kLength, "mm")
      .Add("castor_trail", g.castor_trail, D::kLength, "mm")
      .Add("hub_offset", g.hub_offset, D::kLength, "mm")
      .Add("hub_lever", g.hub_lever, D::kLength, "mm")
      .Add("castor_offset_at_hub", g.castor_offset_at_hub, D::kLength, "mm")
      .Add("column_friction", c.options.column_friction, D::kTorque, "N m")
      .Add("return_dead_band", g.return_dead_band, D::kAngle, "deg");
  auto& returning = j.Rows("returnability");
  for (const auto& q : g.returning)
    returning.Row()
        .Add("inner", q.inner, D::kAngle, "deg")
        .Add("centring_moment", q.centring_moment, D::kTorque, "N m")
        .Add("return_torque", q.return_torque, D::kTorque, "N m");
  if (g.torque_steer)
    j.Child("torque_steer")
        .Add("drive_torque_per_wheel", g.torque_steer->drive_torque_per_wheel, D::kTorque, "N m")
        .Add("shaft_angle_left", g.torque_steer->shaft_angle_left, D::kAngle, "deg")
        .Add("shaft_angle_right", g.torque_steer->shaft_angle_right, D::kAngle, "deg")
        .Add("moment_left", g.torque_steer->moment_left, D::kTorque, "N m")
        .Add("moment_right", g.torque_steer->moment_right, D::kTorque, "N m")
        .Add("steering_wheel_torque", g.torque_steer->steering_wheel_torque, D::kTorque, "N m", 3);
  else
    j.Null("torque_steer");
  report::Table t{"Steering-axis geometry (book section 2.6)", "", {}};
  t.entries = {{"kingpin inclination", {"geometry.kingpin_inclination"}, ""},
               {"castor", {"geometry.castor"}, ""},
               {"kingpin offset at ground (scrub radius)", {"geometry.kingpin_offset"}, ""},
               {"castor trail", {"geometry.castor_trail"}, ""},
               {"kingpin offset at the hub", {"geometry.hub_offset"}, ""},
               {"disturbing-force lever arm r_a", {"geometry.hub_lever"}, ""},
               {"castor offset at the hub", {"geometry.castor_offset_at_hub"}, ""},
               {"return dead band (inner angle)", {"geometry.return_dead_band"}, "below {0}"}};
  if (g.torque_steer)
    t.entries.push_back(
        {"torque steer at full throttle (1st gear)", {"geometry.torque_steer.steering_wheel_torque"}, ""});
  rep.tables.push_back(std::move(t));
  rep.curves.push_back({"returnability", "Centring torque after a slow turn (10 km/h) against the inner angle",
                        "geometry.returnability", "inner", {"return_torque"}, "torque (N m)", {}, {}});
}

}  // namespace chassis::cli::steering_report
