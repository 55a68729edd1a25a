#include "chassis/ride/single_dof.hpp"

#include <cmath>
#include <limits>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::ride {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

void CheckSdof(const SdofParameters& p) {
  using units::Dimension;
  ParameterChecker c;
  c.InRange("mass", p.mass, Range::Positive(1e6), Dimension::kMass, "kg");
  c.InRange("stiffness", p.stiffness, Range::Positive(1e10), Dimension::kStiffness, "N/m");
  c.InRange("damping", p.damping, Range::NonNegative(1e8), Dimension::kDamping, "N s/m");
  c.ThrowIfAny();
}

SdofProperties AnalyseSdof(const SdofParameters& p, Explanation* explain) {
  CheckSdof(p);
  SdofProperties r;
  r.natural_angular_frequency = std::sqrt(p.stiffness / p.mass);
  r.natural_frequency = r.natural_angular_frequency / (2.0 * kPi);
  r.critical_damping = 2.0 * std::sqrt(p.stiffness * p.mass);
  const double z = p.damping / r.critical_damping;
  r.damping_ratio = z;
  if (z < 1.0) {
    r.damped_frequency = r.natural_frequency * std::sqrt(1.0 - z * z);
    r.log_decrement = 2.0 * kPi * z / std::sqrt(1.0 - z * z);
  } else {
    r.log_decrement = kInf;
  }
  if (2.0 * z * z < 1.0) {
    r.resonance_ratio = std::sqrt(1.0 - 2.0 * z * z);
    r.peak_magnification = z > 0.0 ? 1.0 / (2.0 * z * std::sqrt(1.0 - z * z)) : kInf;
  } else {
    r.peak_magnification = 1.0;  // no resonance peak: the static response is the largest
  }
  if (explain) {
    explain->Section("Single degree of freedom (book appendix)");
    explain->Add({"Undamped natural frequency", "book appendix", "f_n = sqrt(k / m) / (2 pi)",
                  {{"k", p.stiffness, "N/m"}, {"m", p.mass, "kg"}}, {"f_n", r.natural_frequency, "Hz"}, ""});
    explain->Add({"Damping ratio", "book appendix", "zeta = c / (2 sqrt(k m))",
                  {{"c", p.damping, "N s/m"}, {"c_c", r.critical_damping, "N s/m"}}, {"zeta", z, ""}, ""});
    if (z < 1.0)
      explain->Add({"Damped natural frequency", "book appendix", "f_d = f_n sqrt(1 - zeta^2)",
                    {{"f_n", r.natural_frequency, "Hz"}, {"zeta", z, ""}}, {"f_d", r.damped_frequency, "Hz"}, ""});
  }
  return r;
}

double FreeResponse(const SdofParameters& p, double x0, double v0, double t) {
  CheckSdof(p);
  const double wn = std::sqrt(p.stiffness / p.mass);
  const double z = p.damping / (2.0 * std::sqrt(p.stiffness * p.mass));
  if (std::abs(z - 1.0) < 1e-9) return (x0 + (v0 + wn * x0) * t) * std::exp(-wn * t);  // critical
  if (z < 1.0) {
    const double wd = wn * std::sqrt(1.0 - z * z);
    return std::exp(-z * wn * t) * (x0 * std::cos(wd * t) + (v0 + z * wn * x0) / wd * std::sin(wd * t));
  }
  // Over-damped: two real roots s1,2 = -wn (zeta -+ sqrt(zeta^2 - 1)).
  const double q = std::sqrt(z * z - 1.0);
  const double s1 = -wn * (z - q), s2 = -wn * (z + q);
  const double a = (v0 - s2 * x0) / (s1 - s2), b = x0 - a;
  return a * std::exp(s1 * t) + b * std::exp(s2 * t);
}

double DynamicMagnification(double r, double z) {
  return 1.0 / std::sqrt((1.0 - r * r) * (1.0 - r * r) + (2.0 * z * r) * (2.0 * z * r));
}

double PhaseLag(double r, double z) { return std::atan2(2.0 * z * r, 1.0 - r * r); }

double Transmissibility(double r, double z) {
  return std::sqrt(1.0 + (2.0 * z * r) * (2.0 * z * r)) * DynamicMagnification(r, z);
}

double ForcedAmplitude(const SdofParameters& p, double force_amplitude, double frequency) {
  CheckSdof(p);
  if (!(frequency >= 0.0) || !std::isfinite(frequency))
    throw InputError("forcing frequency must be >= 0 Hz and finite");
  const double wn = std::sqrt(p.stiffness / p.mass);
  const double z = p.damping / (2.0 * std::sqrt(p.stiffness * p.mass));
  return force_amplitude / p.stiffness * DynamicMagnification(2.0 * kPi * frequency / wn, z);
}

}  // namespace chassis::ride
