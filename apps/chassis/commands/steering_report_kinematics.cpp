// chassis steering: ratios and regulations, Ackermann geometry, steering-axis geometry (book
// sections 2.2, 2.3, 2.6).

#include <nlohmann/json.hpp>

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
nlohmann::json Optional(const std::optional<double>& v, double scale = 1.0) {
  return v ? nlohmann::json(*v * scale) : nlohmann::json(nullptr);
}
std::string Pass(bool ok) { return ok ? "pass" : "FAIL"; }
}  // namespace

void AddRatios(Context& c) {
  const auto& l = c.layout;
  auto& rep = c.report;
  const auto r = steering::AnalyseRatios(l, c.options.points, c.explain);
  AddSummary(rep, "Overall ratio (on centre)", r.overall_ratio, "");
  AddSummary(rep, "Turns lock to lock", r.turns_lock_to_lock, "");
  if (l.params.type == steering::GearType::kRackAndPinion)
    AddSummary(rep, "Rack gain", r.rack_gain * 1000.0, "mm/rev");
  auto& j = rep.json;
  j["overall_ratio"] = r.overall_ratio;
  j["turns_lock_to_lock"] = r.turns_lock_to_lock;
  j["ratios"] = {{"overall_ratio", r.overall_ratio},
                 {"mean_ratio_to_lock", r.mean_ratio_to_lock},
                 {"steering_wheel_at_lock_deg", Deg(r.steering_wheel_at_lock)},
                 {"turns_lock_to_lock", r.turns_lock_to_lock},
                 {"rack_gain_mm_per_rev", l.params.type == steering::GearType::kRackAndPinion
                                              ? nlohmann::json(r.rack_gain * 1000.0)
                                              : nlohmann::json(nullptr)},
                 {"pinion_pcd_mm", Optional(r.pinion_pcd, 1000.0)},
                 {"travel_lock_to_lock_mm", r.input_travel_lock_to_lock * 1000.0},
                 {"pitman_sweep_deg", Optional(r.pitman_sweep, 57.29577951308232)},
                 {"rim_force_per_torque_N_per_Nm", r.rim_force_per_torque}};
  Curve curve{"ratio",
              "Overall ratio against steering-wheel angle",
              {"steering_wheel_deg", "inner_deg", "outer_deg", "local_ratio"},
              {},
              0,
              {3},
              "ratio"};
  for (const auto& q : r.curve)
    curve.rows.push_back({Deg(q.steering_wheel), Deg(q.inner), Deg(q.outer), q.local_ratio});
  rep.curves.push_back(std::move(curve));

  // Regulations: R79 efforts from the 10 km/h turn, the turning circle where a limit applies.
  const auto g = steering::CheckSteeringRegulations(l, c.parking.steering_wheel_torque, c.explain);
  TextTable t{"Steering requirements (UN R79 effort, category " + g.limits.category + ")",
              {"case", "radius m", "rim force N", "limit N", "result"},
              {}};
  t.rows.push_back({"intact (assisted), 10 km/h", Cell(g.limits.intact_radius), Cell(g.intact_rim_force, 3),
                    Cell(g.limits.intact_effort), Pass(g.intact_ok)});
  t.rows.push_back({"assistance failed, 10 km/h", Cell(g.limits.failed_radius), Cell(g.failed_rim_force, 3),
                    Cell(g.limits.failed_effort), Pass(g.failed_ok)});
  t.rows.push_back(
      {"parking at full lock (unassisted, informative)", "-", Cell(g.parking_rim_force, 3), "-", "-"});
  if (g.limits.max_outer_turning_radius)
    t.rows.push_back({"outer turning radius (EU 1230/2012)", Cell(g.outer_turning_radius, 3), "-",
                      Cell(*g.limits.max_outer_turning_radius) + " m", Pass(*g.turning_circle_ok)});
  rep.tables.push_back(std::move(t));
  if (!g.reaches_intact_radius)
    rep.warnings.push_back(
        "the lock cannot reach the R79 test radius of 12 m; the intact test runs at full lock");
  j["regulation"] = {{"standard", "UN R79 (steering effort), EU 1230/2012 (turning circle)"},
                     {"vehicle_category", g.limits.category},
                     {"intact_rim_force_N", g.intact_rim_force},
                     {"intact_limit_N", g.limits.intact_effort},
                     {"intact_radius_m", g.limits.intact_radius},
                     {"intact_ok", g.intact_ok},
                     {"failed_rim_force_N", g.failed_rim_force},
                     {"failed_limit_N", g.limits.failed_effort},
                     {"failed_radius_m", g.limits.failed_radius},
                     {"failed_ok", g.failed_ok},
                     {"reaches_intact_radius", g.reaches_intact_radius},
                     {"parking_rim_force_N", g.parking_rim_force},
                     {"outer_turning_radius_m", g.outer_turning_radius},
                     {"max_outer_turning_radius_m", Optional(g.limits.max_outer_turning_radius)},
                     {"turning_circle_ok",
                      g.turning_circle_ok ? nlohmann::json(*g.turning_circle_ok) : nlohmann::json(nullptr)}};
}

