#pragma once
/// @file
/// A suspension linkage as the kinematic constraints on one rigid body (book Sect. 3.6): the wheel carrier
/// (upright) of an independent corner, or the beam of a solid axle. The body has six coordinates (three of
/// position, three of rotation), a Watt's linkage adds its crank angle. Each member removes some of them:
///   a two-force link (wishbone leg, track rod, Panhard rod) between body point B and chassis point A:
///       |B - A| = l                                         (1 equation)
///   a strut, a body-fixed line through B along d that slides through the chassis top mount A:
///       (A - B) . e1 = 0, (A - B) . e2 = 0, e1, e2 perpendicular to d     (2 equations)
///   a body point B on a chassis axis through A along d (with a coincident point: a revolute joint)
///       (B - A) . e1 = 0, (B - A) . e2 = 0                  (2 equations)
///   a spherical joint to the chassis, B = A                 (3 equations)
///   a crank link of a Watt's linkage, |E(B, theta) - A| = l with the crank end E turned by theta about its
///   pivot
///   a body point B of a twist beam's left half that stays where the heave rotation H(theta) about the
///   lateral axis through the bush A puts it: (B - A) and H(theta)(B0 - A) agree in y and in direction in
///   side view                                               (2 equations)
/// and the prescribed inputs close the system: the height of the wheel centre (wheel travel) for an
/// independent corner, of both wheel centres (heave and roll) for a solid axle. The rack travel moves the
/// steered links' chassis points along y. This is the closure formulation of multibody kinematics (e.g. Haug,
/// Computer-Aided Kinematics and Dynamics of Mechanical Systems, 1989, ch. 3); the book solves the same
/// geometry graphically.

#include <optional>
#include <string>
#include <vector>

#include "chassis/suspension/suspension_parameters.hpp"
#include "chassis/suspension/vec3.hpp"

