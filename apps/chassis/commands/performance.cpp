// chassis performance car.toml: straight-line performance (book section 1.3).

#include <CLI/CLI.hpp>
#include <cmath>
#include <limits>

#include "chassis/core/constants.hpp"
#include "chassis/mechanics/performance.hpp"
#include "command_registry.hpp"
#include "common.hpp"
#include "towing_option.hpp"

namespace chassis::cli {
namespace {

using mechanics::PerformanceResult;
constexpr double kKmh = 3.6;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json Optional(const std::optional<double>& value, double scale = 1.0) {
  return value ? nlohmann::json(*value * scale) : nlohmann::json(nullptr);
}

Report BuildReport(const mechanics::Vehicle& v, const mechanics::PerformanceOptions& o, PerformanceResult r) {
  Report rep;
  rep.title = "Performance of " + v.name;
  const auto& ts = r.top_speed;
  AddSummary(rep, "Top speed", ts.speed * kKmh, "km/h");
  rep.summary.back().second += " in gear " + std::to_string(ts.gear) + (ts.redline_limited ? " (at the redline)" : "");
  nlohmann::json& j = rep.json;
  j["vehicle"] = v.name;
  j["grade_pct"] = std::tan(o.road.grade) * 100.0;
  j["headwind_kmh"] = o.road.headwind * kKmh;
  j["top_speed_kmh"] = ts.speed * kKmh;
  j["top_speed_gear"] = ts.gear;
  j["top_speed_redline_limited"] = ts.redline_limited;

  if (r.run) {
    const auto& run = *r.run;
    auto line = [&](const std::string& label, const mechanics::Milestone& m, bool with_speed) {
      if (!m.time) {
        rep.summary.emplace_back(label, "not reached");
        return;
      }
      AddSummary(rep, label, *m.time, "s");
      if (with_speed && m.speed) rep.summary.back().second += ", exit " + Cell(*m.speed * kKmh) + " km/h";
    };
    line("0-50 km/h", run.to_50_kmh, false);
    line("0-100 km/h", run.to_100_kmh, false);
    line("80-120 km/h", run.from_80_to_120_kmh, false);
    line("Standing 400 m", run.standing_400_m, true);
    line("Standing 1 km", run.standing_1_km, true);
    j["time_0_50_kmh_s"] = Optional(run.to_50_kmh.time);
    j["time_0_100_kmh_s"] = Optional(run.to_100_kmh.time);
    j["time_80_120_kmh_s"] = Optional(run.from_80_to_120_kmh.time);
    j["time_0_400m_s"] = Optional(run.standing_400_m.time);
    j["speed_400m_kmh"] = Optional(run.standing_400_m.speed, kKmh);
    j["time_0_1km_s"] = Optional(run.standing_1_km.time);
    j["speed_1km_kmh"] = Optional(run.standing_1_km.speed, kKmh);
    nlohmann::json shifts = nlohmann::json::array();
    for (double s : run.shift_speeds) shifts.push_back(s * kKmh);
    j["shift_speeds_kmh"] = shifts;
    if (!run.completed) rep.warnings.push_back(run.message);
    j["acceleration_run_completed"] = run.completed;

    Curve trace{"trace", "Acceleration from rest: speed against time",
                {"time_s", "distance_m", "speed_kmh", "gear", "acceleration_m_s2", "drive_force_N", "engine_speed_rpm"},
                {}, 0, {2}, "speed (km/h)"};
    nlohmann::json jt = nlohmann::json::array();
    for (const auto& p : run.trace) {
      const double rpm = p.engine_speed * 60.0 / (2.0 * kPi);
      trace.rows.push_back({p.time, p.distance, p.speed * kKmh, static_cast<double>(p.gear), p.acceleration,
                            p.drive_force, rpm});
      jt.push_back({{"time_s", p.time}, {"distance_m", p.distance}, {"speed_kmh", p.speed * kKmh}, {"gear", p.gear},
                    {"acceleration_m_s2", p.acceleration}, {"drive_force_N", p.drive_force},
                    {"engine_speed_rpm", rpm}, {"traction_limited", p.traction_limited}});
    }
    j["acceleration_trace"] = jt;
    rep.curves.push_back(std::move(trace));
  }
  const double slope = r.coast_down.free_wheel_slope;
  AddSummary(rep, "Free-wheel slope", slope * 180.0 / kPi, "deg");
  if (slope > 0.0) rep.summary.back().second += " (1 in " + Cell(1.0 / std::tan(slope)) + ")";
  j["free_wheel_slope_deg"] = slope * 180.0 / kPi;
  j["free_wheel_gradient_pct"] = std::tan(slope) * 100.0;

  // Gears: the headline numbers and the TE/TR diagram on a common speed axis (book Fig. 1.9).
  TextTable gears{"Gears", {"gear", "ratio n_g n_d", "speed range km/h", "max TE N", "max accel m/s^2",
                             "max grade %", "grade limited by"}, {}};
  nlohmann::json jg = nlohmann::json::array();
  for (const auto& g : r.gears) {
    gears.rows.push_back({std::to_string(g.gear), Cell(g.overall_ratio),
                          Cell(g.min_speed * kKmh, 3) + "-" + Cell(g.max_speed * kKmh, 4), Cell(g.max_tractive_effort),
                          Cell(g.max_acceleration, 3), Cell(g.max_gradeability * 100.0, 3),
                          g.gradeability_limited_by});
    nlohmann::json curve = nlohmann::json::array();
    for (const auto& p : g.curve)
      curve.push_back({{"speed_kmh", p.speed * kKmh}, {"engine_speed_rpm", p.engine_speed * 60.0 / (2.0 * kPi)},
                       {"tractive_effort_N", p.tractive_effort}, {"drive_force_N", p.drive_force},
                       {"resistance_N", p.resistance}, {"acceleration_m_s2", p.acceleration}});
    jg.push_back({{"gear", g.gear}, {"overall_ratio", g.overall_ratio}, {"effective_mass_kg", g.effective_mass},
                  {"min_speed_kmh", g.min_speed * kKmh}, {"max_speed_kmh", g.max_speed * kKmh},
                  {"max_tractive_effort_N", g.max_tractive_effort}, {"max_acceleration_m_s2", g.max_acceleration},
                  {"max_acceleration_speed_kmh", g.max_acceleration_speed * kKmh},
                  {"max_gradeability_pct", g.max_gradeability * 100.0},
                  {"max_gradeability_deg", std::atan(g.max_gradeability) * 180.0 / kPi},
                  {"gradeability_limited_by", g.gradeability_limited_by}, {"curve", curve}});
  }
  j["gears"] = jg;
  rep.tables.push_back(std::move(gears));

  Curve tetr{"te-tr", "Tractive effort per gear and tractive resistance against speed (book Fig. 1.9)",
             {"speed_kmh", "resistance_N"}, {}, 0, {}, "force (N)"};
  for (const auto& g : r.gears) tetr.columns.push_back("drive_force_gear" + std::to_string(g.gear) + "_N");
  const double v_end = r.resistance_curve.back().speed;
  const int n = 120;
  for (int i = 0; i <= n; ++i) {
    const double s = v_end * i / n;
    std::vector<double> row{s * kKmh, mechanics::TractiveResistance(v, s, o.road).total};
    for (const auto& g : r.gears) {
      // Linear interpolation in the gear's own curve; empty outside its speed range.
      double value = kNaN;
      for (std::size_t k = 1; k < g.curve.size(); ++k)
        if (s >= g.curve[k - 1].speed && s <= g.curve[k].speed) {
          const double t = (s - g.curve[k - 1].speed) / (g.curve[k].speed - g.curve[k - 1].speed);
          value = g.curve[k - 1].drive_force + t * (g.curve[k].drive_force - g.curve[k - 1].drive_force);
          break;
        }
      row.push_back(value);
    }
    tetr.rows.push_back(std::move(row));
  }
  rep.curves.insert(rep.curves.begin(), std::move(tetr));

  nlohmann::json jr = nlohmann::json::array();
  for (const auto& p : r.resistance_curve)
    jr.push_back({{"speed_kmh", p.speed * kKmh}, {"gradient_N", p.gradient}, {"aerodynamic_N", p.aerodynamic},
                  {"rolling_N", p.rolling}, {"total_N", p.total}});
  j["resistance_curve"] = jr;

  Curve coast{"coast-down", "Coast-down in neutral on the level: speed against time",
              {"time_s", "speed_kmh", "distance_m", "deceleration_m_s2"}, {}, 0, {1}, "speed (km/h)"};
  nlohmann::json jc = nlohmann::json::array();
  for (const auto& p : r.coast_down.curve) {
    coast.rows.push_back({p.time, p.speed * kKmh, p.distance, p.deceleration});
    jc.push_back({{"time_s", p.time}, {"speed_kmh", p.speed * kKmh}, {"distance_m", p.distance},
                  {"deceleration_m_s2", p.deceleration}});
  }
  j["coast_down"] = jc;
  j["coast_down_time_s"] = r.coast_down.duration;
  j["coast_down_distance_m"] = r.coast_down.distance;
  rep.curves.push_back(std::move(coast));
  rep.explanation = std::move(r.explanation);
  return rep;
}

}  // namespace

namespace {
void Register(CLI::App& app) {
  auto* c = app.add_subcommand("performance",
                               "Straight-line performance: TE/TR per gear, top speed, acceleration, gradeability, "
                               "coasting (book section 1.3)");
  struct Args {
    CommonArgs common;
    std::string grade = "0%";
    std::string wind = "0 km/h";
    std::string steer = "0 deg";
    std::string coast_from = "100 km/h";
    bool no_traction_limit = false;
    std::string trailer;  // --trailer FILE (towing_option.hpp)
  };
  auto args = std::make_shared<Args>();
  AddCommonOptions(c, args->common);
  c->add_option("--grade", args->grade, "Road grade: 5%, \"1 in 12\" or \"3 deg\" (positive uphill)")
      ->capture_default_str();
  c->add_option("--wind", args->wind, "Headwind speed, e.g. \"10 km/h\" (negative: tailwind)")->capture_default_str();
  c->add_option("--corner-steer", args->steer,
                "Steer angle for the cornering rolling resistance dC_R = mu sin(alpha), e.g. \"5 deg\"")
      ->capture_default_str();
  c->add_option("--coast-from", args->coast_from, "Speed the coast-down starts from")->capture_default_str();
  c->add_flag("--no-traction-limit", args->no_traction_limit,
              "Do not limit the drive force by tyre adhesion (engine-limited figures)");
  c->add_option("--trailer", args->trailer, "Trailer or caravan file (TOML): the performance of the combination");
  c->callback([args] {
    const auto file = LoadVehicle(args->common);
    const auto trailer = LoadTrailerOption(args->trailer);
    const auto towing = TowingForPerformance(file.vehicle, trailer);
    const mechanics::Vehicle& vehicle = towing ? towing->vehicle : file.vehicle;
    mechanics::PerformanceOptions o;
    o.road.grade = ParseGradeOption("--grade", args->grade);
    o.road.headwind = ParseOption("--wind", args->wind, units::Dimension::kSpeed);
    o.road.cornering_steer_angle = ParseOption("--corner-steer", args->steer, units::Dimension::kAngle);
    o.coast_down_speed = ParseOption("--coast-from", args->coast_from, units::Dimension::kSpeed);
    o.traction_limited = !args->no_traction_limit;
    o.explain = args->common.explain;
    Report report = BuildReport(vehicle, o, mechanics::AnalysePerformance(vehicle, o));
    if (towing) AddTowingPerformance(report, file.vehicle, *trailer, *towing);
    Emit(report, args->common);
  });
}

const CommandRegistration kRegistration(10, Register);
}  // namespace

}  // namespace chassis::cli
