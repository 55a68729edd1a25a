#pragma once
/// @file
/// Numbers on their way out of the library, in a unit people read: the steps of a calculation note and the values
/// in a message. Both go through core's one units table (units.hpp), so that no file converts by hand.

#include <string>
#include <string_view>

#include "chassis/core/constants.hpp"
#include "chassis/core/explain.hpp"
#include "chassis/core/units.hpp"

namespace chassis {

/// One degree in radians, for angles given in degrees in code (a default, a test), exact by definition.
inline constexpr double kDegree = kPi / 180.0;
/// One km/h in m/s, for speeds given in km/h in code, exact by definition.
inline constexpr double kKilometrePerHour = 1000.0 / 3600.0;

/// A value of a calculation step shown in `unit`: `si` (in the SI unit of `d`) converted through the units table.
/// @throws chassis::InputError when `unit` is not a unit of `d` (a defect of the caller)
ExplainValue Shown(std::string symbol, double si, units::Dimension d, std::string_view unit);

/// "80 km/h": `si` in `unit` with `digits` significant digits and the unit, for messages.
/// @throws chassis::InputError when `unit` is not a unit of `d` (a defect of the caller)
std::string ShownText(double si, units::Dimension d, std::string_view unit, int digits = 6);

}  // namespace chassis
