#include "chassis/suspension/coil_spring.hpp"

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/core/text.hpp"

namespace chassis::suspension {
namespace {

using units::Dimension;

void Check(const ParameterChecker& c) { c.ThrowIfAny(); }

void CheckGeometry(ParameterChecker& c, double g, double d, double dm) {
  c.InRange("shear modulus G", g, Range::Positive(500e9), Dimension::kPressure, "GPa");
  c.InRange("wire diameter d", d, Range::Positive(0.1), Dimension::kLength, "mm");
  c.InRange("mean coil diameter D", dm, Range{d, 1.0, false, true}, Dimension::kLength, "mm");
}

ExplainStep Step(std::string title, std::string reference, std::string equation,
                 std::vector<ExplainValue> inputs, ExplainValue result, std::string note = "") {
  return {std::move(title),  std::move(reference), std::move(equation),
          std::move(inputs), std::move(result),    std::move(note)};
}

}  // namespace

double CoilSpringRate(double g, double d, double dm, double n) {
  ParameterChecker c;
  CheckGeometry(c, g, d, dm);
  c.InRange("active coils n", n, Range::Positive(100.0), Dimension::kDimensionless, "");
  Check(c);
  return g * std::pow(d, 4) / (8.0 * n * std::pow(dm, 3));
}

double ActiveCoilsForRate(double k, double g, double d, double dm) {
  ParameterChecker c;
  c.InRange("spring rate k", k, Range::Positive(1e8), Dimension::kStiffness, "N/mm");
  CheckGeometry(c, g, d, dm);
  Check(c);
  return g * std::pow(d, 4) / (8.0 * k * std::pow(dm, 3));
}

double WahlFactor(double index) {
  if (!(index > 1.0 && index <= 100.0))
    throw InputError("spring index C = D/d = " + text::FormatNumber(index) + " is outside (1, 100]");
  return (4.0 * index - 1.0) / (4.0 * index - 4.0) + 0.615 / index;
}

CoilSpringDesign DesignCoilSpring(const CoilSpringDesignInput& in) {
  ParameterChecker c;
  c.InRange("density", in.density, Range::Positive(20000.0), Dimension::kDensity, "kg/m^3");
  if (in.force) c.InRange("force", *in.force, Range::Positive(1e6), Dimension::kForce, "N");
  Check(c);
  CoilSpringDesign out;
  const double d = in.wire_diameter, dm = in.mean_diameter, g = in.shear_modulus, k = in.rate;
  out.active_coils = ActiveCoilsForRate(k, g, d, dm);
  const double n = out.active_coils;
  out.spring_index = dm / d;
  out.wahl_factor = WahlFactor(out.spring_index);
  out.stress_per_force = out.wahl_factor * 8.0 * dm / (kPi * d * d * d);
  switch (in.ends) {
    case CoilEnds::kPlain:
      out.total_coils = n;
      out.solid_length = d * (n + 1.0);
      break;
    case CoilEnds::kPlainGround:
      out.total_coils = n + 1.0;
      out.solid_length = d * (n + 1.0);
      break;
    case CoilEnds::kSquared:
      out.total_coils = n + 2.0;
      out.solid_length = d * (n + 3.0);
      break;
    case CoilEnds::kSquaredGround:
      out.total_coils = n + 2.0;
      out.solid_length = d * (n + 2.0);
      break;
  }
  out.active_mass = in.density * (kPi * d * d / 4.0) * (kPi * dm * n);
  out.surge_frequency = 0.5 * std::sqrt(k / out.active_mass);
  if (in.free_length) {
    if (!(*in.free_length > out.solid_length && *in.free_length <= 5.0))
      throw InputError("free length " + FormatQuantity(*in.free_length, Dimension::kLength, "mm") +
                       " must be above the solid length " +
                       FormatQuantity(out.solid_length, Dimension::kLength, "mm") + " (and at most 5 m)");
    out.force_at_solid = k * (*in.free_length - out.solid_length);
    out.stress_at_solid = out.stress_per_force * *out.force_at_solid;
  }
  if (in.force) {
    out.working_deflection = *in.force / k;
    out.working_stress = out.stress_per_force * *in.force;
  }

  Explanation& e = out.explanation;
  e.Section("Coil spring design");
  const double mm = 1000.0;
  e.Add(Step("Active coils for the rate", "book Sect. 3.4.1; Shigley Eq. 10-9", "n = G d^4 / (8 k D^3)",
             {{"G", g / 1e9, "GPa"}, {"d", d * mm, "mm"}, {"k", k / 1000.0, "N/mm"}, {"D", dm * mm, "mm"}},
             {"n", n, ""}));
  e.Add(Step("Spring index", "", "C = D / d", {{"D", dm * mm, "mm"}, {"d", d * mm, "mm"}},
             {"C", out.spring_index, ""},
             out.spring_index < 4.0 || out.spring_index > 12.0
                 ? "outside the usual 4..12: hard to coil or prone to buckle"
                 : ""));
  e.Add(Step("Wahl factor", "Shigley Eq. 10-5", "K_W = (4C - 1)/(4C - 4) + 0.615/C",
             {{"C", out.spring_index, ""}}, {"K_W", out.wahl_factor, ""}));
  e.Add(Step("Shear stress per unit force", "Shigley Eq. 10-7", "tau/F = K_W 8 D / (pi d^3)",
             {{"K_W", out.wahl_factor, ""}, {"D", dm * mm, "mm"}, {"d", d * mm, "mm"}},
             {"tau/F", out.stress_per_force / 1e6, "MPa/N"}));
  e.Add(Step("Solid length", "Shigley Table 10-1", "L_s = d N_t (ground ends) or d (N_t + 1)",
             {{"d", d * mm, "mm"}, {"N_t", out.total_coils, ""}}, {"L_s", out.solid_length * mm, "mm"}));
  e.Add(Step("Surge frequency", "Shigley Eq. 10-25", "f = 1/2 sqrt(k / m_a), m_a = rho (pi d^2/4)(pi D n)",
             {{"k", k / 1000.0, "N/mm"}, {"m_a", out.active_mass, "kg"}}, {"f", out.surge_frequency, "Hz"},
             "keep it well above the wheel-hop frequency (about 10-15 Hz)"));
  if (out.force_at_solid)
    e.Add(Step("Stress at solid", "", "tau_s = (tau/F) k (L_0 - L_s)",
               {{"L_0", *in.free_length * mm, "mm"},
                {"L_s", out.solid_length * mm, "mm"},
                {"k", k / 1000.0, "N/mm"}},
               {"tau_s", *out.stress_at_solid / 1e6, "MPa"}));
  if (out.working_stress)
    e.Add(Step("Stress at the working load", "", "tau = (tau/F) F", {{"F", *in.force, "N"}},
               {"tau", *out.working_stress / 1e6, "MPa"}));
  return out;
}

}  // namespace chassis::suspension
