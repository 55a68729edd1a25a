// chassis ride quarter-car: the two-degree-of-freedom quarter car (book section 3.13.1): natural frequencies
// and mode shapes, damped modes, frequency responses and, on an ISO 8608 road, the r.m.s. responses by
// spectral integration and by a time-domain run over a generated profile (Wk-weighted acceleration, VDV).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/ride/quarter_car.hpp"
#include "chassis/ride/quarter_car_response.hpp"
#include "chassis/ride/quarter_car_simulation.hpp"
#include "chassis/ride/road_synthesis.hpp"
#include "ride_cli.hpp"

namespace chassis::cli::ride_cli {
namespace {

using report::Object;
using units::Dimension;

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

// A complex mode-shape amplitude as its magnitude and phase.
void AddComplex(Object& o, const std::string& stem, std::complex<double> z) {
  o.Child(stem).Number("magnitude", std::abs(z)).Add("phase", std::arg(z), Dimension::kAngle, "deg");
}

// The time-domain run over a generated profile of the road: the check on the spectral figures, and the VDV.
void AddTimeDomain(report::Report& rep, const ride::RoadProfile& profile, std::uint64_t seed,
                   const ride::QuarterCarSimulation& t) {
  auto& td = rep.data.Child("time_domain")
                 .Add("length", ProfileLength(profile), Dimension::kLength, "m")
                 .Integer("seed", static_cast<std::int64_t>(seed))
                 .Add("duration", t.duration, Dimension::kTime, "s")
                 .Add("body_acceleration_rms", t.body_acceleration_rms, Dimension::kAcceleration, "m/s^2")
                 .Add("suspension_travel_rms", t.suspension_travel_rms, Dimension::kLength, "mm")
                 .Add("dynamic_tyre_load_rms", t.dynamic_tyre_load_rms, Dimension::kForce, "N")
                 .Add("max_compression", t.max_compression, Dimension::kLength, "mm")
                 .Add("max_extension", t.max_extension, Dimension::kLength, "mm")
                 .Add("min_tyre_load", t.min_tyre_load, Dimension::kForce, "N")
                 .Integer("lift_offs", t.lift_offs)
                 .Add("airborne_time", t.airborne_time, Dimension::kTime, "s")
                 .Add("road_work", t.road_work, Dimension::kEnergy, "J")
                 .Add("damper_dissipation", t.damper_dissipation, Dimension::kEnergy, "J")
                 .Add("energy_change", t.energy_change, Dimension::kEnergy, "J")
                 .Add("energy_residual", t.energy_residual, Dimension::kEnergy, "J");
  if (!t.comfort) return;
  const auto& c = *t.comfort;
  td.Add("weighted_acceleration_rms", c.weighted_rms, Dimension::kAcceleration, "m/s^2")
      .Add("vdv", c.vdv, Dimension::kVibrationDose, "m/s^1.75")
      .LegacyKey("vdv_m_s175")
      .Add("mtvv", c.mtvv, Dimension::kAcceleration, "m/s^2", 3)
      .Number("crest_factor", c.crest_factor, 3);
  // The comfort figures of the run at the top too, where the spectral ones are.
  rep.data
      .Add("vdv", c.vdv, Dimension::kVibrationDose, "m/s^1.75")
      .LegacyKey("vdv_m_s175")
      .Add("mtvv", c.mtvv, Dimension::kAcceleration, "m/s^2", 3)
      .Number("crest_factor", c.crest_factor, 3);
  rep.AddHeadline("VDV (time domain)", {"vdv", "mtvv", "crest_factor"},
                  "{0} over " + ShownText(c.duration, Dimension::kTime, "s", 3) +
                      "; MTVV {1}, crest factor {2}");
}

void AddRoadResponse(report::Report& rep, const Args& a, const ride::QuarterCarParameters& p,
                     const ride::RoadSpectrum& road, const std::string& road_name, Explanation* explain) {
  const double v = ParseOption("--speed", a.speed, Dimension::kSpeed);
  if (!(v > 0.0))
    throw InputError("--speed " + a.speed + ": a spectral analysis of the ride on a road needs a speed > 0");
  if (!(p.damping > 0.0))
    throw InputError(
        "--road needs --damper: the undamped quarter car has an infinite response at its natural "
        "frequencies; give e.g. --damper \"1500 N s/m\"");
  if (explain) ride::ExplainRoadSpectrum(road, v, *explain);
  ride::SpectralOptions so;
  so.speed = v;
  so.curve_points = a.points;
  const ride::QuarterCarRms s = ride::SpectralRms(p, road, so, explain);
  const auto comfort = ride::ComfortReactions(s.weighted_acceleration);
  auto& j = rep.data;
  j.Text("road", road_name)
      .Add("psd_n0", road.gd_n0, Dimension::kRoadPsd, "m^3")
      .Number("waviness", road.waviness)
      .Add("speed", v, Dimension::kSpeed, "km/h")
      .Add("road_rms", s.road_elevation, Dimension::kLength, "mm", 3)
      .Add("body_acceleration_rms", s.body_acceleration, Dimension::kAcceleration, "m/s^2")
      .Add("weighted_acceleration_rms", s.weighted_acceleration, Dimension::kAcceleration, "m/s^2")
      .Add("suspension_travel_rms", s.suspension_travel, Dimension::kLength, "mm")
      .Add("dynamic_tyre_load_rms", s.dynamic_tyre_load, Dimension::kForce, "N")
      .Add("static_tyre_load", s.static_tyre_load, Dimension::kForce, "N")
      .Number("tyre_load_ratio", s.tyre_load_ratio, 3)
      .Number("lift_off_probability", s.lift_off_probability)
      .Texts("comfort", comfort);
  rep.AddHeadline("Road", {"speed", "road_rms"},
                  road_name + " at {0} (r.m.s. {1} in " + text::FormatNumber(ride::kIsoBandLow, 3) + "-" +
                      ShownText(ride::kIsoBandHigh, Dimension::kSpatialFrequency, "cycles/m", 3) + ")")
      .AddHeadline("Body acceleration r.m.s.", {"body_acceleration_rms"})
      .AddHeadline("Weighted (Wk) r.m.s. a_w", {"weighted_acceleration_rms"},
                   "(" + text::Join(comfort, " / ") + ")")
      .AddHeadline("Suspension travel r.m.s.", {"suspension_travel_rms"})
      .AddHeadline("Dynamic tyre load r.m.s.", {"dynamic_tyre_load_rms", {"tyre_load_ratio", "%"}},
                   "{0} ({1} of the static load)");
  if (ViewRows(a.common)) {
    auto& psd = j.Rows("psd_curve");
    for (const auto& q : s.psd)
      psd.Row()
          .Add("frequency", q.frequency, Dimension::kFrequency, "Hz")
          .Add("road", q.road, Dimension::kDisplacementPsd, "m^2/Hz")
          .Add("body_acceleration", q.body_acceleration, Dimension::kAccelerationPsd, "m^2/s^4/Hz")
          .LegacyKey("body_acceleration_m2_s4_per_Hz")
          .Add("weighted_acceleration", q.weighted_acceleration, Dimension::kAccelerationPsd, "m^2/s^4/Hz")
          .LegacyKey("weighted_acceleration_m2_s4_per_Hz")
          .Add("suspension_travel", q.suspension_travel, Dimension::kDisplacementPsd, "m^2/Hz")
          .Number("tyre_load", q.tyre_load)  // N^2/Hz: core's units table has no force spectral density
          .LegacyKey("tyre_load_N2_per_Hz");
    rep.curves.push_back({"psd",
                          "Response spectra on the road at the speed",
                          "psd_curve",
                          "frequency",
                          {"body_acceleration", "weighted_acceleration"},
                          "PSD",
                          {},
                          {}});
  }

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
  ride::SimulationOptions passive = sim;
  passive.record = ViewRows(a.common);
  const ride::QuarterCarSimulation t = ride::SimulateQuarterCar(p, profile, passive, explain);
  AddTimeDomain(rep, profile, a.seed, t);
  report::Table check{"Spectral integration against the time domain (" +
                          ShownText(ProfileLength(profile), Dimension::kLength, "km", 3) +
                          " generated profile, seed " + std::to_string(a.seed) + "): spectral, time domain",
                      "",
                      {}};
  for (const auto& [label, field] :
       {std::pair<std::string, std::string>{"body acceleration", "body_acceleration_rms"},
        {"weighted a_w", "weighted_acceleration_rms"},
        {"suspension travel", "suspension_travel_rms"},
        {"dynamic tyre load", "dynamic_tyre_load_rms"}})
    check.entries.push_back({label, {field, "time_domain." + field}, ""});
  rep.tables.push_back(std::move(check));
  if (t.lift_offs > 0)
    rep.warnings.push_back("the wheel left the road " + std::to_string(t.lift_offs) + " times (" +
                           ShownText(t.airborne_time, Dimension::kTime, "s", 3) +
                           " airborne): the linear spectral "
                           "figures overstate the tyre load's lower swings");
  AddQuarterCarStudies(rep, a.study, p, road, profile, sim, explain);
  if (ViewRows(a.common)) {
    AddTimeHistory(j, "time_history", t, SampleStride(a.common, t.time.size()));
    rep.curves.push_back({"time",
                          "Time-domain run over the generated profile",
                          "time_history",
                          "time",
                          {"body_acceleration"},
                          "body acceleration (m/s^2)",
                          {},
                          {}});
  }
}

// Frequency responses per unit road displacement, kept where they are finite (an undamped car's are not at
// its natural frequencies).
void AddFrequencyResponse(report::Report& rep, const Args& a, const ride::QuarterCarParameters& p, double f1,
                          double f2) {
  std::vector<ride::QuarterCarFrf> frf;
  for (const auto& r : ride::FrequencyResponse(p, f1, f2, a.points)) {
    bool ok = true;
    for (double v : {r.frequency, std::abs(r.body_displacement), std::abs(r.wheel_displacement),
                     std::abs(r.body_acceleration), std::abs(r.suspension_travel), std::abs(r.tyre_load)})
      ok = ok && std::isfinite(v);
    if (ok) frf.push_back(r);
  }
  std::vector<double> f, body, wheel, acceleration, travel, load, phase;
  for (const auto& r : frf) {
    f.push_back(r.frequency);
    body.push_back(std::abs(r.body_displacement));
    wheel.push_back(std::abs(r.wheel_displacement));
    acceleration.push_back(std::abs(r.body_acceleration));
    travel.push_back(std::abs(r.suspension_travel));
    load.push_back(std::abs(r.tyre_load));
    phase.push_back(std::arg(r.body_displacement));
  }
  rep.data.Child("frequency_response")
      .List("frequency", f, Dimension::kFrequency, "Hz")
      .List("body_displacement", body, Dimension::kDimensionless, "")
      .List("wheel_displacement", wheel, Dimension::kDimensionless, "")
      .List("body_acceleration", acceleration, Dimension::kAccelerationPerLength, "m/s^2/m")
      .LegacyKey("body_acceleration_m_s2_per_m")
      .List("suspension_travel", travel, Dimension::kDimensionless, "")
      .List("tyre_load", load, Dimension::kStiffness, "N/m")
      .List("body_displacement_phase", phase, Dimension::kAngle, "deg");
  if (!ViewRows(a.common)) return;
  auto& rows = rep.data.Rows("frf_curve");
  for (std::size_t i = 0; i < f.size(); ++i)
    rows.Row()
        .Add("frequency", f[i], Dimension::kFrequency, "Hz")
        .Number("body_displacement", body[i])
        .Number("wheel_displacement", wheel[i])
        .Add("body_acceleration", acceleration[i], Dimension::kAccelerationPerLength, "m/s^2/m")
        .LegacyKey("body_acceleration_m_s2_per_m")
        .Number("suspension_travel", travel[i])
        .Add("tyre_load", load[i], Dimension::kStiffness, "N/m");
  rep.curves.push_back({"frf",
                        "Frequency responses per unit road displacement",
                        "frf_curve",
                        "frequency",
                        {"body_displacement", "wheel_displacement", "suspension_travel"},
                        "gain",
                        {},
                        {}});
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

  report::Report rep;
  rep.title = "Quarter car: M_s " + ShownText(p.sprung_mass, Dimension::kMass, "kg", 4) + ", M_u " +
              ShownText(p.unsprung_mass, Dimension::kMass, "kg", 4) + ", K_s " +
              ShownText(p.spring_stiffness, Dimension::kStiffness, "kN/m", 4) + ", K_t " +
              ShownText(p.tyre_stiffness, Dimension::kStiffness, "kN/m", 4) + ", C_s " +
              ShownText(p.damping, Dimension::kDamping, "N s/m", 4);
  Explanation* explain = WantsExplanation(a.common) ? &rep.explanation : nullptr;
  const ride::QuarterCarModes m = ride::UndampedModes(p, explain);
  auto& j = rep.data;
  j.Add("sprung_mass", p.sprung_mass, Dimension::kMass, "kg")
      .Add("unsprung_mass", p.unsprung_mass, Dimension::kMass, "kg")
      .Add("spring_stiffness", p.spring_stiffness, Dimension::kStiffness, "N/m")
      .LegacyKey("spring_stiffness_N_m")
      .Add("tyre_stiffness", p.tyre_stiffness, Dimension::kStiffness, "N/m")
      .LegacyKey("tyre_stiffness_N_m")
      .Add("damping", p.damping, Dimension::kDamping, "N s/m")
      .LegacyKey("damping_N_s_m")
      .List("natural_frequencies", {m.body.frequency, m.wheel_hop.frequency}, Dimension::kFrequency, "Hz");
  auto& shapes = j.Rows("mode_shapes");
  for (const auto& [name, mode] : {std::pair<std::string, ride::UndampedMode>{"body bounce", m.body},
                                   std::pair<std::string, ride::UndampedMode>{"wheel hop", m.wheel_hop}})
    shapes.Row()
        .Text("mode", name)
        .Add("frequency", mode.frequency, Dimension::kFrequency, "Hz")
        .Number("sprung", mode.shape[0])
        .Number("unsprung", mode.shape[1])
        .Number("amplitude_ratio", mode.amplitude_ratio);
  rep.tables.push_back({"Undamped modes (book Eqs. 3.82-3.84)",
                        "mode_shapes",
                        {{"mode", "mode"},
                         {"frequency", "f Hz"},
                         {"sprung", "Z_s"},
                         {"unsprung", "Z_u"},
                         {"amplitude_ratio", "Z_u/Z_s"}}});
  j.Add("uncoupled_body_frequency", m.uncoupled_body, Dimension::kFrequency, "Hz")
      .Add("uncoupled_wheel_hop_frequency", m.uncoupled_wheel_hop, Dimension::kFrequency, "Hz");
  rep.AddHeadline("Natural frequencies", {"natural_frequencies"}, "(body bounce, wheel hop)");
  if (!a.cobble_pitch.empty()) {
    // Cobbles of pitch p excite f = v / p: wheel hop at v = f_hop p.
    const double pitch = Positive("--cobble-pitch", a.cobble_pitch, Dimension::kLength);
    const double speed = m.wheel_hop.frequency * pitch;
    j.Add("cobble_pitch", pitch, Dimension::kLength, "m")
        .Add("wheel_hop_speed", speed, Dimension::kSpeed, "km/h")
        .Add("body_resonance_speed", m.body.frequency * pitch, Dimension::kSpeed, "km/h");
    rep.AddHeadline("Wheel-hop speed on cobbles", {"wheel_hop_speed", {"cobble_pitch", "mm"}},
                    "{0} (pitch {1}: f = v / p)");
    if (explain) {
      explain->Section("Wheel hop on cobbles");
      explain->Add({"Speed at which the cobble pitch excites wheel hop",
                    "f = v / p",
                    "v = f_hop p",
                    {{"f_hop", m.wheel_hop.frequency, "Hz"}, Shown("p", pitch, Dimension::kLength, "mm")},
                    Shown("v", speed, Dimension::kSpeed, "km/h"),
                    ""});
    }
  }

  if (p.damping > 0.0 || p.tyre_damping > 0.0) {
    auto& damped = j.Rows("damped_modes");
    for (const auto& d : ride::DampedModes(p, explain)) {
      auto& row = damped.Row()
                      .Add("natural_frequency", d.natural_frequency, Dimension::kFrequency, "Hz")
                      .Add("damped_frequency", d.damped_frequency, Dimension::kFrequency, "Hz")
                      .Number("damping_ratio", d.damping_ratio, 3)
                      .Add("eigenvalue_real", d.eigenvalue.real(), Dimension::kInverseTime, "1/s")
                      .LegacyKey("eigenvalue_real")
                      .Add("eigenvalue_imag", d.eigenvalue.imag(), Dimension::kInverseTime, "1/s")
                      .LegacyKey("eigenvalue_imag")
                      .Flag("oscillatory", d.oscillatory);
      AddComplex(row, "sprung", d.shape[0]);
      AddComplex(row, "unsprung", d.shape[1]);
    }
    rep.tables.push_back({"Damped modes (eigenvalues of the state matrix)",
                          "damped_modes",
                          {{"natural_frequency", "f_n Hz"},
                           {"damped_frequency", "f_d Hz"},
                           {"damping_ratio", "zeta"},
                           {"oscillatory", "oscillatory"}}});
  }

  AddFrequencyResponse(rep, a, p, f1, f2);
  if (!(p.damping > 0.0 || p.tyre_damping > 0.0))
    rep.warnings.push_back("no damping: the frequency responses are infinite at the natural frequencies");

  if (!a.events.empty()) {
    const double v = ParseOption("--speed", a.speed, Dimension::kSpeed);
    if (!(v > 0.0)) throw InputError("--speed " + a.speed + ": a run over road events needs a speed > 0");
    AddQuarterCarEvents(rep, a.common, a.events, p, v, !a.no_lift_off, explain);
  }
  if (a.road.empty() && a.kappa.empty() && a.study.any())
    throw InputError(
        "--skyhook, --groundhook, --semi-active and --carpet compare rides on a road: add --road");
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
      name = "S(n) = " + text::FormatNumber(kappa) + " n^-2.5 (book Eq. 3.72)";
    }
    AddRoadResponse(rep, a, p, road, name, explain);
  }
  Emit(rep, a.common);
}

}  // namespace

