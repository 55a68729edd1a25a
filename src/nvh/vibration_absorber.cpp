#include "chassis/nvh/vibration_absorber.hpp"

#include <cmath>
#include <complex>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::nvh {
namespace {
using units::Dimension;
using C = std::complex<double>;

// Den Hartog's denominator as a complex number, D = (1 - g^2)(f^2 - g^2 + 2 i zeta g) - mu g^2 (f^2 + 2 i zeta g);
// |D| is the square root of the closed form's denominator.
C Denominator(const AbsorberTuning& a, double g) {
  const double f2 = a.tuning_ratio * a.tuning_ratio, g2 = g * g;
  const C damper(0.0, 2.0 * a.damping_ratio * g);
  return (1.0 - g2) * (f2 - g2 + damper) - a.mass_ratio * g2 * (f2 + damper);
}

void CheckRatio(double g) {
  ParameterChecker c;
  c.InRange("forcing_ratio", g, Range::NonNegative(1e3), Dimension::kDimensionless, "");
  c.ThrowIfAny();
}

C CheckedDenominator(const AbsorberTuning& a, double g) {
  CheckAbsorberTuning(a);
  CheckRatio(g);
  const C d = Denominator(a, g);
  const double scale = 1.0 + std::pow(g, 4.0);
  if (!(std::abs(d) > 1e-14 * scale))
    throw InputError("forcing_ratio = " + FormatQuantity(g, Dimension::kDimensionless, "") +
                     " is a natural frequency of the undamped absorber system: the response is unbounded");
  return d;
}
}  // namespace

void CheckAbsorberTuning(const AbsorberTuning& a) {
  ParameterChecker c;
  c.InRange("mass_ratio", a.mass_ratio, Range::Positive(10.0), Dimension::kDimensionless, "");
  c.InRange("tuning_ratio", a.tuning_ratio, Range::Positive(10.0), Dimension::kDimensionless, "");
  c.InRange("damping_ratio", a.damping_ratio, Range::NonNegative(10.0), Dimension::kDimensionless, "");
  c.ThrowIfAny();
}

double AbsorberMagnification(const AbsorberTuning& a, double g) {
  const C d = CheckedDenominator(a, g);
  const double f2 = a.tuning_ratio * a.tuning_ratio;
  return std::abs(C(f2 - g * g, 2.0 * a.damping_ratio * g)) / std::abs(d);
}

double AbsorberMassMagnification(const AbsorberTuning& a, double g) {
  const C d = CheckedDenominator(a, g);
  const double f2 = a.tuning_ratio * a.tuning_ratio;
  return std::abs(C(f2, 2.0 * a.damping_ratio * g)) / std::abs(d);
}

OptimumAbsorber DenHartogOptimum(double mu) {
  ParameterChecker c;
  c.InRange("mass_ratio", mu, Range::Positive(10.0), Dimension::kDimensionless, "");
  c.ThrowIfAny();
  OptimumAbsorber o;
  o.tuning = {mu, 1.0 / (1.0 + mu), std::sqrt(3.0 * mu / (8.0 * std::pow(1.0 + mu, 3.0)))};
  const double s = std::sqrt(mu / (2.0 + mu));
  o.fixed_point_lower = std::sqrt((1.0 - s) / (1.0 + mu));
  o.fixed_point_upper = std::sqrt((1.0 + s) / (1.0 + mu));
  o.peak_magnification = std::sqrt(1.0 + 2.0 / mu);
  return o;
}

std::vector<double> UndampedAbsorberFrequencies(const AbsorberTuning& a) {
  CheckAbsorberTuning(a);
  const double f2 = a.tuning_ratio * a.tuning_ratio;
  const double b = 1.0 + f2 * (1.0 + a.mass_ratio);
  const double upper = 0.5 * (b + std::sqrt(b * b - 4.0 * f2));
  const double lower = f2 / upper;  // the product of the roots is f^2
  return {std::sqrt(lower), std::sqrt(upper)};
}

AbsorberPeak AbsorberPeakMagnification(const AbsorberTuning& a, double g_min, double g_max, int points) {
  CheckAbsorberTuning(a);
  CheckRatio(g_min);
  CheckRatio(g_max);
  if (!(g_max > g_min)) throw InputError("forcing-ratio range: g_max must be above g_min");
  if (points < 16 || points > 1000000)
    throw InputError("points = " + std::to_string(points) + " is outside the allowed range [16, 1000000]");
  if (a.damping_ratio == 0.0) throw InputError("damping_ratio = 0: the undamped absorber's peaks are unbounded");
  const double step = (g_max - g_min) / (points - 1);
  int best = 0;
  double best_value = -1.0;
  for (int i = 0; i < points; ++i) {
    const double v = AbsorberMagnification(a, g_min + step * i);
    if (v > best_value) best_value = v, best = i;
  }
  // Golden-section refinement of the maximum in the two cells around the best grid point (60 steps: 1e-12 of a cell).
  double lo = g_min + step * std::max(0, best - 1), hi = g_min + step * std::min(points - 1, best + 1);
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = AbsorberMagnification(a, x1), f2 = AbsorberMagnification(a, x2);
  for (int k = 0; k < 60; ++k) {
    if (f1 > f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - phi * (hi - lo), f1 = AbsorberMagnification(a, x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + phi * (hi - lo), f2 = AbsorberMagnification(a, x2);
    }
  }
  AbsorberPeak p{0.5 * (lo + hi), AbsorberMagnification(a, 0.5 * (lo + hi))};
  if (best_value > p.magnification) p = {g_min + step * best, best_value};
  return p;
}

AbsorberResponse AbsorberSystemResponse(const AbsorberSystem& s, double force_amplitude, double frequency) {
  ParameterChecker c;
  c.InRange("main_mass", s.main_mass, Range::Positive(1e6), Dimension::kDimensionless, "");
  c.InRange("main_stiffness", s.main_stiffness, Range::Positive(1e10), Dimension::kDimensionless, "");
  c.InRange("main_damping", s.main_damping, Range::NonNegative(1e8), Dimension::kDimensionless, "");
  c.InRange("absorber_mass", s.absorber_mass, Range::Positive(1e6), Dimension::kDimensionless, "");
  c.InRange("absorber_stiffness", s.absorber_stiffness, Range::Positive(1e10), Dimension::kDimensionless, "");
  c.InRange("absorber_damping", s.absorber_damping, Range::NonNegative(1e8), Dimension::kDimensionless, "");
  c.InRange("force_amplitude", force_amplitude, Range::NonNegative(1e9), Dimension::kDimensionless, "");
  c.InRange("frequency", frequency, Range::NonNegative(1e6), Dimension::kFrequency, "Hz");
  c.ThrowIfAny();
  const double w = 2.0 * kPi * frequency;
  const C z1(s.main_stiffness, w * s.main_damping), z2(s.absorber_stiffness, w * s.absorber_damping);
  const C a11 = z1 + z2 - w * w * s.main_mass, a22 = z2 - w * w * s.absorber_mass;
  const C det = a11 * a22 - z2 * z2;
  if (!(std::abs(det) > 1e-14 * std::abs(z1 * z2)))
    throw InputError("frequency = " + FormatQuantity(frequency, Dimension::kFrequency, "Hz") +
                     " is an undamped natural frequency of the absorber system: the response is unbounded");
  // Cramer's rule on the symmetric 2x2 system.
  const C x1 = force_amplitude * a22 / det, x2 = force_amplitude * z2 / det;
  return {std::abs(x1), std::abs(x2), std::abs(x2 - x1)};
}

}  // namespace chassis::nvh
