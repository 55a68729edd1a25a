#pragma once
// chassis spring: pieces shared by the spring sub-commands; from-wheel-rate and air live in their own files
// and are added to the `spring` command by spring.cpp.

#include <initializer_list>
#include <string>

#include "chassis/core/error.hpp"

namespace CLI {
class App;
}

namespace chassis::cli::spring_cli {

/// `chassis spring from-wheel-rate`: the spring curve for a target wheel-rate curve
/// (spring_from_wheel_rate.cpp).
void AddFromWheelRate(CLI::App* spring);

/// `chassis spring air`: the polytropic air spring's force and rate curve (spring_air.cpp).
void AddAirSpring(CLI::App* spring);

/// A library parameter name (the start of its range message, "leaf width = ...") and the option that set it.
struct OptionName {
  const char* parameter;  ///< e.g. "leaf width"
  const char* option;     ///< e.g. "--width"
  std::string text;       ///< what the user typed
};

/// Rethrows `e` as "<option> <text>: <message>" when its message is about one of `names`, else unchanged.
[[noreturn]] void RethrowNamingOption(const InputError& e, std::initializer_list<OptionName> names);

/// Runs `f`; a range error of the library is rethrown naming the option (RethrowNamingOption).
template <class F>
auto NamingOptions(std::initializer_list<OptionName> names, F f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    RethrowNamingOption(e, names);
  }
}

}  // namespace chassis::cli::spring_cli
