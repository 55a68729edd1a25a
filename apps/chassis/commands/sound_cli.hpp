#pragma once
// Helpers of the `sound` commands: levels in dB as the command line gives them ("80dB", "80 dB", "80").

#include <cmath>
#include <cstdlib>
#include <string>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::cli {

/// Parses a level in dB: a number, optionally followed by "dB" (any case, with or without a space).
/// @throws chassis::InputError naming the option, the text and the accepted form
inline double ParseLevelOption(const std::string& option, const std::string& text, double lo = -100.0,
                               double hi = 250.0) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  std::string rest = end != nullptr ? std::string(end) : std::string();
  while (!rest.empty() && rest.front() == ' ') rest.erase(rest.begin());
  const bool unit_ok = rest.empty() || rest == "dB" || rest == "db" || rest == "DB";
  if (end == begin || !unit_ok || !std::isfinite(value))
    throw InputError(option + " \"" + text + "\": give a level in dB, e.g. 80dB or \"80 dB\"");
  if (value < lo || value > hi)
    throw InputError(option + " " + text + " is outside the allowed range [" + text::FormatNumber(lo) + ", " +
                     text::FormatNumber(hi) + "] dB");
  return value;
}

/// Parses a temperature: "20 degC", "20degC", "293.15 K".
inline double ParseTemperatureOption(const std::string& option, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  std::string rest = end != nullptr ? std::string(end) : std::string();
  while (!rest.empty() && rest.front() == ' ') rest.erase(rest.begin());
  double kelvin = 0.0;
  if (end != begin && (rest == "degC" || rest == "C")) {
    kelvin = value + 273.15;
  } else if (end != begin && rest == "K") {
    kelvin = value;
  } else {
    throw InputError(option + " \"" + text + "\": give a temperature with its unit, e.g. \"20 degC\" or \"293.15 K\"");
  }
  if (!(kelvin >= 173.15 && kelvin <= 373.15))
    throw InputError(option + " " + text + " is outside the allowed range [-100, 100] degC");
  return kelvin;
}

}  // namespace chassis::cli
