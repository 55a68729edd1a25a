#pragma once
// chassis ride: shared pieces of the ride calculators (book sections 3.12-3.13). Each sub-command lives in its own
// ride_*.cpp and is added to the `ride` command by ride.cpp.

#include <string>
#include <vector>

#include "chassis/core/units.hpp"
#include "chassis/ride/quarter_car.hpp"
#include "chassis/ride/quarter_car_simulation.hpp"
#include "chassis/ride/road_roughness.hpp"
#include "common.hpp"

namespace CLI {
class App;
}

namespace chassis::cli::ride_cli {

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

/// Adds the hook and semi-active comparisons and the carpet to a quarter-car report on a road.
void AddQuarterCarStudies(Report& rep, const QuarterCarStudyArgs& a, const ride::QuarterCarParameters& p,
                          const ride::RoadSpectrum& road, const ride::RoadProfile& profile,
                          const ride::SimulationOptions& sim, const ride::QuarterCarSimulation& passive,
                          Explanation* explain);

/// Adds a time-domain run over discrete road events (--event KIND:POSITION:LENGTH:HEIGHT[:EXTRA]) to a report.
void AddQuarterCarEvents(Report& rep, const std::vector<std::string>& events, const ride::QuarterCarParameters& p,
                         double speed, bool lift_off, Explanation* explain);

/// The sub-commands.
void AddQuarterCar(CLI::App& ride);
void AddRoad(CLI::App& ride);
void AddWeighting(CLI::App& ride);
void AddHalfCar(CLI::App& ride);
/// `chassis ride car.toml ...`: the full car of a vehicle file (options on the `ride` command itself).
void AddVehicleRide(CLI::App& ride);

}  // namespace chassis::cli::ride_cli
