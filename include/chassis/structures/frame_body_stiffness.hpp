#pragma once
/// @file
/// The book's static load cases of a vehicle body (section 4.3.1) on a frame whose suspension mounts are named.
///
/// Torsion: the rear mounts held (rear left in x, y, z; rear right in x, z), the front mounts moved vertically by
/// +d (left) and -d (right). The torque is T = sum over the front mounts of (y_i - y_c) R_z,i (y_c midway between
/// them), the twist theta = (w_fl - w_fr) / (y_fl - y_fr), and the torsional stiffness K_T = T / theta in N m/rad.
/// Prescribing the displacements leaves no rigid-body motion and gives the twist of the axle line exactly.
/// Bending: the body on its four mounts (rear left x, y, z; rear right x, z; front mounts z), a vertical load F
/// shared by the bending load nodes (the mounts' `bending_load_nodes`, or on each side the node nearest the
/// mid-wheelbase point at the mounts' mean height); the bending stiffness K_B = F / (mean deflection there), N/m.
/// The file's own supports and load cases are not used; the body's mass is.

#include <cstddef>
#include <vector>

#include "chassis/structures/frame_model.hpp"
#include "chassis/structures/frame_solve.hpp"

namespace chassis::structures {

/// The rotation about x of the body at one station along it.
struct TwistStation {
  double x = 0.0;      ///< m
  double twist = 0.0;  ///< rad, the mean r_x of the nodes at this x (to 1 mm)
};

struct BodyStiffness {
  double torsional_stiffness = 0.0;  ///< K_T in N m/rad
  double torque = 0.0;               ///< N m, at the front mounts
  double twist = 0.0;                ///< rad, of the front axle line against the rear
  double bending_stiffness = 0.0;    ///< K_B in N/m
  double bending_load = 0.0;         ///< N, total
  double bending_deflection = 0.0;   ///< m, mean at the load nodes (positive down)
  std::vector<std::size_t> bending_load_nodes;
  std::vector<TwistStation> twist_along_body;  ///< by x, front to rear as the nodes' x sort
  double mass = 0.0;                           ///< kg, of the structure
  double torsional_stiffness_per_mass = 0.0;   ///< N m/rad per kg
  LoadCaseResult torsion;                      ///< the full results of the two cases
  LoadCaseResult bending;
};

/// @throws chassis::InputError when the model has no mounts, two mounts share a node, the front (or rear) mounts
///         are at the same y, or the model fails SolveFrame's checks (a mechanism names its node)
BodyStiffness BodyStiffnessCases(const FrameModel& model, const FrameOptions& options = {});

}  // namespace chassis::structures
