// chassis ride quarter-car: the two-degree-of-freedom quarter car (book section 3.13.1): natural frequencies and
// mode shapes, damped modes, frequency responses and, on an ISO 8608 road, the r.m.s. responses by spectral
// integration and by a time-domain run over a generated profile (Wk-weighted acceleration, VDV).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/ride/quarter_car.hpp"
#include "chassis/ride/quarter_car_response.hpp"
#include "chassis/ride/quarter_car_simulation.hpp"
#include "chassis/ride/road_synthesis.hpp"
#include "ride_cli.hpp"

namespace chassis::cli::ride_cli {
namespace {

using units::Dimension;
constexpr double kKmh = 3.6;

struct Args {
  CommonArgs common;
  std::string sprung_mass, unsprung_mass, spring, tyre, damper, tyre_damping;
  std::string road, kappa, speed = "80 km/h", length = "2 km", spacing = "0.05 m", cobble_pitch;
  std::string f_min = "0.1 Hz", f_max = "50 Hz";
  int points = 200;
  std::uint64_t seed = 1;
  bool no_lift_off = false;
  QuarterCarStudyArgs study;
  std::vector<std::string> events;
};

nlohmann::json Complex(std::complex<double> z) { return {{"magnitude", std::abs(z)}, {"phase_deg", std::arg(z) * 180 / kPi}}; }

void AddRoadResponse(Report& rep, const Args& a, const ride::QuarterCarParameters& p, const ride::RoadSpectrum& road,
                     const std::string& road_name, Explanation* explain) {
  const double v = ParseOption("--speed", a.speed, Dimension::kSpeed);
  if (!(v > 0.0))
    throw InputError("--speed " + a.speed + ": a spectral analysis of the ride on a road needs a speed > 0");
  if (!(p.damping > 0.0))
    throw InputError("--road needs --damper: the undamped quarter car has an infinite response at its natural "
                     "frequencies; give e.g. --damper \"1500 N s/m\"");
  if (explain) ride::ExplainRoadSpectrum(road, v, *explain);
  ride::SpectralOptions so;
  so.speed = v;
  so.curve_points = a.points;
  const ride::QuarterCarRms s = ride::SpectralRms(p, road, so, explain);
  auto& j = rep.json;
  j["road"] = road_name;
  j["psd_n0_m3"] = road.gd_n0;
  j["waviness"] = road.waviness;
  j["speed_kmh"] = v * kKmh;
  j["road_rms_mm"] = s.road_elevation * 1e3;
  j["body_acceleration_rms_m_s2"] = s.body_acceleration;
  j["weighted_acceleration_rms_m_s2"] = s.weighted_acceleration;
  j["suspension_travel_rms_mm"] = s.suspension_travel * 1e3;
  j["dynamic_tyre_load_rms_N"] = s.dynamic_tyre_load;
  j["static_tyre_load_N"] = s.static_tyre_load;
  j["tyre_load_ratio"] = s.tyre_load_ratio;
  j["lift_off_probability"] = s.lift_off_probability;
  j["comfort"] = ride::ComfortReactions(s.weighted_acceleration);
  rep.summary.emplace_back("Road", road_name + " at " + Cell(v * kKmh) + " km/h (r.m.s. " +
                                       Cell(s.road_elevation * 1e3, 3) + " mm in 0.011-2.83 cycles/m)");
  AddSummary(rep, "Body acceleration r.m.s.", s.body_acceleration, "m/s^2");
  AddSummary(rep, "Weighted (Wk) r.m.s. a_w", s.weighted_acceleration, "m/s^2");
  rep.summary.back().second += " (" + text::Join(ride::ComfortReactions(s.weighted_acceleration), " / ") + ")";
  AddSummary(rep, "Suspension travel r.m.s.", s.suspension_travel * 1e3, "mm");
  AddSummary(rep, "Dynamic tyre load r.m.s.", s.dynamic_tyre_load, "N");
  rep.summary.back().second += " (" + Cell(100 * s.tyre_load_ratio, 3) + " % of the static load)";

  Curve psd{"psd", "Response spectra on the road at the speed",
            {"frequency_Hz", "road_m2_per_Hz", "body_acceleration_m2_s4_per_Hz", "weighted_acceleration_m2_s4_per_Hz",
             "suspension_travel_m2_per_Hz", "tyre_load_N2_per_Hz"},
            {}, 0, {2, 3}, "PSD"};
  for (const auto& q : s.psd)
    psd.rows.push_back({q.frequency, q.road, q.body_acceleration, q.weighted_acceleration, q.suspension_travel,
                        q.tyre_load});
  rep.curves.push_back(std::move(psd));

  // Time domain over a generated profile of the same road: the check on the spectral figures, and the VDV.
  ride::SynthesisOptions syn;
  syn.length = Positive("--length", a.length, Dimension::kLength);
  syn.spacing = Positive("--spacing", a.spacing, Dimension::kLength);
  syn.seed = a.seed;
  const ride::RoadProfile profile = ride::GenerateProfile(road, syn);
  ride::SimulationOptions sim;
  sim.speed = v;
  sim.lift_off = !a.no_lift_off;
  sim.settle_time = std::min(2.0, 0.25 * ProfileLength(profile) / v);
  const ride::QuarterCarSimulation t = ride::SimulateQuarterCar(p, profile, sim, explain);
  nlohmann::json jt = {{"length_m", ProfileLength(profile)},
                       {"seed", a.seed},
                       {"duration_s", t.duration},
                       {"body_acceleration_rms_m_s2", t.body_acceleration_rms},
                       {"suspension_travel_rms_mm", t.suspension_travel_rms * 1e3},
                       {"dynamic_tyre_load_rms_N", t.dynamic_tyre_load_rms},
                       {"max_compression_mm", t.max_compression * 1e3},
                       {"max_extension_mm", t.max_extension * 1e3},
                       {"min_tyre_load_N", t.min_tyre_load},
                       {"lift_offs", t.lift_offs},
                       {"airborne_time_s", t.airborne_time},
                       {"road_work_J", t.road_work},
                       {"damper_dissipation_J", t.damper_dissipation},
                       {"energy_change_J", t.energy_change},
                       {"energy_residual_J", t.energy_residual}};
  if (t.comfort) {
    const auto& c = *t.comfort;
    jt["weighted_acceleration_rms_m_s2"] = c.weighted_rms;
    jt["vdv_m_s175"] = c.vdv;
    jt["mtvv_m_s2"] = c.mtvv;
    jt["crest_factor"] = c.crest_factor;
    j["vdv_m_s175"] = c.vdv;
    j["mtvv_m_s2"] = c.mtvv;
    j["crest_factor"] = c.crest_factor;
    AddSummary(rep, "VDV (time domain)", c.vdv, "m/s^1.75");
    rep.summary.back().second += " over " + Cell(c.duration, 3) + " s; MTVV " + Cell(c.mtvv, 3) + " m/s^2, crest factor " +
                                 Cell(c.crest_factor, 3);
  }
  j["time_domain"] = jt;
  TextTable check{"Spectral integration against the time domain (" + Cell(ProfileLength(profile) / 1000, 3) +
                      " km generated profile, seed " + std::to_string(a.seed) + ")",
                  {"response", "spectral", "time domain"}, {}};
  check.rows.push_back({"body acceleration m/s^2", Cell(s.body_acceleration), Cell(t.body_acceleration_rms)});
  if (t.comfort) check.rows.push_back({"weighted a_w m/s^2", Cell(s.weighted_acceleration), Cell(t.comfort->weighted_rms)});
  check.rows.push_back({"suspension travel mm", Cell(s.suspension_travel * 1e3), Cell(t.suspension_travel_rms * 1e3)});
  check.rows.push_back({"dynamic tyre load N", Cell(s.dynamic_tyre_load), Cell(t.dynamic_tyre_load_rms)});
  rep.tables.push_back(std::move(check));
  if (t.lift_offs > 0)
    rep.warnings.push_back("the wheel left the road " + std::to_string(t.lift_offs) + " times (" +
                           Cell(t.airborne_time, 3) + " s airborne): the linear spectral figures overstate the "
                           "tyre load's lower swings");
  AddQuarterCarStudies(rep, a.study, p, road, profile, sim, t, explain);
  Curve trace{"time", "Time-domain run over the generated profile",
              {"time_s", "road_mm", "body_mm", "wheel_mm", "body_acceleration_m_s2", "suspension_travel_mm",
               "tyre_load_N"},
              {}, 0, {4}, "body acceleration (m/s^2)"};
  // Every sample for CSV; the HTML plot gets at most about 4000 points.
  const std::size_t every = a.common.html.empty() ? 1 : std::max<std::size_t>(1, t.time.size() / 4000);
  for (std::size_t i = 0; i < t.time.size(); i += every)
    trace.rows.push_back({t.time[i], t.road[i] * 1e3, t.body_displacement[i] * 1e3, t.wheel_displacement[i] * 1e3,
                          t.body_acceleration[i], t.suspension_travel[i] * 1e3, t.tyre_load[i]});
  rep.curves.push_back(std::move(trace));
}

void Run(const Args& a) {
  ride::QuarterCarParameters p;
  p.sprung_mass = Positive("--sprung-mass", a.sprung_mass, Dimension::kMass);
  p.unsprung_mass = Positive("--unsprung-mass", a.unsprung_mass, Dimension::kMass);
  p.spring_stiffness = Positive("--spring", a.spring, Dimension::kStiffness);
  p.tyre_stiffness = Positive("--tyre", a.tyre, Dimension::kStiffness);
  if (!a.damper.empty()) {
    p.damping = ParseOption("--damper", a.damper, Dimension::kDamping);
    if (!(p.damping >= 0.0)) throw InputError("--damper " + a.damper + ": must be >= 0");
  }
  if (!a.tyre_damping.empty()) {
    p.tyre_damping = ParseOption("--tyre-damping", a.tyre_damping, Dimension::kDamping);
    if (!(p.tyre_damping >= 0.0)) throw InputError("--tyre-damping " + a.tyre_damping + ": must be >= 0");
  }
  ride::CheckQuarterCar(p);
  const double f1 = Positive("--f-min", a.f_min, Dimension::kFrequency);
  const double f2 = Positive("--f-max", a.f_max, Dimension::kFrequency);
  if (!(f2 > f1)) throw InputError("--f-max " + a.f_max + " must be above --f-min " + a.f_min);
  if (a.points < 2 || a.points > 100000)
    throw InputError("--points " + std::to_string(a.points) + " is outside [2, 100000]");

  Report rep;
  rep.title = "Quarter car: M_s " + Cell(p.sprung_mass) + " kg, M_u " + Cell(p.unsprung_mass) + " kg, K_s " +
              Cell(p.spring_stiffness / 1e3) + " kN/m, K_t " + Cell(p.tyre_stiffness / 1e3) + " kN/m, C_s " +
              Cell(p.damping) + " N s/m";
  Explanation* explain = a.common.explain ? &rep.explanation : nullptr;
  const ride::QuarterCarModes m = ride::UndampedModes(p, explain);
  auto& j = rep.json;
  j["sprung_mass_kg"] = p.sprung_mass;
  j["unsprung_mass_kg"] = p.unsprung_mass;
  j["spring_stiffness_N_m"] = p.spring_stiffness;
  j["tyre_stiffness_N_m"] = p.tyre_stiffness;
  j["damping_N_s_m"] = p.damping;
  j["natural_frequencies_Hz"] = {m.body.frequency, m.wheel_hop.frequency};
  j["mode_shapes"] = nlohmann::json::array();
  TextTable modes{"Undamped modes (book Eqs. 3.82-3.84)", {"mode", "f Hz", "Z_s", "Z_u", "Z_u/Z_s"}, {}};
  for (const auto& [name, mode] : {std::pair<std::string, ride::UndampedMode>{"body bounce", m.body},
                                   std::pair<std::string, ride::UndampedMode>{"wheel hop", m.wheel_hop}}) {
    j["mode_shapes"].push_back({{"mode", name}, {"frequency_Hz", mode.frequency}, {"sprung", mode.shape[0]},
                                {"unsprung", mode.shape[1]}, {"amplitude_ratio", mode.amplitude_ratio}});
    modes.rows.push_back({name, Cell(mode.frequency), Cell(mode.shape[0]), Cell(mode.shape[1]),
                          Cell(mode.amplitude_ratio)});
  }
  rep.tables.push_back(std::move(modes));
  AddSummary(rep, "Body natural frequency", m.body.frequency, "Hz");
  AddSummary(rep, "Wheel-hop frequency", m.wheel_hop.frequency, "Hz");
  j["uncoupled_body_frequency_Hz"] = m.uncoupled_body;
  j["uncoupled_wheel_hop_frequency_Hz"] = m.uncoupled_wheel_hop;
  if (!a.cobble_pitch.empty()) {
    // Cobbles of pitch p excite f = v / p: wheel hop at v = f_hop p.
    const double pitch = Positive("--cobble-pitch", a.cobble_pitch, Dimension::kLength);
    const double speed = m.wheel_hop.frequency * pitch;
    j["cobble_pitch_m"] = pitch;
    j["wheel_hop_speed_kmh"] = speed * kKmh;
    j["body_resonance_speed_kmh"] = m.body.frequency * pitch * kKmh;
    AddSummary(rep, "Wheel-hop speed on cobbles", speed * kKmh, "km/h");
    rep.summary.back().second += " (pitch " + Cell(pitch * 1e3) + " mm: f = v / p)";
    if (explain) {
      explain->Section("Wheel hop on cobbles");
      explain->Add({"Speed at which the cobble pitch excites wheel hop", "f = v / p", "v = f_hop p",
                    {{"f_hop", m.wheel_hop.frequency, "Hz"}, {"p", pitch * 1e3, "mm"}}, {"v", speed * kKmh, "km/h"},
                    ""});
    }
  }

  if (p.damping > 0.0 || p.tyre_damping > 0.0) {
    const auto damped = ride::DampedModes(p, explain);
    j["damped_modes"] = nlohmann::json::array();
    TextTable dt{"Damped modes (eigenvalues of the state matrix)", {"mode", "f_n Hz", "f_d Hz", "zeta"}, {}};
    for (std::size_t i = 0; i < damped.size(); ++i) {
      const auto& d = damped[i];
      j["damped_modes"].push_back({{"natural_frequency_Hz", d.natural_frequency},
                                   {"damped_frequency_Hz", d.damped_frequency},
                                   {"damping_ratio", d.damping_ratio},
                                   {"eigenvalue_real", d.eigenvalue.real()},
                                   {"eigenvalue_imag", d.eigenvalue.imag()},
                                   {"oscillatory", d.oscillatory},
                                   {"sprung", Complex(d.shape[0])},
                                   {"unsprung", Complex(d.shape[1])}});
      dt.rows.push_back({std::to_string(i + 1), Cell(d.natural_frequency), Cell(d.damped_frequency),
                         Cell(d.damping_ratio, 3)});
    }
    rep.tables.push_back(std::move(dt));
  }

  // Frequency responses per unit road displacement.
  const auto frf = ride::FrequencyResponse(p, f1, f2, a.points);
  Curve curve{"frf", "Frequency responses per unit road displacement",
              {"frequency_Hz", "body_displacement", "wheel_displacement", "body_acceleration_m_s2_per_m",
               "suspension_travel", "tyre_load_N_per_m"},
              {}, 0, {1, 2, 4}, "gain"};
  nlohmann::json jf = {{"frequency_Hz", nlohmann::json::array()}, {"body_displacement", nlohmann::json::array()},
                       {"wheel_displacement", nlohmann::json::array()},
                       {"body_acceleration_m_s2_per_m", nlohmann::json::array()},
                       {"suspension_travel", nlohmann::json::array()}, {"tyre_load_N_per_m", nlohmann::json::array()},
                       {"body_displacement_phase_deg", nlohmann::json::array()}};
  const bool finite = p.damping > 0.0 || p.tyre_damping > 0.0;
  for (const auto& r : frf) {
    std::vector<double> row{r.frequency, std::abs(r.body_displacement), std::abs(r.wheel_displacement),
                            std::abs(r.body_acceleration), std::abs(r.suspension_travel), std::abs(r.tyre_load)};
    bool ok = true;
    for (double v : row) ok = ok && std::isfinite(v);
    if (!ok) continue;  // exactly at an undamped resonance
    jf["frequency_Hz"].push_back(row[0]);
    jf["body_displacement"].push_back(row[1]);
    jf["wheel_displacement"].push_back(row[2]);
    jf["body_acceleration_m_s2_per_m"].push_back(row[3]);
    jf["suspension_travel"].push_back(row[4]);
    jf["tyre_load_N_per_m"].push_back(row[5]);
    jf["body_displacement_phase_deg"].push_back(std::arg(r.body_displacement) * 180 / kPi);
    curve.rows.push_back(std::move(row));
  }
  j["frequency_response"] = jf;
  rep.curves.push_back(std::move(curve));
  if (!finite) rep.warnings.push_back("no damping: the frequency responses are infinite at the natural frequencies");

  if (!a.events.empty()) {
    const double v = ParseOption("--speed", a.speed, Dimension::kSpeed);
    if (!(v > 0.0)) throw InputError("--speed " + a.speed + ": a run over road events needs a speed > 0");
    AddQuarterCarEvents(rep, a.events, p, v, !a.no_lift_off, explain);
  }
  if (a.road.empty() && a.kappa.empty() && a.study.any())
    throw InputError("--skyhook, --groundhook, --semi-active and --carpet compare rides on a road: add --road");
  if (!a.road.empty() || !a.kappa.empty()) {
    if (!a.road.empty() && !a.kappa.empty()) throw InputError("give --road or --kappa, not both");
    std::string name;
    ride::RoadSpectrum road;
    if (!a.road.empty()) {
      const ride::RoadClass c = ride::ParseRoadClass(a.road);
      road = ride::IsoRoadSpectrum(c);
      name = "ISO 8608 class " + ride::RoadClassName(c);
    } else {
      const double kappa = ParseOption("--kappa", a.kappa, Dimension::kDimensionless);
      road = ride::BookRoadSpectrum(kappa);
      name = "S(n) = " + Cell(kappa) + " n^-2.5 (book Eq. 3.72)";
    }
    AddRoadResponse(rep, a, p, road, name, explain);
  }
  Emit(rep, a.common);
}

}  // namespace

void AddQuarterCar(CLI::App& ride) {
  auto* c = ride.add_subcommand("quarter-car",
                                "Quarter car (book 3.13.1): natural frequencies, mode shapes, damped modes, frequency "
                                "responses; with --road the r.m.s. ride on an ISO 8608 road");
  auto a = std::make_shared<Args>();
  AddOutputOptions(c, a->common);
  c->add_option("--sprung-mass", a->sprung_mass, "Sprung mass M_s, e.g. \"317.5 kg\"")->required();
  c->add_option("--unsprung-mass", a->unsprung_mass, "Unsprung mass M_u, e.g. \"45.4 kg\"")->required();
  c->add_option("--spring", a->spring, "Suspension spring rate at the wheel K_s, e.g. \"22 kN/m\"")->required();
  c->add_option("--tyre", a->tyre, "Tyre vertical stiffness K_t, e.g. \"192 kN/m\"")->required();
  c->add_option("--damper", a->damper, "Damper rate at the wheel C_s, e.g. \"1500 N s/m\" (default: none)");
  c->add_option("--tyre-damping", a->tyre_damping, "Tyre damping C_t (default: none)");
  c->add_option("--road", a->road, "ISO 8608 road class A-H for the r.m.s. responses");
  c->add_option("--kappa", a->kappa, "Or the book's road S(n) = kappa n^-2.5 (Eq. 3.72), kappa in m^3 (cycles/m)^2.5");
  c->add_option("--speed", a->speed, "Speed on the road")->capture_default_str();
  c->add_option("--length", a->length, "Length of the generated road for the time-domain run")->capture_default_str();
  c->add_option("--spacing", a->spacing, "Sample spacing of the generated road")->capture_default_str();
  c->add_option("--seed", a->seed, "Seed of the generated road")->capture_default_str();
  c->add_flag("--no-lift-off", a->no_lift_off, "Time domain: a linear tyre that may pull (no wheel lift-off)");
  c->add_option("--cobble-pitch", a->cobble_pitch, "Cobble pitch for the wheel-hop speed, e.g. \"150 mm\"");
  AddStudyOptions(c, a->study);
  c->add_option("--event", a->events,
                "A road event on a flat road, KIND:POSITION:LENGTH:HEIGHT[:EXTRA] in m, e.g. bump:20:0.5:0.08, "
                "pothole:20:0.6:0.05, kerb:20:0:0.1, cobbles:10:30:0.02:0.15 (repeatable)")
      ->allow_extra_args(false);
  c->add_option("--f-min", a->f_min, "Lowest frequency of the responses")->capture_default_str();
  c->add_option("--f-max", a->f_max, "Highest frequency of the responses")->capture_default_str();
  c->add_option("--points", a->points, "Points of the response curves")->capture_default_str();
  c->callback([a] { Run(*a); });
}

}  // namespace chassis::cli::ride_cli
