// chassis ride quarter-car --event KIND:POSITION:LENGTH:HEIGHT[:EXTRA]: the quarter car in the time domain over
// discrete road events (book section 3.12.1): a bump, a pothole, a kerb or cobbles, on a flat road.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/ride/road_events.hpp"
#include "ride_cli.hpp"

namespace chassis::cli::ride_cli {
namespace {

using units::Dimension;

double Length(const std::string& option, const std::string& text) {
  try {
    return units::ParseQuantity(text, Dimension::kDimensionless);  // a bare number is metres
  } catch (const InputError&) {
    return ParseOption(option, text, Dimension::kLength);
  }
}

ride::RoadEvent ParseEvent(const std::string& text) {
  std::vector<std::string> parts(1);
  for (char ch : text) {
    if (ch == ':') {
      parts.emplace_back();
    } else {
      parts.back() += ch;
    }
  }
  if (parts.size() < 4 || parts.size() > 5)
    throw InputError("--event " + text + ": give KIND:POSITION:LENGTH:HEIGHT[:EXTRA], e.g. bump:20:0.5:0.08 (metres; "
                     "EXTRA is the cobble pitch or the pothole/kerb ramp; a kerb's LENGTH is its ramp)");
  ride::RoadEvent e;
  e.kind = ride::ParseRoadEventKind(parts[0]);
  e.position = Length("--event", parts[1]);
  e.length = Length("--event", parts[2]);
  e.height = Length("--event", parts[3]);
  if (e.kind == ride::RoadEventKind::kKerb) {
    e.ramp = e.length;
    e.length = 1.0;
  }
  if (parts.size() == 5) {
    const double extra = Length("--event", parts[4]);
    if (e.kind == ride::RoadEventKind::kCobbles) {
      e.pitch = extra;
    } else {
      e.ramp = extra;
    }
  } else if (e.kind == ride::RoadEventKind::kCobbles) {
    throw InputError("--event " + text + ": cobbles need their pitch, e.g. cobbles:10:20:0.02:0.15");
  }
  ride::CheckRoadEvent(e);
  return e;
}

}  // namespace

void AddQuarterCarEvents(Report& rep, const std::vector<std::string>& events, const ride::QuarterCarParameters& p,
                         double speed, bool lift_off, Explanation* explain) {
  std::vector<ride::RoadEvent> list;
  double end = 0.0;
  for (const auto& text : events) {
    list.push_back(ParseEvent(text));
    const auto& e = list.back();
    end = std::max(end, e.position + (e.kind == ride::RoadEventKind::kKerb ? e.ramp : e.length));
  }
  if (!(end > 0.0)) throw InputError("--event: the events must lie ahead of the start (position > 0)");
  // A flat road from 0 to 3 s past the last event, sampled finely enough for sharp edges (1 cm).
  const ride::RoadProfile road = ride::WithEvents(ride::FlatRoad(end + 3.0 * speed + 1.0, 0.01), list);
  ride::SimulationOptions o;
  o.speed = speed;
  o.lift_off = lift_off;
  o.settle_time = 0.0;
  o.evaluate_comfort = false;
  const ride::QuarterCarSimulation t = ride::SimulateQuarterCar(p, road, o, explain);
  double peak_acc = 0.0, peak_load = 0.0;
  for (std::size_t i = 0; i < t.time.size(); ++i) {
    peak_acc = std::max(peak_acc, std::abs(t.body_acceleration[i]));
    peak_load = std::max(peak_load, t.tyre_load[i]);
  }
  nlohmann::json je = {{"events", events},
                       {"speed_kmh", speed * 3.6},
                       {"peak_body_acceleration_m_s2", peak_acc},
                       {"max_compression_mm", t.max_compression * 1e3},
                       {"max_extension_mm", t.max_extension * 1e3},
                       {"max_tyre_load_N", peak_load},
                       {"min_tyre_load_N", t.min_tyre_load},
                       {"lift_offs", t.lift_offs},
                       {"airborne_time_s", t.airborne_time},
                       {"energy_residual_J", t.energy_residual}};
  rep.json["road_events"] = je;
  TextTable table{"Over the road events at " + Cell(speed * 3.6) + " km/h (time domain)", {"response", "value"}, {}};
  table.rows.push_back({"peak body acceleration m/s^2", Cell(peak_acc)});
  table.rows.push_back({"largest compression / extension mm",
                        Cell(t.max_compression * 1e3) + " / " + Cell(t.max_extension * 1e3)});
  table.rows.push_back({"tyre load min / max N", Cell(t.min_tyre_load) + " / " + Cell(peak_load)});
  table.rows.push_back({"wheel lift-offs (time airborne s)", std::to_string(t.lift_offs) + " (" + Cell(t.airborne_time, 3) + ")"});
  rep.tables.push_back(std::move(table));
  Curve trace{"events", "Time history over the road events",
              {"time_s", "road_mm", "body_mm", "wheel_mm", "body_acceleration_m_s2", "suspension_travel_mm",
               "tyre_load_N"},
              {}, 0, {1, 2, 3}, "mm"};
  for (std::size_t i = 0; i < t.time.size(); ++i)
    trace.rows.push_back({t.time[i], t.road[i] * 1e3, t.body_displacement[i] * 1e3, t.wheel_displacement[i] * 1e3,
                          t.body_acceleration[i], t.suspension_travel[i] * 1e3, t.tyre_load[i]});
  rep.curves.push_back(std::move(trace));
}

}  // namespace chassis::cli::ride_cli
