#pragma once
// Private to the io domain: the [steering] section of a vehicle file (docs/vehicle-file.md).

#include "chassis/mechanics/vehicle.hpp"
#include "chassis/steering/steering_parameters.hpp"
#include "io/toml_reader.hpp"

namespace chassis::io {

/// Reads [steering] (with its assist table and the optional [steering.steer_by_wire], [steering.compliance]
/// and [steering.bump_steer] sub-tables) into SI.
/// @throws chassis::InputError naming file:line, key and value for a missing, unknown or malformed key
steering::SteeringParameters ReadSteeringSection(TableReader t);

/// Range and consistency checks of the steering on its vehicle (steering::CheckSteeringOnVehicle), reported
/// at the line the offending value came from.
/// @throws chassis::InputError with the first issue
void CheckSteeringSection(const TomlDocument& doc, const mechanics::Vehicle& v,
                          const steering::SteeringParameters& s);

}  // namespace chassis::io
