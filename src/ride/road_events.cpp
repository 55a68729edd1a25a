#include "chassis/ride/road_events.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::ride {
namespace {

const std::vector<std::string>& EventNames() {
  static const std::vector<std::string> names = {"bump", "pothole", "kerb", "cobbles"};
  return names;
}

// A raised-cosine ramp from 0 to 1 over [0, ramp]; a step when ramp = 0.
double Ramp(double s, double ramp) {
  if (s <= 0.0) return ramp > 0.0 ? 0.0 : (s < 0.0 ? 0.0 : 1.0);
  if (s >= ramp) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * s / ramp));
}

}  // namespace

std::string RoadEventName(RoadEventKind k) { return EventNames()[static_cast<std::size_t>(k)]; }

RoadEventKind ParseRoadEventKind(std::string_view text) {
  const auto& names = EventNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (text == names[i]) return static_cast<RoadEventKind>(i);
  throw InputError("unknown road event '" + std::string(text) + "'" + text::DidYouMean(text, names) +
                   ": give one of " + text::Join(names));
}

void CheckRoadEvent(const RoadEvent& e) {
  const std::string what = RoadEventName(e.kind);
  if (!std::isfinite(e.position)) throw InputError(what + " position must be a finite distance");
  if (!(std::abs(e.height) <= 0.5))
    throw InputError(what + " height " + text::FormatNumber(e.height * 1e3) + " mm is outside [-500, 500] mm");
  if (e.kind != RoadEventKind::kKerb && (!(e.length > 0.0) || e.length > 1e4))
    throw InputError(what + " length " + text::FormatNumber(e.length) + " m is outside (0, 10000] m");
  if (!(e.ramp >= 0.0) || e.ramp > 100.0)
    throw InputError(what + " ramp " + text::FormatNumber(e.ramp) + " m is outside [0, 100] m");
  if (e.kind == RoadEventKind::kPothole && 2.0 * e.ramp > e.length)
    throw InputError("pothole ramps of " + text::FormatNumber(e.ramp) + " m each side do not fit in its length of " +
                     text::FormatNumber(e.length) + " m");
  if (e.kind == RoadEventKind::kCobbles && (!(e.pitch > 0.0) || e.pitch > 5.0))
    throw InputError("cobble pitch " + text::FormatNumber(e.pitch * 1e3) + " mm is outside (0, 5000] mm");
}

double EventHeight(const RoadEvent& e, double x) {
  const double s = x - e.position;
  switch (e.kind) {
    case RoadEventKind::kBump:
      if (s < 0.0 || s > e.length) return 0.0;
      return e.height * 0.5 * (1.0 - std::cos(2.0 * kPi * s / e.length));
    case RoadEventKind::kPothole:
      if (s < 0.0 || s > e.length) return 0.0;
      return -e.height * std::min(Ramp(s, e.ramp), Ramp(e.length - s, e.ramp));
    case RoadEventKind::kKerb:
      return e.height * Ramp(s, e.ramp);
    case RoadEventKind::kCobbles:
      if (s < 0.0 || s > e.length) return 0.0;
      return e.height * std::abs(std::sin(kPi * s / e.pitch));
  }
  return 0.0;
}

RoadProfile WithEvents(const RoadProfile& base, const std::vector<RoadEvent>& events) {
  CheckRoadProfile(base);
  for (const auto& e : events) CheckRoadEvent(e);
  RoadProfile p = base;
  for (std::size_t i = 0; i < p.heights.size(); ++i) {
    const double x = SampleDistance(p, i);
    for (const auto& e : events) p.heights[i] += EventHeight(e, x);
  }
  return p;
}

}  // namespace chassis::ride
