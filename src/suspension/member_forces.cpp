#include "chassis/suspension/member_forces.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/suspension/corner_geometry.hpp"

namespace chassis::suspension {
namespace {

using MatX = Eigen::MatrixXd;
using VecX = Eigen::VectorXd;

Vec3 Rotate(Vec3 v, Vec3 u, double t) {
  return std::cos(t) * v + std::sin(t) * Cross(u, v) + (1.0 - std::cos(t)) * Dot(u, v) * u;
}

// A spring (or the equivalent spring): where its force acts on the carrier and the force there per newton of
// compression; with them its generalised force is C [per_unit; (point - p) x per_unit] = C grad(l).
struct Spring {
  std::string name;
  Vec3 point;     ///< where it acts on the carrier
  Vec3 per_unit;  ///< force on the carrier per newton of compression
};

// The generalised force of a force at a point: [F; (point - p) x F].
Eigen::Matrix<double, 6, 1> Column(const Vec3& force, const Vec3& point, const Vec3& p) {
  const Vec3 m = Cross(point - p, force);
  Eigen::Matrix<double, 6, 1> out;
  out << force.x, force.y, force.z, m.x, m.y, m.z;
  return out;
}

}  // namespace

MemberForceCase AnalyseMemberForces(const KinematicSolver& solver, const Pose& pose,
                                    const KinematicInputs& in, const WheelLoad& load) {
  const LinkageModel& m = solver.model();
  if (m.twist_beam)
    throw SolverError(
        m.label +
        ": a twist beam's two halves are two bodies joined by the beam (the solver's body is only the left "
        "half): its member forces are AnalyseTwistBeamMemberForces' (twist_beam.hpp)");
  const int n = solver.size();
  const Vec3 p = pose.position;
  MatX j(n, n);
  {
    std::vector<double> raw(n * n);
    solver.Jacobian(pose, in, raw.data());
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) j(a, b) = raw[a * n + b];
  }
  int rows = 0;
  for (const auto& c : m.constraints) rows += EquationCount(c.kind);

  // The springs as forces on the carrier per unit compression.
  std::vector<Spring> springs;
  const Vec3 wl = solver.Point(pose, m.wheel_centre);
  auto spring_of = [&](const ElasticElement& e, bool right) {
    Spring s;
    const MountedPoint& low = e.lower;
    const Vec3 upper = right ? MirrorY(e.upper) : e.upper;
    const std::optional<Arm>& arm = low.body == MountBody::kLowerWishbone   ? m.lower_arm
                                    : low.body == MountBody::kUpperWishbone ? m.upper_arm
                                                                            : std::optional<Arm>{};
    if (!arm) {
      const Vec3 at = solver.Point(pose, right ? MirrorY(low.point) : low.point);
      s.name = right ? "right spring" : "spring";
      s.point = at;
      s.per_unit = Normalized(at - upper);  // the spring pushes its lower end away from the upper
      return s;
    }
    // On a wishbone: the spring's moment about the pivot axis reaches the carrier as a tangential force at
    // the ball joint, C dl/dL with dl/dL = (dl/dtheta) (u x (L - a)) / rho^2.
    const Vec3 joint = solver.Point(pose, arm->outer);
    const Vec3 u = Normalized(arm->pivot_b - arm->pivot_a);
    const Vec3 seat = PointOnArm(*arm, joint, low.point);
    const double length = Norm(seat - upper);
    const double dl_dtheta = Dot((1.0 / length) * (seat - upper), Cross(u, seat - arm->pivot_a));
    const Vec3 tangent = Cross(u, joint - arm->pivot_a);
    s.name = std::string("spring (through the ") +
             (low.body == MountBody::kLowerWishbone ? "lower" : "upper") + " wishbone's ball joint)";
    s.point = joint;
    s.per_unit = (dl_dtheta / Dot(tangent, tangent)) * tangent;
    return s;
  };
  if (m.spring) {
    springs.push_back(spring_of(*m.spring, false));
    if (m.solid_axle) springs.push_back(spring_of(*m.spring, true));
  } else {
    springs.push_back({"equivalent spring at the wheel centre", wl, {0.0, 0.0, -1.0}});
    if (m.solid_axle)
      springs.push_back({"equivalent spring at the right wheel centre",
                         solver.Point(pose, m.right_wheel_centre),
                         {0.0, 0.0, -1.0}});
  }
  if (rows + static_cast<int>(springs.size()) != n)
    throw SolverError(m.label + ": the member forces need " + std::to_string(n) +
                      " unknowns, the linkage has " + std::to_string(rows + springs.size()) +
                      " (internal model error)");

