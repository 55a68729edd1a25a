#pragma once
/// @file
/// The twist-beam axle's right half and its roll centre (linkage_model.hpp, TwistBeamAxes). The solver's body
/// is the left half; the right half is the mirror image (y -> -y) of the left half turned by R' = H R^T H
/// about the bush P, H the heave rotation about y by theta and R the left half's rotation. Its angular
/// velocity (before mirroring) follows from dR' R'^T:
///   omega' = theta_dot y - H R^T omega + theta_dot H R^T y
/// The roll centre is that of two semi-trailing arms: the intersection, in front view, of the lines through
/// each contact patch perpendicular to the patch's velocity in the roll mode (book Sect. 3.7.1), which for
/// a symmetric pose is h_RC = y_C v_y(C) / v_z(C) with v the velocity of the left arm's point at C when it
/// turns about the axis from its bush to the shear centre (the usual description of the axle, e.g. Reimpell,
/// Betzler, Fahrwerktechnik: Grundlagen: it acts as trailing arms in parallel springing and as semi-trailing
/// arms in opposite springing).

#include <optional>

#include "chassis/suspension/corner_geometry.hpp"
#include "chassis/suspension/kinematic_solver.hpp"
#include "chassis/suspension/member_forces.hpp"

namespace chassis::suspension {

/// The right half as a pose of the left half's design points (mirror the points it gives with MirrorY).
/// @throws chassis::InputError when the solver's linkage is not a twist beam
Pose TwistBeamRightHalf(const KinematicSolver& solver, const Pose& pose);

/// The right half's velocity (before mirroring) for a velocity `t` of the left half at `pose`, with its
/// reference point at TwistBeamRightHalf(solver, pose).position.
/// @throws chassis::InputError when the solver's linkage is not a twist beam
Twist TwistBeamRightHalfRate(const KinematicSolver& solver, const Pose& pose, const Twist& t);

/// The roll centre of a twist beam at a solved pose (roll mode: left wheel up, right down, per unit).
/// Absent when the two lines are parallel.
/// @throws chassis::SolverError when the velocity analysis is singular; InputError for another linkage
std::optional<RollCentre> RollCentreOfTwistBeam(const KinematicSolver& solver, const Pose& pose,
                                                const KinematicInputs& in);

/// The forces in the members of a twist-beam axle for tyre forces on both wheels (`load.force` on the left,
/// `load.right_force` on the right, or the left one mirrored), at a solved pose symmetric in roll (the design
/// pose, or one in heave), in the small-displacement sense of AnalyseMemberForces. The axle (both halves and the beam) is one system on two bushes, two springs
/// and the beam's own torsion, so:
/// - heave (both arms about the bush line; the beam does not twist): the virtual work of the tyre forces in
/// the
///   heave mode equals that of the springs, Q_h = (S_L + S_R) c_h, c_h the springs' compression per unit
///   heave;
/// - roll (opposite wheel travel): the springs and the beam share the roll by their stiffnesses. With the
///   springs' antisymmetric part S_L - S_R = 2 k c_r rho and the beam's generalised force K_rho rho,
///   K_rho = K_b (dphi/drho)^2 (phi the axle's roll angle, K_b in N m/rad), Q_r = (S_L - S_R) c_r + K_rho
///   rho, so S_L - S_R = 2 k c_r Q_r / (2 k c_r^2 + K_rho);
/// - the bushes (each a ball joint at its pivot, x, y, z) take the rest of the six equations of the whole
/// axle,
///   the lateral force shared equally by the two (identical) bushes.
/// Reported: each bush, each spring (compression positive), the roll moment the beam carries (N m, about the
/// roll axis: "cross beam twisting moment"), and any bump stop; the residuals are those of the whole axle.
/// An anti-roll bar, as for the other linkages, is not among the members.
/// @param spring_rate          k of each road spring, N/m, > 0
/// @param beam_roll_stiffness  K_b, N m/rad of axle roll, >= 0 (0: the springs carry all the roll)
/// @throws chassis::InputError when the linkage is not a twist beam or a rate is out of range;
///         chassis::SolverError when the springs do not work in heave or roll (c_h or c_r zero)
MemberForceCase AnalyseTwistBeamMemberForces(const KinematicSolver& solver, const Pose& pose,
                                             const KinematicInputs& in, const WheelLoad& load,
                                             double spring_rate, double beam_roll_stiffness);

}  // namespace chassis::suspension
