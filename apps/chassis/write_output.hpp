#pragma once
// Writing a rendered report: to stdout, or atomically to a file (nothing is left behind when writing fails).

#include <string>

namespace chassis::cli {

/// Writes text to `path` atomically (a temporary file in the same folder, then rename), or to stdout when empty or
/// "-".
/// @throws chassis::InputError when the path is a folder or the file cannot be written
void WriteOutput(const std::string& text, const std::string& path);

}  // namespace chassis::cli
