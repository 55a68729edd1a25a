// chassis traction car.toml --mu 0.8 --grade 12%: traction and braking limits of RWD, FWD and 4WD, alone or
// towing (book sections 1.5.3-1.5.4).

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "analysis_options.hpp"
#include "chassis/core/constants.hpp"
#include "chassis/mechanics/towing.hpp"
#include "chassis/mechanics/traction_analysis.hpp"
#include "command_registry.hpp"
#include "common.hpp"
#include "towing_option.hpp"

namespace chassis::cli {
namespace {

constexpr double kG = kStandardGravity;

nlohmann::json Finite(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
nlohmann::json Pct(double grade) { return std::tan(grade) * 100.0; }
std::string Demand(double mu) { return std::isfinite(mu) ? Cell(mu, 3) : "no load"; }

void AddBraking(Report& rep, const mechanics::BrakingAnalysis& b) {
  auto& j = rep.json["braking"];
  j["friction"] = b.friction;
  j["front_share"] = b.front_share ? nlohmann::json(*b.front_share) : nlohmann::json(nullptr);
  Curve ideal{"ideal-brakes",
              "Ideal brake force distribution against deceleration (book section 1.5.3)",
              {"deceleration_g", "front_force_N", "rear_force_N", "front_share"},
              {},
              1,
              {2},
              "rear brake force (N)"};
  nlohmann::json ji = nlohmann::json::array();
  for (const auto& p : b.ideal_curve) {
    ideal.rows.push_back({p.deceleration / kG, p.front_force, p.rear_force, p.front_share});
    ji.push_back({{"deceleration_m_s2", p.deceleration},
                  {"deceleration_g", p.deceleration / kG},
                  {"front_force_N", p.front_force},
                  {"rear_force_N", p.rear_force},
                  {"front_share", p.front_share},
                  {"friction_demand", p.friction_demand}});
  }
  j["ideal_distribution"] = ji;
  rep.curves.push_back(std::move(ideal));
  if (!b.locks) {
    j["lock_limits"] = nullptr;
    rep.summary.emplace_back("Brake balance", "not given ([brakes] front_share): ideal distribution only");
    return;
  }
  const auto& l = *b.locks;
  j["lock_limits"] = {{"front_lock_deceleration_m_s2",
                       l.front_lock ? nlohmann::json(*l.front_lock) : nlohmann::json(nullptr)},
                      {"front_lock_deceleration_g",
                       l.front_lock ? nlohmann::json(*l.front_lock / kG) : nlohmann::json(nullptr)},
                      {"rear_lock_deceleration_m_s2", l.rear_lock},
                      {"rear_lock_deceleration_g", l.rear_lock / kG},
                      {"first_to_lock", l.first_to_lock},
                      {"stable", l.stable},
                      {"max_deceleration_without_lock_m_s2", l.max_deceleration_without_lock},
                      {"max_stable_deceleration_m_s2", l.max_stable_deceleration},
                      {"max_stable_deceleration_g", l.max_stable_deceleration / kG},
                      {"ideal_deceleration_m_s2", l.ideal_deceleration},
                      {"braking_efficiency", l.braking_efficiency},
                      {"critical_friction",
                       l.critical_friction ? nlohmann::json(*l.critical_friction) : nlohmann::json(nullptr)},
                      {"ideal_front_share_at_mu", l.ideal_front_share_at_mu}};
  rep.summary.emplace_back("Brake balance", Cell(100.0 * l.front_share, 3) + " % front; ideal at this mu " +
                                                Cell(100.0 * l.ideal_front_share_at_mu, 3) + " %");
  rep.summary.emplace_back("First axle to lock",
                           l.first_to_lock + (l.stable ? " (stable)" : " (unstable: the car spins)"));
  AddSummary(rep, "Deceleration without lock", l.max_deceleration_without_lock / kG, "g", 3);
  AddSummary(rep, "Greatest stable deceleration", l.max_stable_deceleration / kG, "g", 3);
  Curve adhesion{"adhesion",
                 "Adhesion utilisation of each axle with the fixed brake balance",
                 {"deceleration_g", "front_utilisation", "rear_utilisation", "ideal"},
                 {},
                 0,
                 {},
                 "friction used"};
  nlohmann::json ju = nlohmann::json::array();
  for (const auto& u : b.utilisation) {
    const double z = u.deceleration / kG;
    adhesion.rows.push_back({z, std::isfinite(u.front) ? u.front : NAN, std::isfinite(u.rear) ? u.rear : NAN,
                             u.brake_force / (u.front_load + u.rear_load)});
    ju.push_back({{"deceleration_g", z}, {"front", Finite(u.front)}, {"rear", Finite(u.rear)}});
  }
  j["adhesion_utilisation"] = ju;
  rep.curves.push_back(std::move(adhesion));
}

Report BuildReport(const mechanics::Vehicle& v, const mechanics::TractionOptions& o,
                   mechanics::TractionAnalysis r) {
  Report rep;
  rep.title = "Traction and braking of " + v.name + (o.trailer ? " towing " + o.trailer->name : "") +
              " (mu = " + Cell(r.friction, 3) + ")";
  auto& j = rep.json;
  j["vehicle"] = v.name;
  j["friction"] = r.friction;
  j["grade_pct"] = Pct(o.road.grade);
  j["acceleration_m_s2"] = o.acceleration;
  j["speed_kmh"] = o.speed * 3.6;
  j["drive"] = r.drive.Name();
  rep.summary.emplace_back("Drive", r.drive.Name());
  rep.summary.emplace_back("Friction demand at " + Cell(o.acceleration, 3) + " m/s^2",
                           "front " + Demand(r.demand.front) + ", rear " + Demand(r.demand.rear));
  AddSummary(rep, "Greatest acceleration", r.max_acceleration, "m/s^2", 3);
  rep.summary.back().second += " (" + Cell(r.max_acceleration / kG, 3) + " g), limited by " + r.limited_by;
  AddSummary(rep, "Steepest start grade", std::tan(r.max_start_grade) * 100.0, "%", 3);
  rep.summary.back().second += ", limited by " + r.start_limited_by;
  j["front_friction_demand"] = Finite(r.demand.front);
  j["rear_friction_demand"] = Finite(r.demand.rear);
  j["drive_force_N"] = r.demand.drive_force;
  j["front_axle_load_N"] = r.demand.front_load;
  j["rear_axle_load_N"] = r.demand.rear_load;
  j["max_acceleration_m_s2"] = r.max_acceleration;
  j["limited_by"] = r.limited_by;
  j["traction_limited_acceleration_m_s2"] = r.traction.max_acceleration;
  j["traction_limited_by"] = r.traction.limited_by;
  j["power_limited_acceleration_m_s2"] = r.power_limited_acceleration;
  j["max_start_grade_pct"] = Pct(r.max_start_grade);
  j["start_grade_limited_by"] = r.start_limited_by;
  j["traction_start_grade_pct"] = Pct(r.traction_start_grade.grade);
  j["traction_start_grade_limited_by"] = r.traction_start_grade.limited_by;
  j["power_start_grade_pct"] = Pct(r.power_start_grade);

  TextTable layouts{"Drive layouts" + std::string(o.trailer ? " (towing)" : ""),
                    {"drive", "max accel m/s^2", "limited by", "start grade %", "limited by"},
                    {}};
  nlohmann::json jl = nlohmann::json::array();
  for (const auto& l : r.layouts) {
    layouts.rows.push_back({l.drive.Name() + (l.vehicle_layout ? " *" : ""),
                            Cell(l.limit.max_acceleration, 3), l.limit.limited_by,
                            Cell(std::tan(l.start.grade) * 100.0, 3), l.start.limited_by});
    jl.push_back({{"drive", l.drive.Name()},
                  {"vehicle_layout", l.vehicle_layout},
                  {"max_acceleration_m_s2", l.limit.max_acceleration},
                  {"limited_by", l.limit.limited_by},
                  {"max_start_grade_pct", Pct(l.start.grade)},
                  {"start_grade_limited_by", l.start.limited_by}});
  }
  j["layouts"] = jl;
  rep.tables.push_back(std::move(layouts));
  AddBraking(rep, r.braking);
  if (o.trailer) {
    mechanics::TowingCase tc;
    tc.acceleration = o.acceleration;
    tc.speed = o.speed;
    tc.road = o.road;
    tc.friction = r.friction;
    const mechanics::TowingLoads l = mechanics::SolveTowingLoads(v, *o.trailer, tc);
    AddTowingLoads(rep, l);
    AddTowingChecks(rep, v, *o.trailer, l);
    rep.json["braking"]["note"] =
        "the car alone: the trailer's braking is in chassis loads --accel <negative>";
  }
  if (!std::isfinite(r.demand.Max()))
    rep.warnings.push_back("a driven axle carries no load in this case: its friction demand is unbounded");
  if (r.max_acceleration < 0.0)
    rep.warnings.push_back("the vehicle cannot hold this grade: the greatest acceleration is negative");
  rep.explanation = std::move(r.explanation);
  return rep;
}

void Register(CLI::App& app) {
  auto* c = app.add_subcommand(
      "traction",
      "Friction demand, greatest acceleration and start grade for RWD, FWD and 4WD, and the "
      "braking limits of a brake balance (book sections 1.5.3-1.5.4)");
  struct Args {
    CommonArgs common;
    std::string mu;
    std::string grade = "0%";
    std::string accel = "0 m/s^2";
    std::string speed = "0 km/h";
    std::string wind = "0 km/h";
    std::string trailer;
  };
  auto args = std::make_shared<Args>();
  AddCommonOptions(c, args->common);
  c->add_option("--mu", args->mu, "Tyre/road friction coefficient (default: tyres.friction)");
  c->add_option("--grade", args->grade, "Road grade: 12%, \"1 in 8\" or \"7 deg\" (positive uphill)")
      ->capture_default_str();
  c->add_option("--accel", args->accel, "Acceleration at which the friction demand is shown, e.g. 0.2g")
      ->capture_default_str();
  c->add_option("--speed", args->speed, "Road speed (0: a start, with the starting resistance)")
      ->capture_default_str();
  c->add_option("--wind", args->wind, "Headwind, e.g. \"20 km/h\"")->capture_default_str();
  c->add_option("--trailer", args->trailer, "Trailer or caravan file (TOML): the combination's traction");
  c->callback([args] {
    const auto file = LoadVehicle(args->common);
    mechanics::TractionOptions o;
    o.friction = ParseFrictionOption(args->mu, file.vehicle.tyres.friction);
    o.road.grade = ParseGradeOption("--grade", args->grade);
    o.acceleration = ParseBoundedOption("--accel", args->accel, units::Dimension::kAcceleration,
                                        Range::Closed(-30.0, 30.0), "m/s^2");
    o.speed = ParseBoundedOption("--speed", args->speed, units::Dimension::kSpeed, Range::Closed(0.0, 150.0),
                                 "km/h");
    o.road.headwind = ParseBoundedOption("--wind", args->wind, units::Dimension::kSpeed,
                                         Range::Closed(-100.0, 100.0), "km/h");
    o.trailer = LoadTrailerOption(args->trailer);
    o.explain = args->common.explain;
    Emit(BuildReport(file.vehicle, o, mechanics::AnalyseTraction(file.vehicle, o)), args->common);
  });
}

const CommandRegistration kRegistration(41, Register);

}  // namespace
}  // namespace chassis::cli
