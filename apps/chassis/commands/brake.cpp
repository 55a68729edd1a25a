// chassis brake squeal|sprag|stick-slip|terms: braking-system NVH (book section 5.11): mode-coupling squeal of a
// two-degree-of-freedom pad-disc model (complex eigenvalues against mu, the coalescence mu in closed form), the
// sprag-slip strut (Eqs. 5.55-5.58), the stick-slip oscillator's critical speed, and the terminology table.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "analysis_options.hpp"
#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/nvh/brake_squeal.hpp"
#include "chassis/nvh/friction_oscillators.hpp"
#include "command_registry.hpp"
#include "common.hpp"

namespace chassis::cli {
namespace {

using D = units::Dimension;

struct SquealArgs {
  CommonArgs common;
  std::string f1 = "2506 Hz", f2 = "2520 Hz", m1 = "1 kg", m2 = "1 kg", k12 = "0 N/m", k21 = "1e6 N/m",
              kf = "-1e7 N/m", mu = "0.4";
};

report::Report SquealReport(const SquealArgs& a) {
  nvh::TwoDofCoupling p;
  p.mass1 = ParseBoundedOption("--mass1", a.m1, D::kMass, Range::Positive(1e6), "kg");
  p.mass2 = ParseBoundedOption("--mass2", a.m2, D::kMass, Range::Positive(1e6), "kg");
  const double f1 = ParseBoundedOption("--frequency1", a.f1, D::kFrequency, Range::Positive(1e5), "Hz");
  const double f2 = ParseBoundedOption("--frequency2", a.f2, D::kFrequency, Range::Positive(1e5), "Hz");
  p.k11 = p.mass1 * std::pow(2.0 * kPi * f1, 2.0);
  p.k22 = p.mass2 * std::pow(2.0 * kPi * f2, 2.0);
  p.k12 = ParseBoundedOption("--k12", a.k12, D::kStiffness, Range::Closed(-1e12, 1e12), "N/m");
  p.k21 = ParseBoundedOption("--k21", a.k21, D::kStiffness, Range::Closed(-1e12, 1e12), "N/m");
  p.friction_stiffness =
      ParseBoundedOption("--friction-stiffness", a.kf, D::kStiffness, Range::Closed(-1e12, 1e12), "N/m");
  const double mu = ParseBoundedOption("--friction", a.mu, D::kDimensionless, Range::NonNegative(5.0), "");
  const nvh::TwoDofResult r = nvh::AnalyseTwoDofCoupling(p, mu);

  report::Report rep;
  rep.title = "Mode-coupling squeal of two modes at " + FormatQuantity(f1, D::kFrequency, "Hz") + " and " +
              FormatQuantity(f2, D::kFrequency, "Hz") + ", mu = " + text::FormatNumber(mu, 3);
  auto& j = rep.data;
  j.Number("friction", mu)
      .Add("coalescence_friction", r.coalescence_exists ? std::optional<double>(r.coalescence_mu) : std::nullopt,
           D::kDimensionless, "")
      .Flag("squeal", std::any_of(r.modes.begin(), r.modes.end(), [](const auto& m) { return m.unstable; }));
  auto& modes = j.Rows("modes");
  for (const auto& m : r.modes)
    modes.Row()
        .Add("frequency", m.frequency, D::kFrequency, "Hz")
        .Number("real_part_per_s", m.real_part)
        .Number("damping_ratio", m.damping_ratio)
        .Flag("unstable", m.unstable);
  rep.AddHeadline("Coalescence friction coefficient", {"coalescence_friction"},
                  "mu_c = -((k11/m1 - k22/m2)^2 m1 m2 / (4 k21) + k12) / k_f")
      .AddHeadline("Squeal at this mu", {"squeal"}, "(a mode with a positive real part)");
  rep.tables.push_back({"Complex modes", "modes", {{"frequency", ""}, {"real_part_per_s", ""},
                                                   {"damping_ratio", ""}, {"unstable", ""}}});
  // Frequencies and real parts against mu, up to twice the coalescence (or 1).
  const double top = r.coalescence_exists ? std::min(5.0, 2.0 * r.coalescence_mu) : 1.0;
  auto& sweep = j.Rows("friction_sweep");
  for (int i = 0; i <= 200; ++i) {
    const double m = top * i / 200.0;
    const auto s = nvh::AnalyseTwoDofCoupling(p, m).modes;
    sweep.Row()
        .Number("friction", m)
        .Add("frequency_1", s[0].frequency, D::kFrequency, "Hz")
        .Add("frequency_2", s[1].frequency, D::kFrequency, "Hz")
        .Number("real_part_1_per_s", s[0].real_part)
        .Number("real_part_2_per_s", s[1].real_part);
  }
  rep.curves.push_back({"frequencies", "The two frequencies against mu: they merge at the coalescence",
                        "friction_sweep", "friction", {"frequency_1", "frequency_2"}, "frequency (Hz)", {}, {}});
  rep.curves.push_back({"real_parts", "Real parts of the eigenvalues against mu (positive: squeal)",
                        "friction_sweep", "friction", {"real_part_1_per_s", "real_part_2_per_s"}, "sigma (1/s)",
                        {}, {}});
  rep.assumptions.push_back("undamped two-DoF model M = diag(m1, m2), K = [k11, k12 + mu k_f; k21, k22] with k11, k22 "
                            "from the two frequencies (Hoffmann et al. 2002, book section 5.11.4)");
  return rep;
}

struct SpragArgs {
  CommonArgs common;
  std::string mu = "0.4", load = "1 kN", angle = "30 deg";
};

report::Report SpragReport(const SpragArgs& a) {
  const double mu = ParseBoundedOption("--friction", a.mu, D::kDimensionless, Range::NonNegative(5.0), "");
  const double load = ParseBoundedOption("--load", a.load, D::kForce, Range::NonNegative(1e9), "N");
  const double angle = ParseBoundedOption("--angle", a.angle, D::kAngle, Range{0.0, kPi / 2, true, false}, "deg");
  const nvh::SpragSlip s = nvh::AnalyseSpragSlip(mu, load, angle);
  report::Report rep;
  rep.title = "Sprag-slip strut at " + FormatQuantity(angle, D::kAngle, "deg") + ", mu = " + text::FormatNumber(mu, 3);
  auto& j = rep.data;
  j.Flag("locked", s.locked)
      .Add("friction_force", s.locked ? std::nullopt : std::optional<double>(s.friction_force), D::kForce, "N")
      .Add("normal_force", s.locked ? std::nullopt : std::optional<double>(s.normal_force), D::kForce, "N")
      .Number("margin", s.margin)
      .Add("critical_angle", s.critical_angle, D::kAngle, "deg");
  rep.AddHeadline("Friction force", {"friction_force"}, "F = mu L / (1 - mu tan theta) (book Eq. 5.57)")
      .AddHeadline("Sprag margin", {"margin"}, "1 - mu tan theta (0: the strut locks)")
      .AddHeadline("Critical angle", {"critical_angle"}, "atan(1 / mu)");
  auto& curve = j.Rows("angle_sweep");
  for (int i = 0; i < 90; ++i) {
    const nvh::SpragSlip si = nvh::AnalyseSpragSlip(mu, load, i * kPi / 180.0);
    if (si.locked || si.friction_force > 20.0 * std::max(load, 1.0)) break;
    curve.Row().Add("angle", i * kPi / 180.0, D::kAngle, "deg").Add("friction_force", si.friction_force, D::kForce,
                                                                    "N");
  }
  rep.curves.push_back({"friction_force", "Friction force against the strut angle, up to 20 times the load",
                        "angle_sweep", "angle", {"friction_force"}, "force (N)", {}, {}});
  if (s.locked) rep.warnings.push_back("mu tan theta >= 1: the strut sprags (locks) at this angle");
  return rep;
}

struct StickSlipArgs {
  CommonArgs common;
  std::string mass = "1 kg", stiffness = "10 kN/m", damping = "2 N s/m", mu_s = "0.5", mu_k = "0.3",
              decay = "0.1 m/s", speed = "0.2 m/s";
};

report::Report StickSlipReport(const StickSlipArgs& a) {
  nvh::StickSlipOscillator o;
  o.mass = ParseBoundedOption("--mass", a.mass, D::kMass, Range::Positive(1e6), "kg");
  o.stiffness = ParseBoundedOption("--stiffness", a.stiffness, D::kStiffness, Range::Positive(1e10), "N/m");
  o.damping = ParseBoundedOption("--damping", a.damping, D::kDamping, Range::NonNegative(1e8), "N s/m");
  o.static_friction = ParseBoundedOption("--static-friction", a.mu_s, D::kDimensionless, Range::Positive(5.0), "");
  o.kinetic_friction =
      ParseBoundedOption("--kinetic-friction", a.mu_k, D::kDimensionless, Range::Positive(o.static_friction), "");
  o.decay_speed = ParseBoundedOption("--decay-speed", a.decay, D::kSpeed, Range::Positive(100.0), "m/s");
  const double v = ParseBoundedOption("--speed", a.speed, D::kSpeed, Range::Positive(1e3), "m/s");
  const nvh::StickSlipResult r = nvh::AnalyseStickSlip(o, v);
  report::Report rep;
  rep.title = "Stick-slip oscillator at a sliding speed of " + FormatQuantity(v, D::kSpeed, "m/s");
  auto& j = rep.data;
  j.Number("friction", r.friction)
      .Add("spring_deflection", r.spring_deflection, D::kLength, "mm")
      .Add("effective_damping", r.effective_damping, D::kDamping, "N s/m")
      .Flag("steady", r.steady)
      .Add("critical_speed", r.critical_speed, D::kSpeed, "m/s")
      .Add("natural_frequency", r.natural_frequency, D::kFrequency, "Hz");
  rep.AddHeadline("Steady sliding", {"steady"}, "effective damping c + N mu'(v) > 0")
      .AddHeadline("Critical speed", {"critical_speed"}, "v* = v_c ln(N (mu_s - mu_k) / (c v_c))")
      .AddHeadline("Spring deflection", {"spring_deflection"}, "x = m g mu(v) / k")
      .AddHeadline("Natural frequency", {"natural_frequency"});
  auto& curve = j.Rows("speed_sweep");
  const double top = std::max(2.0 * v, r.critical_speed ? 2.0 * *r.critical_speed : 0.0);
  for (int i = 1; i <= 200; ++i) {
    const auto ri = nvh::AnalyseStickSlip(o, top * i / 200.0);
    curve.Row().Add("speed", top * i / 200.0, D::kSpeed, "m/s").Add("effective_damping", ri.effective_damping,
                                                                     D::kDamping, "N s/m");
  }
  rep.curves.push_back({"effective_damping", "Effective damping against the sliding speed (negative: stick-slip)",
                        "speed_sweep", "speed", {"effective_damping"}, "N s/m", {}, {}});
  if (!r.critical_speed) rep.warnings.push_back("no damping: sliding is never steady under a falling friction law");
  return rep;
}

// Brake noise and vibration terms: commonly quoted frequency ranges, which differ between sources by a factor.
struct Term {
  const char* name;
  const char* range;
  const char* mechanism;
  const char* source;
};
constexpr Term kTerms[] = {
    {"judder", "below about 100 Hz (a low wheel order)", "disc thickness and brake torque variation forced at wheel "
     "orders, felt at the steering wheel and pedal; hot spots", "book section 5.11; Ferodo: below 300 Hz"},
    {"groan", "about 30-600 Hz", "stick-slip of pad and disc at low speed and high pressure",
     "book section 5.11; Kinkaid, O'Reilly and Papadopoulos, J. Sound Vib. 267 (2003)"},
    {"moan", "about 100-600 Hz", "friction-excited suspension and caliper modes (mode coupling at low frequency)",
     "Kinkaid et al. (2003)"},
    {"squeal", "about 1-16 kHz (low 1-5 kHz, high above 5 kHz)", "mode coupling of disc, pad and caliper modes "
     "(binary flutter), sprag-slip", "book section 5.11.4; Kinkaid et al. (2003); Ferodo: 300 Hz-5 kHz"},
    {"wire brush", "about 3-11 kHz", "a random, rotating mode-coupling instability", "Kinkaid et al. (2003)"},
    {"squeak", "above about 5 kHz", "short squeal at low speed, friction-material vibration", "Ferodo"},
};

report::Report TermsReport() {
  report::Report rep;
  rep.title = "Brake noise and vibration: terms and frequency ranges";
  auto& rows = rep.data.Rows("terms");
  for (const Term& t : kTerms)
    rows.Row().Text("name", t.name).Text("range", t.range).Text("mechanism", t.mechanism).Text("source", t.source);
  rep.tables.push_back({"Brake NVH terms", "terms", {{"name", ""}, {"range", ""}, {"mechanism", ""}, {"source", ""}}});
  rep.assumptions.push_back("ranges are those commonly quoted; the sources differ and overlap");
  return rep;
}

void Register(CLI::App& app) {
  auto* b = app.add_subcommand("brake", "Braking-system NVH (book section 5.11): mode-coupling squeal, sprag-slip, "
                                        "stick-slip, terms. Calculators: squeal, sprag, stick-slip, terms");
  b->require_subcommand(1, 1);
  {
    auto* c = b->add_subcommand("squeal", "Mode-coupling squeal of a two-DoF pad-disc model: complex modes, the "
                                          "coalescence friction coefficient");
    auto a = std::make_shared<SquealArgs>();
    c->add_option("--frequency1", a->f1, "Uncoupled frequency of mode 1")->capture_default_str();
    c->add_option("--frequency2", a->f2, "Uncoupled frequency of mode 2")->capture_default_str();
    c->add_option("--mass1", a->m1, "Modal mass 1")->capture_default_str();
    c->add_option("--mass2", a->m2, "Modal mass 2")->capture_default_str();
    c->add_option("--k12", a->k12, "Coupling stiffness k12")->capture_default_str();
    c->add_option("--k21", a->k21, "Coupling stiffness k21")->capture_default_str();
    c->add_option("--friction-stiffness", a->kf, "Friction stiffness k_f added to k12 per unit mu")
        ->capture_default_str();
    c->add_option("--friction", a->mu, "Friction coefficient mu, [0, 5]")->capture_default_str();
    AddOutputOptions(c, a->common);
    c->callback([a] { Emit(SquealReport(*a), a->common); });
  }
  {
    auto* c = b->add_subcommand("sprag", "Sprag-slip strut (book Eqs. 5.55-5.58)");
    auto a = std::make_shared<SpragArgs>();
    c->add_option("--friction", a->mu, "Friction coefficient mu, [0, 5]")->capture_default_str();
    c->add_option("--load", a->load, "Load L on the strut")->capture_default_str();
    c->add_option("--angle", a->angle, "Strut angle theta from the normal, [0, 90) deg")->capture_default_str();
    AddOutputOptions(c, a->common);
    c->callback([a] { Emit(SpragReport(*a), a->common); });
  }
  {
    auto* c = b->add_subcommand("stick-slip", "Stick-slip oscillator with a falling friction law: critical speed");
    auto a = std::make_shared<StickSlipArgs>();
    c->add_option("--mass", a->mass, "Mass m")->capture_default_str();
    c->add_option("--stiffness", a->stiffness, "Spring k")->capture_default_str();
    c->add_option("--damping", a->damping, "Damper c")->capture_default_str();
    c->add_option("--static-friction", a->mu_s, "mu_s")->capture_default_str();
    c->add_option("--kinetic-friction", a->mu_k, "mu_k, <= mu_s")->capture_default_str();
    c->add_option("--decay-speed", a->decay, "v_c of mu = mu_k + (mu_s - mu_k) exp(-v / v_c)")
        ->capture_default_str();
    c->add_option("--speed", a->speed, "Sliding (belt) speed v")->capture_default_str();
    AddOutputOptions(c, a->common);
    c->callback([a] { Emit(StickSlipReport(*a), a->common); });
  }
  {
    auto* c = b->add_subcommand("terms", "Brake NVH terms and frequency ranges, with sources");
    auto a = std::make_shared<CommonArgs>();
    AddOutputOptions(c, *a);
    c->callback([a] { Emit(TermsReport(), *a); });
  }
}

const CommandRegistration kRegistration(97, Register);

}  // namespace
}  // namespace chassis::cli