namespace chassis::suspension {

enum class ConstraintKind {
  kDistance,          ///< |B - A| = length (1 equation)
  kLineThroughPoint,  ///< chassis point A on the body line through B along `direction` (2 equations)
  kPointOnLine,       ///< body point B on the chassis line through A along `direction` (2 equations)
  kCoincident,        ///< B = A (3 equations)
  kCrankDistance,     ///< |B + R_theta crank_arm - A| = length, crank axis `direction` (1 equation)
  kHeaveArc,          ///< twist beam: B on the arc of B0 about the lateral axis through A at the heave angle
                      ///< theta: y_B = y_B0 and y . ((B - A) x H(theta)(B0 - A)) / l_xz = 0 (2 equations)
};

/// Number of scalar equations of a constraint kind.
int EquationCount(ConstraintKind k);

struct Constraint {
  ConstraintKind kind = ConstraintKind::kDistance;
  std::string members;   ///< the member(s) for messages, e.g. "lower wishbone, front leg"
  Vec3 body_point;       ///< B at design, m
  Vec3 chassis_point;    ///< A, m (at zero rack travel)
  Vec3 direction;        ///< unit vector at design: the strut, the chassis axis or the crank axis
  Vec3 crank_arm;        ///< kCrankDistance: crank end minus crank pivot at design, m
  double length = 0.0;   ///< m at design (kDistance, kCrankDistance)
  bool steered = false;  ///< A moves with the rack: A + (0, rack, 0)
};

/// A point of the linkage that is not on the main body: a wishbone carries it about its pivot axis.
struct Arm {
  Vec3 pivot_a, pivot_b;  ///< the two inner pivots (on the vehicle body), m
  Vec3 outer;             ///< the arm's joint on the main body at design, m
};

/// The lower end of a spring, damper or bar link, on the main body or on a wishbone.
struct MountedPoint {
  MountBody body = MountBody::kUpright;
  Vec3 point;  ///< m at design
};

/// A spring, damper or drop link: from a moving lower end to a fixed upper end (on the vehicle body).
struct ElasticElement {
  MountedPoint lower;
  Vec3 upper;  ///< m; for the anti-roll bar, the upper end is taken straight above: only the vertical travel
               ///< counts
};

/// A twist-beam axle (compound crank axle, e.g. Reimpell, Betzler, Fahrwerktechnik: Grundlagen, ch. 1): two
/// trailing arms on body bushes at P and its mirror, joined by a cross beam that is stiff in bending and soft
/// in torsion, with its shear centre S on the centreline. The solver's body is the LEFT half (arm and half
/// beam); its seventh coordinate theta is the heave angle of the whole axle about the bush line (the lateral
/// line through P). The left half's rotation about P is R = H(theta) T(a0, phi), H the rotation about y by
/// theta and T a twist by phi about a0 = (S0 - P) / |S0 - P|; the right half is the mirror image of the left
/// one twisted by -phi, with rotation H R^T H about its bush (before mirroring). Both wheels together
/// (heave): phi = 0 and the axle turns about the bush line as a trailing arm; opposite wheel travel (roll):
/// theta = 0 to first order, S stays put and each wheel turns about the line from its bush to S, as a
/// semi-trailing arm. Single-wheel travel is half of each.
struct TwistBeamAxes {
  Vec3 pivot;         ///< P, the left bush, m
  Vec3 shear_centre;  ///< S0, the cross beam's shear centre at design (y = 0), m
};

struct LinkageModel {
  LinkageType type = LinkageType::kDoubleWishbone;
  std::string label;  ///< for messages, e.g. "front double_wishbone"
  std::vector<Constraint> constraints;
  bool crank = false;       ///< a Watt's crank angle is the seventh coordinate
  bool solid_axle = false;  ///< both wheels on the body; two travel inputs
  /// A twist beam: the body is the left half, the seventh coordinate (Pose::crank_angle) the heave angle
  /// theta, and two travel inputs (the right wheel's from the mirrored half).
  std::optional<TwistBeamAxes> twist_beam;
  Vec3 origin;              ///< reference point of the body pose at design, m (the left wheel centre, or the
                            ///< middle between the wheel centres of a solid axle)
  Vec3 wheel_centre;        ///< left wheel centre at design, m
  Vec3 wheel_axis;          ///< unit spin axis of the left wheel at design, pointing out of the car (+y)
  Vec3 right_wheel_centre;  ///< solid axle only: the right wheel centre at design
  Vec3 right_wheel_axis;    ///< solid axle only: pointing out of the car (-y)
  double loaded_radius = 0.0;  ///< m from the wheel centre to the ground along the wheel plane at design
  /// Steering (kingpin) axis: from `kingpin_lower` (on the body) to `kingpin_upper`, which is on the body too
  /// unless `kingpin_upper_on_chassis` (a MacPherson top mount). Absent for linkages without one.
  std::optional<Vec3> kingpin_lower, kingpin_upper;
  bool kingpin_upper_on_chassis = false;
  std::optional<Arm> lower_arm, upper_arm;
  std::optional<ElasticElement> spring, damper, bar_link;
};

/// Number of travel inputs (and of travel equations): 2 for a solid axle or a twist beam, else 1.
int TravelInputCount(const LinkageModel& m);

/// Builds the constraints of an axle's linkage from its hardpoints (left corner; a solid axle's right-hand
/// links are the mirror images), with the wheel axis from the static camber and toe.
/// @param label  names the linkage in messages, e.g. "front"
/// @throws chassis::InputError when the type is lumped or a required hardpoint is missing
LinkageModel BuildLinkageModel(const AxleSuspension& s, const std::string& label);

/// Spin axis of the left wheel (out of the car) for a camber gamma (negative: top inboard) and toe delta
/// (positive: toe-in, the front of the wheel towards the centreline): a = (sin delta cos gamma, cos delta cos
/// gamma, -sin gamma).
Vec3 WheelAxis(double camber, double toe);

}  // namespace chassis::suspension
