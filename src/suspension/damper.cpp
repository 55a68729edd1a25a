#include "chassis/suspension/damper.hpp"

#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/core/text.hpp"

namespace chassis::suspension {
namespace {

using units::Dimension;

void Check(const Damper& d) {
  ParameterChecker c;
  const auto coefficient = [&](const char* key, double v, bool zero_ok) {
    c.InRange(key, v, zero_ok ? Range::NonNegative(1e6) : Range::Positive(1e6), Dimension::kDamping, "N s/m");
  };
  switch (d.type) {
    case DamperType::kLinear:
      coefficient("damper bump coefficient", d.bump_coefficient, false);
      coefficient("damper rebound coefficient", d.rebound_coefficient, false);
      break;
    case DamperType::kBilinear:
      coefficient("damper bump coefficient", d.bump_coefficient, false);
      coefficient("damper rebound coefficient", d.rebound_coefficient, false);
      coefficient("damper bump high-speed coefficient", d.bump_high, true);
      coefficient("damper rebound high-speed coefficient", d.rebound_high, true);
      c.InRange("damper knee velocity", d.knee_velocity, Range::Positive(5.0), Dimension::kSpeed, "m/s");
      break;
    case DamperType::kDigressive:
      c.InRange("damper knee velocity", d.knee_velocity, Range::Positive(5.0), Dimension::kSpeed, "m/s");
      c.InRange("damper bump knee force", d.bump_knee_force, Range::Positive(1e5), Dimension::kForce, "N");
      c.InRange("damper rebound knee force", d.rebound_knee_force, Range::Positive(1e5), Dimension::kForce,
                "N");
      c.InRange("damper exponent", d.exponent, Range{0.0, 1.0, false, true}, Dimension::kDimensionless, "");
      break;
    case DamperType::kTable:
      c.Require(d.table.x().size() >= 2, "damper table",
                "a damper table needs at least two (velocity, force) points");
      break;
  }
  c.ThrowIfAny();
}

}  // namespace

double DamperForce(const Damper& d, double v) {
  Check(d);
  if (!std::isfinite(v)) throw InputError("damper velocity is not a finite number");
  const bool bump = v >= 0.0;
  const double s = bump ? 1.0 : -1.0, a = std::abs(v);
  switch (d.type) {
    case DamperType::kLinear:
      return (bump ? d.bump_coefficient : d.rebound_coefficient) * v;
    case DamperType::kBilinear: {
      const double low = bump ? d.bump_coefficient : d.rebound_coefficient;
      const double high = bump ? d.bump_high : d.rebound_high;
      return a <= d.knee_velocity ? low * v : s * (low * d.knee_velocity + high * (a - d.knee_velocity));
    }
    case DamperType::kDigressive:
      return s * (bump ? d.bump_knee_force : d.rebound_knee_force) *
             std::pow(a / d.knee_velocity, d.exponent);
    case DamperType::kTable:
      return d.table(v);
  }
  return 0.0;
}

double LowSpeedCoefficient(const Damper& d) {
  Check(d);
  switch (d.type) {
    case DamperType::kLinear:
    case DamperType::kBilinear:
      return 0.5 * (d.bump_coefficient + d.rebound_coefficient);
    case DamperType::kDigressive:
      // The secant through the knee: F_k / v_k (the curve itself is infinitely steep at v = 0 for e < 1).
      return 0.5 * (d.bump_knee_force + d.rebound_knee_force) / d.knee_velocity;
    case DamperType::kTable: {
      const double h = 0.05;  // m/s: the secant over a typical low-speed range
      return (d.table(h) - d.table(-h)) / (2.0 * h);
    }
  }
  return 0.0;
}

double CornerDampingRatio(double c, double mr, double k, double m) {
  ParameterChecker p;
  p.InRange("damping coefficient", c, Range::Positive(1e6), Dimension::kDamping, "N s/m");
  p.InRange("damper motion ratio", mr, Range::Positive(3.0), Dimension::kDimensionless, "");
  p.InRange("ride rate", k, Range::Positive(1e8), Dimension::kStiffness, "N/mm");
  p.InRange("corner mass", m, Range::Positive(1e5), Dimension::kMass, "kg");
  p.ThrowIfAny();
  return c * mr * mr / (2.0 * std::sqrt(k * m));
}

double SkyhookForce(double sky, double minimum, double vb, double vw) {
  if (!(sky >= 0.0) || !(minimum >= 0.0))
    throw InputError("skyhook coefficients must be >= 0 N s/m (c_sky = " + text::FormatNumber(sky) +
                     ", c_min = " + text::FormatNumber(minimum) + ")");
  const double relative = vb - vw;
  return vb * relative > 0.0 ? -sky * vb : -minimum * relative;
}

}  // namespace chassis::suspension
