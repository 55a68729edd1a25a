#pragma once
// Private: the range check of the acoustics functions. The message names the quantity, its value with its unit and
// the allowed interval: "temperature = 500 K is outside the allowed range [173.15, 373.15] K".

#include <cmath>
#include <string>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::nvh::detail {

/// Throws chassis::InputError unless lo <= value <= hi (value finite). `unit` is appended to the numbers ("" for none).
inline void CheckRange(const char* name, double value, double lo, double hi, const char* unit) {
  if (std::isfinite(value) && value >= lo && value <= hi) return;
  const std::string u = unit[0] != '\0' ? std::string(" ") + unit : std::string();
  const std::string shown = std::isfinite(value) ? text::FormatNumber(value) + u : std::string("not a number");
  throw InputError(std::string(name) + " = " + shown + " is outside the allowed range [" + text::FormatNumber(lo) +
                   ", " + text::FormatNumber(hi) + "]" + u);
}

/// Throws unless lo < value <= hi (a strictly positive lower end, e.g. a distance or an area).
inline void CheckPositive(const char* name, double value, double hi, const char* unit) {
  if (std::isfinite(value) && value > 0.0 && value <= hi) return;
  const std::string u = unit[0] != '\0' ? std::string(" ") + unit : std::string();
  const std::string shown = std::isfinite(value) ? text::FormatNumber(value) + u : std::string("not a number");
  throw InputError(std::string(name) + " = " + shown + " is outside the allowed range (0, " + text::FormatNumber(hi) +
                   "]" + u);
}

}  // namespace chassis::nvh::detail
