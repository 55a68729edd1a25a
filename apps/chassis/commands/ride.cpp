// chassis ride: road roughness, human response to vibration and ride models (book sections 3.12-3.13,
// appendix). `chassis ride car.toml` runs the full car of a vehicle file; the calculators quarter-car,
// half-car, road and weighting take none.

#include <CLI/CLI.hpp>
#include <cmath>

#include "chassis/core/error.hpp"
#include "command_registry.hpp"
#include "ride_cli.hpp"

namespace chassis::cli {
namespace ride_cli {

double Positive(const std::string& option, const std::string& text, units::Dimension d) {
  const double v = ParseOption(option, text, d);
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError(option + " " + text + ": must be > 0");
  return v;
}

std::vector<double> FrequencyList(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::string part;
  auto flush = [&] {
    const auto b = part.find_first_not_of(' '), e = part.find_last_not_of(' ');
    const std::string item = b == std::string::npos ? "" : part.substr(b, e - b + 1);
    if (item.empty())
      throw InputError(option + " " + text + ": an empty entry; give frequencies like 0.5,1,2");
    double f = 0.0;
    try {
      f = units::ParseQuantity(item, units::Dimension::kDimensionless);  // a bare number is Hz
    } catch (const InputError&) {
      f = ParseOption(option, item, units::Dimension::kFrequency);
    }
    if (!(f > 0.0) || f > 1e4)
      throw InputError(option + " " + item + ": a frequency must be in (0, 10000] Hz");
    out.push_back(f);
    part.clear();
  };
  for (char ch : text) {
    if (ch == ',')
      flush();
    else
      part += ch;
  }
  flush();
  if (out.size() > 10000) throw InputError(option + ": at most 10000 frequencies");
  return out;
}

}  // namespace ride_cli

namespace {

void Register(CLI::App& app) {
  auto* ride = app.add_subcommand(
      "ride",
      "Ride (book sections 3.12-3.13): road roughness (ISO 8608), human response to vibration (ISO 2631-1), "
      "quarter-car and half-car models; `chassis ride car.toml --road C` runs the vehicle's 7-DOF full car. "
      "Calculators: quarter-car, half-car, road, weighting");
  ride->require_subcommand(0, 1);
  ride_cli::AddQuarterCar(*ride);
  ride_cli::AddRoad(*ride);
  ride_cli::AddWeighting(*ride);
  ride_cli::AddHalfCar(*ride);
  ride_cli::AddVehicleRide(*ride);
}

const CommandRegistration kRegistration(60, Register);

}  // namespace
}  // namespace chassis::cli
