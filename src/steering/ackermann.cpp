#include "chassis/steering/ackermann.hpp"

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::steering {
namespace {

std::string Deg(double rad) { return ShownText(rad, units::Dimension::kAngle, "deg", 5); }

void CheckLengths(double t, double L) {
  if (!(t > 0.0) || !std::isfinite(t)) throw InputError("the kingpin track must be > 0 m");
  if (!(L > 0.0) || !std::isfinite(L)) throw InputError("the wheelbase must be > 0 m");
}

}  // namespace

double IdealOuterAngle(double inner, double t, double L) {
  CheckLengths(t, L);
  if (!(inner >= 0.0 && inner < kPi / 2.0))
    throw InputError("an inner steer angle of " + Deg(inner) + " is outside [0, 90) deg");
  if (inner == 0.0) return 0.0;
  // tan(delta_o) = 1 / (cot(delta_i) + t/L), written without the cotangent's pole at 0.
  return std::atan2(std::sin(inner), std::cos(inner) + (t / L) * std::sin(inner));
}

double IdealInnerAngle(double outer, double t, double L) {
  CheckLengths(t, L);
  const double limit = std::atan(L / t);
  if (!(outer >= 0.0 && outer < limit))
    throw InputError("an outer steer angle of " + Deg(outer) + " is outside [0, " + Deg(limit) +
                     "): the ideal inner wheel would reach 90 deg");
  if (outer == 0.0) return 0.0;
  return std::atan2(std::sin(outer), std::cos(outer) - (t / L) * std::sin(outer));
}

double AckermannPercentage(double inner, double outer, double t, double L) {
  if (!(inner > 0.0)) throw InputError("the Ackermann percentage needs an inner steer angle > 0");
  return 100.0 * (inner - outer) / (inner - IdealOuterAngle(inner, t, L));
}

TurningCircle TurningCircleFor(double outer, double t, double L, double d, std::optional<double> f,
                               std::optional<double> w) {
  CheckLengths(t, L);
  if (!(outer > 0.0 && outer < kPi / 2.0))
    throw InputError("an outer steer angle of " + Deg(outer) + " is outside (0, 90) deg");
  TurningCircle c;
  c.kerb_to_kerb = 2.0 * (L / std::sin(outer) + d);
  const double to_outer_kingpin = L / std::tan(outer);  // lateral, from the centre to the outer kingpin
  c.centre_to_axle_midpoint = to_outer_kingpin - t / 2.0;
  if (f && w) {
    const double lateral = c.centre_to_axle_midpoint + *w / 2.0;
    c.wall_to_wall = 2.0 * std::hypot(L + *f, lateral);
  }
  return c;
}

}  // namespace chassis::steering
