#pragma once
/// @file
/// Natural frequencies and mode shapes of a frame (frame_model.hpp): K phi = omega^2 M phi on the free DoFs (the
/// supports' fixed DoFs removed, their springs kept), M the members' consistent mass (or HRZ-lumped) plus the
/// [[mass]] items. The lowest N pairs by the Lanczos method in shift-invert mode about 0 (Spectra's
/// SymGEigsShiftSolver; one sparse LDL^T of K, the same as the static solution's).
///
/// Effective modal mass in direction d (x, y, z): with phi normalised to phi^T M phi = 1 and r_d the unit rigid
/// translation of the free DoFs along d, Gamma_d = phi^T M r_d and m_eff = Gamma_d^2 (Chopra, Dynamics of
/// Structures, 4th ed., section 13.2.5). Summed over all modes it is r_d^T M r_d, the mass that moves with the free
/// DoFs (the mass at fixed DoFs does not take part).

#include <array>
#include <cstddef>
#include <vector>

#include "chassis/structures/frame_model.hpp"
#include "chassis/structures/frame_solve.hpp"

namespace chassis::structures {

struct ModeOptions {
  int count = 10;                ///< modes wanted, [1, 500] and fewer than the free DoFs
  bool lumped = false;           ///< HRZ-lumped member masses instead of consistent
  bool euler_bernoulli = false;  ///< ignore shear deformation even when the model says Timoshenko
};

struct FrameMode {
  double frequency = 0.0;                  ///< Hz
  std::vector<NodeResult> shape;           ///< by node, scaled so that the largest translation is 1
  std::array<double, 3> effective_mass{};  ///< kg along x, y, z
  std::array<double, 3> participation{};   ///< Gamma_d in sqrt(kg) (sign of the mass-normalised shape)
};

struct FrameModes {
  std::vector<FrameMode> modes;                ///< lowest first
  std::array<double, 3> moving_mass{};         ///< r_d^T M r_d, kg: the bound of the effective masses' sums
};

/// @throws chassis::InputError when the model fails CheckFrameModel, is a mechanism, or `count` is outside
///         [1, min(500, free DoFs - 1)]
/// @throws chassis::SolverError when the eigensolver does not converge (it names the modes found)
FrameModes ComputeModes(const FrameModel& model, const ModeOptions& options = {});

}  // namespace chassis::structures
