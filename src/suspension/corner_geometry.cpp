#include "chassis/suspension/corner_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace chassis::suspension {
namespace {

// Rotation of v by angle t about the unit axis u (Rodrigues).
Vec3 Rotate(Vec3 v, Vec3 u, double t) {
  return std::cos(t) * v + std::sin(t) * Cross(u, v) + (1.0 - std::cos(t)) * Dot(u, v) * u;
}

Vec3 Perpendicular(Vec3 v, Vec3 u) { return v - Dot(u, v) * u; }

// The downward unit vector in the wheel plane (normal a): the normalised part of -z perpendicular to a.
Vec3 Down(Vec3 a) { return Normalized(Vec3{0, 0, -1} + a.z * a); }

// Its rate for an axis turning at adot.
Vec3 DownRate(Vec3 a, Vec3 adot) {
  const Vec3 u = Vec3{0, 0, -1} + a.z * a;
  const Vec3 udot = adot.z * a + a.z * adot;
  const double n = Norm(u);
  const Vec3 d = (1.0 / n) * u;
  return (1.0 / n) * (udot - Dot(d, udot) * d);
}

struct Moving {
  Vec3 point;
  Vec3 rate;
};

// A mounted point and its velocity per unit input: on the carrier, or on a wishbone turning about its pivots.
Moving Track(const KinematicSolver& solver, const Pose& pose, const Twist& t, const MountedPoint& mp) {
  const LinkageModel& m = solver.model();
  const std::optional<Arm>& arm = mp.body == MountBody::kLowerWishbone   ? m.lower_arm
                                  : mp.body == MountBody::kUpperWishbone ? m.upper_arm
                                                                         : std::optional<Arm>{};
  if (!arm) {
    const Vec3 p = solver.Point(pose, mp.point);
    return {p, t.At(p, pose.position)};
  }
  const Vec3 outer = solver.Point(pose, arm->outer);
  const Vec3 u = Normalized(arm->pivot_b - arm->pivot_a);
  const Vec3 lever = Cross(u, outer - arm->pivot_a);
  const double rate = Dot(lever, t.At(outer, pose.position)) / Dot(lever, lever);
  const Vec3 p = PointOnArm(*arm, outer, mp.point);
  return {p, rate * Cross(u, p - arm->pivot_a)};
}

// Length of an element and its compression per unit input.
void Element(const KinematicSolver& solver, const Pose& pose, const Twist& t, const ElasticElement& e,
             std::optional<double>& length, std::optional<double>& ratio) {
  const Moving low = Track(solver, pose, t, e.lower);
  const Vec3 axis = e.upper - low.point;
  length = Norm(axis);
  ratio = Dot(low.rate, axis) / *length;  // the lower end moving towards the upper end compresses it
}

}  // namespace

double ElementCompressionRate(const KinematicSolver& solver, const Pose& pose, const Twist& t,
                              const ElasticElement& e, bool vertical) {
  const Moving low = Track(solver, pose, t, e.lower);
  if (vertical) return low.rate.z;
  const Vec3 axis = e.upper - low.point;
  return Dot(low.rate, axis) / Norm(axis);
}

Vec3 PointOnArm(const Arm& arm, Vec3 outer_now, Vec3 design_point) {
  const Vec3 u = Normalized(arm.pivot_b - arm.pivot_a);
  const Vec3 from = Perpendicular(arm.outer - arm.pivot_a, u), to = Perpendicular(outer_now - arm.pivot_a, u);
  const double angle = std::atan2(Dot(u, Cross(from, to)), Dot(from, to));
  return arm.pivot_a + Rotate(design_point - arm.pivot_a, u, angle);
}

