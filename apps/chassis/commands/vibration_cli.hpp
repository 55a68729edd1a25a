#pragma once
// chassis vibration: the vibration calculators of the book's appendix and section 5.9. vibration.cpp holds the
// command and `sdof`; vibration_isolation.cpp `isolation`; vibration_absorber.cpp `absorber`.

#include <optional>
#include <string>

#include <cmath>

#include "analysis_options.hpp"
#include "chassis/core/text.hpp"
#include "report/report.hpp"

namespace CLI {
class App;
}

namespace chassis::cli::vibration_cli {

void AddIsolation(CLI::App& vibration);
void AddAbsorber(CLI::App& vibration);

/// A dimensionless option such as --damping-ratio 0.05 or --efficiency 90%, within `range`.
inline double Ratio(const std::string& option, const std::string& text, const Range& range) {
  return ParseBoundedOption(option, text, units::Dimension::kDimensionless, range, "");
}

/// A value for a curve point: absent (a gap) when it is not finite (an undamped resonance).
inline std::optional<double> Finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

}  // namespace chassis::cli::vibration_cli
