// chassis spring air: force, rate and pressure of a polytropic air spring over its travel (book
// section 3.4.1).

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/suspension/spring_types.hpp"
#include "chassis/suspension/wheel_rate.hpp"
#include "common.hpp"
#include "spring_cli.hpp"

namespace chassis::cli::spring_cli {
namespace {

using units::Dimension;

struct AirArgs {
  CommonArgs common;
  std::string area, volume, pressure, atmospheric = "101.325 kPa", travel = "80 mm", compression = "0 mm";
  double index = 1.4;
  int points = 33;
};

}  // namespace

void AddAirSpring(CLI::App* spring) {
  auto* t = spring->add_subcommand(
      "air", "Air spring, p V^n constant: F = (p - p_a) A_e, k = n p A_e^2 / V (book Sect. 3.4.1)");
  auto a = std::make_shared<AirArgs>();
  t->add_option("--effective-area", a->area, "Effective area A_e, e.g. \"150 cm^2\"")->required();
  t->add_option("--volume", a->volume, "Gas volume V_0 at design, e.g. \"2.5 l\"")->required();
  t->add_option("--pressure", a->pressure, "Gauge pressure p_0 - p_a at design, e.g. \"5 bar\"")->required();
  t->add_option("--polytropic-index", a->index, "n: 1.4 adiabatic (ride frequencies), 1 isothermal (slow)")
      ->capture_default_str();
  t->add_option("--atmospheric-pressure", a->atmospheric, "Atmospheric pressure p_a")->capture_default_str();
  t->add_option("--travel", a->travel, "Compression and extension each way for the curve")
      ->capture_default_str();
  t->add_option("--compression", a->compression,
                "The point of the summary and --explain, from design (bump +)")
      ->capture_default_str();
  t->add_option("--points", a->points, "Points of the curve, 3..10001")->capture_default_str();
  AddCommonOptions(t, a->common, false);
  t->callback([a] {
    suspension::AirSpring s;
    s.effective_area = ParseOption("--effective-area", a->area, Dimension::kArea);
    s.gauge_pressure = ParseOption("--pressure", a->pressure, Dimension::kPressure);
    s.atmospheric_pressure = ParseOption("--atmospheric-pressure", a->atmospheric, Dimension::kPressure);
    s.volume = ParseOption("--volume", a->volume, Dimension::kVolume);
    s.polytropic_index = a->index;
    const double travel = ParseOption("--travel", a->travel, Dimension::kLength);
    const double x = ParseOption("--compression", a->compression, Dimension::kLength);
    if (!(s.volume > 0.0 && s.volume <= 0.1))
      throw InputError("--volume " + a->volume + " is outside the allowed range (0, 100] l");
    if (!(a->index >= 1.0 && a->index <= 1.4))
      throw InputError("--polytropic-index " + Cell(a->index) + " is outside the allowed range [1, 1.4]");
    if (!(travel > 0.0 && travel <= 0.5))
      throw InputError("--travel " + a->travel + " is outside the allowed range (0, 500] mm");
    if (!(a->points >= 3 && a->points <= 10001))
      throw InputError("--points " + std::to_string(a->points) + " is outside [3, 10001]");
    // The spring's own parameters first, at design, so that their errors name their options.
    NamingOptions({{"air spring effective area", "--effective-area", a->area},
                   {"air spring gauge pressure", "--pressure", a->pressure},
                   {"atmospheric pressure", "--atmospheric-pressure", a->atmospheric}},
                  [&] { return suspension::AirSpringAt(s, 0.0); });
    auto at = [&](const std::string& option, const std::string& text, double xi) {
      try {
        return suspension::AirSpringAt(s, xi);
      } catch (const InputError& e) {
        throw InputError(option + " " + text + ": " + e.what());
      }
    };
    const suspension::AirSpringPoint p = at("--compression", a->compression, x);

    Report rep;
    rep.title = "Air spring of " + Cell(s.effective_area * 1e4) + " cm^2, " + Cell(s.volume * 1e3) +
                " l at " + Cell(s.gauge_pressure / 1e5) + " bar";
    AddSummary(rep, "Compression", x * 1000.0, "mm");
    AddSummary(rep, "Gauge pressure", p.pressure / 1e5, "bar");
    AddSummary(rep, "Force", p.force, "N");
    AddSummary(rep, "Rate", p.rate / 1000.0, "N/mm");
    auto& j = rep.json;
    j["compression_mm"] = x * 1000.0;
    j["gauge_pressure_bar"] = p.pressure / 1e5;
    j["force_N"] = p.force;
    j["rate_N_mm"] = p.rate / 1000.0;
    // The mass F / g that the spring holds up bounces on it at sqrt(k g / F) / (2 pi).
    if (p.force > 0.0) {
      const double f = suspension::NaturalFrequency(p.rate, p.force / kStandardGravity);
      AddSummary(rep, "Natural frequency of the load it carries", f, "Hz", 3);
      j["natural_frequency_Hz"] = f;
    } else {
      j["natural_frequency_Hz"] = nullptr;
      rep.warnings.push_back("the spring carries no load at this compression (gauge pressure <= 0)");
    }

    Curve cv{"air_spring",
             "Force, rate and gauge pressure against compression (bump positive)",
             {"compression_mm", "force_N", "rate_N_mm", "gauge_pressure_bar"},
             {},
             0,
             {1},
             "N"};
    TextTable table{"Air spring curve", {"Compression mm", "Force N", "Rate N/mm", "Gauge pressure bar"}, {}};
    nlohmann::json points = nlohmann::json::array();
    for (int i = 0; i < a->points; ++i) {
      const double xi = -travel + 2.0 * travel * i / (a->points - 1);
      const auto q = at("--travel", a->travel, xi);
      cv.rows.push_back({xi * 1000.0, q.force, q.rate / 1000.0, q.pressure / 1e5});
      table.rows.push_back({Cell(xi * 1000.0), Cell(q.force), Cell(q.rate / 1000.0), Cell(q.pressure / 1e5)});
      points.push_back({{"compression_mm", xi * 1000.0},
                        {"force_N", q.force},
                        {"rate_N_mm", q.rate / 1000.0},
                        {"gauge_pressure_bar", q.pressure / 1e5}});
    }
    if (cv.rows.front()[1] < 0.0)
      rep.warnings.push_back(
          "at full extension the gauge pressure is negative: the bellows would not stay full");
    j["curve"] = points;
    rep.tables.push_back(std::move(table));
    rep.curves.push_back(std::move(cv));
    rep.explanation = suspension::ExplainAirSpring(s, x);
    Emit(rep, a->common);
  });
}

}  // namespace chassis::cli::spring_cli
