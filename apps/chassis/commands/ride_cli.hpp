#pragma once
// chassis ride: shared pieces of the ride calculators (book sections 3.12-3.13). Each sub-command lives in
// its own ride_*.cpp and is added to the `ride` command by ride.cpp.

#include <algorithm>
#include <string>
#include <vector>

#include "chassis/core/display.hpp"
#include "chassis/core/units.hpp"
#include "chassis/ride/quarter_car.hpp"
#include "chassis/ride/quarter_car_simulation.hpp"
#include "chassis/ride/road_roughness.hpp"
#include "common.hpp"

namespace CLI {
class App;
}

namespace chassis::cli::ride_cli {

/// Whether the rows behind tables and curves that the JSON object does not carry go into the report's data:
/// every format but JSON shows them. They are a time history (megabytes of samples that the JSON of earlier
/// releases left out) or a response that the JSON writes as columns of numbers (`frequency_response`), so
/// that the JSON keeps its keys and its size.
inline bool ViewRows(const CommonArgs& a) { return !a.json; }

/// Every how many samples a time history is shown: each one for CSV, about 4000 points on an HTML page.
inline std::size_t SampleStride(const CommonArgs& a, std::size_t samples) {
  return a.html.empty() ? 1 : std::max<std::size_t>(1, samples / 4000);
}

/// Parses a quantity that must be > 0, naming the option: "--spring -22 kN/m: must be > 0".
double Positive(const std::string& option, const std::string& text, units::Dimension d);

/// Parses a comma-separated list of frequencies; bare numbers are Hz ("0.5,1,2" or "0.5 Hz,1 Hz"). Each > 0.
std::vector<double> FrequencyList(const std::string& option, const std::string& text);

/// Options of the quarter car's control and damping studies (ride_quarter_car_control.cpp).
struct QuarterCarStudyArgs {
  std::string skyhook, groundhook;  ///< ideal hook rates for the spectral comparison
  std::string semi_active;          ///< LAW:GAIN:CMIN:CMAX for the time-domain comparison
  bool carpet = false;              ///< the damping trade-off carpet
  std::string carpet_springs;       ///< spring rates of the carpet, comma-separated
  bool any() const { return !skyhook.empty() || !groundhook.empty() || !semi_active.empty() || carpet; }
};
void AddStudyOptions(CLI::App* command, QuarterCarStudyArgs& args);

/// Adds the hook and semi-active comparisons and the carpet to a quarter-car report on a road. The passive
/// car's time-domain statistics are at `time_domain` in the report's data.
void AddQuarterCarStudies(report::Report& rep, const QuarterCarStudyArgs& a,
                          const ride::QuarterCarParameters& p, const ride::RoadSpectrum& road,
                          const ride::RoadProfile& profile, const ride::SimulationOptions& sim,
                          Explanation* explain);

/// Adds a time-domain run over discrete road events (--event KIND:POSITION:LENGTH:HEIGHT[:EXTRA]) to a
/// report.
void AddQuarterCarEvents(report::Report& rep, const CommonArgs& args, const std::vector<std::string>& events,
                         const ride::QuarterCarParameters& p, double speed, bool lift_off,
                         Explanation* explain);

/// The time histories of a quarter-car run as rows of `stem` in `data` (every `every`-th sample): time, road,
/// body and wheel displacement, body acceleration, suspension travel and tyre load.
void AddTimeHistory(report::Object& data, const std::string& stem, const ride::QuarterCarSimulation& t,
                    std::size_t every);

/// The sub-commands.
void AddQuarterCar(CLI::App& ride);
void AddRoad(CLI::App& ride);
void AddWeighting(CLI::App& ride);
void AddHalfCar(CLI::App& ride);
/// `chassis ride car.toml ...`: the full car of a vehicle file (options on the `ride` command itself).
void AddVehicleRide(CLI::App& ride);

}  // namespace chassis::cli::ride_cli
