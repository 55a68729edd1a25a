// chassis vibration isolation: mounts for a target isolation efficiency at a forcing frequency (book section
// 5.9.2, "90 % isolation at idle"), or the efficiency of given mounts; the transmissibility curve (Eq. 5.33) and,
// with an intermediate mass, the two-stage isolator.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/nvh/isolation.hpp"
#include "chassis/ride/single_dof.hpp"
#include "vibration_cli.hpp"

namespace chassis::cli::vibration_cli {
namespace {

using D = units::Dimension;

struct IsolationArgs {
  CommonArgs common;
  std::string mass, frequency, speed, efficiency = "90%", damping_ratio = "0.05", stiffness;
  double order = 2.0;
  int mounts = 4;
  std::string intermediate_mass, second_stiffness;
};

report::Report IsolationReport(const IsolationArgs& a) {
  const double m = ParseBoundedOption("--mass", a.mass, D::kMass, Range::Positive(1e6), "kg");
  const double zeta = Ratio("--damping-ratio", a.damping_ratio, Range::NonNegative(2.0));
  if (a.frequency.empty() == a.speed.empty())
    throw InputError("--frequency or --speed: give one (the forcing frequency, or the engine speed with --order)");
  double f = 0.0;
  std::string source;
  if (!a.frequency.empty()) {
    f = ParseBoundedOption("--frequency", a.frequency, D::kFrequency, Range::Positive(1e5), "Hz");
    source = "at " + FormatQuantity(f, D::kFrequency, "Hz");
  } else {
    const double w = ParseBoundedOption("--speed", a.speed, D::kAngularSpeed, Range::Positive(5000.0), "rpm");
    if (!(a.order > 0.0 && a.order <= 48.0))
      throw InputError("--order " + text::FormatNumber(a.order) + " is outside the allowed range (0, 48]");
    f = a.order * w / (2.0 * kPi);
    source = "order " + text::FormatNumber(a.order) + " at " + FormatQuantity(w, D::kAngularSpeed, "rpm");
  }
  if (a.mounts < 1 || a.mounts > 100)
    throw InputError("--mounts " + std::to_string(a.mounts) + " is outside the allowed range [1, 100]");

  report::Report rep;
  rep.title = "Vibration isolation of " + FormatQuantity(m, D::kMass, "kg") + ", " + source;
  auto& j = rep.data;
  j.Add("mass", m, D::kMass, "kg").Add("forcing_frequency", f, D::kFrequency, "Hz").Number("damping_ratio", zeta)
      .Integer("mounts", a.mounts);
  double k = 0.0;
  if (a.stiffness.empty()) {
    const double e = Ratio("--efficiency", a.efficiency, Range::Open(0.0, 1.0));
    const nvh::IsolatorDesign d = nvh::DesignIsolator(m, f, e, zeta, a.mounts);
    k = d.total_stiffness;
    j.Add("target_efficiency", e, D::kDimensionless, "%");
    j.Child("design")
        .Number("frequency_ratio", d.frequency_ratio)
        .Add("natural_frequency", d.natural_frequency, D::kFrequency, "Hz")
        .Add("total_stiffness", d.total_stiffness, D::kStiffness, "kN/m")
        .Add("stiffness_per_mount", d.stiffness_per_mount, D::kStiffness, "kN/m")
        .Add("damping_per_mount", d.damping_per_mount, D::kDamping, "N s/m")
        .Add("static_deflection", d.static_deflection, D::kLength, "mm");
    rep.AddHeadline("Highest mounted natural frequency", {"design.natural_frequency"},
                    "f / r for the target efficiency")
        .AddHeadline("Stiffness in all, per mount", {"design.total_stiffness", "design.stiffness_per_mount"},
                     "(the largest that isolates enough)")
        .AddHeadline("Static deflection", {"design.static_deflection"}, "m g / k");
  } else {
    k = ParseBoundedOption("--stiffness", a.stiffness, D::kStiffness, Range::Positive(1e10), "kN/m");
  }
  const double fn = std::sqrt(k / m) / (2.0 * kPi), r = f / fn;
  if (zeta == 0.0 && std::abs(r - 1.0) < 1e-12)
    throw InputError("--stiffness " + a.stiffness + ": the undamped mounts resonate at the forcing frequency");
  const double t = ride::Transmissibility(r, zeta);
  j.Child("result")
      .Add("natural_frequency", fn, D::kFrequency, "Hz")
      .Number("frequency_ratio", r)
      .Number("transmissibility", t)
      .Add("efficiency", 1.0 - t, D::kDimensionless, "%");
  rep.AddHeadline("Frequency ratio", {"result.frequency_ratio"}, "r = f / f_n (isolation needs r > sqrt 2)")
      .AddHeadline("Transmissibility", {"result.transmissibility"}, "(book Eq. 5.33)")
      .AddHeadline("Isolation efficiency", {"result.efficiency"}, "E = 1 - T (book Eq. 5.34)");
  if (t >= 1.0) rep.warnings.push_back("the mounts amplify: the forcing frequency is below sqrt 2 f_n");

  const bool two_stage = !a.intermediate_mass.empty() || !a.second_stiffness.empty();
  nvh::TwoStageIsolator ts;
  if (two_stage) {
    if (a.intermediate_mass.empty() || a.second_stiffness.empty())
      throw InputError("--intermediate-mass and --second-stiffness: give both for a two-stage isolator");
    ts = {m, k, zeta * 2.0 * std::sqrt(k * m),
          ParseBoundedOption("--intermediate-mass", a.intermediate_mass, D::kMass, Range::Positive(1e6), "kg"), 0.0,
          0.0};
    ts.stiffness2 = ParseBoundedOption("--second-stiffness", a.second_stiffness, D::kStiffness,
                                       Range::Positive(1e10), "kN/m");
    ts.damping2 = zeta * 2.0 * std::sqrt(ts.stiffness2 * ts.mass2);
    const auto fns = nvh::TwoStageNaturalFrequencies(ts);
    const double t2 = nvh::TwoStageTransmissibility(ts, f);
    j.Child("two_stage")
        .Add("intermediate_mass", ts.mass2, D::kMass, "kg")
        .Add("second_stiffness", ts.stiffness2, D::kStiffness, "kN/m")
        .List("natural_frequencies", fns, D::kFrequency, "Hz")
        .Number("transmissibility", t2)
        .Add("efficiency", 1.0 - t2, D::kDimensionless, "%");
    rep.AddHeadline("Two-stage transmissibility", {"two_stage.transmissibility"}, "(same damping ratio per stage)");
  }

  // Transmissibility against frequency from 0 to 2 f (or 6 f_n): the design's damping and undamped.
  auto& curve = j.Rows("transmissibility_curve");
  const double top = std::max(2.0 * f, 6.0 * fn);
  for (int i = 0; i <= 600; ++i) {
    const double fi = top * i / 600.0, ri = fi / fn;
    auto& row = curve.Row();
    row.Add("frequency", fi, D::kFrequency, "Hz").Number("frequency_ratio", ri)
        .Add("transmissibility", (zeta == 0.0 && std::abs(ri - 1.0) < 1e-9) ? std::nullopt
                                                                             : Finite(ride::Transmissibility(ri, zeta)),
             D::kDimensionless, "")
        .Add("undamped", std::abs(ri - 1.0) < 1e-9 ? std::nullopt : Finite(ride::Transmissibility(ri, 0.0)),
             D::kDimensionless, "");
    if (two_stage) {
      std::optional<double> v;
      try {
        v = nvh::TwoStageTransmissibility(ts, fi);
      } catch (const InputError&) {  // an undamped natural frequency on the grid: a gap in the curve
      }
      row.Add("two_stage", v, D::kDimensionless, "");
    }
  }
  std::vector<std::string> ys{"transmissibility", "undamped"};
  if (two_stage) ys.push_back("two_stage");
  rep.curves.push_back({"transmissibility", "Force (and motion) transmissibility against frequency",
                        "transmissibility_curve", "frequency", ys, "transmissibility", {}, {}});
  rep.assumptions.push_back("the mounts act in parallel on one vertical degree of freedom, viscous damping of the "
                            "given ratio (book section 5.9.1)");
  return rep;
}

}  // namespace

void AddIsolation(CLI::App& vibration) {
  auto* c = vibration.add_subcommand("isolation",
                                     "Vibration isolation (book 5.9.1-5.9.2): the mount stiffness for a target "
                                     "efficiency E = 1 - T at a forcing frequency, or the efficiency of given mounts; "
                                     "two-stage isolation");
  auto a = std::make_shared<IsolationArgs>();
  c->add_option("--mass", a->mass, "Isolated mass m, (0, 1e6] kg")->required();
  c->add_option("--frequency", a->frequency, "Forcing frequency f, e.g. \"25 Hz\"");
  c->add_option("--speed", a->speed, "Engine speed (with --order), e.g. \"750 rpm\"");
  c->add_option("--order", a->order, "Engine order of the forcing (4-cylinder 4-stroke firing: 2)")
      ->capture_default_str();
  c->add_option("--efficiency", a->efficiency, "Target isolation efficiency, (0, 1) or %")->capture_default_str();
  c->add_option("--damping-ratio", a->damping_ratio, "Mount damping ratio zeta, [0, 2]")->capture_default_str();
  c->add_option("--mounts", a->mounts, "Number of mounts sharing the load, [1, 100]")->capture_default_str();
  c->add_option("--stiffness", a->stiffness, "Total mount stiffness: evaluate these mounts instead of designing");
  c->add_option("--intermediate-mass", a->intermediate_mass, "Two-stage: the intermediate mass m2");
  c->add_option("--second-stiffness", a->second_stiffness, "Two-stage: the second stage's stiffness k2");
  AddOutputOptions(c, a->common);
  c->callback([a] { Emit(IsolationReport(*a), a->common); });
}

}  // namespace chassis::cli::vibration_cli
