// chassis corner car.toml --ay 0.6g [--ax -0.3g] [--bank 5deg] [--radius 50m]: wheel loads and friction
// demand in a bend, the rollover threshold and the sliding limit (book section 1.6).

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "analysis_options.hpp"
#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/mechanics/cornering.hpp"
#include "chassis/mechanics/wheel_loads.hpp"
#include "chassis/suspension/cornering_transfer.hpp"
#include "chassis/suspension/suspension_analysis.hpp"
#include "command_registry.hpp"
#include "common.hpp"

namespace chassis::cli {
namespace {

constexpr double kG = kStandardGravity;

nlohmann::json Opt(const std::optional<double>& x, double scale = 1.0) {
  return x ? nlohmann::json(*x * scale) : nlohmann::json(nullptr);
}
std::string OptCell(const std::optional<double>& x, double scale = 1.0, int digits = 3) {
  return x ? Cell(*x * scale, digits) : "none";
}

Report BuildReport(const mechanics::Vehicle& v, const mechanics::CorneringCase& c,
                   std::optional<double> radius, const mechanics::CorneringLoads& r,
                   const mechanics::CorneringLimits& lim, Explanation ex) {
  Report rep;
  const bool left = c.lateral_acceleration >= 0.0;
  rep.title =
      "Cornering of " + v.name + ": " + Cell(std::abs(c.lateral_acceleration) / kG, 3) + " g " +
      (left ? "left" : "right") +
      (c.longitudinal_acceleration != 0.0 ? ", " + Cell(c.longitudinal_acceleration / kG, 3) + " g along"
                                          : std::string());
  AddSummary(rep, "Rollover threshold", lim.rollover_threshold.value_or(0.0), "g", 3);
  if (!lim.rollover_threshold) rep.summary.back().second = "none on this bank";
  rep.summary.back().second += " (t/2h = " + Cell(lim.level_rollover_threshold, 3) + " on the level)";
  AddSummary(rep, "Sliding limit", lim.sliding_limit.value_or(0.0), "g", 3);
  if (!lim.sliding_limit) rep.summary.back().second = "none on this bank";
  rep.summary.emplace_back("First limit reached", lim.first_limit);
  rep.summary.emplace_back("Inner wheel lifts at", "front " + OptCell(lim.front_inner_lift) + " g, rear " +
                                                       OptCell(lim.rear_inner_lift) + " g");
  if (radius) {
    rep.summary.emplace_back("Speed on the radius",
                             Cell(std::sqrt(std::abs(c.lateral_acceleration) * *radius) * 3.6, 4) + " km/h");
    rep.summary.emplace_back("Sliding speed on the radius", OptCell(lim.sliding_speed, 3.6, 4) + " km/h");
    rep.summary.emplace_back("Rollover speed on the radius", OptCell(lim.rollover_speed, 3.6, 4) + " km/h");
  }
  rep.summary.emplace_back("Saturates first",
                           r.saturating_wheel + " (utilisation " + Cell(r.max_utilisation, 3) + ")");
  if (r.saturation_scale)
    rep.summary.emplace_back("Limit of this manoeuvre", Cell(*r.saturation_scale, 3) +
                                                            " x the accelerations (" + r.saturation_by +
                                                            " at " + r.saturation_wheel + ")");

  TextTable wheels{"Wheels", {"wheel", "load N", "F_x N", "F_y N", "friction demand", "utilisation"}, {}};
  nlohmann::json jw = nlohmann::json::array();
  for (const auto& w : r.wheels) {
    wheels.rows.push_back({w.position, Cell(w.normal_load, 5), Cell(w.longitudinal_force, 4),
                           Cell(w.lateral_force, 4), w.lifted ? "lifted" : Cell(*w.friction_demand, 3),
                           w.lifted ? "-" : Cell(*w.utilisation, 3)});
    jw.push_back({{"position", w.position},
                  {"normal_load_N", w.normal_load},
                  {"longitudinal_force_N", w.longitudinal_force},
                  {"lateral_force_N", w.lateral_force},
                  {"friction_demand", Opt(w.friction_demand)},
                  {"utilisation", Opt(w.utilisation)},
                  {"lifted", w.lifted}});
    if (w.lifted)
      rep.warnings.push_back(w.position + " has lifted: the vehicle is at or past its rollover threshold");
  }
  rep.tables.push_back(std::move(wheels));

  auto& j = rep.json;
  j["vehicle"] = v.name;
  j["lateral_acceleration_m_s2"] = c.lateral_acceleration;
  j["lateral_acceleration_g"] = c.lateral_acceleration / kG;
  j["longitudinal_acceleration_m_s2"] = c.longitudinal_acceleration;
  j["turn"] = left ? "left" : "right";
  j["bank_deg"] = c.bank * 180.0 / kPi;
  j["friction"] = c.friction;
  j["speed_kmh"] = c.speed * 3.6;
  j["radius_m"] = Opt(radius);
  j["wheels"] = jw;
  j["front_axle_load_N"] = r.front_axle_load;
  j["rear_axle_load_N"] = r.rear_axle_load;
  j["normal_load_total_N"] = r.normal_total;
  j["lateral_force_N"] = r.lateral_force;
  j["longitudinal_force_N"] = r.longitudinal_force;
  j["front_lateral_transfer_N"] = r.front_transfer;
  j["rear_lateral_transfer_N"] = r.rear_transfer;
  j["lateral_transfer_front_share"] = r.model.front_share;
  j["lateral_transfer_model"] = r.model.source;
  j["saturating_wheel"] = r.saturating_wheel;
  j["max_utilisation"] = r.max_utilisation;
  j["saturation_scale"] = Opt(r.saturation_scale);
  j["saturation_by"] = r.saturation_by;
  j["rollover_threshold_g"] = Opt(lim.rollover_threshold);
  j["level_rollover_threshold_g"] = lim.level_rollover_threshold;
  j["sliding_limit_g"] = Opt(lim.sliding_limit);
  j["first_limit"] = lim.first_limit;
  j["front_inner_lift_g"] = Opt(lim.front_inner_lift);
  j["rear_inner_lift_g"] = Opt(lim.rear_inner_lift);
  j["effective_track_m"] = lim.effective_track;
  j["sliding_speed_kmh"] = Opt(lim.sliding_speed, 3.6);
  j["rollover_speed_kmh"] = Opt(lim.rollover_speed, 3.6);
  if (r.max_utilisation > 1.0)
    rep.warnings.push_back(r.saturating_wheel + " needs " + Cell(r.max_utilisation * 100.0, 3) +
                           " % of its grip: the manoeuvre is beyond the tyres");
  rep.explanation = std::move(ex);
  return rep;
}

void Register(CLI::App& app) {
  auto* c = app.add_subcommand("corner",
                               "Wheel loads and friction demand in a bend, braking or accelerating, rollover "
                               "threshold and sliding limit, banked roads (book section 1.6)");
  struct Args {
    CommonArgs common;
    std::string ay, ax = "0 m/s^2", bank = "0 deg", radius, speed, mu;
  };
  auto args = std::make_shared<Args>();
  AddCommonOptions(c, args->common);
  c->add_option("--ay", args->ay, "Lateral (centripetal) acceleration, e.g. 0.6g; positive turns left");
  c->add_option("--ax", args->ax, "Longitudinal acceleration in the bend, e.g. -0.3g (braking)")
      ->capture_default_str();
  c->add_option("--bank", args->bank, "Bank angle, positive rising to the outside; negative: adverse camber")
      ->capture_default_str();
  c->add_option("--radius", args->radius, "Radius of the bend, e.g. 50m: gives the speeds");
  c->add_option("--speed", args->speed, "Speed, for drag and lift; with --radius instead of --ay");
  c->add_option("--mu", args->mu, "Tyre/road friction coefficient (default: tyres.friction)");
  c->callback([args] {
    const auto file = LoadVehicle(args->common);
    const auto& v = file.vehicle;
    mechanics::CorneringCase cc;
    cc.friction = ParseFrictionOption(args->mu, v.tyres.friction);
    cc.longitudinal_acceleration = ParseBoundedOption("--ax", args->ax, units::Dimension::kAcceleration,
                                                      Range::Closed(-30.0, 30.0), "m/s^2");
    cc.bank = ParseBoundedOption("--bank", args->bank, units::Dimension::kAngle,
                                 Range::Open(-kPi / 4.0, kPi / 4.0), "deg");
    std::optional<double> radius;
    if (!args->radius.empty())
      radius =
          ParseBoundedOption("--radius", args->radius, units::Dimension::kLength, Range::Positive(1e5), "m");
    std::optional<double> speed;
    if (!args->speed.empty())
      speed = ParseBoundedOption("--speed", args->speed, units::Dimension::kSpeed, Range::Closed(0.0, 150.0),
                                 "km/h");
    if (!args->ay.empty()) {
      if (speed && radius)
        throw InputError(
            "--ay, --speed and --radius: give two of them (the third follows from a_y = v^2 / R)");
      cc.lateral_acceleration = ParseBoundedOption("--ay", args->ay, units::Dimension::kAcceleration,
                                                   Range::Closed(-30.0, 30.0), "m/s^2");
      if (radius) speed = std::sqrt(std::abs(cc.lateral_acceleration) * *radius);
    } else if (speed && radius) {
      cc.lateral_acceleration = *speed * *speed / *radius;
      if (cc.lateral_acceleration > 30.0)
        throw InputError("--speed " + args->speed + " on --radius " + args->radius + " gives a_y = " +
                         Cell(cc.lateral_acceleration / kG, 3) + " g, beyond any tyre (at most 30 m/s^2)");
    } else {
      throw InputError("give the lateral acceleration, --ay 0.6g, or --speed with --radius");
    }
    cc.speed = speed.value_or(0.0);
    Explanation ex;
    // With suspension data the roll centres and roll stiffnesses share the overturning moment between the
    // axles (book Sect. 3.8); without, the rigid-body split of chapter 1.
    std::optional<mechanics::LateralLoadTransferModel> model;
    if (file.suspension) {
      try {
        const auto s = suspension::AnalyseSuspension(v, *file.suspension);
        model = suspension::CorneringTransferModel(v, s.load_transfer);
        ex.Section("Lateral load transfer of the suspension (book section 3.8)");
        ex.Append(s.load_transfer.explanation);
      } catch (const SolverError& e) {
        throw InputError(file.source + ": " + e.what());
      }
    }
    ex.Section("Steady-state limits (book section 1.6.1)");
    const auto limits = mechanics::SteadyCorneringLimits(v, cc.friction, cc.bank, radius, model, &ex);
    ex.Section("Wheel loads and friction demand (book section 1.6.2)");
    const auto loads = mechanics::SolveCorneringLoads(v, cc, model, &ex);
    Emit(BuildReport(v, cc, radius, loads, limits, std::move(ex)), args->common);
  });
}

const CommandRegistration kRegistration(42, Register);

}  // namespace
}  // namespace chassis::cli
