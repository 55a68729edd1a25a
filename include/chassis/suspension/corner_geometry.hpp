#pragma once
/// @file
/// The wheel geometry of a solved linkage position (book Sect. 3.1.5) and its rates with wheel travel, from
/// the pose and the velocity analysis of kinematic_solver.hpp. Angles of the LEFT wheel, ISO 8855 axes:
///   camber  gamma = -asin(a_z), with a the wheel's spin axis out of the car: negative with the top inboard
///   toe     delta = atan2(a_x, a_y): positive toe-in (the front of the wheel towards the centreline)
///   kingpin inclination (KPI) = atan2(-k_y, k_z) and castor = atan2(-k_x, k_z) of the steering axis k
///   (upwards):
///           positive with the top of the axis inboard / rearward
///   kingpin offset at the ground (scrub radius) = y_C - y_K, positive with the contact patch C outboard of
///   the
///           point K where the steering axis meets the ground; castor trail = x_K - x_C, positive with K
///           ahead of C
/// The contact patch is the lowest point of the wheel's circle of loaded radius r (the design wheel-centre
/// height over cos(static camber)): C = W + r d, d the downward unit vector in the wheel plane. Front-view
/// instant centre: the point of the plane x = x_C about which the wheel carrier momentarily turns in front
/// view; the kinematic roll centre of an independent axle lies on the line from C through it (the line
/// perpendicular to the front-view velocity of the carrier's point at C), at the centreline for equal wheel
/// travel:
///   h_RC = y_C v_y(C) / v_z(C)  above the ground (book Sect. 3.7.1; Milliken & Milliken, RCVD, ch. 17).

#include <optional>

#include "chassis/suspension/kinematic_solver.hpp"
#include "chassis/suspension/vec3.hpp"

namespace chassis::suspension {

/// A point of a front view (y, z) or a side view (x, z), m.
struct Point2 {
  double a = 0.0;  ///< y (front view) or x (side view)
  double z = 0.0;
};

struct CornerGeometry {
  Vec3 wheel_centre;                          ///< m
  Vec3 contact_patch;                         ///< m
  Vec3 wheel_axis;                            ///< unit, out of the car
  double camber = 0.0;                        ///< rad
  double toe = 0.0;                           ///< rad, toe-in positive
  std::optional<double> kingpin_inclination;  ///< rad (linkages with a steering axis)
  std::optional<double> castor;               ///< rad
  std::optional<double> kingpin_offset;       ///< m at the ground (scrub radius), outboard positive
  std::optional<double> kingpin_offset_hub;   ///< m at the wheel-centre height, outboard positive
  std::optional<double> castor_trail;         ///< m, positive with the axis ahead of the contact patch

  // Rates per metre of wheel travel (wheel-centre height), from the velocity analysis.
  double camber_gain = 0.0;    ///< d gamma / ds, rad/m
  double bump_steer = 0.0;     ///< d delta / ds, rad/m (toe-in positive)
  Vec3 contact_patch_rate;     ///< dC/ds of the geometric contact patch (its y: half the track change rate)
  Vec3 carrier_rate_at_patch;  ///< velocity per unit travel of the carrier's point at C (instant-centre
                               ///< methods)
  Vec3 wheel_centre_rate;      ///< dW/ds (z component 1 by definition)

  std::optional<double> spring_length, spring_motion_ratio;  ///< m; spring compression per wheel travel
  std::optional<double> damper_length, damper_motion_ratio;  ///< m; damper compression per wheel travel
  std::optional<double> bar_motion_ratio;                    ///< drop-link vertical travel per wheel travel

  std::optional<Point2> front_view_ic;  ///< (y, z) in m; absent when at infinity (parallel arms)
  std::optional<Point2> side_view_ic;   ///< (x, z) in m; absent when at infinity
  /// Kinematic roll centre height above the ground for equal travel of both wheels, m (independent corner;
  /// for a solid axle the roll-mode centre, see RollCentreOfAxle).
  double roll_centre_height = 0.0;
  /// Side-view path slopes for anti-dive and anti-squat (book Sect. 3.11): dx/dz of the carrier's point at
  /// the contact patch (outboard brakes, beam axles) and of the wheel centre (inboard brakes or drive).
  double patch_path_slope = 0.0;
  double centre_path_slope = 0.0;
};

/// The geometry and rates of the left wheel at a solved pose; `heave` chooses the input of the rates (kTravel
/// for an independent corner, kHeave for a solid axle).
/// @throws chassis::SolverError when the velocity analysis is singular at the pose
CornerGeometry AnalyseCorner(const KinematicSolver& solver, const Pose& pose, const KinematicInputs& in,
                             RateInput heave = RateInput::kTravel);

/// Compression rate of a spring or damper (its lower end moving towards its upper end) for a velocity `t` of
/// the linkage at `pose`; for the anti-roll bar's drop link, pass `vertical` for the upward rate of its lower
/// end.
double ElementCompressionRate(const KinematicSolver& solver, const Pose& pose, const Twist& t,
                              const ElasticElement& e, bool vertical = false);

/// Where a point on a wishbone (arm) is when the arm's outer joint is at `outer_now`: the design point turned
/// about the arm's pivot axis by the arm's angle.
Vec3 PointOnArm(const Arm& arm, Vec3 outer_now, Vec3 design_point);

/// The roll centre (y, z) in the vehicle body's frame from two contact patches and the velocities of the
/// carrier points at them (the intersection of the two lines through C perpendicular to the front-view
/// velocity), and its height above the line joining the contact patches. Absent when the lines are parallel.
struct RollCentre {
  double y = 0.0;       ///< m, lateral position (positive left)
  double z = 0.0;       ///< m in the body frame
  double height = 0.0;  ///< m above the ground line between the two contact patches
};
std::optional<RollCentre> IntersectRollCentreLines(Vec3 left_patch, Vec3 left_rate, Vec3 right_patch,
                                                   Vec3 right_rate);

/// The roll centre of a solid axle: the front-view instant centre of the axle relative to the body in the
/// roll mode (left wheel up, right wheel down), at a solved pose.
/// @throws chassis::SolverError when singular
std::optional<RollCentre> RollCentreOfAxle(const KinematicSolver& solver, const Pose& pose,
                                           const KinematicInputs& in);

}  // namespace chassis::suspension
