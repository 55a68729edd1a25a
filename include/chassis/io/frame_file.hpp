#pragma once
/// @file
/// Reading a frame file (TOML with units; docs/frame-file.md) into structures::FrameModel: [[material]],
/// [[section]], `nodes` and `members` tables with one unit per table, [[member]] entries, [[support]], [[mass]],
/// [[load_case]] and the [mounts] of a vehicle body. Every error names the file and line (or the --set override),
/// the table and row, the value and what is allowed.

#include <string>
#include <string_view>
#include <vector>

#include "chassis/structures/frame_model.hpp"

namespace chassis::io {

struct FrameFile {
  std::string source;             ///< file name as given, for messages
  std::string title;              ///< the file's `name`, or the file name
  structures::FrameModel model;   ///< checked by structures::CheckFrameModel; its name is the file's
};

/// Reads and checks a frame file.
/// @param overrides  "key.path=value" assignments applied before reading, e.g. "theory=euler_bernoulli"
/// @throws chassis::InputError for a missing file, invalid TOML, a missing, unknown or malformed key or row, a
///         value without its unit or out of its range, a duplicate or unknown node, section or material name
FrameFile LoadFrameFile(const std::string& path, const std::vector<std::string>& overrides = {});

/// As LoadFrameFile, from TOML text; `source_name` stands for the file name in messages.
FrameFile ParseFrameFile(std::string_view toml_text, const std::string& source_name,
                         const std::vector<std::string>& overrides = {});

}  // namespace chassis::io
