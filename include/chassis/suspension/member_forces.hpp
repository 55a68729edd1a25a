#pragma once
/// @file
/// Static forces in the members of a suspension linkage (book Sect. 3.10) for loads at the tyre: vertical,
/// braking and accelerating, cornering and combined, with the bump stop by superposition (Sect. 3.10.4).
///
/// Method: the principle of virtual work on the wheel carrier (or beam axle) in its solved position. With G
/// the constraint rows of the closure Jacobian (kinematic_solver.hpp), the members' forces T (tension
/// positive along each link; the transverse force at a strut's top mount; the reaction of a pivot) and the
/// springs' forces C (compression positive) balance the external generalised force Q:
///   G^T T - C grad(l) = Q,   Q = [F; (P - p) x F] for a force F at the point P
/// n equations for the n - 1 (independent corner: 5 members and 1 spring) or n - 2 (beam axle: its links and
/// two springs) members and springs. A spring on a wishbone acts on the carrier through the wishbone's ball
/// joint, tangentially to the wishbone's circle; the legs then carry the rest. Without spring hardpoints the
/// wheel rate is taken as an equivalent vertical spring at the wheel centre. The solution satisfies the
/// equilibrium of forces and moments on the carrier exactly (the tests check both, and the virtual power C
/// dl/ds = F . v(P)).

#include <optional>
#include <string>
#include <vector>

#include "chassis/suspension/kinematic_solver.hpp"
#include "chassis/suspension/vec3.hpp"

namespace chassis::suspension {

/// A load on the tyre(s), from the road, in N. For a beam axle `right_force` loads the right wheel too.
struct WheelLoad {
  std::string name;  ///< e.g. "braking at 0.5 g"
  Vec3 force;        ///< on the left wheel, N
  bool at_wheel_centre =
      false;  ///< true: applied at the wheel centre (inboard brakes or drive), else the patch
  std::optional<Vec3> right_force;  ///< beam axle: the right wheel's force
  double bump_stop_force =
      0.0;  ///< N, vertical, carried by the bump stop between body and wheel (superposed)
};

struct MemberForce {
  std::string member;  ///< as in the linkage model, e.g. "lower wishbone, front leg"; "spring", "bump stop"
  double axial = 0.0;  ///< N: tension positive for links; compression positive for springs; |force| otherwise
  Vec3 force;          ///< N, the force of the member on the carrier (or axle)
  Vec3 point;          ///< m, where it acts
  bool moment = false;  ///< true: `axial` is a moment in N m (a twist beam's cross beam) and `force` is zero
};

struct MemberForceCase {
  WheelLoad load;
  std::vector<MemberForce> members;  ///< links, strut, pivots, then the springs (and the bump stop)
  double force_residual = 0.0;       ///< N, |sum of forces on the carrier| (0 up to rounding)
  double moment_residual = 0.0;      ///< N m, |sum of moments about the wheel centre|
};

/// The member forces of one load case at a solved pose (usually design).
/// @throws chassis::SolverError when the members cannot carry the load (a singular system: a locked linkage)
///         or for a twist beam (AnalyseTwistBeamMemberForces in twist_beam.hpp takes both halves and the beam)
MemberForceCase AnalyseMemberForces(const KinematicSolver& solver, const Pose& pose,
                                    const KinematicInputs& in, const WheelLoad& load);

}  // namespace chassis::suspension
