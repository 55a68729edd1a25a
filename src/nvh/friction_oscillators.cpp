#include "chassis/nvh/friction_oscillators.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::nvh {

using units::Dimension;

SpragSlip AnalyseSpragSlip(double mu, double load, double angle) {
  ParameterChecker c;
  c.InRange("friction", mu, Range::NonNegative(5.0), Dimension::kDimensionless, "");
  c.InRange("load", load, Range::NonNegative(1e9), Dimension::kForce, "N");
  c.InRange("angle", angle, Range{0.0, kPi / 2, true, false}, Dimension::kAngle, "deg");
  c.ThrowIfAny();
  SpragSlip s;
  s.margin = 1.0 - mu * std::tan(angle);
  s.critical_angle = mu > 0.0 ? std::atan(1.0 / mu) : kPi / 2;
  // Within 1e-9 of the sprag condition the forces exceed 1e9 times the load: treated as locked.
  s.locked = s.margin <= 1e-9;
  if (!s.locked) {
    s.normal_force = load / s.margin;
    s.friction_force = mu * s.normal_force;
  }
  return s;
}

StickSlipResult AnalyseStickSlip(const StickSlipOscillator& o, double v) {
  ParameterChecker c;
  c.InRange("mass", o.mass, Range::Positive(1e6), Dimension::kMass, "kg");
  c.InRange("stiffness", o.stiffness, Range::Positive(1e10), Dimension::kStiffness, "N/m");
  c.InRange("damping", o.damping, Range::NonNegative(1e8), Dimension::kDamping, "N s/m");
  c.InRange("static_friction", o.static_friction, Range::Positive(5.0), Dimension::kDimensionless, "");
  c.InRange("kinetic_friction", o.kinetic_friction, Range::Positive(o.static_friction), Dimension::kDimensionless,
            "");
  c.InRange("decay_speed", o.decay_speed, Range::Positive(100.0), Dimension::kSpeed, "m/s");
  c.InRange("normal_load", o.normal_load, Range::NonNegative(1e9), Dimension::kForce, "N");
  c.InRange("belt_speed", v, Range::Positive(1e3), Dimension::kSpeed, "m/s");
  c.ThrowIfAny();
  const double n = o.normal_load > 0.0 ? o.normal_load : o.mass * kStandardGravity;
  const double drop = o.static_friction - o.kinetic_friction, e = std::exp(-v / o.decay_speed);
  StickSlipResult r;
  r.friction = o.kinetic_friction + drop * e;
  r.spring_deflection = n * r.friction / o.stiffness;
  r.effective_damping = o.damping - n * drop / o.decay_speed * e;
  r.steady = r.effective_damping > 0.0;
  r.natural_frequency = std::sqrt(o.stiffness / o.mass) / (2.0 * kPi);
  if (o.damping > 0.0) {
    const double ratio = n * drop / (o.damping * o.decay_speed);
    r.critical_speed = ratio > 1.0 ? o.decay_speed * std::log(ratio) : 0.0;
  }
  return r;
}

}  // namespace chassis::nvh
