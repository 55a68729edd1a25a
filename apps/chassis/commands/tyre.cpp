// chassis tyre CODE: what a tyre's sidewall designation says, and the radii that follow (book section 1.4.2).

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/core/units.hpp"
#include "chassis/tyre/tyre_designation.hpp"
#include "chassis/tyre/tyre_radius.hpp"
#include "command_registry.hpp"
#include "common.hpp"

namespace chassis::cli {
namespace {

const char* ConstructionName(tyre::Construction c) {
  switch (c) {
    case tyre::Construction::kRadial:
      return "radial";
    case tyre::Construction::kBiasBelted:
      return "bias-belted";
    case tyre::Construction::kDiagonal:
      return "diagonal";
  }
  return "?";
}

// A single number for one index, a list for a dual (single/dual fitment) marking, null when absent.
template <typename T>
nlohmann::json OneOrList(const std::vector<T>& values) {
  if (values.empty()) return nullptr;
  if (values.size() == 1) return values.front();
  return values;
}

Report BuildReport(const tyre::TyreDesignation& t, const tyre::TyreRadiusEstimate& r) {
  Report rep;
  const std::string canonical = tyre::FormatTyreDesignation(t);
  rep.title = "Tyre " + canonical;
  rep.summary.emplace_back("Construction", std::string(ConstructionName(t.construction)) +
                                               (t.zr ? " (ZR)" : "") + (t.run_flat ? ", run-flat" : "") +
                                               (t.extra_load ? ", extra load" : "") +
                                               (t.commercial ? ", commercial (C)" : ""));
  AddSummary(rep, "Section width", t.width_mm, "mm");
  AddSummary(rep, "Aspect ratio", t.aspect_ratio_pct, "%");
  AddSummary(rep, "Rim diameter", t.rim_diameter_in, "in");
  std::vector<std::string> loads;
  for (std::size_t i = 0; i < t.load_indices.size(); ++i)
    loads.push_back(std::to_string(t.load_indices[i]) + " = " + Cell(t.load_capacity_kg[i]) + " kg" +
                    (t.load_indices.size() > 1 ? (i == 0 ? " single" : " dual") : ""));
  rep.summary.emplace_back("Load index", loads.empty() ? "not marked" : text::Join(loads));
  if (t.max_speed_kmh)
    rep.summary.emplace_back("Speed rating", (t.speed_symbol ? *t.speed_symbol : std::string("ZR")) + ": " +
                                                 (t.speed_open_ended ? "above " : "") +
                                                 Cell(*t.max_speed_kmh) + " km/h");
  else
    rep.summary.emplace_back("Speed rating", "not marked");
  AddSummary(rep, "Sidewall height", t.sidewall_height_mm, "mm", 6);
  AddSummary(rep, "Unladen diameter", t.unladen_diameter_mm, "mm", 6);
  AddSummary(rep, "Circumference", t.circumference_mm, "mm", 5);
  AddSummary(rep, "Revolutions per km (unladen)", t.revs_per_km, "");
  AddSummary(rep, "Static loaded radius (estimate)", r.loaded_radius * 1000.0, "mm");
  AddSummary(rep, "Effective rolling radius (estimate)", r.rolling_radius * 1000.0, "mm");
  AddSummary(rep, "Revolutions per km (rolling)", 1000.0 / (2.0 * kPi * r.rolling_radius), "");
  rep.summary.emplace_back("Loaded radius method", r.loaded_method);
  rep.summary.emplace_back("Rolling radius method", r.rolling_method);

  auto& j = rep.json;
  j["designation"] = canonical;
  j["input"] = t.text;
  j["prefix"] = t.prefix_code;
  j["flotation"] = t.flotation;
  j["width_mm"] = t.width_mm;
  j["aspect_ratio_pct"] = t.aspect_ratio_pct;
  j["construction"] = ConstructionName(t.construction);
  j["construction_code"] = t.construction_code;
  j["zr"] = t.zr;
  j["run_flat"] = t.run_flat;
  j["rim_diameter_in"] = t.rim_diameter_in;
  j["commercial"] = t.commercial;
  j["extra_load"] = t.extra_load;
  j["load_index"] = OneOrList(t.load_indices);
  j["load_capacity_kg"] = OneOrList(t.load_capacity_kg);
  j["speed_symbol"] = t.speed_symbol ? nlohmann::json(*t.speed_symbol) : nlohmann::json(nullptr);
  j["service_in_brackets"] = t.service_in_brackets;
  j["max_speed_kmh"] = t.max_speed_kmh ? nlohmann::json(*t.max_speed_kmh) : nlohmann::json(nullptr);
  j["max_speed_open_ended"] = t.speed_open_ended;
  j["suffixes"] = t.suffixes;
  j["sidewall_height_mm"] = t.sidewall_height_mm;
  j["unladen_diameter_mm"] = t.unladen_diameter_mm;
  j["circumference_mm"] = t.circumference_mm;
  j["revs_per_km"] = t.revs_per_km;
  j["deflection_ratio"] = r.deflection_ratio;
  j["growth_pct"] = r.growth_fraction * 100.0;
  j["static_loaded_radius_mm"] = r.loaded_radius * 1000.0;
  j["effective_rolling_radius_mm"] = r.rolling_radius * 1000.0;
  j["rolling_revs_per_km"] = 1000.0 / (2.0 * kPi * r.rolling_radius);
  j["loaded_radius_method"] = r.loaded_method;
  j["rolling_radius_method"] = r.rolling_method;
  rep.explanation = tyre::ExplainTyreDesignation(t, r.deflection_ratio, r.growth_fraction);
  return rep;
}

void Register(CLI::App& app) {
  auto* c =
      app.add_subcommand("tyre",
                         "Read a tyre designation such as \"215/65 R15 95H\": sizes, load and speed rating, "
                         "diameter, revolutions per km, loaded and rolling radius (book section 1.4.2)");
  struct Args {
    CommonArgs common;
    std::vector<std::string> words;
    std::string growth = "0%";
    std::string deflection = "0.2";
  };
  auto args = std::make_shared<Args>();
  c->add_option("code", args->words, "The designation, e.g. \"215/65 R15 95H\" (quote it, or give its words)")
      ->required();
  c->add_option(
       "--growth", args->growth,
       "Growth of the free radius at speed for the rolling radius, e.g. 6% (book: circa 6 %), 0..10 %")
      ->capture_default_str();
  c->add_option(
       "--deflection", args->deflection,
       "Vertical deflection as a fraction of the sidewall height, 0..0.5 (0.15-0.25 for a car radial)")
      ->capture_default_str();
  // No vehicle file and no curves: only the output options.
  auto* json = c->add_flag("--json", args->common.json, "Print one JSON object (keys carry their units)");
  auto* html = c->add_option("--html", args->common.html, "Write an HTML report to FILE");
  json->excludes(html);
  c->add_flag("--explain", args->common.explain, "Show the calculation as a worked example");
  c->add_option("-o,--output", args->common.output,
                "Write the output to FILE (atomically) instead of stdout");
  c->callback([args] {
    const tyre::TyreDesignation t = tyre::ParseTyreDesignation(text::Join(args->words, " "));
    const double growth = ParseOption("--growth", args->growth, units::Dimension::kDimensionless);
    const double deflection = ParseOption("--deflection", args->deflection, units::Dimension::kDimensionless);
    tyre::TyreRadiusEstimate radii;
    try {
      radii = tyre::EstimateTyreRadii(t, deflection, growth);
    } catch (const InputError& e) {
      throw InputError("--growth " + args->growth + " / --deflection " + args->deflection + ": " + e.what());
    }
    Emit(BuildReport(t, radii), args->common);
  });
}

const CommandRegistration kRegistration(30, Register);

}  // namespace
}  // namespace chassis::cli
