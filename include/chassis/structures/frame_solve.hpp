#pragma once
/// @file
/// Static analysis of a 3D frame (frame_model.hpp) by the direct stiffness method: K u = F, assembled sparse from
/// 12-DoF beam elements, the supports' fixed DoFs (and each load case's prescribed ones) eliminated, springs added
/// to the diagonal. One sparse LDL^T factorisation (Eigen's SimplicialLDLT; reverse Cuthill-McKee or AMD ordering,
/// whichever its symbolic analysis predicts less work for) serves every load case with the same constrained DoFs.
/// A singular stiffness (a mechanism) is an error naming a free node and direction.
///
/// Loads: nodal forces and moments; uniform member loads as their fixed-end forces (wL/2, wL^2/12); gravity on the
/// members (rho A g per metre) and on the lumped masses (m g). Prescribed displacements move their DoFs.
/// Results: node displacements and rotations; reactions R = K u - F at the supported and prescribed nodes (springs
/// give -k u); member end forces f = k u_e - f_fixed-end in member axes; stresses at the extreme fibres along each
/// member (the ends, the quarter points and where a uniform load makes the shear zero):
///   sigma = N/A + M_y z / I_y - M_z y / I_z (principal axes; a round section: |N|/A + sqrt(M_y^2 + M_z^2) / W),
///   tau = |T| / W_t + sqrt((V_y / A_sy)^2 + (V_z / A_sz)^2), sigma_vm = sqrt(sigma^2 + 3 tau^2),
/// the von Mises combination taken at the worst fibre with the largest shear (conservative), and the utilisation
/// sigma_vm / sigma_y.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "chassis/structures/frame_model.hpp"

namespace chassis::structures {

struct NodeResult {
  std::array<double, 3> displacement{};  ///< m, global axes
  std::array<double, 3> rotation{};      ///< rad, global axes
};

/// The force and moment the support supplies to the structure at a node, global axes.
struct Reaction {
  std::size_t node = 0;
  std::array<double, 3> force{};   ///< N
  std::array<double, 3> moment{};  ///< N m
};

struct MemberResult {
  /// The forces and moments the nodes apply to the member, in member axes: N_x, V_y, V_z (N), T, M_y, M_z (N m).
  std::array<double, 6> end_a{};
  std::array<double, 6> end_b{};
  double axial_force = 0.0;       ///< N, tension positive
  double max_stress = 0.0;        ///< von Mises combination at the worst fibre, Pa
  double max_stress_at = 0.0;     ///< where along the member, 0 (node a) to 1 (node b)
  double utilisation = 0.0;       ///< max_stress / yield strength
};

struct LoadCaseResult {
  std::string name;
  std::vector<NodeResult> nodes;      ///< by node
  std::vector<Reaction> reactions;    ///< one per supported or prescribed node, in node order
  std::vector<MemberResult> members;  ///< by member
  double max_displacement = 0.0;      ///< m, the largest translation's magnitude
  std::size_t max_displacement_node = 0;
  double max_stress = 0.0;            ///< Pa
  double max_utilisation = 0.0;
  std::size_t critical_member = 0;    ///< the member of max_utilisation
};

struct FrameOptions {
  bool euler_bernoulli = false;  ///< ignore shear deformation even when the model says Timoshenko
};

struct FrameResult {
  FrameMass mass;
  std::vector<LoadCaseResult> cases;  ///< by FrameModel::load_cases
  std::size_t free_dofs = 0;          ///< size of the solved system
  std::size_t factorisations = 0;     ///< one per distinct set of constrained DoFs
};

/// Solves every load case of the model.
/// @throws chassis::InputError when the model fails CheckFrameModel, has no load case, or is a mechanism:
///         "the frame is a mechanism: node N7 can move in uz without resistance ..." (a node on no member and
///         without support is named as such)
FrameResult SolveFrame(const FrameModel& model, const FrameOptions& options = {});

}  // namespace chassis::structures
