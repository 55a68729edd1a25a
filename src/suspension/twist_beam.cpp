#include "chassis/suspension/twist_beam.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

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

namespace chassis::suspension {
namespace {

// A point of the axle and its velocity in one mode, in vehicle axes: on the left half, or on the right half
// (found on the mirrored left half and mirrored back).
struct ModePoint {
  Vec3 point, velocity;
};

class TwistBeamModes {
 public:
  TwistBeamModes(const KinematicSolver& solver, const Pose& pose, const KinematicInputs& in)
      : solver_(solver), pose_(pose), right_(TwistBeamRightHalf(solver, pose)) {
    for (int k = 0; k < 2; ++k) {
      left_rate_[k] = solver.Rate(pose, in, k == 0 ? RateInput::kHeave : RateInput::kRoll);
      right_rate_[k] = TwistBeamRightHalfRate(solver, pose, left_rate_[k]);
    }
  }
  // The design point `p` of the left half, on the left (right = false) or right half, moving in mode k (0
  // heave, 1 roll).
  ModePoint At(Vec3 p, bool right, int k) const {
    if (!right) {
      const Vec3 x = solver_.Point(pose_, p);
      return {x, left_rate_[k].At(x, pose_.position)};
    }
    const Vec3 x = solver_.Point(right_, p);
    return {MirrorY(x), MirrorY(right_rate_[k].At(x, right_.position))};
  }
  // The contact patch (or wheel centre) of a wheel and its velocity in mode k.
  ModePoint Wheel(bool right, bool at_centre, int k) const {
    const LinkageModel& m = solver_.model();
    const ModePoint centre = At(m.wheel_centre, right, k);
    if (at_centre) return centre;
    const Pose& body = right ? right_ : pose_;
    Vec3 axis = solver_.Direction(body, m.wheel_axis);
    if (right) axis = MirrorY(axis);
    const Vec3 patch = Patch(centre.point, axis, m.loaded_radius);
    // The patch is a point of the wheel's body: its velocity from the body's twist.
    const ModePoint on_body =
        right ? ModePoint{patch, MirrorY(right_rate_[k].At(MirrorY(patch), right_.position))}
              : ModePoint{patch, left_rate_[k].At(patch, pose_.position)};
    return on_body;
  }

