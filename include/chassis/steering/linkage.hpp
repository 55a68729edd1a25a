#pragma once
/// @file
/// Plan-view kinematics of the steering linkage (book section 2.3): the Ackermann trapezoid of steering arms
/// and a one-piece track rod (a four-bar linkage), and the rack (or centre link) with two track rods (a
/// six-bar linkage).
///
/// Axes (ISO 8855, plan view): origin mid-way between the kingpin axes at the ground, x forward, y left.
/// Steer angles are positive anticlockwise seen from above (turning left) for both wheels. At straight ahead
/// each steering arm points rearwards (or forwards) and leans inwards by the trapezoid angle beta towards the
/// centreline, so the steering-arm lines converge behind the axle (Ackermann). The linkage is driven by one
/// linear coordinate x:
///  - rack (six-bar): the rack displacement, positive to the right (-y), which turns the wheels to the left;
///  - four-bar: the lateral displacement x = l sin(delta_L) of the left arm's drag-link joint (the drag link
///  from a
///    steering box drives the left steering arm; the track rod carries the right wheel).
/// Every position is solved in closed form as the intersection of two circles (the arm about its kingpin, the
/// rod about its other end), on the assembly branch of the straight-ahead position. Where the arm and its rod
/// become collinear the linkage is at a dead centre: no position beyond it can be reached and the rod can no
/// longer turn the wheel. Such positions raise chassis::InputError.

#include <string>

namespace chassis::steering {

/// Where the steering arms point from the kingpins.
enum class ArmPosition {
  kRearward,  ///< arms and track rod behind the axle (the usual layout with the rack behind the wheel
              ///< centres)
  kForward,   ///< arms and track rod ahead of the axle; beta then leans the arms outwards
};

enum class LinkageKind {
  kFourBar,  ///< one-piece track rod between the steering arms
  kSixBar,   ///< rack or centre link with a track rod to each arm
};

/// The trapezoid of the two steering arms.
struct TrapezoidGeometry {
  double kingpin_track = 0.0;  ///< t in m between the kingpin axes at the ground, (0.3, 3.5]
  double arm_length = 0.0;     ///< l in m, kingpin axis to track-rod ball joint in plan view, (0, 0.5]
  double arm_angle =
      0.0;  ///< beta in rad from the longitudinal, (-pi/4, pi/4); positive converges (Ackermann)
  ArmPosition position = ArmPosition::kRearward;
};

/// The rack of a six-bar linkage (or the centre link of a box with relay linkage).
struct RackGeometry {
  double length = 0.0;  ///< s in m between the rack's inner track-rod ball joints, (0, t)
  double offset =
      0.0;  ///< x_r in m from the kingpin line to the rack axis, measured towards the arms, [-0.5, 0.5]
};

/// The linkage at one position.
struct LinkageState {
  LinkageKind kind = LinkageKind::kSixBar;
  double x = 0.0;            ///< input coordinate in m (rack displacement, or the drag-link joint's travel)
  double steer_left = 0.0;   ///< delta_L in rad, positive turning left
  double steer_right = 0.0;  ///< delta_R in rad, positive turning left
  double rate_left = 0.0;    ///< d delta_L / dx in rad/m
  double rate_right = 0.0;   ///< d delta_R / dx in rad/m
  double lever_left = 0.0;   ///< moment arm in m of the left track rod's force about the left kingpin (> 0)
  double lever_right = 0.0;  ///< moment arm in m of the right track rod's force about the right kingpin (> 0)
  /// Transmission angles in rad between each track rod and its steering arm, (0, pi); 0 or pi is a dead
  /// centre.
  double transmission_left = 0.0;
  double transmission_right = 0.0;
};

/// Forces in the linkage that hold the road's moments about the two kingpins.
struct LinkageForces {
  double input_force =
      0.0;  ///< N along x that the rack (or drag link) must apply, Q = -(M_L dd_L/dx + M_R dd_R/dx)
  /// N magnitude in the left track rod (six-bar), or in the drag link, |Q| (four-bar)
  double rod_force_left = 0.0;
  double rod_force_right =
      0.0;  ///< N magnitude in the right track rod (the one-piece track rod of a four-bar)
};

/// The steering linkage of a vehicle: immutable, validated on construction.
class SteeringLinkage {
 public:
  /// A one-piece track rod between the arm ends; its length is their distance at straight ahead.
  /// @throws chassis::InputError when a length is not positive or the arms overlap (t <= 2 l sin(beta))
  static SteeringLinkage FourBar(const TrapezoidGeometry& trapezoid);
  /// A rack with a track rod from each rack joint to its arm end; rod lengths from the straight-ahead
  /// position.
  /// @throws chassis::InputError when a length is not positive or a track rod would have zero length
  static SteeringLinkage SixBar(const TrapezoidGeometry& trapezoid, const RackGeometry& rack);

  LinkageKind kind() const { return kind_; }
  const TrapezoidGeometry& trapezoid() const { return trapezoid_; }
  const RackGeometry& rack() const { return rack_; }
  /// Lengths of the track rods in m (both equal for a four-bar: the one rod).
  double track_rod_length() const { return rod_length_; }

  /// Position for an input coordinate x (either sign).
  /// @throws chassis::InputError when the position cannot be reached (beyond a dead centre)
  LinkageState AtInput(double x) const;
  /// Position for a turn whose inner wheel is at `inner_angle` (> 0): to the left when `left_turn`, else to
  /// the right.
  /// @throws chassis::InputError when that inner angle is beyond the linkage's dead centre or cannot be
  /// reached
  LinkageState AtInnerAngle(double inner_angle, bool left_turn) const;
  /// The largest inner angle in rad the linkage reaches before a dead centre (or pi/2), to 1e-9 rad.
  double MaxInnerAngle() const;

  /// Forces for the road's moments M_L, M_R about the kingpins (N m, positive anticlockwise) at a position.
  static LinkageForces Forces(const LinkageState& s, double moment_left, double moment_right);

 private:
  LinkageKind kind_ = LinkageKind::kSixBar;
  TrapezoidGeometry trapezoid_;
  RackGeometry rack_;
  double rod_length_ = 0.0;
};

/// "rearward" / "forward".
std::string ArmPositionName(ArmPosition p);

}  // namespace chassis::steering
