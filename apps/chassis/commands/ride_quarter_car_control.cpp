// chassis ride quarter-car, the studies on a road: ideal skyhook / groundhook against the passive car
// (spectral), a semi-active damper against it (time domain), and the damping trade-off carpet (book
// sections 3.5.2, 3.13.1).

#include <CLI/CLI.hpp>
#include <cmath>
#include <utility>
#include <variant>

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
    throw InputError("--semi-active " + text +
                     ": give LAW:GAIN:CMIN:CMAX, e.g. skyhook:3000:300:5000 (N s/m)");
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

// The r.m.s. responses of one spectral run.
void AddRms(report::Object& o, const ride::QuarterCarRms& r) {
  o.Add("body_acceleration_rms", r.body_acceleration, Dimension::kAcceleration, "m/s^2")
      .Add("weighted_acceleration_rms", r.weighted_acceleration, Dimension::kAcceleration, "m/s^2")
      .Add("suspension_travel_rms", r.suspension_travel, Dimension::kLength, "mm")
      .Add("dynamic_tyre_load_rms", r.dynamic_tyre_load, Dimension::kForce, "N");
}

// A "response | before, after (change)" table of two sets of r.m.s. values in the data, `before` and `after`
// the paths of their objects.
report::Table Comparison(const report::Report& rep, const std::string& title, const std::string& before,
                         const std::string& after) {
  report::Table t{title, "", {}};
  for (const auto& [label, field] :
       {std::pair<std::string, std::string>{"weighted a_w", "weighted_acceleration_rms"},
        {"body acceleration", "body_acceleration_rms"},
        {"suspension travel", "suspension_travel_rms"},
        {"dynamic tyre load", "dynamic_tyre_load_rms"}}) {
    const auto x = report::FindPath(rep.data, before + "." + field),
               y = report::FindPath(rep.data, after + "." + field);
    const auto* qx = x ? std::get_if<report::Quantity>(&*x) : nullptr;
    const auto* qy = y ? std::get_if<report::Quantity>(&*y) : nullptr;
    if (!qx || !qy || !qx->si || !qy->si) continue;
    const double change = *qy->si / *qx->si - 1.0;
    t.entries.push_back(
        {label,
         {before + "." + field, after + "." + field},
         std::isfinite(change) ? "(" + ShownText(change, Dimension::kDimensionless, "%", 3) + ")" : ""});
  }
  return t;
}

}  // namespace

void AddStudyOptions(CLI::App* c, QuarterCarStudyArgs& a) {
  c->add_option("--skyhook", a.skyhook,
                "Ideal skyhook rate C_sky for a spectral comparison, e.g. \"2500 N s/m\"");
  c->add_option("--groundhook", a.groundhook, "Ideal groundhook rate C_gnd for a spectral comparison");
  c->add_option(
      "--semi-active", a.semi_active,
      "A semi-active damper in the time domain, LAW:GAIN:CMIN:CMAX in N s/m, e.g. skyhook:3000:300:5000");
  c->add_flag("--carpet", a.carpet,
              "The damping trade-off carpet: comfort against road holding (curve carpet)");
  c->add_option(
      "--carpet-springs", a.carpet_springs,
      "Spring rates of the carpet, e.g. \"15 kN/m,22 kN/m,35 kN/m\" (default 0.6, 1 and 1.6 x --spring)");
}

