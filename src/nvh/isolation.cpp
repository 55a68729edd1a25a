#include "chassis/nvh/isolation.hpp"

#include <cmath>
#include <complex>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/ride/single_dof.hpp"

namespace chassis::nvh {
namespace {
using units::Dimension;

void CheckRatioAndDamping(double r, double zeta) {
  ParameterChecker c;
  c.InRange("frequency_ratio", r, Range::NonNegative(1e6), Dimension::kDimensionless, "");
  c.InRange("damping_ratio", zeta, Range::NonNegative(2.0), Dimension::kDimensionless, "");
  c.ThrowIfAny();
  if (zeta == 0.0 && r == 1.0)
    throw InputError("damping_ratio = 0 at frequency_ratio = 1: the undamped transmissibility is unbounded");
}
}  // namespace

double IsolationEfficiency(double r, double zeta) {
  CheckRatioAndDamping(r, zeta);
  return 1.0 - ride::Transmissibility(r, zeta);
}

double FrequencyRatioForTransmissibility(double t, double zeta) {
  ParameterChecker c;
  c.InRange("transmissibility", t, Range::Open(0.0, 1.0), Dimension::kDimensionless, "");
  c.InRange("damping_ratio", zeta, Range::NonNegative(2.0), Dimension::kDimensionless, "");
  c.ThrowIfAny();
  const double a = t * t, b = 4.0 * zeta * zeta * (t * t - 1.0) - 2.0 * t * t, cc = t * t - 1.0;
  // cc < 0: the roots have opposite signs; the positive one, written to avoid cancellation.
  const double u = (-b + std::sqrt(b * b - 4.0 * a * cc)) / (2.0 * a);
  return std::sqrt(u);
}

IsolatorDesign DesignIsolator(double mass, double frequency, double efficiency, double zeta, int mounts) {
  ParameterChecker c;
  c.InRange("mass", mass, Range::Positive(1e6), Dimension::kMass, "kg");
  c.InRange("frequency", frequency, Range::Positive(1e5), Dimension::kFrequency, "Hz");
  c.InRange("efficiency", efficiency, Range::Open(0.0, 1.0), Dimension::kDimensionless, "");
  c.InRange("damping_ratio", zeta, Range::NonNegative(2.0), Dimension::kDimensionless, "");
  c.Require(mounts >= 1 && mounts <= 100, "mounts",
            "mounts = " + std::to_string(mounts) + " is outside the allowed range [1, 100]");
  c.ThrowIfAny();
  IsolatorDesign d;
  d.frequency_ratio = FrequencyRatioForTransmissibility(1.0 - efficiency, zeta);
  d.natural_frequency = frequency / d.frequency_ratio;
  const double wn = 2.0 * kPi * d.natural_frequency;
  d.total_stiffness = mass * wn * wn;
  d.stiffness_per_mount = d.total_stiffness / mounts;
  d.static_deflection = mass * kStandardGravity / d.total_stiffness;
  d.damping_per_mount = zeta * 2.0 * std::sqrt(d.total_stiffness * mass) / mounts;
  return d;
}

void CheckTwoStage(const TwoStageIsolator& s) {
  ParameterChecker c;
  c.InRange("mass1", s.mass1, Range::Positive(1e6), Dimension::kMass, "kg");
  c.InRange("stiffness1", s.stiffness1, Range::Positive(1e10), Dimension::kStiffness, "N/m");
  c.InRange("damping1", s.damping1, Range::NonNegative(1e8), Dimension::kDamping, "N s/m");
  c.InRange("mass2", s.mass2, Range::Positive(1e6), Dimension::kMass, "kg");
  c.InRange("stiffness2", s.stiffness2, Range::Positive(1e10), Dimension::kStiffness, "N/m");
  c.InRange("damping2", s.damping2, Range::NonNegative(1e8), Dimension::kDamping, "N s/m");
  c.ThrowIfAny();
}

double TwoStageTransmissibility(const TwoStageIsolator& s, double frequency) {
  CheckTwoStage(s);
  ParameterChecker c;
  c.InRange("frequency", frequency, Range::NonNegative(1e6), Dimension::kFrequency, "Hz");
  c.ThrowIfAny();
  using C = std::complex<double>;
  const double w = 2.0 * kPi * frequency;
  const C z1(s.stiffness1, w * s.damping1), z2(s.stiffness2, w * s.damping2);
  const C det = (z1 - w * w * s.mass1) * (z1 + z2 - w * w * s.mass2) - z1 * z1;
  const double t = std::abs(z1 * z2);
  if (!(std::abs(det) > 1e-14 * t))
    throw InputError("frequency = " + FormatQuantity(frequency, Dimension::kFrequency, "Hz") +
                     " is an undamped natural frequency of the two-stage isolator: the response is unbounded");
  return t / std::abs(det);
}

std::vector<double> TwoStageNaturalFrequencies(const TwoStageIsolator& s) {
  CheckTwoStage(s);
  // m1 m2 l^2 - (k1 (m1 + m2) + k2 m1) l + k1 k2 = 0 with l = w^2.
  const double a = s.mass1 * s.mass2, b = s.stiffness1 * (s.mass1 + s.mass2) + s.stiffness2 * s.mass1,
               cc = s.stiffness1 * s.stiffness2;
  const double root = std::sqrt(b * b - 4.0 * a * cc);
  const double l2 = (b + root) / (2.0 * a), l1 = cc / (a * l2);  // product of the roots: no cancellation
  return {std::sqrt(l1) / (2.0 * kPi), std::sqrt(l2) / (2.0 * kPi)};
}

}  // namespace chassis::nvh
