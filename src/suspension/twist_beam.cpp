#include "chassis/suspension/twist_beam.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "chassis/core/error.hpp"

namespace chassis::suspension {
namespace {

using M3 = Eigen::Matrix3d;
using V3 = Eigen::Vector3d;

V3 E(Vec3 v) { return {v.x, v.y, v.z}; }
Vec3 U(const V3& v) { return {v.x(), v.y(), v.z()}; }

M3 Rot(const Pose& p) {
  M3 r;
  r << p.rotation[0], p.rotation[1], p.rotation[2], p.rotation[3], p.rotation[4], p.rotation[5],
      p.rotation[6], p.rotation[7], p.rotation[8];
  return r;
}

M3 Heave(double theta) { return Eigen::AngleAxisd(theta, V3::UnitY()).toRotationMatrix(); }

const TwistBeamAxes& Axes(const KinematicSolver& solver) {
  if (!solver.model().twist_beam)
    throw InputError(solver.model().label + ": not a twist beam (type = \"twist_beam\")");
  return *solver.model().twist_beam;
}

// The contact patch of the wheel with centre w and spin axis a: C = W + r d, d down in the wheel plane.
Vec3 Patch(Vec3 w, Vec3 a, double radius) { return w + radius * Normalized(Vec3{0, 0, -1} + a.z * a); }

}  // namespace

Pose TwistBeamRightHalf(const KinematicSolver& solver, const Pose& pose) {
  const TwistBeamAxes& tb = Axes(solver);
  const M3 h = Heave(pose.crank_angle);
  const M3 r = h * Rot(pose).transpose() * h;
  Pose out;
  const V3 pivot = E(tb.pivot);
  out.position = U(pivot + r * (E(solver.model().origin) - pivot));
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) out.rotation[3 * i + k] = r(i, k);
  out.crank_angle = pose.crank_angle;
  return out;
}

Twist TwistBeamRightHalfRate(const KinematicSolver& solver, const Pose& pose, const Twist& t) {
  const TwistBeamAxes& tb = Axes(solver);
  const M3 h = Heave(pose.crank_angle);
  const M3 hrt = h * Rot(pose).transpose();
  const V3 y = V3::UnitY();
  const V3 omega = t.crank_rate * y - hrt * E(t.angular_velocity) + t.crank_rate * (hrt * y);
  const Pose right = TwistBeamRightHalf(solver, pose);
  Twist out;
  out.angular_velocity = U(omega);
  out.velocity = U(omega.cross(E(right.position) - E(tb.pivot)));  // it turns about its (fixed) bush
  out.crank_rate = t.crank_rate;
  return out;
}

std::optional<RollCentre> RollCentreOfTwistBeam(const KinematicSolver& solver, const Pose& pose,
                                                const KinematicInputs& in) {
  (void)Axes(solver);
  const LinkageModel& m = solver.model();
  const Twist roll = solver.Rate(pose, in, RateInput::kRoll);
  const Vec3 cl =
      Patch(solver.Point(pose, m.wheel_centre), solver.Direction(pose, m.wheel_axis), m.loaded_radius);
  const Pose right = TwistBeamRightHalf(solver, pose);
  const Twist right_rate = TwistBeamRightHalfRate(solver, pose, roll);
  const Vec3 cr =
      Patch(solver.Point(right, m.wheel_centre), solver.Direction(right, m.wheel_axis), m.loaded_radius);
  return IntersectRollCentreLines(cl, roll.At(cl, pose.position), MirrorY(cr),
                                  MirrorY(right_rate.At(cr, right.position)));
}

}  // namespace chassis::suspension
