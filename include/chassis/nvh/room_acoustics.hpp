#pragma once
/// @file
/// Sound in enclosures (book section 5.2.10): reverberation time by Sabine and by Eyring, the room constant, the
/// direct plus reverberant field and the critical distance. With S_i the surface areas, alpha_i their absorption
/// coefficients, S = sum S_i, A = sum S_i alpha_i (m^2 sabine) and the mean alpha = A / S:
///   Sabine  T60 = 24 ln(10) V / (c A)            (= 0.161 V / A at c = 343 m/s)
///   Eyring  T60 = 24 ln(10) V / (c (-S ln(1 - alpha)))
///   room constant R = S alpha / (1 - alpha)
///   Lp = LW + 10 log10(Q / (4 pi r^2) + 4 / R)
///   critical distance (direct = reverberant) r_c = sqrt(Q R / (16 pi)).
/// Air absorption is an extra 4 m V in A (m the power attenuation coefficient in 1/m, ISO 9613-1), left to the
/// caller as an extra surface. The diffuse-field model assumes a room whose dimensions are comparable, with its
/// absorption spread over it; the vehicle interior (a few m^3, strongly absorbing seats and headliner) is a small
/// enclosure below its Schroeder frequency 2000 sqrt(T60 / V) Hz, where single modes dominate and these averages
/// hold only in bands above it.

#include <vector>

namespace chassis::nvh {

/// One surface of an enclosure.
struct Surface {
  double area = 1.0;        ///< S_i in m^2, in (0, 1e6]
  double absorption = 0.1;  ///< alpha_i, dimensionless, in [0, 1]
};

/// An enclosure.
struct Room {
  double volume = 100.0;          ///< V in m^3, in (0, 1e7]
  std::vector<Surface> surfaces;  ///< at least one; the total absorption must be > 0
};

/// @throws chassis::InputError naming the surface, its value and the allowed range
void CheckRoom(const Room& room);

/// The diffuse-field description of a room.
struct RoomAcoustics {
  double surface_area = 0.0;         ///< S in m^2
  double absorption_area = 0.0;      ///< A = sum S_i alpha_i in m^2
  double mean_absorption = 0.0;      ///< alpha = A / S
  double sabine_time = 0.0;          ///< T60 (Sabine) in s
  double eyring_time = 0.0;          ///< T60 (Eyring) in s, <= Sabine's; equal as alpha -> 0
  double room_constant = 0.0;        ///< R in m^2 (infinite for alpha = 1: then this is 1e12)
  double schroeder_frequency = 0.0;  ///< 2000 sqrt(T60 / V) in Hz (Sabine's T60)
};

/// Reverberation times and room constant.
/// @param sound_speed  c in m/s, in (0, 2000] (343.2 at 20 degC)
/// @throws chassis::InputError when the room is invalid or has no absorption
RoomAcoustics AnalyseRoom(const Room& room, double sound_speed);

/// Sound pressure level at distance r from a source of power level LW in a room of constant R:
/// Lp = LW + 10 log10(Q / (4 pi r^2) + 4 / R) (the 400 rayl approximation, as the book).
/// @param power_level    LW in dB, in [-100, 250]
/// @param q              directivity factor, in [1, 100]
/// @param distance       r in m, in (0, 1e5]
/// @param room_constant  R in m^2, in (0, 1e12]
double RoomPressureLevel(double power_level, double q, double distance, double room_constant);

/// Distance at which the direct and the reverberant field are equal, r_c = sqrt(Q R / (16 pi)) in m.
double CriticalDistance(double q, double room_constant);

/// Reduction of the reverberant level when the absorption area goes from A1 to A2: 10 log10(A2 / A1) in dB.
/// @param before, after  A1 and A2 in m^2, each in (0, 1e7]
double AbsorptionLevelReduction(double before, double after);

}  // namespace chassis::nvh
