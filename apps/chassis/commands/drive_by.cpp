// chassis drive-by --power P --mass M --gear "a:Lwot:Lcrs" [--gear ...]: the urban sound level L_urban of ISO
// 362-1:2015 from the wide-open-throttle and constant-speed results of one or two gears, against the UN R51.03
// limit of the category and phase (book section 5.7.1; nvh/drive_by.hpp).

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "analysis_options.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/nvh/drive_by.hpp"
#include "command_registry.hpp"
#include "common.hpp"
#include "sound_cli.hpp"

namespace chassis::cli {
namespace {

using D = units::Dimension;

struct DriveByArgs {
  CommonArgs common;
  std::string power, mass, max_mass;
  std::vector<std::string> gears;
  std::string category = "M1";
  int phase = 3;
  bool sports = false;
};

nvh::GearTest ParseGear(const std::string& text) {
  const std::size_t a = text.find(':'), b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos)
    throw InputError("--gear \"" + text + "\": give acceleration:L_wot:L_crs, e.g. \"1.6 m/s^2:71.2dB:65.8dB\"");
  nvh::GearTest g;
  g.acceleration = ParseBoundedOption("--gear", text.substr(0, a), D::kAcceleration, Range::Positive(10.0), "m/s^2");
  g.level_wot = ParseLevelOption("--gear L_wot", text.substr(a + 1, b - a - 1), 30.0, 130.0);
  g.level_crs = ParseLevelOption("--gear L_crs", text.substr(b + 1), 30.0, 130.0);
  return g;
}

report::Report DriveByReport(const DriveByArgs& a) {
  const double power = ParseBoundedOption("--power", a.power, D::kPower, Range::Positive(2e6), "kW");
  const double mass = ParseBoundedOption("--mass", a.mass, D::kMass, Range::Positive(1e5), "kg");
  if (a.category != "M1" && a.category != "N1")
    throw InputError("--category " + a.category + ": give M1 or N1 (the limits of the other categories are not "
                     "tabulated)");
  if (a.phase < 1 || a.phase > 3) throw InputError("--phase " + std::to_string(a.phase) + ": give 1, 2 or 3");
  std::vector<nvh::GearTest> gears;
  for (const std::string& g : a.gears) gears.push_back(ParseGear(g));
  const double pmr = nvh::PowerToMassRatio(power, mass);
  const nvh::DriveByResult r = nvh::UrbanLevel(pmr, gears);
  const nvh::DriveByCategory cat = a.category == "M1" ? nvh::DriveByCategory::kM1 : nvh::DriveByCategory::kN1;
  double max_mass = mass;
  if (!a.max_mass.empty())
    max_mass = ParseBoundedOption("--max-mass", a.max_mass, D::kMass, Range::Positive(3500.0), "kg");
  else if (cat == nvh::DriveByCategory::kN1)
    throw InputError("--max-mass: give the N1 vehicle's technically permissible maximum laden mass, e.g. \"3 t\"");
  const nvh::DriveByPhase phase = a.phase == 1 ? nvh::DriveByPhase::kPhase1
                                  : a.phase == 2 ? nvh::DriveByPhase::kPhase2 : nvh::DriveByPhase::kPhase3;
  const int limit = nvh::DriveByLimit(cat, phase, pmr, max_mass, a.sports);
  const long rounded = std::lround(r.level_urban);

  report::Report rep;
  rep.title = "Drive-by noise by ISO 362-1:2015, " + a.category + " phase " + std::to_string(a.phase) + " of UN R51.03";
  auto& j = rep.data;
  j.Number("pmr_kW_per_t", pmr, 5)
      .Add("reference_acceleration", r.reference_acceleration, D::kAcceleration, "m/s^2")
      .Add("urban_acceleration", r.urban_acceleration, D::kAcceleration, "m/s^2")
      .Integer("gears_used", r.gears_used)
      .Number("gear_weighting", r.gear_weighting)
      .Number("partial_power_factor", r.partial_power_factor)
      .Number("L_wot_rep_dB", r.level_wot, 5)
      .Number("L_crs_rep_dB", r.level_crs, 5)
      .Number("L_urban_dB", r.level_urban, 5)
      .Integer("L_urban_rounded_dB", rounded)
      .Integer("limit_dB", limit)
      .Flag("passes", rounded <= limit);
  rep.AddHeadline("L_urban", {"L_urban_dB"}, "dB(A); " + std::to_string(rounded) + " rounded against the limit " +
                                                 std::to_string(limit) + (rounded <= limit ? ": passes" : ": fails"))
      .AddHeadline("PMR", {"pmr_kW_per_t"}, "kW/t")
      .AddHeadline("a_wot,ref, a_urban", {"reference_acceleration", "urban_acceleration"})
      .AddHeadline("L_wot,rep, L_crs,rep", {"L_wot_rep_dB", "L_crs_rep_dB"}, "dB(A)")
      .AddHeadline("Partial power factor k_P", {"partial_power_factor"},
                   "(gear weighting k = " + text::FormatNumber(r.gear_weighting, 4) + ")");
  rep.assumptions.push_back("the levels are the averages of the standard's runs on each side, in dB(A) at 7.5 m");
  return rep;
}

void Register(CLI::App& app) {
  auto* c = app.add_subcommand("drive-by", "Urban drive-by level L_urban (ISO 362-1:2015) from the results of one or "
                                           "two gears, against the UN R51.03 limit (book section 5.7.1)");
  auto a = std::make_shared<DriveByArgs>();
  c->add_option("--power", a->power, "Rated engine power P_n, e.g. \"100 kW\"")->required();
  c->add_option("--mass", a->mass, "Mass in running order m_ro, e.g. \"1400 kg\"")->required();
  c->add_option("--gear", a->gears, "Results of a gear as a_wot:L_wot:L_crs (lower gear first; one or two)")
      ->required();
  c->add_option("--category", a->category, "M1 or N1")->capture_default_str();
  c->add_option("--phase", a->phase, "Limit phase 1 (2016), 2 (2020) or 3 (2024)")->capture_default_str();
  c->add_option("--max-mass", a->max_mass, "N1: technically permissible maximum laden mass");
  c->add_flag("--sports", a->sports, "M1 with PMR > 200, at most four seats, R point at most 450 mm high");
  AddOutputOptions(c, a->common);
  c->callback([a] { Emit(DriveByReport(*a), a->common); });
}

const CommandRegistration kRegistration(113, Register);

}  // namespace
}  // namespace chassis::cli
