#pragma once
/// @file
/// Discrete road events laid on a profile (book section 3.12.1): a bump (speed hump), a pothole, a kerb and a
/// cobbled section of given pitch. Each is an analytic shape added to the elevation of a profile; the wheel follows
/// it as a point contact (no tyre enveloping), so sharp edges act as the severest case.

#include <string>
#include <string_view>
#include <vector>

#include "chassis/ride/road_profile.hpp"

namespace chassis::ride {

enum class RoadEventKind {
  kBump,     ///< raised-cosine hump: z = h (1 - cos(2 pi s / L)) / 2 for 0 <= s <= L
  kPothole,  ///< hole of depth h: raised-cosine edges of length `ramp` each side of a flat bottom; ramp 0 = sharp
  kKerb,     ///< step up (h > 0) or down (h < 0) at `position`, over a ramp of length `ramp` (0 = a sharp step)
  kCobbles,  ///< cobbled section: z = h |sin(pi s / p)| for 0 <= s <= L, one cobble per pitch p
};

/// One event. Distances in m along the track from the profile's origin, heights in m.
struct RoadEvent {
  RoadEventKind kind = RoadEventKind::kBump;
  double position = 0.0;  ///< m, where the event starts
  double length = 1.0;    ///< m, extent along the road (bump, pothole, cobbles), > 0; unused by a kerb
  double height = 0.05;   ///< m: bump height, pothole depth, kerb step (signed), cobble height; |h| <= 0.5 m
  double ramp = 0.0;      ///< m, pothole edge / kerb ramp length, >= 0
  double pitch = 0.15;    ///< m, cobble pitch (centre to centre), > 0
};

/// "bump", "pothole", "kerb", "cobbles".
std::string RoadEventName(RoadEventKind k);

/// Parses an event kind name.
/// @throws chassis::InputError naming the kinds there are
RoadEventKind ParseRoadEventKind(std::string_view text);

/// Checks the fields of an event.
/// @throws chassis::InputError naming the field, value and allowed range
void CheckRoadEvent(const RoadEvent& e);

/// The elevation the event adds at distance x, in m (zero outside it; a kerb holds its step beyond it).
double EventHeight(const RoadEvent& e, double x);

/// The profile with the events added to its samples (checked first).
/// @throws chassis::InputError from CheckRoadProfile or CheckRoadEvent
RoadProfile WithEvents(const RoadProfile& base, const std::vector<RoadEvent>& events);

}  // namespace chassis::ride
