#pragma once
/// @file
/// A 3D frame as data (book section 4.3): nodes, beam members with their sections and materials, supports (fixed
/// degrees of freedom or springs), lumped masses and load cases. SI throughout; global axes ISO 8855 (x forward,
/// y left, z up) when the frame is a vehicle body.
///
/// Member axes: x from node a to node b. Before the roll angle, y is horizontal, y0 = Z x x / |Z x x| (for a member
/// within 0.1 deg of vertical, y0 = global Y), and z0 = x x y0 (up for a horizontal member). The roll angle beta
/// turns the section about x: y = cos(beta) y0 + sin(beta) z0. The section's own y and z axes (section.hpp) lie
/// along these; the element works in the section's principal axes (its principal angle added to the roll).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "chassis/structures/material.hpp"
#include "chassis/structures/section.hpp"

namespace chassis::structures {

/// Degrees of freedom of a node, in global axes: translations u_x, u_y, u_z (m) and rotations r_x, r_y, r_z (rad).
enum class Dof { kUx = 0, kUy, kUz, kRx, kRy, kRz };
inline constexpr int kDofsPerNode = 6;

/// "ux", "uy", "uz", "rx", "ry", "rz".
const char* DofName(int dof);

struct FrameNode {
  std::string id;
  double x = 0.0, y = 0.0, z = 0.0;  ///< m, |x| <= 10 km
};

struct FrameSection {
  std::string name;
  SectionProperties properties;
};

struct FrameMember {
  std::string id;
  std::size_t node_a = 0, node_b = 0;  ///< indices into FrameModel::nodes, different nodes
  std::size_t section = 0;             ///< index into FrameModel::sections
  std::size_t material = 0;            ///< index into FrameModel::materials
  double roll = 0.0;                   ///< beta in rad, finite
};

/// A support at a node: fixed degrees of freedom (zero displacement), and/or springs to ground in N/m (the
/// translations) and N m/rad (the rotations) on the others.
struct FrameSupport {
  std::size_t node = 0;
  std::array<bool, 6> fixed{};     ///< by Dof
  std::array<double, 6> spring{};  ///< by Dof, >= 0 and finite; ignored where fixed
};

/// A lumped mass at a node (engine, occupant, fuel): mass and rotary inertias about global axes through the node.
struct LumpedMass {
  std::string name;
  std::size_t node = 0;
  double mass = 0.0;                 ///< kg, [0, 1e6]
  std::array<double, 3> inertia{};   ///< kg m^2 about x, y, z, >= 0
};

struct NodalLoad {
  std::size_t node = 0;
  std::array<double, 3> force{};   ///< N, global axes
  std::array<double, 3> moment{};  ///< N m, global axes
};

/// A uniformly distributed load along a member, in N/m of its length, global axes.
struct MemberLoad {
  std::size_t member = 0;
  std::array<double, 3> per_length{};
};

/// A degree of freedom held at a given value in one load case (m or rad).
struct PrescribedDisplacement {
  std::size_t node = 0;
  int dof = 0;         ///< Dof as an integer, 0..5
  double value = 0.0;  ///< m or rad, |value| <= 10 m or 1 rad
};

struct FrameLoadCase {
  std::string name;
  std::array<double, 3> gravity{};  ///< acceleration field in m/s^2 on every mass and member (factor x (0, 0, -g))
  std::vector<NodalLoad> nodal;
  std::vector<MemberLoad> distributed;
  std::vector<PrescribedDisplacement> prescribed;
};

/// The suspension mounts of a vehicle body: the nodes of the book's torsion and bending cases (section 4.3.1).
struct SuspensionMounts {
  std::size_t front_left = 0, front_right = 0, rear_left = 0, rear_right = 0;
  std::vector<std::size_t> bending_load_nodes;  ///< where the bending load goes; empty: near mid-wheelbase
};

enum class BeamTheory { kEulerBernoulli, kTimoshenko };

struct FrameModel {
  std::string name;
  std::vector<FrameNode> nodes;
  std::vector<FrameSection> sections;
  std::vector<Material> materials;
  std::vector<FrameMember> members;
  std::vector<FrameSupport> supports;
  std::vector<LumpedMass> masses;
  std::vector<FrameLoadCase> load_cases;
  BeamTheory theory = BeamTheory::kTimoshenko;
  std::optional<SuspensionMounts> mounts;
};

/// Limits that keep a model in bounded memory and time.
inline constexpr std::size_t kMaxFrameNodes = 500000;
inline constexpr std::size_t kMaxFrameMembers = 1000000;

/// Checks every index, coordinate, section, material and load of a model.
/// @throws chassis::InputError naming the node, member, support, mass or load case and the value that is wrong:
///         too many nodes or members, an index out of range, a member of zero length (its nodes coincide), a value
///         not finite or out of range
void CheckFrameModel(const FrameModel& model);

/// The member's length, m.
double MemberLength(const FrameModel& model, const FrameMember& member);

/// Mass of the structure (members rho A L plus lumped masses) and its centre of gravity.
struct FrameMass {
  double total = 0.0;            ///< kg
  double members = 0.0;          ///< kg
  double lumped = 0.0;           ///< kg
  std::array<double, 3> cg{};    ///< m, global axes
};

/// @throws chassis::InputError as CheckFrameModel, or when the structure has no mass
FrameMass MassProperties(const FrameModel& model);

}  // namespace chassis::structures