void AddQuarterCar(CLI::App& ride) {
  auto* c = ride.add_subcommand(
      "quarter-car",
      "Quarter car (book 3.13.1): natural frequencies, mode shapes, damped modes, frequency "
      "responses; with --road the r.m.s. ride on an ISO 8608 road");
  auto a = std::make_shared<Args>();
  AddOutputOptions(c, a->common);
  c->add_option("--sprung-mass", a->sprung_mass, "Sprung mass M_s, e.g. \"317.5 kg\"")->required();
  c->add_option("--unsprung-mass", a->unsprung_mass, "Unsprung mass M_u, e.g. \"45.4 kg\"")->required();
  c->add_option("--spring", a->spring, "Suspension spring rate at the wheel K_s, e.g. \"22 kN/m\"")
      ->required();
  c->add_option("--tyre", a->tyre, "Tyre vertical stiffness K_t, e.g. \"192 kN/m\"")->required();
  c->add_option("--damper", a->damper, "Damper rate at the wheel C_s, e.g. \"1500 N s/m\" (default: none)");
  c->add_option("--tyre-damping", a->tyre_damping, "Tyre damping C_t (default: none)");
  c->add_option("--road", a->road, "ISO 8608 road class A-H for the r.m.s. responses");
  c->add_option("--kappa", a->kappa,
                "Or the book's road S(n) = kappa n^-2.5 (Eq. 3.72), kappa in m^3 (cycles/m)^2.5");
  c->add_option("--speed", a->speed, "Speed on the road")->capture_default_str();
  c->add_option("--length", a->length, "Length of the generated road for the time-domain run")
      ->capture_default_str();
  c->add_option("--spacing", a->spacing, "Sample spacing of the generated road")->capture_default_str();
  c->add_option("--seed", a->seed, "Seed of the generated road")->capture_default_str();
  c->add_flag("--no-lift-off", a->no_lift_off,
              "Time domain: a linear tyre that may pull (no wheel lift-off)");
  c->add_option("--cobble-pitch", a->cobble_pitch, "Cobble pitch for the wheel-hop speed, e.g. \"150 mm\"");
  AddStudyOptions(c, a->study);
  c->add_option(
       "--event", a->events,
       "A road event on a flat road, KIND:POSITION:LENGTH:HEIGHT[:EXTRA] in m, e.g. bump:20:0.5:0.08, "
       "pothole:20:0.6:0.05, kerb:20:0:0.1, cobbles:10:30:0.02:0.15 (repeatable)")
      ->allow_extra_args(false);
  c->add_option("--f-min", a->f_min, "Lowest frequency of the responses")->capture_default_str();
  c->add_option("--f-max", a->f_max, "Highest frequency of the responses")->capture_default_str();
  c->add_option("--points", a->points, "Points of the response curves")->capture_default_str();
  c->callback([a] { Run(*a); });
}

}  // namespace chassis::cli::ride_cli
