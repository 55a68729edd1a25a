#pragma once
/// @file
/// A car towing a trailer as one equivalent vehicle, so that the straight-line performance analysis
/// (performance.hpp: TE/TR per gear, top speed, gradeability, acceleration run) runs on the combination
/// unchanged (book sections 1.3 and 1.5.4).
///
/// The equivalent vehicle has
///   - the combined mass M = m + m_t, and rotating inertias that keep the car's own effective and
///     contact-patch masses: m_eff' = m_eff + m_t in every gear (a rotating-mass factor (f m + m_t) / M;
///     explicit inertias as they are; Wong's rule as I_w = 0.01 m r^2, I_e = 0.0025 m r^2 / eta);
///   - the combined drag area C_D' A' = C_D A + C_Dt A_t with A' = A + A_t, and the car's lift forces;
///   - a rolling-resistance coefficient weighted by the static tyre loads,
///     C_R' = [C_R (m g + N_h0) + C_Rt (m_t g - N_h0)] / (M g), exact when C_R = C_Rt;
///   - a centre of gravity (a', h') and centre-of-pressure height chosen so that its driven axle carries, at
///     every acceleration, grade and speed, the load the car's driven axle carries in the combination
///     (coupling loads included): that load (SolveTowingLoads) is linear in g cos(theta), g sin(theta) + a
///     and v^2, and DynamicAxleLoads of the equivalent is matched term by term.
/// For 4WD the axle that limits traction on the level at the vehicle's tyres.friction (the mu the
/// performance analysis uses) is matched; the other axle then carries the trailer's axle load as well, so
/// the equivalent's traction limit is exact while the matched axle limits and never below the exact one
/// otherwise (towing_traction.hpp gives the exact one). The match holds while the trailer is pulled (T >= 0);
/// with the overrun brake acting (braking, steep downhill) it does not, and the performance analysis does not
/// brake.

#include <string>

#include "chassis/core/explain.hpp"
#include "chassis/mechanics/trailer.hpp"
#include "chassis/mechanics/vehicle.hpp"

namespace chassis::mechanics {

struct TowingEquivalent {
  Vehicle vehicle;           ///< the combination as one vehicle
  std::string matched_axle;  ///< "front" or "rear": the car axle whose load the equivalent reproduces
  Explanation explanation;   ///< how each equivalent parameter was found
};

/// @param car      a validated vehicle
/// @param trailer  a validated trailer
/// @throws chassis::InputError when the combination has no valid equivalent (a driven axle unloaded at
///         rest, so that the matched centre of gravity falls outside the wheelbase)
TowingEquivalent TowingEquivalentVehicle(const Vehicle& car, const Trailer& trailer);

}  // namespace chassis::mechanics