CornerGeometry AnalyseCorner(const KinematicSolver& solver, const Pose& pose, const KinematicInputs& in,
                             RateInput heave) {
  const LinkageModel& m = solver.model();
  CornerGeometry g;
  const Vec3 w = solver.Point(pose, m.wheel_centre);
  const Vec3 a = solver.Direction(pose, m.wheel_axis);
  const Vec3 down = Down(a);
  const Vec3 c = w + m.loaded_radius * down;
  g.wheel_centre = w;
  g.wheel_axis = a;
  g.contact_patch = c;
  g.camber = -std::asin(std::clamp(a.z, -1.0, 1.0));
  g.toe = std::atan2(a.x, a.y);

  const Twist t = solver.Rate(pose, in, heave);
  const Vec3 adot = Cross(t.angular_velocity, a);
  g.wheel_centre_rate = t.At(w, pose.position);
  g.carrier_rate_at_patch = t.At(c, pose.position);
  g.contact_patch_rate = g.wheel_centre_rate + m.loaded_radius * DownRate(a, adot);
  g.camber_gain = -adot.z / std::sqrt(std::max(1e-30, 1.0 - a.z * a.z));
  g.bump_steer = (a.y * adot.x - a.x * adot.y) / (a.x * a.x + a.y * a.y);

  if (m.kingpin_lower && m.kingpin_upper) {
    const Vec3 lower = solver.Point(pose, *m.kingpin_lower);
    const Vec3 upper = m.kingpin_upper_on_chassis ? *m.kingpin_upper : solver.Point(pose, *m.kingpin_upper);
    const Vec3 k = Normalized(upper - lower);
    g.kingpin_inclination = std::atan2(-k.y, k.z);
    g.castor = std::atan2(-k.x, k.z);
    const Vec3 ground = lower + ((c.z - lower.z) / k.z) * k;
    const Vec3 hub = lower + ((w.z - lower.z) / k.z) * k;
    g.kingpin_offset = c.y - ground.y;
    g.kingpin_offset_hub = w.y - hub.y;
    g.castor_trail = ground.x - c.x;
  }
  if (m.spring) Element(solver, pose, t, *m.spring, g.spring_length, g.spring_motion_ratio);
  if (m.damper) Element(solver, pose, t, *m.damper, g.damper_length, g.damper_motion_ratio);
  if (m.bar_link) g.bar_motion_ratio = Track(solver, pose, t, m.bar_link->lower).rate.z;

  // Instant centres: the points of the front view (x = x_C) and side view (y = y_C) whose velocity in that
  // view vanishes: v + omega x (Q - p) = 0 in its two components.
  const Vec3 v = t.velocity, om = t.angular_velocity, p = pose.position;
  const double scale = Norm(v) + 1e-12;
  if (std::abs(om.x) * 10.0 > 1e-9 * scale) {
    const double rx = c.x - p.x;
    const double rz = (v.y + om.z * rx) / om.x, ry = (om.y * rx - v.z) / om.x;
    if (std::abs(ry) < 1e3 && std::abs(rz) < 1e3) g.front_view_ic = Point2{p.y + ry, p.z + rz};
  }
  if (std::abs(om.y) * 10.0 > 1e-9 * scale) {
    const double ry = c.y - p.y;
    const double rz = (om.z * ry - v.x) / om.y, rx = (v.z + om.x * ry) / om.y;
    if (std::abs(rx) < 1e3 && std::abs(rz) < 1e3) g.side_view_ic = Point2{p.x + rx, p.z + rz};
  }
  const Vec3 vc = g.carrier_rate_at_patch;
  g.roll_centre_height = c.y * vc.y / vc.z;
  g.patch_path_slope = vc.x / vc.z;
  g.centre_path_slope = g.wheel_centre_rate.x / g.wheel_centre_rate.z;
  return g;
}

std::optional<RollCentre> IntersectRollCentreLines(Vec3 cl, Vec3 vl, Vec3 cr, Vec3 vr) {
  // (Q - C) . v = 0 in (y, z) for both lines.
  const double a11 = vl.y, a12 = vl.z, b1 = cl.y * vl.y + cl.z * vl.z;
  const double a21 = vr.y, a22 = vr.z, b2 = cr.y * vr.y + cr.z * vr.z;
  const double det = a11 * a22 - a12 * a21;
  if (std::abs(det) < 1e-12 * (std::abs(a11 * a22) + std::abs(a12 * a21) + 1e-300)) return std::nullopt;
  RollCentre rc;
  rc.y = (b1 * a22 - a12 * b2) / det;
  rc.z = (a11 * b2 - a21 * b1) / det;
  const double ground = cl.z + (cr.z - cl.z) * (rc.y - cl.y) / (cr.y - cl.y);
  rc.height = rc.z - ground;
  return rc;
}

std::optional<RollCentre> RollCentreOfAxle(const KinematicSolver& solver, const Pose& pose,
                                           const KinematicInputs& in) {
  const LinkageModel& m = solver.model();
  const Twist t = solver.Rate(pose, in, RateInput::kRoll);
  const Vec3 v = t.velocity, om = t.angular_velocity, p = pose.position;
  if (std::abs(om.x) < 1e-12) return std::nullopt;
  const Vec3 wl = solver.Point(pose, m.wheel_centre), wr = solver.Point(pose, m.right_wheel_centre);
  const Vec3 cl = wl + m.loaded_radius * Down(solver.Direction(pose, m.wheel_axis));
  const Vec3 cr = wr + m.loaded_radius * Down(solver.Direction(pose, m.right_wheel_axis));
  const double rx = 0.5 * (cl.x + cr.x) - p.x;
  RollCentre rc;
  rc.z = p.z + (v.y + om.z * rx) / om.x;
  rc.y = p.y + (om.y * rx - v.z) / om.x;
  const double ground = cl.z + (cr.z - cl.z) * (rc.y - cl.y) / (cr.y - cl.y);
  rc.height = rc.z - ground;
  return rc;
}

}  // namespace chassis::suspension
