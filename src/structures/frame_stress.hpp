#pragma once
// Private to the structures domain: the stresses along a member from its end forces (frame_solve.hpp gives the
// combination and its assumptions).

#include <Eigen/Dense>

#include "chassis/structures/section.hpp"
#include "structures/frame_element.hpp"

namespace chassis::structures::detail {

struct MemberStress {
  double von_mises = 0.0;  ///< Pa
  double position = 0.0;   ///< 0..1 from node a
};

/// The worst combined stress along a member: the stress resultants at x follow from the end-a forces f_a (applied
/// by node a, member axes) and the uniform load q: N = -f_x - q_x x, V = -f_v - q_v x, T = -m_x,
/// M_y = -m_y - x f_z - q_z x^2 / 2, M_z = -m_z + x f_y + q_y x^2 / 2; evaluated at the ends, the quarter points and
/// where V_y or V_z is zero.
MemberStress WorstStress(const ElementData& d, const SectionProperties& section,
                         const Eigen::Matrix<double, 6, 1>& end_a, const Eigen::Vector3d& q);

}  // namespace chassis::structures::detail
