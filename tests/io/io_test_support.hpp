#pragma once
// Shared by the io tests: edits of a base file's text, and the message of a file the reader rejects.

#include <gtest/gtest.h>

#include <string>

#include "chassis/core/error.hpp"
#include "chassis/io/vehicle_file.hpp"

namespace chassis::io::test_support {

/// `text` with the first `from` replaced by `to`. A `from` that is not in the text fails the test: the base
/// file and the case have drifted apart.
inline std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test set-up: '" << from << "' not in the base file";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The message of the InputError that `parse()` throws, or "(no error)".
template <class Parse>
std::string ErrorOf(Parse parse) {
  try {
    parse();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

/// The message of ParseVehicleFile(text, "car.toml"), or "(no error)".
inline std::string VehicleFileError(const std::string& text) {
  return ErrorOf([&text] { static_cast<void>(ParseVehicleFile(text, "car.toml")); });
}

}  // namespace chassis::io::test_support
