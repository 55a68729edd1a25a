#pragma once
/// @file
/// Reading a trailer or caravan file (TOML, values with units; docs/vehicle-file.md, "Trailer files") into
/// mechanics::Trailer. Every error names the file and line (or the override), the key path, the value and
/// what is allowed.

#include <string>
#include <string_view>
#include <vector>

#include "chassis/mechanics/trailer.hpp"

namespace chassis::io {

struct TrailerFile {
  std::string source;          ///< file name as given, for messages
  mechanics::Trailer trailer;  ///< [mass], [axle], [hitch], [aero], [tyres], [overrun_brake], [towing]
};

/// Reads and validates a trailer file.
/// @param overrides  "key.path=value" assignments applied before reading, e.g. "mass.total=1500 kg"
/// @throws chassis::InputError for a missing file, invalid TOML, a missing, unknown or malformed key, a value
///         without its unit or out of its range
TrailerFile LoadTrailerFile(const std::string& path, const std::vector<std::string>& overrides = {});

/// As LoadTrailerFile, from TOML text; `source_name` stands for the file name in messages.
TrailerFile ParseTrailerFile(std::string_view toml_text, const std::string& source_name,
                             const std::vector<std::string>& overrides = {});

}  // namespace chassis::io
