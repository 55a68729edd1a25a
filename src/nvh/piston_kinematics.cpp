#include "chassis/nvh/piston_kinematics.hpp"

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::nvh {
namespace {
using units::Dimension;

// a / (r w^2) at theta, exact.
double NormalisedAcceleration(double lambda, double theta) {
  const double sn = std::sin(theta), cs = std::cos(theta);
  const double s2 = 1.0 - lambda * lambda * sn * sn, s = std::sqrt(s2);
  return cs + lambda * (std::cos(2.0 * theta) * s2 + lambda * lambda * sn * sn * cs * cs) / (s2 * s);
}
}  // namespace

void CheckSliderCrank(const SliderCrank& g) {
  ParameterChecker c;
  c.InRange("crank_radius", g.crank_radius, Range::Positive(1.0), Dimension::kLength, "mm");
  c.InRange("rod_length", g.rod_length, Range::Positive(5.0), Dimension::kLength, "mm");
  c.ThrowIfAny();
  if (!(g.crank_radius < 0.9 * g.rod_length))
    throw InputError("rod_length = " + FormatQuantity(g.rod_length, Dimension::kLength, "mm") +
                     " is too short for crank_radius = " + FormatQuantity(g.crank_radius, Dimension::kLength, "mm") +
                     ": the rod ratio r / l must be below 0.9 (engines: 0.25-0.35)");
}

PistonState PistonKinematics(const SliderCrank& g, double theta, double w) {
  CheckSliderCrank(g);
  ParameterChecker c;
  c.InRange("crank_angle", theta, Range::Closed(-1e6, 1e6), Dimension::kAngle, "deg");
  c.InRange("crank_speed", w, Range::NonNegative(1e5), Dimension::kAngularSpeed, "rpm");
  c.ThrowIfAny();
  const double r = g.crank_radius, l = g.rod_length, lambda = r / l;
  const double sn = std::sin(theta), cs = std::cos(theta), s = std::sqrt(1.0 - lambda * lambda * sn * sn);
  PistonState p;
  p.displacement = r * (1.0 - cs) + l * (1.0 - s);
  p.dx_dtheta = r * (sn + lambda * sn * cs / s);
  p.velocity = p.dx_dtheta * w;
  p.acceleration = r * w * w * NormalisedAcceleration(lambda, theta);
  return p;
}

std::vector<double> AccelerationHarmonics(const SliderCrank& g, int max_order) {
  CheckSliderCrank(g);
  if (max_order < 1 || max_order > 24)
    throw InputError("max_order = " + std::to_string(max_order) + " is outside the allowed range [1, 24]");
  constexpr int kPoints = 256;
  const double lambda = g.crank_radius / g.rod_length;
  std::vector<double> samples(kPoints);
  for (int n = 0; n < kPoints; ++n) samples[n] = NormalisedAcceleration(lambda, 2.0 * kPi * n / kPoints);
  // The function is even in theta: only cosine terms, C_k = (2 / N) sum f_n cos(k theta_n) (C_0 with 1 / N).
  std::vector<double> c(max_order + 1, 0.0);
  for (int k = 0; k <= max_order; ++k) {
    double sum = 0.0;
    for (int n = 0; n < kPoints; ++n) sum += samples[n] * std::cos(2.0 * kPi * ((k * n) % kPoints) / kPoints);
    c[k] = (k == 0 ? 1.0 : 2.0) * sum / kPoints;
  }
  return c;
}

}  // namespace chassis::nvh
