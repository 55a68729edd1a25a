// chassis vibration sdof|isolation|absorber: single-degree-of-freedom vibration (book appendix), isolation (book
// section 5.9.1-5.9.2) and tuned absorbers (section 5.9.3). This file holds the command and `sdof`.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/nvh/sdof_response.hpp"
#include "chassis/ride/single_dof.hpp"
#include "command_registry.hpp"
#include "common.hpp"
#include "vibration_cli.hpp"

namespace chassis::cli {
namespace {

using D = units::Dimension;
using vibration_cli::Finite;

struct SdofArgs {
  CommonArgs common;
  std::string mass, stiffness, damping, damping_ratio, force, base, frequency;
};

report::Report SdofReport(const SdofArgs& a) {
  ride::SdofParameters p;
  p.mass = ParseBoundedOption("--mass", a.mass, D::kMass, Range::Positive(1e6), "kg");
  p.stiffness = ParseBoundedOption("--stiffness", a.stiffness, D::kStiffness, Range::Positive(1e10), "N/m");
  if (!a.damping.empty() && !a.damping_ratio.empty())
    throw InputError("--damping and --damping-ratio: give one of them");
  if (!a.damping.empty())
    p.damping = ParseBoundedOption("--damping", a.damping, D::kDamping, Range::NonNegative(1e8), "N s/m");
  else if (!a.damping_ratio.empty())
    p.damping = vibration_cli::Ratio("--damping-ratio", a.damping_ratio, Range::NonNegative(10.0)) * 2.0 *
                std::sqrt(p.stiffness * p.mass);
  if (!a.force.empty() && !a.base.empty()) throw InputError("--force and --base-amplitude: give one of them");
  const bool forced = !a.force.empty() || !a.base.empty();
  if (forced && a.frequency.empty()) throw InputError("--frequency: give the forcing frequency, e.g. \"25 Hz\"");

  report::Report rep;
  Explanation* note = &rep.explanation;
  const ride::SdofProperties s = ride::AnalyseSdof(p, note);
  const double z = s.damping_ratio;
  rep.title = "Single degree of freedom: " + FormatQuantity(p.mass, D::kMass, "kg") + " on " +
              FormatQuantity(p.stiffness, D::kStiffness, "N/m");
  auto& j = rep.data;
  j.Add("mass", p.mass, D::kMass, "kg")
      .Add("stiffness", p.stiffness, D::kStiffness, "N/m")
      .Add("damping", p.damping, D::kDamping, "N s/m")
      .Add("natural_frequency", s.natural_frequency, D::kFrequency, "Hz")
      .Add("damped_frequency", z < 1.0 ? std::optional<double>(s.damped_frequency) : std::nullopt, D::kFrequency,
           "Hz")
      .Add("critical_damping", s.critical_damping, D::kDamping, "N s/m")
      .Number("damping_ratio", z)
      .Add("log_decrement", Finite(s.log_decrement), D::kDimensionless, "")
      .Add("peak_magnification", Finite(s.peak_magnification), D::kDimensionless, "")
      .Add("static_deflection", p.mass * kStandardGravity / p.stiffness, D::kLength, "mm");
  rep.AddHeadline("Natural frequency", {"natural_frequency"}, "undamped, sqrt(k / m) / (2 pi)")
      .AddHeadline("Damped natural frequency", {"damped_frequency"})
      .AddHeadline("Damping ratio", {"damping_ratio"}, "c / (2 sqrt(k m))")
      .AddHeadline("Logarithmic decrement", {"log_decrement"}, "2 pi zeta / sqrt(1 - zeta^2)")
      .AddHeadline("Peak magnification", {"peak_magnification"}, "X k / F0 at resonance");
  if (z > 0.0 && z <= 0.38) {
    const nvh::HalfPowerPoints hp = nvh::HalfPower(z);
    j.Child("half_power")
        .Add("lower_frequency", hp.lower_ratio * s.natural_frequency, D::kFrequency, "Hz")
        .Add("upper_frequency", hp.upper_ratio * s.natural_frequency, D::kFrequency, "Hz")
        .Add("bandwidth", hp.bandwidth * s.natural_frequency, D::kFrequency, "Hz")
        .Number("quality_factor", hp.quality_factor);
    rep.AddHeadline("Half-power points", {"half_power.lower_frequency", "half_power.upper_frequency"},
                    "(-3 dB of the displacement response)")
        .AddHeadline("Quality factor", {"half_power.quality_factor"}, "1 / (2 zeta)");
  }
  if (forced) {
    const double f = ParseBoundedOption("--frequency", a.frequency, D::kFrequency, Range::NonNegative(1e6), "Hz");
    auto& r = j.Child("response");
    if (!a.force.empty()) {
      const double f0 = ParseBoundedOption("--force", a.force, D::kForce, Range::NonNegative(1e9), "N");
      const nvh::HarmonicResponse h = nvh::ForceResponse(p, f0, f);
      r.Text("excitation", "force").Add("force_amplitude", f0, D::kForce, "N")
          .Add("amplitude", h.amplitude, D::kLength, "mm")
          .Add("phase_lag", h.phase_lag, D::kAngle, "deg")
          .Add("transmitted_force", h.transmitted_force, D::kForce, "N");
    } else {
      const double y = ParseBoundedOption("--base-amplitude", a.base, D::kLength, Range::NonNegative(1.0), "mm");
      const nvh::HarmonicResponse h = nvh::BaseMotionResponse(p, y, f);
      r.Text("excitation", "base motion").Add("base_amplitude", y, D::kLength, "mm")
          .Add("amplitude", h.amplitude, D::kLength, "mm")
          .Add("relative_amplitude", h.relative_amplitude, D::kLength, "mm")
          .Add("phase_lag", h.phase_lag, D::kAngle, "deg")
          .Add("transmitted_force", h.transmitted_force, D::kForce, "N");
    }
    r.Add("frequency", f, D::kFrequency, "Hz").Number("frequency_ratio", 2.0 * kPi * f / s.natural_angular_frequency)
        .Number("transmissibility", ride::Transmissibility(2.0 * kPi * f / s.natural_angular_frequency, z));
    rep.AddHeadline("Response amplitude, phase lag", {"response.amplitude", "response.phase_lag"},
                    "of the mass at the forcing frequency")
        .AddHeadline("Force into the base", {"response.transmitted_force"});
  }
  // The frequency-response curve from 0 to 4 f_n: magnification, transmissibility and phase.
  auto& curve = j.Rows("frequency_response");
  for (int i = 0; i <= 400; ++i) {
    const double r = 0.01 * i;
    const bool pole = z == 0.0 && i == 100;
    curve.Row()
        .Number("frequency_ratio", r)
        .Add("frequency", r * s.natural_frequency, D::kFrequency, "Hz")
        .Add("magnification", pole ? std::nullopt : Finite(ride::DynamicMagnification(r, z)), D::kDimensionless, "")
        .Add("transmissibility", pole ? std::nullopt : Finite(ride::Transmissibility(r, z)), D::kDimensionless, "")
        .Add("phase_lag", ride::PhaseLag(r, z), D::kAngle, "deg");
  }
  rep.curves.push_back({"magnification", "Dynamic magnification X k / F0 and transmissibility against r = f / f_n",
                        "frequency_response", "frequency_ratio", {"magnification", "transmissibility"},
                        "ratio", {}, {}});
  rep.curves.push_back({"phase", "Phase lag of the displacement behind the force", "frequency_response",
                        "frequency_ratio", {"phase_lag"}, "phase lag (deg)", {}, {}});
  rep.assumptions.push_back("linear spring and viscous damper; steady harmonic response (book appendix)");
  return rep;
}

void AddSdof(CLI::App& vibration) {
  auto* c = vibration.add_subcommand("sdof",
                                     "Single degree of freedom (book appendix): natural and damped frequency, damping "
                                     "ratio, log decrement, half-power points; the response to a force or a base "
                                     "motion");
  auto a = std::make_shared<SdofArgs>();
  c->add_option("--mass", a->mass, "Mass m, (0, 1e6] kg")->required();
  c->add_option("--stiffness", a->stiffness, "Stiffness k, (0, 1e10] N/m")->required();
  c->add_option("--damping", a->damping, "Viscous damping c, [0, 1e8] N s/m (default 0)");
  c->add_option("--damping-ratio", a->damping_ratio, "Damping ratio zeta instead of c, [0, 10]");
  c->add_option("--force", a->force, "Force amplitude F0 of F0 sin(w t)");
  c->add_option("--base-amplitude", a->base, "Base displacement amplitude Y of Y sin(w t)");
  c->add_option("--frequency", a->frequency, "Forcing frequency f, [0, 1e6] Hz, e.g. \"25 Hz\"");
  AddOutputOptions(c, a->common);
  c->callback([a] { Emit(SdofReport(*a), a->common); });
}

void Register(CLI::App& app) {
  auto* v = app.add_subcommand("vibration",
                               "Vibration fundamentals and control (book appendix, section 5.9): single degree of "
                               "freedom, isolation, tuned absorbers. Calculators: sdof, isolation, absorber");
  v->require_subcommand(1, 1);
  AddSdof(*v);
  vibration_cli::AddIsolation(*v);
  vibration_cli::AddAbsorber(*v);
}

const CommandRegistration kRegistration(95, Register);

}  // namespace
}  // namespace chassis::cli
