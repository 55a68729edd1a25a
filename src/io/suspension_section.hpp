#pragma once
// Private to the io domain: the [suspension.front] and [suspension.rear] sections of a vehicle file
// (docs/vehicle-file.md).

#include "chassis/mechanics/vehicle.hpp"
#include "chassis/suspension/suspension_parameters.hpp"
#include "io/toml_reader.hpp"

namespace chassis::io {

/// Reads [suspension] with its [suspension.front] and [suspension.rear] tables into SI: the type, the
/// hardpoints of that type (3D points with length units), the springs, the anti-roll bar and the sweep
/// ranges.
/// @throws chassis::InputError naming file:line, key and value for a missing, unknown or malformed key
suspension::SuspensionParameters ReadSuspensionSection(TableReader t);

/// Range and consistency checks of the suspension on its vehicle (suspension::CheckSuspension), reported at
/// the line the offending value came from.
/// @throws chassis::InputError with the first issue
void CheckSuspensionSection(const TomlDocument& doc, const mechanics::Vehicle& v,
                            const suspension::SuspensionParameters& s);

}  // namespace chassis::io
