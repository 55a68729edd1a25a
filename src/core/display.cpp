#include "chassis/core/display.hpp"

#include <utility>

#include "chassis/core/text.hpp"

namespace chassis {

ExplainValue Shown(std::string symbol, double si, units::Dimension d, std::string_view unit) {
  return {std::move(symbol), units::FromSi(si, unit, d), std::string(unit)};
}

std::string ShownText(double si, units::Dimension d, std::string_view unit, int digits) {
  const std::string number = text::FormatNumber(units::FromSi(si, unit, d), digits);
  return unit.empty() ? number : number + " " + std::string(unit);
}

}  // namespace chassis
