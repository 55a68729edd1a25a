#pragma once
/// @file
/// Reading a silencer file (TOML, values with units; docs/cli.md, "chassis silencer") into the element chain and
/// options of nvh/silencer.hpp: the gas (sound_speed, density), the mean flow in the inlet pipe, the frequency range
/// and one [[elements]] table per element in order from the inlet, each with its type (pipe, extended_tube,
/// helmholtz, quarter_wave) and dimensions. Every error names the file and line, the key path, the value and what is
/// allowed.

#include <string>
#include <string_view>
#include <vector>

#include "chassis/nvh/silencer.hpp"

namespace chassis::io {

struct SilencerFile {
  std::string source;  ///< file name as given, for messages
  std::string name;
  std::vector<nvh::SilencerElement> elements;
  nvh::SilencerOptions options;
};

/// Reads and validates a silencer file.
/// @param overrides  "key.path=value" assignments applied before reading, e.g. "flow_speed=30 m/s"
/// @throws chassis::InputError for a missing file, invalid TOML, a missing, unknown or malformed key, a value without
///         its unit or out of its range, a chain that does not begin and end with a pipe
SilencerFile LoadSilencerFile(const std::string& path, const std::vector<std::string>& overrides = {});

/// As LoadSilencerFile, from TOML text; `source_name` stands for the file name in messages.
SilencerFile ParseSilencerFile(std::string_view toml_text, const std::string& source_name,
                               const std::vector<std::string>& overrides = {});

}  // namespace chassis::io
