#pragma once
// Private to the structures domain: the 12-DoF space-frame beam element (Przemieniecki, Theory of Matrix Structural
// Analysis, 1968, section 5.6: the Timoshenko beam with shear parameters Phi = 12 E I / (G A_s L^2); Phi = 0 is
// Euler-Bernoulli), its consistent mass (ibid. section 11.3, rotary inertia of bending left out) and HRZ-lumped mass
// (Hinton, Rock and Zienkiewicz 1976), the member axes and the fixed-end forces of a uniform load.
// Element DoFs: node a (u, v, w, theta_x, theta_y, theta_z), then node b, in member axes.

#include <Eigen/Dense>

#include "chassis/structures/frame_model.hpp"

namespace chassis::structures::detail {

using Matrix12 = Eigen::Matrix<double, 12, 12>;
using Vector12 = Eigen::Matrix<double, 12, 1>;

/// The member's properties as the element uses them: in the section's principal axes.
struct ElementData {
  double length = 0.0;
  double e = 0.0, g = 0.0, rho = 0.0;
  double area = 0.0;
  double iy = 0.0, iz = 0.0, j = 0.0;     ///< about the member's (principal) y and z axes
  double asy = 0.0, asz = 0.0;
  Eigen::Matrix3d rotation;               ///< rows: the member's x, y, z axes in global coordinates
  double cos_alpha = 1.0, sin_alpha = 0.0;  ///< section axes -> principal axes (the section's principal angle)
};

/// The element data of a member (its section turned to principal axes by its principal angle plus the roll).
ElementData MakeElement(const FrameModel& model, const FrameMember& member);

/// Stiffness in member axes (Timoshenko unless `euler_bernoulli`).
Matrix12 LocalStiffness(const ElementData& d, bool euler_bernoulli);

/// Consistent mass in member axes; or HRZ lumped (diagonal: m/2 per translation, m L^2 / 78 per bending rotation,
/// rho I_p L / 2 in torsion) when `lumped`.
Matrix12 LocalMass(const ElementData& d, bool lumped);

/// The 12 x 12 block-diagonal transformation: local = T global.
Matrix12 Transformation(const ElementData& d);

/// Fixed-end forces (the equivalent nodal loads) of a uniform load q in N/m along the member axes.
Vector12 UniformLoadForces(const ElementData& d, const Eigen::Vector3d& q_local);

}  // namespace chassis::structures::detail
