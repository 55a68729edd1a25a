#pragma once
/// @file
/// The powertrain as a rigid body on resilient mounts (book section 5.10.3): mass m, inertia tensor I about the
/// centre of gravity, three or more mounts, each at a position p_i with its own axes (a rotation R_i from the
/// vehicle's) and three stiffnesses along them. Six degrees of freedom q = (x, y, z, roll, pitch, yaw) of the CG in
/// ISO 8855 vehicle axes. A mount at r_i = p_i - cg moves by u_i = (x, y, z) + theta x r_i, so with
/// T_i = [I_3, -[r_i]x] and K_i = R_i diag(k_u, k_v, k_w) R_i^T,
///   K = sum T_i^T K_i T_i,   M = diag(m, m, m, I),   K phi = w^2 M phi (generalised symmetric eigenproblem).
/// The kinetic-energy decoupling of a mode is the share of its kinetic energy in each coordinate,
/// E_j = phi_j (M phi)_j / (phi^T M phi) (100 % in one coordinate: a decoupled mode). The torque roll axis is the
/// axis the free body turns about under a torque about the crankshaft axis e: the direction of I^-1 e.

#include <array>
#include <vector>

namespace chassis::nvh {

struct EngineMount {
  std::array<double, 3> position{};     ///< p in m, vehicle axes, each within +-10 m
  std::array<double, 3> orientation{};  ///< rotations about x, then y, then z (rad, [-pi, pi]) of the mount's u, v,
                                        ///< w axes from the vehicle's x, y, z
  std::array<double, 3> stiffness{};    ///< k_u, k_v, k_w in N/m, each (0, 1e9]
};

struct PowertrainOnMounts {
  double mass = 150.0;                       ///< kg, (0, 1e4]
  std::array<double, 3> cg{};                ///< m, vehicle axes
  std::array<double, 9> inertia{};           ///< I about the CG, row-major, kg m^2, symmetric positive definite
  std::array<double, 3> crank_axis{1, 0, 0};  ///< direction of the crankshaft (the drive-torque axis), non-zero
  std::vector<EngineMount> mounts;           ///< 3 to 12
};

/// @throws chassis::InputError naming the field (mounts[i].stiffness ...), its value and the allowed range, or an
///         inertia tensor that is not symmetric positive definite
void CheckPowertrain(const PowertrainOnMounts& p);

struct MountMode {
  double frequency = 0.0;                 ///< Hz
  std::array<double, 6> shape{};          ///< phi, largest magnitude 1 (m, m, m, rad, rad, rad)
  std::array<double, 6> energy_fraction{};  ///< kinetic-energy shares in x, y, z, roll, pitch, yaw, summing to 1
  int dominant = 0;                       ///< index of the largest share
};

struct MountAnalysis {
  std::array<double, 36> stiffness{};  ///< K, row-major, SI (N/m, N, N m/rad)
  std::vector<MountMode> modes;        ///< six, ascending
  std::array<double, 3> torque_roll_axis{};  ///< unit direction of I^-1 e through the CG
  double torque_roll_axis_angle = 0.0;  ///< rad between the torque roll axis and the crank axis
};

/// @throws chassis::InputError via CheckPowertrain, or when the mounts do not restrain all six motions
MountAnalysis AnalyseMounts(const PowertrainOnMounts& p);

struct MountLoad {
  std::array<double, 6> displacement{};      ///< q of the CG (m, rad)
  std::vector<std::array<double, 3>> forces;  ///< on the body at each mount, vehicle axes, N
};

/// Static response to a torque T (N m, [-1e5, 1e5]) about the crank axis (the drive-torque reaction): K q = F.
/// @throws chassis::InputError via CheckPowertrain or AnalyseMounts
MountLoad StaticTorqueResponse(const PowertrainOnMounts& p, double torque);

/// Undamped harmonic response to a torque amplitude T about the crank axis at f (Hz, [0, 1e4]):
/// (K - w^2 M) q = F; the mount force amplitudes into the body.
/// @throws chassis::InputError as above, or at a natural frequency
MountLoad HarmonicTorqueResponse(const PowertrainOnMounts& p, double torque_amplitude, double frequency);

}  // namespace chassis::nvh
