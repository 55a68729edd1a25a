#pragma once
/// @file
/// The book's two-dimensional method for a double wishbone (Sect. 3.7.1, Example E3.4): in the front view the
/// linkage is a planar four-bar. The two arms turn about their inner pivots; the upright is the coupler
/// between the outer joints. The front-view instant centre of the upright is where the lines of the two arms
/// meet, and the roll centre is where the line from the contact patch through that instant centre crosses the
/// vehicle's centreline (y = 0). The position at another lower-arm angle follows from intersecting the circle
/// of the upper outer joint about its inner pivot with the circle about the moved lower joint. Independent of
/// the 3D solver; exact for arms whose pivot axes are parallel to x, and the usual first approximation
/// otherwise (the arms' front-view projections).

#include <optional>

#include "chassis/suspension/corner_geometry.hpp"

namespace chassis::suspension {

/// The front view of a double wishbone: (y, z) of each joint, m, left corner.
struct FrontViewLinkage {
  Point2 lower_inner, lower_outer;
  Point2 upper_inner, upper_outer;
  Point2 contact_patch;  ///< on the upright (coupler), at the ground
};

struct FrontViewCentres {
  std::optional<Point2> instant_centre;  ///< absent for parallel arms (at infinity)
  double roll_centre_height = 0.0;       ///< m above the contact patch, at y = 0
};

/// Instant centre (the arm lines' intersection) and roll centre of the book's construction. With parallel
/// arms the line from the contact patch is parallel to them.
/// @throws chassis::InputError when an arm has zero length
FrontViewCentres FrontViewRollCentre(const FrontViewLinkage& f);

/// The four-bar after turning the lower arm by `angle` (rad, anticlockwise seen from the front, i.e. about
/// +x): the outer lower joint on its circle, the upper outer joint at the circle intersection nearer to its
/// design place, the contact patch carried with the coupler.
/// @throws chassis::SolverError when the circles do not meet (the position is out of reach)
FrontViewLinkage MoveFrontView(const FrontViewLinkage& design, double angle);

/// Rotation of the coupler (upright) in front view between two positions, rad, anticlockwise about +x.
double CouplerRotation(const FrontViewLinkage& from, const FrontViewLinkage& to);

}  // namespace chassis::suspension
