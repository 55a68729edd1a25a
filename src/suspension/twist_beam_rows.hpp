#pragma once
// Private to the kinematic solver: the closure equations of a twist-beam axle (linkage_model.hpp,
// TwistBeamAxes) and their analytic derivatives in the solver's increments (dp, dw, dtheta). Kept apart so
// that kinematic_solver.cpp stays one concept.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace chassis::suspension::twist_beam_rows {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

/// H(theta): the heave rotation about +y by theta.
inline M3 Heave(double theta) { return Eigen::AngleAxisd(theta, V3::UnitY()).toRotationMatrix(); }

/// kHeaveArc at one pose: the body point b (now, design b0) stays on the arc that b0 traces about the lateral
/// axis through the bush a at the heave angle theta. With u = b - a and v = H(theta)(b0 - a):
///   r1 = b_y - b0_y,   r2 = y . (u x v) / l_xz,  l_xz = |(b0 - a) in side view|
/// dr/dp = g, dr/dw = (b - p) x g with g = y for r1 and g = (v x y) / l_xz for r2; dr2/dtheta = y . (u x (y x
/// v)) / l_xz (dv/dtheta = y x v).
template <typename Mat>
void HeaveArcRows(const V3& b, const V3& b0, const V3& a, const V3& p, double theta, int row, int n,
                  double* res, Mat* j) {
  const V3 y = V3::UnitY();
  const V3 r0 = b0 - a;
  const double l = std::max(1e-9, std::hypot(r0.x(), r0.z()));
  const V3 u = b - a, v = Heave(theta) * r0;
  res[row] = b.y() - b0.y();
  res[row + 1] = y.dot(u.cross(v)) / l;
  if (!j) return;
  const V3 g2 = v.cross(y) / l;
  const V3 m1 = (b - p).cross(y), m2 = (b - p).cross(g2);
  for (int k = 0; k < 3; ++k) {
    (*j)(row, k) = y(k);
    (*j)(row, 3 + k) = m1(k);
    (*j)(row + 1, k) = g2(k);
    (*j)(row + 1, 3 + k) = m2(k);
  }
  if (n == 7) {
    (*j)(row, 6) = 0.0;
    (*j)(row + 1, 6) = y.dot(u.cross(y.cross(v))) / l;
  }
}

/// The right wheel's travel equation: the right half is the left one's mirror image turned by H R^T H about
/// its bush, so its wheel centre is at height P_z + [H R^T H (W0 - P)]_z (a mirror keeps z):
///   r = P_z + [H R^T H r_W]_z - (W0_z + travel_right),  r_W = W0 - P
/// dr/dp = 0; dr/dw = (R H^T z) x (H r_W) (R^T <- R^T exp(-[dw])); dr/dtheta = [y x (H R^T H r_W) + H R^T (y
/// x H r_W)]_z.
template <typename Mat>
void RightTravelRow(const M3& r, double theta, const V3& pivot, const V3& w0, double travel_right, int row,
                    double* res, Mat* j) {
  const V3 y = V3::UnitY(), z = V3::UnitZ();
  const M3 h = Heave(theta);
  const V3 g = h * (w0 - pivot);
  const V3 q = h * (r.transpose() * g);
  res[row] = pivot.z() + q.z() - (w0.z() + travel_right);
  if (!j) return;
  const V3 dw = (r * (h.transpose() * z)).cross(g);
  for (int k = 0; k < 3; ++k) {
    (*j)(row, k) = 0.0;
    (*j)(row, 3 + k) = dw(k);
  }
  (*j)(row, 6) = (y.cross(q) + h * (r.transpose() * y.cross(g))).z();
}

}  // namespace chassis::suspension::twist_beam_rows
