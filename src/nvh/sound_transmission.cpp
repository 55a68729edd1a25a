#include "chassis/nvh/sound_transmission.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

using detail::CheckPositive;
using detail::CheckRange;

double MassLawNormal(double m, double f, double impedance) {
  CheckPositive("surface mass", m, 1e4, "kg/m^2");
  CheckPositive("frequency", f, 1e6, "Hz");
  CheckPositive("characteristic impedance", impedance, 1e4, "Pa s/m");
  const double x = kPi * f * m / impedance;
  return 10.0 * std::log10(1.0 + x * x);
}

double MassLawField(double m, double f, double impedance) { return std::max(0.0, MassLawNormal(m, f, impedance) - 5.0); }

namespace {
void CheckPlate(const Plate& p) {
  CheckPositive("plate.thickness", p.thickness, 1.0, "m");
  CheckPositive("plate.density", p.density, 3e4, "kg/m^3");
  CheckPositive("plate.youngs_modulus", p.youngs_modulus, 1e12, "Pa");
  CheckRange("plate.poisson_ratio", p.poisson_ratio, 0.0, 0.499, "");
}
}  // namespace

double CriticalFrequency(const Plate& p, double c) {
  CheckPlate(p);
  CheckPositive("speed of sound", c, 2000.0, "m/s");
  const double b = p.youngs_modulus * p.thickness * p.thickness * p.thickness / (12.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
  return c * c / (2.0 * kPi) * std::sqrt(p.density * p.thickness / b);
}

double CoincidenceFrequency(const Plate& p, double c, double angle) {
  if (!(angle > 0.0 && angle <= kPi / 2.0))
    throw InputError("incidence angle = " + text::FormatNumber(angle * 180.0 / kPi) +
                     " deg is outside the allowed range (0, 90] deg");
  const double s = std::sin(angle);
  return CriticalFrequency(p, c) / (s * s);
}

double MassAirMassResonance(double m1, double m2, double gap, double density, double c) {
  CheckPositive("leaf 1 surface mass", m1, 1e4, "kg/m^2");
  CheckPositive("leaf 2 surface mass", m2, 1e4, "kg/m^2");
  CheckPositive("air gap", gap, 10.0, "m");
  CheckPositive("air density", density, 100.0, "kg/m^3");
  CheckPositive("speed of sound", c, 2000.0, "m/s");
  return std::sqrt(density * c * c * (m1 + m2) / (gap * m1 * m2)) / (2.0 * kPi);
}

double CompositeTransmissionLoss(const std::vector<WallElement>& e) {
  if (e.empty()) throw InputError("composite wall: give at least one element (area and transmission loss)");
  double area = 0.0, transmitted = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const std::string key = "wall.elements[" + std::to_string(i) + "]";
    CheckPositive((key + ".area").c_str(), e[i].area, 1e6, "m^2");
    CheckRange((key + ".transmission_loss").c_str(), e[i].transmission_loss, 0.0, 200.0, "dB");
    area += e[i].area;
    transmitted += e[i].area * std::pow(10.0, -e[i].transmission_loss / 10.0);
  }
  return -10.0 * std::log10(transmitted / area);
}

double NoiseReductionCoefficient(double a250, double a500, double a1000, double a2000) {
  for (const double a : {a250, a500, a1000, a2000}) CheckRange("absorption coefficient", a, 0.0, 1.2, "");
  return std::round((a250 + a500 + a1000 + a2000) / 4.0 / 0.05) * 0.05;
}

}  // namespace chassis::nvh