  // External generalised force: the tyre loads and the bump stop (pushing each wheel centre down).
  VecX q = VecX::Zero(n);
  auto add = [&](Vec3 force, Vec3 point) { q.head<6>() += Column(force, point, p); };
  const Vec3 down = Vec3{0, 0, -1};
  struct Applied {
    Vec3 force, point;
  };
  std::vector<Applied> external;
  auto wheel = [&](Vec3 force, bool right) {
    const Vec3 centre = right ? solver.Point(pose, m.right_wheel_centre) : wl;
    const Vec3 axis = solver.Direction(pose, right ? m.right_wheel_axis : m.wheel_axis);
    const Vec3 patch = centre + m.loaded_radius * Normalized(down + axis.z * axis);
    const Vec3 at = load.at_wheel_centre ? centre : patch;
    external.push_back({force, at});
    if (load.bump_stop_force != 0.0) external.push_back({load.bump_stop_force * down, centre});
  };
  wheel(load.force, false);
  if (m.solid_axle) wheel(load.right_force.value_or(Vec3{load.force.x, -load.force.y, load.force.z}), true);
  for (const auto& e : external) add(e.force, e.point);

  // G^T T - C grad(l) = Q, with the spring columns as forces per unit compression (sign: C grad(l) is the
  // spring's generalised force, so it enters as -column on the left).
  MatX a(n, n);
  a.leftCols(rows) = j.topRows(rows).transpose();
  for (std::size_t k = 0; k < springs.size(); ++k) {
    a.col(rows + k).setZero();
    a.col(rows + k).head<6>() = -Column(springs[k].per_unit, springs[k].point, p);
  }
  const Eigen::FullPivLU<MatX> lu(a);
  if (!lu.isInvertible())
    throw SolverError(m.label + ": the members cannot carry the load '" + load.name + "' (the " +
                      solver.LockingMembers(pose, in) + " lock)");
  const VecX x = lu.solve(q);

  MemberForceCase out;
  out.load = load;
  Vec3 force_sum, moment_sum;
  auto record = [&](MemberForce f) {
    force_sum = force_sum + f.force;
    moment_sum = moment_sum + Cross(f.point - wl, f.force);
    out.members.push_back(std::move(f));
  };
  // Members: physical forces from their geometry (not from the Jacobian), so that the balance below checks
  // it.
  int row = 0;
  for (const auto& c : m.constraints) {
    const Vec3 a_pt = solver.ChassisPoint(c, in.rack);
    MemberForce f;
    f.member = c.members;
    switch (c.kind) {
      case ConstraintKind::kDistance: {
        const Vec3 b = solver.Point(pose, c.body_point);
        const double t = x(row);
        f.axial = t;
        f.force = -t * Normalized(b - a_pt);  // a link in tension pulls the carrier's joint towards the body
        f.point = b;
        break;
      }
      case ConstraintKind::kCrankDistance: {
        const Vec3 pivot = solver.Point(pose, c.body_point);
        const Vec3 end = pivot + solver.Direction(pose, Rotate(c.crank_arm, c.direction, pose.crank_angle));
        const double t = x(row);
        f.axial = t;
        f.force = -t * Normalized(end - a_pt);
        f.point = end;
        break;
      }
      case ConstraintKind::kLineThroughPoint:
      case ConstraintKind::kPointOnLine:
      case ConstraintKind::kHeaveArc:
      case ConstraintKind::kCoincident: {
        // Reactions: the force part of -sum lambda grad(g), which is a force at the joint (the top mount for
        // a strut).
        Vec3 r;
        for (int k = 0; k < EquationCount(c.kind); ++k)
          r = r - x(row + k) * Vec3{j(row + k, 0), j(row + k, 1), j(row + k, 2)};
        f.force = r;
        f.axial = Norm(r);
        f.point = c.kind == ConstraintKind::kLineThroughPoint ? a_pt : solver.Point(pose, c.body_point);
        if (c.kind == ConstraintKind::kLineThroughPoint) f.member += ": transverse force at the top mount";
        break;
      }
    }
    row += EquationCount(c.kind);
    record(std::move(f));
  }
  for (std::size_t k = 0; k < springs.size(); ++k) {
    const double compression = x(rows + k);
    record({springs[k].name, compression, compression * springs[k].per_unit, springs[k].point});
  }
  for (const auto& e : external) {
    force_sum = force_sum + e.force;
    moment_sum = moment_sum + Cross(e.point - wl, e.force);
  }
  if (load.bump_stop_force != 0.0)
    out.members.push_back({"bump stop", load.bump_stop_force, load.bump_stop_force * down, wl});
  out.force_residual = Norm(force_sum);
  out.moment_residual = Norm(moment_sum);
  return out;
}

}  // namespace chassis::suspension
