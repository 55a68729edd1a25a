#pragma once
/// @file
/// Compliance steer, elastokinematics (book section 2.5.2): steer of a front wheel under lateral and braking
/// forces from two compliances, each optional in steering.compliance:
///  - the steering system's torsional stiffness k_s about each kingpin (track rods, rack mounts, column, with
///  the
///    steering wheel held): a moment M about the kingpin steers the wheel by M / k_s. The lateral force F_y
///    acts (n + t_p) behind the kingpin (M = -(n + t_p) F_y); a braking force F_b at the ground acts at the
///    kingpin offset d (M = s d F_b, side s = +1 left: toe-out for a positive scrub radius);
///  - the two rubber bushes of the link carrying the wheel (plan view, positions p_i from the wheel centre,
///  radial
///    stiffness k_i): the carrier's small displacement q = (u, v, psi) under a force (F_x, F_y) at point c
///    solves K q = (F_x, F_y, c_x F_y - c_y F_x), K = sum_i k_i [[1, 0, -p_iy], [0, 1, p_ix], [-p_iy, p_ix,
///    |p_i|^2]], and psi is the compliance steer (lateral force at c = (-t_p, 0), braking at the contact
///    centre c = (0, 0)).
/// In a steady turn each front wheel carries about (W_f / 2)(a_y / g), so a steer delta_c per unit F_y adds
/// Delta K = -delta_c W_f / 2 to the understeer gradient (rad per g): steering out of the turn is understeer.

#include <optional>

#include "chassis/core/constants.hpp"
#include "chassis/core/explain.hpp"
#include "chassis/steering/steering_layout.hpp"

namespace chassis::steering {

/// Plan-view carrier rotation psi (rad, positive anticlockwise) of a link on two bushes under a force (fx,
/// fy) in N applied at (cx, cy) m from the wheel centre.
/// @throws chassis::InputError when the bushes coincide or a stiffness is not positive
double BushComplianceSteer(const Bush& front, const Bush& rear, double fx, double fy, double cx, double cy);

struct ComplianceSteerResult {
  /// Left-wheel steer per newton of leftward lateral force (rad/N): from the kingpin stiffness, the bushes,
  /// total.
  std::optional<double> lateral_kingpin, lateral_bushes;
  double lateral_total = 0.0;
  double understeer_contribution = 0.0;  ///< Delta K in rad per g
  /// Left-wheel steer per newton of braking force (rad/N, positive: toe-out).
  std::optional<double> braking_kingpin, braking_bushes;
  double braking_total = 0.0;
  double braking_deceleration = 0.0;     ///< m/s^2 of the braking case
  double braking_force_per_wheel = 0.0;  ///< N on each front wheel
  double braking_toe_out = 0.0;          ///< rad per wheel (toe-out positive) in that case
};

/// Empty when the layout has no steering.compliance.
/// @param braking_deceleration  m/s^2, >= 0, shared between the axles by the dynamic loads (ideal
/// distribution)
std::optional<ComplianceSteerResult> AnalyseComplianceSteer(const SteeringLayout& layout,
                                                            double braking_deceleration = 0.5 *
                                                                                          kStandardGravity,
                                                            Explanation* explain = nullptr);

}  // namespace chassis::steering
