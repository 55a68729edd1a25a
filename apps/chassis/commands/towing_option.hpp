#pragma once
// The --trailer FILE option shared by loads, traction and performance: loading the trailer file and reporting
// the towing rules (book section 1.5.4) in the same words everywhere.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/io/trailer_file.hpp"
#include "chassis/mechanics/towing.hpp"
#include "chassis/mechanics/towing_equivalent.hpp"
#include "report.hpp"

namespace chassis::cli {

/// The trailer named by --trailer, or none when the option is empty.
inline std::optional<mechanics::Trailer> LoadTrailerOption(const std::string& path) {
  if (path.empty()) return std::nullopt;
  return io::LoadTrailerFile(path).trailer;
}

/// The towing rules for the combination parked on the level and in `loads`, as report warnings and JSON.
inline void AddTowingChecks(Report& rep, const mechanics::Vehicle& car, const mechanics::Trailer& trailer,
                            const mechanics::TowingLoads& loads) {
  mechanics::TowingCase parked;
  parked.rolling = false;
  const mechanics::TowingCheck at_rest =
      mechanics::CheckTowing(car, trailer, mechanics::SolveTowingLoads(car, trailer, parked));
  const mechanics::TowingCheck in_case = mechanics::CheckTowing(car, trailer, loads);
  for (const auto& w : at_rest.warnings) rep.warnings.push_back(w);
  // The case may unload the front axle further; its other checks repeat the parked ones.
  if (in_case.front_axle_share < mechanics::TowingGuidelines{}.min_front_axle_share &&
      at_rest.front_axle_share >= mechanics::TowingGuidelines{}.min_front_axle_share &&
      !in_case.warnings.empty())
    rep.warnings.push_back(in_case.warnings.back() + " (in the case analysed)");
  auto& j = rep.json["trailer"];
  j["name"] = trailer.name;
  j["mass_kg"] = trailer.mass;
  j["static_nose_weight_kg"] = at_rest.nose_weight_kg;
  j["nose_weight_min_kg"] =
      trailer.nose_weight_min ? nlohmann::json(*trailer.nose_weight_min) : nlohmann::json(nullptr);
  j["nose_weight_max_kg"] =
      trailer.nose_weight_max ? nlohmann::json(*trailer.nose_weight_max) : nlohmann::json(nullptr);
  j["car_kerb_mass_kg"] = at_rest.kerb_mass;
  j["mass_ratio_pct"] = at_rest.mass_ratio * 100.0;
  j["front_axle_share_parked_pct"] = at_rest.front_axle_share * 100.0;
  j["front_axle_share_pct"] = in_case.front_axle_share * 100.0;
  j["overrun_brake"] = trailer.overrun_brake.has_value();
}

/// The towing loads of one case in the JSON "trailer" object and the summary.
inline void AddTowingLoads(Report& rep, const mechanics::TowingLoads& l) {
  auto& j = rep.json["trailer"];
  j["hitch_load_N"] = l.hitch_load;
  j["nose_weight_kg"] = l.hitch_load / kStandardGravity;
  j["drawbar_pull_N"] = l.drawbar_pull;
  j["trailer_axle_load_N"] = l.trailer_axle;
  j["trailer_brake"] = l.trailer_brake;
  j["trailer_brake_force_N"] = l.trailer_brake_force;
  j["trailer_drag_N"] = l.trailer_drag;
  j["trailer_rolling_resistance_N"] = l.trailer_rolling;
  AddSummary(rep, "Hitch load (nose weight)", l.hitch_load, "N", 5);
  rep.summary.back().second += " (" + Cell(l.hitch_load / kStandardGravity) + " kg)";
  AddSummary(rep, "Drawbar pull", l.drawbar_pull, "N", 5);
  AddSummary(rep, "Trailer axle load", l.trailer_axle, "N", 5);
  if (l.trailer_brake != "off")
    rep.summary.emplace_back("Trailer brake", l.trailer_brake + ", " + Cell(l.trailer_brake_force) + " N");
}

}  // namespace chassis::cli

namespace chassis::cli {

/// performance --trailer: the combination as one equivalent vehicle (mechanics/towing_equivalent.hpp), or
/// none.
inline std::optional<mechanics::TowingEquivalent> TowingForPerformance(
    const mechanics::Vehicle& car, const std::optional<mechanics::Trailer>& t) {
  if (!t) return std::nullopt;
  return mechanics::TowingEquivalentVehicle(car, *t);
}

/// Adds the towing rules, the equivalent vehicle's numbers and how they were found to a performance report.
inline void AddTowingPerformance(Report& rep, const mechanics::Vehicle& car, const mechanics::Trailer& t,
                                 const mechanics::TowingEquivalent& eq) {
  mechanics::TowingCase steady;  // rolling on the level: the case the equivalent stands for
  steady.speed = 80.0 / 3.6;
  AddTowingChecks(rep, car, t, mechanics::SolveTowingLoads(car, t, steady));
  const auto& v = eq.vehicle;
  rep.json["trailer"]["equivalent_vehicle"] = {
      {"mass_kg", v.mass.total},
      {"drag_area_m2", v.aero.drag_coefficient * v.aero.frontal_area},
      {"rolling_resistance", v.tyres.rolling_resistance},
      {"matched_axle", eq.matched_axle},
      {"cg_height_m", v.mass.cg_height},
      {"cg_to_front_axle_m", v.mass.cg_to_front_axle}};
  rep.summary.insert(rep.summary.begin(), {"Towing", t.name + " (" + Cell(t.mass) +
                                                         " kg; the combination as one "
                                                         "vehicle, " +
                                                         eq.matched_axle + " axle load matched)"});
  Explanation e = eq.explanation;
  e.Append(rep.explanation);
  rep.explanation = std::move(e);
}

}  // namespace chassis::cli