void AddQuarterCarStudies(report::Report& rep, const QuarterCarStudyArgs& a,
                          const ride::QuarterCarParameters& p, const ride::RoadSpectrum& road,
                          const ride::RoadProfile& profile, const ride::SimulationOptions& sim,
                          Explanation* explain) {
  auto& j = rep.data;
  if (!a.skyhook.empty() || !a.groundhook.empty()) {
    ride::SpectralOptions o;
    o.speed = sim.speed;
    const ride::QuarterCarRms base = ride::SpectralRms(p, road, o);
    if (!a.skyhook.empty()) o.hooks.skyhook = Positive("--skyhook", a.skyhook, Dimension::kDamping);
    if (!a.groundhook.empty())
      o.hooks.groundhook = Positive("--groundhook", a.groundhook, Dimension::kDamping);
    const ride::QuarterCarRms hooked = ride::SpectralRms(p, road, o);
    auto& hooks = j.Child("hooks")
                      .Add("skyhook", o.hooks.skyhook, Dimension::kDamping, "N s/m")
                      .LegacyKey("skyhook_N_s_m")
                      .Add("groundhook", o.hooks.groundhook, Dimension::kDamping, "N s/m")
                      .LegacyKey("groundhook_N_s_m");
    AddRms(hooks.Child("passive"), base);
    AddRms(hooks.Child("with_hooks"), hooked);
    rep.tables.push_back(
        Comparison(rep,
                   "Ideal skyhook " + ShownText(o.hooks.skyhook, Dimension::kDamping, "N s/m", 4) +
                       " / groundhook " + ShownText(o.hooks.groundhook, Dimension::kDamping, "N s/m", 4) +
                       " against the passive car (spectral, book 3.5.2): passive, with hooks",
                   "hooks.passive", "hooks.with_hooks"));
  }
  if (!a.semi_active.empty()) {
    ride::SimulationOptions o = sim;
    o.control = ParseSemiActive(a.semi_active);
    o.record = false;
    const ride::QuarterCarSimulation s = ride::SimulateQuarterCar(p, profile, o, explain);
    auto& semi = j.Child("semi_active")
                     .Text("law", a.semi_active)
                     .Add("body_acceleration_rms", s.body_acceleration_rms, Dimension::kAcceleration, "m/s^2")
                     .Add("suspension_travel_rms", s.suspension_travel_rms, Dimension::kLength, "mm")
                     .Add("dynamic_tyre_load_rms", s.dynamic_tyre_load_rms, Dimension::kForce, "N")
                     .Add("damper_dissipation", s.damper_dissipation, Dimension::kEnergy, "J");
    if (s.comfort)
      semi.Add("weighted_acceleration_rms", s.comfort->weighted_rms, Dimension::kAcceleration, "m/s^2")
          .Add("vdv", s.comfort->vdv, Dimension::kVibrationDose, "m/s^1.75")
          .LegacyKey("vdv_m_s175");
    rep.tables.push_back(
        Comparison(rep,
                   "Semi-active " + a.semi_active +
                       " against the passive damper (time domain, same profile): passive, semi-active",
                   "time_domain", "semi_active"));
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
    auto& study = j.Child("damping_study");
    auto& points = study.Rows("points");
    for (const auto& q : s.points)
      points.Row()
          .Add("spring", q.spring_rate, Dimension::kStiffness, "N/m", 6)
          .LegacyKey("spring_N_m")
          .Add("damper", q.damper_rate, Dimension::kDamping, "N s/m")
          .LegacyKey("damper_N_s_m")
          .Number("damping_ratio", q.damping_ratio)
          .Add("weighted_acceleration", q.weighted_acceleration, Dimension::kAcceleration, "m/s^2")
          .Add("body_acceleration", q.body_acceleration, Dimension::kAcceleration, "m/s^2")
          .Add("dynamic_tyre_load", q.dynamic_tyre_load, Dimension::kForce, "N")
          .Add("suspension_travel", q.suspension_travel, Dimension::kLength, "mm");
    auto& optima = study.Rows("optima");
    for (const auto& q : s.optima)
      optima.Row()
          .Add("spring", q.spring_rate, Dimension::kStiffness, "N/m", 6)
          .LegacyKey("spring_N_m")
          .Add("comfort_damping", q.comfort_damping, Dimension::kDamping, "N s/m")
          .LegacyKey("comfort_damping_N_s_m")
          .Add("comfort_weighted_acceleration", q.comfort_value, Dimension::kAcceleration, "m/s^2")
          .Add("road_holding_damping", q.road_holding_damping, Dimension::kDamping, "N s/m")
          .LegacyKey("road_holding_damping_N_s_m")
          .Add("road_holding_tyre_load", q.road_holding_value, Dimension::kForce, "N");
    rep.tables.push_back({"Optimum damping per spring rate (spectral, golden-section search)",
                          "damping_study.optima",
                          {{"spring", "K_s N/m"},
                           {"comfort_damping", "C_s comfort N s/m"},
                           {"comfort_weighted_acceleration", "a_w m/s^2"},
                           {"road_holding_damping", "C_s road holding N s/m"},
                           {"road_holding_tyre_load", "tyre load N"}}});
    rep.curves.push_back(
        {"carpet",
         "Damping trade-off: dynamic tyre load (road holding) against weighted acceleration (comfort)",
         "damping_study.points",
         "weighted_acceleration",
         {"dynamic_tyre_load"},
         "dynamic tyre load (N)",
         {},
         {}});
  }
}

}  // namespace chassis::cli::ride_cli
