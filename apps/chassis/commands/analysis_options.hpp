#pragma once
// Command-line values shared by the load, traction and cornering commands, parsed with the option's name in
// every message.

#include <string>

#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "common.hpp"

namespace chassis::cli {

/// --mu: a tyre/road friction coefficient in (0, 2]; `fallback` (the vehicle's tyres.friction) when empty.
inline double ParseFrictionOption(const std::string& text, double fallback) {
  if (text.empty()) return fallback;
  const double mu = ParseOption("--mu", text, units::Dimension::kDimensionless);
  ParameterChecker c;
  c.InRange("friction", mu, Range::Positive(2.0), units::Dimension::kDimensionless, "");
  if (!c.ok())
    throw InputError("--mu " + text + ": " + c.issues().front().message + " (dry asphalt is about 0.9)");
  return mu;
}

/// A quantity option with an allowed range in SI, e.g. --accel within +/-30 m/s^2.
inline double ParseBoundedOption(const std::string& option, const std::string& text, units::Dimension d,
                                 const Range& range, const std::string& display_unit) {
  const double x = ParseOption(option, text, d);
  ParameterChecker c;
  c.InRange(option.substr(2), x, range, d, display_unit);
  if (!c.ok()) throw InputError(option + " " + text + ": " + c.issues().front().message);
  return x;
}

}  // namespace chassis::cli