void AddAckermann(Context& c) {
  const auto& l = c.layout;
  auto& rep = c.report;
  steering::AckermannOptions o;
  o.points = c.options.points;
  o.optimise_range = c.options.optimise_range;
  const auto r = steering::AnalyseAckermann(l, o, c.explain);
  AddSummary(rep, "Turning circle, kerb to kerb", r.turning_circle.kerb_to_kerb, "m");
  if (r.turning_circle.wall_to_wall)
    AddSummary(rep, "Turning circle, wall to wall", *r.turning_circle.wall_to_wall, "m");
  AddSummary(rep, "Ackermann at lock", r.ackermann_pct, "%", 3);
  rep.summary.back().second += " (outer " + Cell(Deg(r.lock_outer_actual)) + " deg, ideal " +
                               Cell(Deg(r.lock_outer_ideal)) + " deg, inner " + Cell(Deg(r.lock_inner)) +
                               " deg)";
  if (r.optimum)
    rep.summary.emplace_back("Arm angle of least error",
                             Cell(Deg(r.optimum->arm_angle)) + " deg (RMS error " +
                                 Cell(Deg(r.optimum->rms_error), 3) + " deg, now " +
                                 Cell(Deg(r.optimum->current_rms_error), 3) + " deg at " +
                                 Cell(Deg(l.params.steering_arm_angle)) + " deg)");
  auto& j = rep.json;
  j["turning_circle_kerb_m"] = r.turning_circle.kerb_to_kerb;
  j["turning_circle_wall_m"] = Optional(r.turning_circle.wall_to_wall);
  j["ackermann_pct"] = r.ackermann_pct;
  nlohmann::json curve = nlohmann::json::array();
  Curve csv{
      "ackermann",
      "Ackermann error over the lock range (inner wheel from straight ahead to lock)",
      {"inner_deg", "outer_ideal_deg", "outer_actual_deg", "error_deg", "steering_wheel_deg", "travel_mm"},
      {},
      0,
      {1, 2},
      "outer angle (deg)"};
  for (const auto& p : r.curve) {
    curve.push_back({{"inner_deg", Deg(p.inner)},
                     {"outer_ideal_deg", Deg(p.outer_ideal)},
                     {"outer_actual_deg", Deg(p.outer_actual)},
                     {"error_deg", Deg(p.error)}});
    csv.rows.push_back({Deg(p.inner), Deg(p.outer_ideal), Deg(p.outer_actual), Deg(p.error),
                        Deg(p.steering_wheel), p.input * 1000.0});
  }
  j["ackermann_curve"] = curve;
  j["ackermann"] = {
      {"linkage", l.linkage.kind() == steering::LinkageKind::kFourBar ? "four-bar" : "six-bar"},
      {"kingpin_track_m", l.kingpin_track},
      {"track_rod_length_mm", r.track_rod_length * 1000.0},
      {"lock_inner_deg", Deg(r.lock_inner)},
      {"lock_outer_actual_deg", Deg(r.lock_outer_actual)},
      {"lock_outer_ideal_deg", Deg(r.lock_outer_ideal)},
      {"ackermann_pct", r.ackermann_pct},
      {"max_abs_error_deg", Deg(r.max_abs_error)},
      {"rms_error_deg", Deg(r.rms_error)},
      {"dead_centre_inner_deg", Deg(r.max_inner_reach)},
      {"min_transmission_angle_deg", Deg(r.min_transmission_angle)},
      {"turning_circle_kerb_m", r.turning_circle.kerb_to_kerb},
      {"turning_circle_kerb_ideal_m", r.turning_circle_ideal.kerb_to_kerb},
      {"turning_circle_wall_m", Optional(r.turning_circle.wall_to_wall)},
      {"optimum_arm_angle_deg",
       r.optimum ? nlohmann::json(Deg(r.optimum->arm_angle)) : nlohmann::json(nullptr)},
      {"optimum_rms_error_deg",
       r.optimum ? nlohmann::json(Deg(r.optimum->rms_error)) : nlohmann::json(nullptr)},
      {"current_rms_error_deg",
       r.optimum ? nlohmann::json(Deg(r.optimum->current_rms_error)) : nlohmann::json(nullptr)},
      {"optimise_range_deg", r.optimum ? nlohmann::json(Deg(r.optimum->range)) : nlohmann::json(nullptr)}};
  TextTable t{"Ackermann error (" +
                  std::string(l.linkage.kind() == steering::LinkageKind::kFourBar ? "four-bar" : "six-bar") +
                  " linkage)",
              {"inner deg", "outer ideal deg", "outer actual deg", "error deg", "steering wheel deg"},
              {}};
  const std::size_t step = std::max<std::size_t>(1, r.curve.size() / 8);
  for (std::size_t i = 0; i < r.curve.size(); i += step) {
    const auto& p = r.curve[i];
    t.rows.push_back({Cell(Deg(p.inner)), Cell(Deg(p.outer_ideal)), Cell(Deg(p.outer_actual)),
                      Cell(Deg(p.error), 3), Cell(Deg(p.steering_wheel))});
  }
  rep.tables.push_back(std::move(t));
  rep.curves.push_back(std::move(csv));
  if (Deg(r.min_transmission_angle) < 20.0)
    rep.warnings.push_back("the steering linkage's transmission angle falls to " +
                           Cell(Deg(r.min_transmission_angle), 3) +
                           " deg within the lock: close to a dead centre, the rod forces grow large");
}

