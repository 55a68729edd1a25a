#pragma once
/// @file
/// Reading an engine file (TOML, values with units; docs/cli.md, "chassis engine") into nvh::Engine: the slider
/// crank, the reciprocating and rotating masses, the firing order and one [[cylinders]] table per cylinder with its
/// position along the crank, crank-pin angle and bank angle. Every error names the file and line, the key path,
/// the value and what is allowed.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "chassis/nvh/engine_balance.hpp"

namespace chassis::io {

struct EngineFile {
  std::string source;  ///< file name as given, for messages
  nvh::Engine engine;
  std::optional<double> speed;  ///< speed = "6000 rpm": the crank speed of the analysis in rad/s, when given
  std::optional<double> bore;   ///< bore = "86 mm" in m, for the gas torque, when given
};

/// Reads and validates an engine file.
/// @param overrides  "key.path=value" assignments applied before reading, e.g. "stroke=90 mm"
/// @throws chassis::InputError for a missing file, invalid TOML, a missing, unknown or malformed key, a value
///         without its unit or out of its range, a firing order that is not a permutation of the cylinders
EngineFile LoadEngineFile(const std::string& path, const std::vector<std::string>& overrides = {});

/// As LoadEngineFile, from TOML text; `source_name` stands for the file name in messages.
EngineFile ParseEngineFile(std::string_view toml_text, const std::string& source_name,
                           const std::vector<std::string>& overrides = {});

}  // namespace chassis::io
