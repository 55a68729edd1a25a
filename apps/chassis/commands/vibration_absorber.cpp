// chassis vibration absorber: a tuned vibration absorber on a main system (book section 5.9.3) in Den Hartog's
// dimensionless form, with his optimum tuning and damping for the mass ratio; with the main system's mass and
// stiffness also the absorber's mass, spring and damper. Curves of X1 / X_st against the forcing ratio; the peak
// response against detuning.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/nvh/vibration_absorber.hpp"
#include "vibration_cli.hpp"

namespace chassis::cli::vibration_cli {
namespace {

using D = units::Dimension;

struct AbsorberArgs {
  CommonArgs common;
  std::string mass_ratio, tuning, damping_ratio, main_mass, main_stiffness;
};

std::optional<double> Magnification(const nvh::AbsorberTuning& t, double g) {
  try {
    return nvh::AbsorberMagnification(t, g);
  } catch (const InputError&) {  // an undamped natural frequency on the grid: a gap in the curve
    return std::nullopt;
  }
}

report::Report AbsorberReport(const AbsorberArgs& a) {
  const double mu = Ratio("--mass-ratio", a.mass_ratio, Range::Positive(10.0));
  const nvh::OptimumAbsorber opt = nvh::DenHartogOptimum(mu);
  nvh::AbsorberTuning t = opt.tuning;
  if (!a.tuning.empty()) t.tuning_ratio = Ratio("--tuning", a.tuning, Range::Positive(10.0));
  if (!a.damping_ratio.empty()) t.damping_ratio = Ratio("--damping-ratio", a.damping_ratio, Range::NonNegative(10.0));
  const bool optimum = a.tuning.empty() && a.damping_ratio.empty();

  report::Report rep;
  rep.title = "Tuned vibration absorber, mass ratio " + text::FormatNumber(mu, 4) +
              (optimum ? " (Den Hartog's optimum)" : "");
  auto& j = rep.data;
  j.Number("mass_ratio", mu).Number("tuning_ratio", t.tuning_ratio).Number("damping_ratio", t.damping_ratio);
  j.Child("den_hartog")
      .Number("tuning_ratio", opt.tuning.tuning_ratio)
      .Number("damping_ratio", opt.tuning.damping_ratio)
      .Number("fixed_point_lower", opt.fixed_point_lower)
      .Number("fixed_point_upper", opt.fixed_point_upper)
      .Number("peak_magnification", opt.peak_magnification);
  rep.AddHeadline("Den Hartog's optimum tuning, damping", {"den_hartog.tuning_ratio", "den_hartog.damping_ratio"},
                  "f = 1 / (1 + mu), zeta = sqrt(3 mu / (8 (1 + mu)^3))")
      .AddHeadline("Fixed-point height", {"den_hartog.peak_magnification"}, "X1 / X_st = sqrt(1 + 2 / mu)");
  const auto undamped = nvh::UndampedAbsorberFrequencies({mu, t.tuning_ratio, 0.0});
  j.List("undamped_frequency_ratios", undamped, D::kDimensionless, "");
  rep.AddHeadline("Undamped natural frequencies", {"undamped_frequency_ratios"}, "x w_n");
  if (t.damping_ratio > 0.0) {
    const nvh::AbsorberPeak p = nvh::AbsorberPeakMagnification(t, 0.0, 3.0, 3000);
    j.Number("peak_magnification", p.magnification).Number("peak_forcing_ratio", p.forcing_ratio);
    rep.AddHeadline("Peak main-mass response", {"peak_magnification", "peak_forcing_ratio"}, "X1 / X_st at g");
  } else {
    rep.warnings.push_back("an undamped absorber: the response is unbounded at the two natural frequencies");
  }
  if (!a.main_mass.empty() || !a.main_stiffness.empty()) {
    if (a.main_mass.empty() || a.main_stiffness.empty())
      throw InputError("--main-mass and --main-stiffness: give both to size the absorber");
    const double m1 = ParseBoundedOption("--main-mass", a.main_mass, D::kMass, Range::Positive(1e6), "kg");
    const double k1 =
        ParseBoundedOption("--main-stiffness", a.main_stiffness, D::kStiffness, Range::Positive(1e10), "N/m");
    const double wn = std::sqrt(k1 / m1), m2 = mu * m1;
    j.Child("absorber")
        .Add("main_natural_frequency", wn / (2.0 * kPi), D::kFrequency, "Hz")
        .Add("mass", m2, D::kMass, "kg")
        .Add("stiffness", m2 * std::pow(t.tuning_ratio * wn, 2.0), D::kStiffness, "N/m")
        .Add("damping", 2.0 * t.damping_ratio * m2 * wn, D::kDamping, "N s/m")
        .Add("natural_frequency", t.tuning_ratio * wn / (2.0 * kPi), D::kFrequency, "Hz");
    rep.AddHeadline("Absorber mass, spring, damper", {"absorber.mass", "absorber.stiffness", "absorber.damping"});
  }

  // X1 / X_st against g: this absorber, Den Hartog's optimum, and the main system alone.
  auto& curve = j.Rows("response");
  for (int i = 0; i <= 600; ++i) {
    const double g = 0.5 + i / 600.0;
    curve.Row()
        .Number("forcing_ratio", g)
        .Add("main_mass", Magnification(t, g), D::kDimensionless, "")
        .Add("optimum", nvh::AbsorberMagnification(opt.tuning, g), D::kDimensionless, "")
        .Add("without_absorber", std::abs(1.0 - g * g) > 1e-9 ? std::optional<double>(1.0 / std::abs(1.0 - g * g))
                                                                : std::nullopt,
             D::kDimensionless, "");
  }
  rep.curves.push_back({"response", "Main-mass magnification X1 / X_st against g = w / w_n", "response",
                        "forcing_ratio", {"main_mass", "optimum", "without_absorber"}, "X1 / X_st", {}, {}});
  // The peak of the response against detuning of the absorber's frequency, -20 % to +20 %.
  if (t.damping_ratio > 0.0) {
    auto& detuning = j.Rows("detuning");
    for (int i = -20; i <= 20; ++i) {
      nvh::AbsorberTuning d = t;
      d.tuning_ratio = t.tuning_ratio * (1.0 + 0.01 * i);
      detuning.Row()
          .Add("detuning", 0.01 * i, D::kDimensionless, "%")
          .Number("tuning_ratio", d.tuning_ratio)
          .Number("peak_magnification", nvh::AbsorberPeakMagnification(d, 0.0, 3.0, 3000).magnification);
    }
    rep.curves.push_back({"detuning", "Peak X1 / X_st against the detuning of the absorber", "detuning", "detuning",
                          {"peak_magnification"}, "peak X1 / X_st", {}, {}});
  }
  rep.assumptions.push_back("undamped main system, viscous absorber damper (Den Hartog, Mechanical Vibrations, "
                            "section 3.3); the same holds for a torsional absorber with inertias and torsional "
                            "stiffnesses");
  return rep;
}

}  // namespace

void AddAbsorber(CLI::App& vibration) {
  auto* c = vibration.add_subcommand("absorber",
                                     "Tuned vibration absorber (book 5.9.3): Den Hartog's optimum tuning and damping "
                                     "for a mass ratio, the response and its peak, detuning; the absorber's mass, "
                                     "spring and damper for a main system");
  auto a = std::make_shared<AbsorberArgs>();
  c->add_option("--mass-ratio", a->mass_ratio, "mu = absorber mass / main mass, (0, 10]")->required();
  c->add_option("--tuning", a->tuning, "Tuning ratio f = w_a / w_n (default: Den Hartog's 1 / (1 + mu))");
  c->add_option("--damping-ratio", a->damping_ratio,
                "Absorber damping ratio c2 / (2 m2 w_n) (default: Den Hartog's optimum)");
  c->add_option("--main-mass", a->main_mass, "Main system mass m1 (with --main-stiffness: size the absorber)");
  c->add_option("--main-stiffness", a->main_stiffness, "Main system stiffness k1");
  AddOutputOptions(c, a->common);
  c->callback([a] { Emit(AbsorberReport(*a), a->common); });
}

}  // namespace chassis::cli::vibration_cli