 private:
  const KinematicSolver& solver_;
  const Pose& pose_;
  Pose right_;
  Twist left_rate_[2], right_rate_[2];
};

}  // namespace

MemberForceCase AnalyseTwistBeamMemberForces(const KinematicSolver& solver, const Pose& pose,
                                             const KinematicInputs& in, const WheelLoad& load,
                                             double spring_rate, double beam_roll_stiffness) {
  const TwistBeamAxes& tb = Axes(solver);
  const LinkageModel& m = solver.model();
  if (!(spring_rate > 0.0 && std::isfinite(spring_rate)))
    throw InputError(m.label + ": spring rate " + std::to_string(spring_rate) + " N/m must be > 0");
  if (!(beam_roll_stiffness >= 0.0 && std::isfinite(beam_roll_stiffness)))
    throw InputError(m.label + ": beam roll stiffness " + std::to_string(beam_roll_stiffness) +
                     " N m/rad must be >= 0");
  const TwistBeamModes modes(solver, pose, in);
  const Vec3 down{0.0, 0.0, -1.0};

  // External forces on the axle: the tyres, and the bump stops pushing each wheel centre down.
  struct Applied {
    Vec3 force;
    bool right, at_centre;
  };
  std::vector<Applied> external;
  const Vec3 right_force = load.right_force.value_or(Vec3{load.force.x, -load.force.y, load.force.z});
  external.push_back({load.force, false, load.at_wheel_centre});
  external.push_back({right_force, true, load.at_wheel_centre});
  if (load.bump_stop_force != 0.0) {
    external.push_back({load.bump_stop_force * down, false, true});
    external.push_back({load.bump_stop_force * down, true, true});
  }

  // The springs: where they act, the force per unit compression, and their compression per unit of each mode.
  struct SpringLine {
    Vec3 point, per_unit;
    double compression_rate[2];
  };
  SpringLine springs[2];
  for (int side = 0; side < 2; ++side) {
    const bool right = side == 1;
    for (int k = 0; k < 2; ++k) {
      ModePoint lower;
      Vec3 per_unit;
      if (m.spring) {
        lower = modes.At(m.spring->lower.point, right, k);
        per_unit = Normalized(lower.point - (right ? MirrorY(m.spring->upper) : m.spring->upper));
      } else {  // an equivalent spring at the wheel centre
        lower = modes.At(m.wheel_centre, right, k);
        per_unit = down;
      }
      springs[side].point = lower.point;
      springs[side].per_unit = per_unit;
      springs[side].compression_rate[k] = -Dot(per_unit, lower.velocity);
    }
  }

  // Generalised forces of the external loads in heave (k = 0) and roll (k = 1).
  double q[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k)
    for (const Applied& a : external) q[k] += Dot(a.force, modes.Wheel(a.right, a.at_centre, k).velocity);

  // The axle's roll angle per unit roll, from the patches' vertical velocities, and the beam's generalised
  // stiffness.
  const ModePoint pl = modes.Wheel(false, false, 1), pr = modes.Wheel(true, false, 1);
  const double dphi = (pl.velocity.z - pr.velocity.z) / (pl.point.y - pr.point.y);
  const double k_beam = beam_roll_stiffness * dphi * dphi;

  // Springs: a common part s (the preload and heave, equal on both sides at a symmetric pose) and the roll
  // part k c_r rho on each. Heave and roll equilibrium give s and rho.
  const double chl = springs[0].compression_rate[0], chr = springs[1].compression_rate[0];
  const double crl = springs[0].compression_rate[1], crr = springs[1].compression_rate[1];
  Eigen::Matrix2d a;
  a << chl + chr, spring_rate * (crl * chl + crr * chr), crl + crr,
      spring_rate * (crl * crl + crr * crr) + k_beam;
  const Eigen::Vector2d b(q[0], q[1]);
  const Eigen::FullPivLU<Eigen::Matrix2d> lu(a);
  if (!lu.isInvertible() || std::abs(chl + chr) < 1e-9 ||
      spring_rate * (crl * crl + crr * crr) + k_beam <= 0.0)
    throw SolverError(m.label +
                      ": the springs do not work in heave or roll at this pose, so they cannot carry '" +
                      load.name + "'");
  const Eigen::Vector2d sr = lu.solve(b);
  const double compression[2] = {sr(0) + spring_rate * crl * sr(1), sr(0) + spring_rate * crr * sr(1)};
  const double beam_moment = beam_roll_stiffness * dphi * sr(1);  // N m about the roll axis

  // The bushes: the whole axle's six equations (moments about the left wheel centre) and equal lateral
  // forces in the two bushes; the moment about the bush line is already balanced by the springs (heave).
  const Vec3 o = solver.Point(pose, m.wheel_centre);
  const Vec3 bush[2] = {tb.pivot, MirrorY(tb.pivot)};
  Vec3 force_sum, moment_sum;
  auto add = [&](Vec3 f, Vec3 at) {
    force_sum = force_sum + f;
    moment_sum = moment_sum + Cross(at - o, f);
  };
  for (const Applied& e : external) add(e.force, modes.Wheel(e.right, e.at_centre, 0).point);
  for (int side = 0; side < 2; ++side) add(compression[side] * springs[side].per_unit, springs[side].point);
  Eigen::Matrix<double, 7, 6> g = Eigen::Matrix<double, 7, 6>::Zero();
  Eigen::Matrix<double, 7, 1> rhs;
  rhs << -force_sum.x, -force_sum.y, -force_sum.z, -moment_sum.x, -moment_sum.y, -moment_sum.z, 0.0;
  for (int side = 0; side < 2; ++side) {
    for (int c = 0; c < 3; ++c) {
      Vec3 unit;
      (c == 0 ? unit.x : c == 1 ? unit.y : unit.z) = 1.0;
      const Vec3 mo = Cross(bush[side] - o, unit);
      g(c, 3 * side + c) = 1.0;
      g(3, 3 * side + c) = mo.x, g(4, 3 * side + c) = mo.y, g(5, 3 * side + c) = mo.z;
    }
  }
  g(6, 1) = 1.0, g(6, 4) = -1.0;  // B_L,y = B_R,y
  const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 7, 6>> qr(g);
  if (qr.rank() < 6)
    throw SolverError(m.label + ": the two bushes cannot carry '" + load.name + "' (they coincide)");
  const Eigen::Matrix<double, 6, 1> x = qr.solve(rhs);

  MemberForceCase out;
  out.load = load;
  for (int side = 0; side < 2; ++side) {
    const Vec3 f{x(3 * side), x(3 * side + 1), x(3 * side + 2)};
    add(f, bush[side]);
    out.members.push_back(
        {side == 0 ? "trailing arm bush" : "right trailing arm bush", Norm(f), f, bush[side]});
  }
  out.members.push_back({"spring", compression[0], compression[0] * springs[0].per_unit, springs[0].point});
  out.members.push_back(
      {"right spring", compression[1], compression[1] * springs[1].per_unit, springs[1].point});
  out.members.push_back({"cross beam twisting moment (N m)", beam_moment, Vec3{}, tb.shear_centre, true});
  if (load.bump_stop_force != 0.0) {
    out.members.push_back(
        {"bump stop", load.bump_stop_force, load.bump_stop_force * down, modes.Wheel(false, true, 0).point});
    out.members.push_back({"right bump stop", load.bump_stop_force, load.bump_stop_force * down,
                           modes.Wheel(true, true, 0).point});
  }
  out.force_residual = Norm(force_sum);
  out.moment_residual = Norm(moment_sum);
  return out;
}

}  // namespace chassis::suspension
