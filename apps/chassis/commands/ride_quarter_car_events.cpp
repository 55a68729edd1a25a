// chassis ride quarter-car --event KIND:POSITION:LENGTH:HEIGHT[:EXTRA]: the quarter car in the time domain
// over discrete road events (book section 3.12.1): a bump, a pothole, a kerb or cobbles, on a flat road.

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
    throw InputError("--event " + text +
                     ": give KIND:POSITION:LENGTH:HEIGHT[:EXTRA], e.g. bump:20:0.5:0.08 (metres; "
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

void AddTimeHistory(report::Object& data, const std::string& stem, const ride::QuarterCarSimulation& t,
                    std::size_t every) {
  auto& rows = data.Rows(stem);
  for (std::size_t i = 0; i < t.time.size(); i += every)
    rows.Row()
        .Add("time", t.time[i], Dimension::kTime, "s")
        .Add("road", t.road[i], Dimension::kLength, "mm")
        .Add("body", t.body_displacement[i], Dimension::kLength, "mm")
        .Add("wheel", t.wheel_displacement[i], Dimension::kLength, "mm")
        .Add("body_acceleration", t.body_acceleration[i], Dimension::kAcceleration, "m/s^2")
        .Add("suspension_travel", t.suspension_travel[i], Dimension::kLength, "mm")
        .Add("tyre_load", t.tyre_load[i], Dimension::kForce, "N");
}

void AddQuarterCarEvents(report::Report& rep, const CommonArgs& args, const std::vector<std::string>& events,
                         const ride::QuarterCarParameters& p, double speed, bool lift_off,
                         Explanation* explain) {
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
  rep.data.Child("road_events")
      .Texts("events", events)
      .Add("speed", speed, Dimension::kSpeed, "km/h")
      .Add("peak_body_acceleration", peak_acc, Dimension::kAcceleration, "m/s^2")
      .Add("max_compression", t.max_compression, Dimension::kLength, "mm")
      .Add("max_extension", t.max_extension, Dimension::kLength, "mm")
      .Add("max_tyre_load", peak_load, Dimension::kForce, "N")
      .Add("min_tyre_load", t.min_tyre_load, Dimension::kForce, "N")
      .Integer("lift_offs", t.lift_offs)
      .Add("airborne_time", t.airborne_time, Dimension::kTime, "s", 3)
      .Add("energy_residual", t.energy_residual, Dimension::kEnergy, "J");
  report::Table table{
      "Over the road events at " + ShownText(speed, Dimension::kSpeed, "km/h", 4) + " (time domain)", "", {}};
  auto entry = [&](const std::string& label, std::vector<report::Ref> values, const std::string& line) {
    for (auto& v : values) v.path = "road_events." + v.path;
    table.entries.push_back({label, std::move(values), line});
  };
  entry("peak body acceleration", {"peak_body_acceleration"}, "");
  entry("largest compression / extension", {"max_compression", "max_extension"}, "{0} / {1}");
  entry("tyre load min / max", {"min_tyre_load", "max_tyre_load"}, "{0} / {1}");
  entry("wheel lift-offs (time airborne)", {"lift_offs", "airborne_time"}, "{0} ({1})");
  rep.tables.push_back(std::move(table));
  if (!ViewRows(args)) return;
  AddTimeHistory(rep.data, "road_events_curve", t, SampleStride(args, t.time.size()));
  rep.curves.push_back({"events",
                        "Time history over the road events",
                        "road_events_curve",
                        "time",
                        {"road", "body", "wheel"},
                        "mm",
                        {},
                        {}});
}

}  // namespace chassis::cli::ride_cli