void AddGeometry(Context& c) {
  const auto& l = c.layout;
  auto& rep = c.report;
  steering::GeometryOptions o;
  o.friction_torque = c.options.column_friction;
  o.points = std::min(c.options.points, 41);
  const auto g = steering::AnalyseGeometry(l, o, c.explain);
  TextTable t{"Steering-axis geometry (book section 2.6)", {"quantity", "value"}, {}};
  t.rows = {{"kingpin inclination", Cell(Deg(g.kingpin_inclination)) + " deg"},
            {"castor", Cell(Deg(g.castor)) + " deg"},
            {"kingpin offset at ground (scrub radius)", Cell(g.kingpin_offset * 1000.0) + " mm"},
            {"castor trail", Cell(g.castor_trail * 1000.0) + " mm"},
            {"kingpin offset at the hub", Cell(g.hub_offset * 1000.0) + " mm"},
            {"disturbing-force lever arm r_a", Cell(g.hub_lever * 1000.0) + " mm"},
            {"castor offset at the hub", Cell(g.castor_offset_at_hub * 1000.0) + " mm"}};
  if (g.return_dead_band)
    t.rows.push_back({"return dead band (inner angle)", "below " + Cell(Deg(*g.return_dead_band)) + " deg"});
  if (g.torque_steer)
    t.rows.push_back({"torque steer at full throttle (1st gear)",
                      Cell(g.torque_steer->steering_wheel_torque, 3) + " N m"});
  rep.tables.push_back(std::move(t));
  Curve curve{"returnability",
              "Centring torque after a slow turn (10 km/h) against the inner angle",
              {"inner_deg", "centring_moment_Nm", "return_torque_Nm"},
              {},
              0,
              {2},
              "torque (N m)"};
  nlohmann::json jr = nlohmann::json::array();
  for (const auto& q : g.returning) {
    curve.rows.push_back({Deg(q.inner), q.centring_moment, q.return_torque});
    jr.push_back({{"inner_deg", Deg(q.inner)},
                  {"centring_moment_Nm", q.centring_moment},
                  {"return_torque_Nm", q.return_torque}});
  }
  rep.curves.push_back(std::move(curve));
  nlohmann::json ts = nullptr;
  if (g.torque_steer)
    ts = {{"drive_torque_per_wheel_Nm", g.torque_steer->drive_torque_per_wheel},
          {"shaft_angle_left_deg", Deg(g.torque_steer->shaft_angle_left)},
          {"shaft_angle_right_deg", Deg(g.torque_steer->shaft_angle_right)},
          {"moment_left_Nm", g.torque_steer->moment_left},
          {"moment_right_Nm", g.torque_steer->moment_right},
          {"steering_wheel_torque_Nm", g.torque_steer->steering_wheel_torque}};
  rep.json["geometry"] = {{"kingpin_inclination_deg", Deg(g.kingpin_inclination)},
                          {"castor_deg", Deg(g.castor)},
                          {"kingpin_offset_mm", g.kingpin_offset * 1000.0},
                          {"castor_trail_mm", g.castor_trail * 1000.0},
                          {"hub_offset_mm", g.hub_offset * 1000.0},
                          {"hub_lever_mm", g.hub_lever * 1000.0},
                          {"castor_offset_at_hub_mm", g.castor_offset_at_hub * 1000.0},
                          {"column_friction_Nm", c.options.column_friction},
                          {"return_dead_band_deg", Optional(g.return_dead_band, 57.29577951308232)},
                          {"returnability", jr},
                          {"torque_steer", ts}};
}

}  // namespace chassis::cli::steering_report
