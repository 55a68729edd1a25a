#pragma once
/// @file
/// Torsion anti-roll bars (book Sect. 3.4.2). The bar of active length L_a twists between its two arms of
/// length a; its torsional stiffness is that of a round (or tubular) shaft,
///   k_t = G J / L_a,  J = pi (d^4 - d_i^4) / 32,
/// and the force at one arm's end with the other end held is F = k_t delta / a^2 (the end rate k_t / a^2).
/// With the drop links moving MR times the wheel travel, body roll phi moves the bar ends by +-MR (t/2) phi
/// and twists the bar by MR t phi / a, so the bar's roll stiffness at the axle is
///   K_bar = k_t (MR t / a)^2   (N m/rad),
/// the arms' bending and the bushes' compliance neglected (they soften a real bar by 10-30 %; Reimpell, The
/// Automotive Chassis, Sect. 5.4). One wheel lifted alone meets the rate k_t MR^2 / a^2 from the bar.

#include "chassis/core/explain.hpp"
#include "chassis/suspension/suspension_parameters.hpp"

namespace chassis::suspension {

/// k_t = G pi (d^4 - d_i^4) / (32 L_a) in N m/rad.
/// @throws chassis::InputError when the bar's dimensions are outside their ranges (suspension_parameters.hpp)
double BarTorsionalStiffness(const AntiRollBar& bar);

/// Rate at one arm's end with the other held, k_t / a^2, in N/m.
/// @throws chassis::InputError as BarTorsionalStiffness
double BarEndRate(const AntiRollBar& bar);

/// Roll stiffness of the axle from the bar, K_bar = k_t (MR t / a)^2, in N m/rad.
/// @param track          t in m, (0.3, 3.5]
/// @param motion_ratio   MR, drop-link travel per wheel travel, (0, 2]
/// @throws chassis::InputError when a parameter is outside its range
double BarRollStiffness(const AntiRollBar& bar, double track, double motion_ratio);

/// The calculation note of BarRollStiffness, for an axle named `axle`.
void ExplainBarRollStiffness(const AntiRollBar& bar, double track, double motion_ratio,
                             const std::string& axle, Explanation& e);

}  // namespace chassis::suspension
