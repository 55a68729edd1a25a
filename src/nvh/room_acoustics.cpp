#include "chassis/nvh/room_acoustics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

using detail::CheckPositive;
using detail::CheckRange;

void CheckRoom(const Room& room) {
  CheckPositive("room.volume", room.volume, 1e7, "m^3");
  if (room.surfaces.empty()) throw InputError("room: give at least one surface (area and absorption coefficient)");
  for (std::size_t i = 0; i < room.surfaces.size(); ++i) {
    const std::string key = "room.surfaces[" + std::to_string(i) + "]";
    CheckPositive((key + ".area").c_str(), room.surfaces[i].area, 1e6, "m^2");
    CheckRange((key + ".absorption").c_str(), room.surfaces[i].absorption, 0.0, 1.0, "");
  }
}

RoomAcoustics AnalyseRoom(const Room& room, double sound_speed) {
  CheckRoom(room);
  CheckPositive("speed of sound", sound_speed, 2000.0, "m/s");
  RoomAcoustics r;
  for (const Surface& s : room.surfaces) {
    r.surface_area += s.area;
    r.absorption_area += s.area * s.absorption;
  }
  if (!(r.absorption_area > 0.0))
    throw InputError("room: the total absorption area is 0 m^2 (every absorption coefficient is 0): the sound never "
                     "decays");
  r.mean_absorption = r.absorption_area / r.surface_area;
  const double k = 24.0 * std::log(10.0) * room.volume / sound_speed;
  r.sabine_time = k / r.absorption_area;
  // Eyring: -ln(1 - alpha) is infinite for alpha = 1 (no reflection at all): T60 = 0 then.
  r.eyring_time = r.mean_absorption >= 1.0 ? 0.0 : k / (-r.surface_area * std::log1p(-r.mean_absorption));
  r.room_constant = r.mean_absorption >= 1.0 ? 1e12
                                              : std::min(1e12, r.absorption_area / (1.0 - r.mean_absorption));
  r.schroeder_frequency = 2000.0 * std::sqrt(r.sabine_time / room.volume);
  return r;
}

double RoomPressureLevel(double power_level, double q, double distance, double room_constant) {
  CheckRange("sound power level", power_level, -100.0, 250.0, "dB");
  CheckRange("directivity factor Q", q, 1.0, 100.0, "");
  CheckPositive("distance", distance, 1e5, "m");
  CheckPositive("room constant", room_constant, 1e12, "m^2");
  return power_level + 10.0 * std::log10(q / (4.0 * kPi * distance * distance) + 4.0 / room_constant);
}

double CriticalDistance(double q, double room_constant) {
  CheckRange("directivity factor Q", q, 1.0, 100.0, "");
  CheckPositive("room constant", room_constant, 1e12, "m^2");
  return std::sqrt(q * room_constant / (16.0 * kPi));
}

double AbsorptionLevelReduction(double before, double after) {
  CheckPositive("absorption area before", before, 1e7, "m^2");
  CheckPositive("absorption area after", after, 1e7, "m^2");
  return 10.0 * std::log10(after / before);
}

}  // namespace chassis::nvh
