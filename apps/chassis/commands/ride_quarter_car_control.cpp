// chassis ride quarter-car, the studies on a road: ideal skyhook / groundhook against the passive car (spectral),
// a semi-active damper against it (time domain), and the damping trade-off carpet (book sections 3.5.2, 3.13.1).

#include <CLI/CLI.hpp>
#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/ride/damping_study.hpp"
#include "chassis/ride/quarter_car_response.hpp"
#include "ride_cli.hpp"

namespace chassis::cli::ride_cli {
namespace {

using units::Dimension;

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char ch : s) {
    if (ch == sep) {
      out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  return out;
}

ride::SemiActiveControl ParseSemiActive(const std::string& text) {
  const auto parts = Split(text, ':');
  if (parts.size() != 4)
    throw InputError("--semi-active " + text + ": give LAW:GAIN:CMIN:CMAX, e.g. skyhook:3000:300:5000 (N s/m)");
  ride::SemiActiveControl c;
  if (parts[0] == "skyhook") {
    c.law = ride::SemiActiveLaw::kSkyhook;
  } else if (parts[0] == "groundhook") {
    c.law = ride::SemiActiveLaw::kGroundhook;
  } else {
    throw InputError("--semi-active " + text + ": the law is skyhook or groundhook, not '" + parts[0] + "'");
  }
  double* v[3] = {&c.gain, &c.min_damping, &c.max_damping};
  for (int i = 0; i < 3; ++i) {
    try {
      *v[i] = units::ParseQuantity(parts[static_cast<std::size_t>(i) + 1], Dimension::kDimensionless);
    } catch (const InputError&) {
      *v[i] = ParseOption("--semi-active", parts[static_cast<std::size_t>(i) + 1], Dimension::kDamping);
    }
  }
  return c;
}

nlohmann::json RmsJson(const ride::QuarterCarRms& r) {
  return {{"body_acceleration_rms_m_s2", r.body_acceleration},
          {"weighted_acceleration_rms_m_s2", r.weighted_acceleration},
          {"suspension_travel_rms_mm", r.suspension_travel * 1e3},
          {"dynamic_tyre_load_rms_N", r.dynamic_tyre_load}};
}

}  // namespace

void AddStudyOptions(CLI::App* c, QuarterCarStudyArgs& a) {
  c->add_option("--skyhook", a.skyhook, "Ideal skyhook rate C_sky for a spectral comparison, e.g. \"2500 N s/m\"");
  c->add_option("--groundhook", a.groundhook, "Ideal groundhook rate C_gnd for a spectral comparison");
  c->add_option("--semi-active", a.semi_active,
                "A semi-active damper in the time domain, LAW:GAIN:CMIN:CMAX in N s/m, e.g. skyhook:3000:300:5000");
  c->add_flag("--carpet", a.carpet, "The damping trade-off carpet: comfort against road holding (curve carpet)");
  c->add_option("--carpet-springs", a.carpet_springs,
                "Spring rates of the carpet, e.g. \"15 kN/m,22 kN/m,35 kN/m\" (default 0.6, 1 and 1.6 x --spring)");
}

void AddQuarterCarStudies(Report& rep, const QuarterCarStudyArgs& a, const ride::QuarterCarParameters& p,
                          const ride::RoadSpectrum& road, const ride::RoadProfile& profile,
                          const ride::SimulationOptions& sim, const ride::QuarterCarSimulation& passive,
                          Explanation* explain) {
  auto& j = rep.json;
  if (!a.skyhook.empty() || !a.groundhook.empty()) {
    ride::SpectralOptions o;
    o.speed = sim.speed;
    const ride::QuarterCarRms base = ride::SpectralRms(p, road, o);
    if (!a.skyhook.empty()) o.hooks.skyhook = Positive("--skyhook", a.skyhook, Dimension::kDamping);
    if (!a.groundhook.empty()) o.hooks.groundhook = Positive("--groundhook", a.groundhook, Dimension::kDamping);
    const ride::QuarterCarRms hooked = ride::SpectralRms(p, road, o);
    j["hooks"] = {{"skyhook_N_s_m", o.hooks.skyhook}, {"groundhook_N_s_m", o.hooks.groundhook},
                  {"passive", RmsJson(base)}, {"with_hooks", RmsJson(hooked)}};
    TextTable t{"Ideal skyhook " + Cell(o.hooks.skyhook) + " / groundhook " + Cell(o.hooks.groundhook) +
                    " N s/m against the passive car (spectral, book 3.5.2)",
                {"response", "passive", "with hooks", "change %"}, {}};
    auto row = [&](const std::string& name, double x, double y) {
      t.rows.push_back({name, Cell(x), Cell(y), Cell(100.0 * (y / x - 1.0), 3)});
    };
    row("weighted a_w m/s^2", base.weighted_acceleration, hooked.weighted_acceleration);
    row("body acceleration m/s^2", base.body_acceleration, hooked.body_acceleration);
    row("suspension travel mm", base.suspension_travel * 1e3, hooked.suspension_travel * 1e3);
    row("dynamic tyre load N", base.dynamic_tyre_load, hooked.dynamic_tyre_load);
    rep.tables.push_back(std::move(t));
  }
  if (!a.semi_active.empty()) {
    ride::SimulationOptions o = sim;
    o.control = ParseSemiActive(a.semi_active);
    o.record = false;
    const ride::QuarterCarSimulation s = ride::SimulateQuarterCar(p, profile, o, explain);
    nlohmann::json js = {{"law", a.semi_active},
                         {"body_acceleration_rms_m_s2", s.body_acceleration_rms},
                         {"suspension_travel_rms_mm", s.suspension_travel_rms * 1e3},
                         {"dynamic_tyre_load_rms_N", s.dynamic_tyre_load_rms},
                         {"damper_dissipation_J", s.damper_dissipation}};
    if (s.comfort) {
      js["weighted_acceleration_rms_m_s2"] = s.comfort->weighted_rms;
      js["vdv_m_s175"] = s.comfort->vdv;
    }
    j["semi_active"] = js;
    TextTable t{"Semi-active " + a.semi_active + " against the passive damper (time domain, same profile)",
                {"response", "passive", "semi-active"}, {}};
    if (s.comfort && passive.comfort)
      t.rows.push_back({"weighted a_w m/s^2", Cell(passive.comfort->weighted_rms), Cell(s.comfort->weighted_rms)});
    t.rows.push_back({"body acceleration m/s^2", Cell(passive.body_acceleration_rms), Cell(s.body_acceleration_rms)});
    t.rows.push_back({"suspension travel mm", Cell(passive.suspension_travel_rms * 1e3), Cell(s.suspension_travel_rms * 1e3)});
    t.rows.push_back({"dynamic tyre load N", Cell(passive.dynamic_tyre_load_rms), Cell(s.dynamic_tyre_load_rms)});
    rep.tables.push_back(std::move(t));
  }
  if (a.carpet) {
    ride::DampingStudyOptions o;
    o.spectral.speed = sim.speed;
    if (a.carpet_springs.empty()) {
      o.spring_rates = {0.6 * p.spring_stiffness, p.spring_stiffness, 1.6 * p.spring_stiffness};
    } else {
      for (const auto& item : Split(a.carpet_springs, ','))
        o.spring_rates.push_back(Positive("--carpet-springs", item, Dimension::kStiffness));
    }
    const ride::DampingStudy s = ride::StudyDamping(p, road, o, explain);
    Curve carpet{"carpet", "Damping trade-off: dynamic tyre load (road holding) against weighted acceleration (comfort)",
                 {"spring_N_m", "damper_N_s_m", "damping_ratio", "weighted_acceleration_m_s2", "body_acceleration_m_s2",
                  "dynamic_tyre_load_N", "suspension_travel_mm"},
                 {}, 3, {5}, "dynamic tyre load (N)"};
    nlohmann::json points = nlohmann::json::array(), optima = nlohmann::json::array();
    for (const auto& q : s.points) {
      carpet.rows.push_back({q.spring_rate, q.damper_rate, q.damping_ratio, q.weighted_acceleration,
                             q.body_acceleration, q.dynamic_tyre_load, q.suspension_travel * 1e3});
      points.push_back({{"spring_N_m", q.spring_rate}, {"damper_N_s_m", q.damper_rate},
                        {"damping_ratio", q.damping_ratio}, {"weighted_acceleration_m_s2", q.weighted_acceleration},
                        {"dynamic_tyre_load_N", q.dynamic_tyre_load}, {"suspension_travel_mm", q.suspension_travel * 1e3}});
    }
    TextTable t{"Optimum damping per spring rate (spectral, golden-section search)",
                {"K_s kN/m", "C_s comfort N s/m", "a_w m/s^2", "C_s road holding N s/m", "tyre load N"}, {}};
    for (const auto& q : s.optima) {
      optima.push_back({{"spring_N_m", q.spring_rate}, {"comfort_damping_N_s_m", q.comfort_damping},
                        {"comfort_weighted_acceleration_m_s2", q.comfort_value},
                        {"road_holding_damping_N_s_m", q.road_holding_damping},
                        {"road_holding_tyre_load_N", q.road_holding_value}});
      t.rows.push_back({Cell(q.spring_rate / 1e3), Cell(q.comfort_damping), Cell(q.comfort_value),
                        Cell(q.road_holding_damping), Cell(q.road_holding_value)});
    }
    j["damping_study"] = {{"points", points}, {"optima", optima}};
    rep.tables.push_back(std::move(t));
    rep.curves.push_back(std::move(carpet));
  }
}

}  // namespace chassis::cli::ride_cli
