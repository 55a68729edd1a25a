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

}  // namespace chassis::suspension
