#pragma once
/// @file
/// Kinematic curves of an axle's linkage (book Sect. 3.6, 3.7): the left wheel's geometry over bump and
/// rebound (both wheels together, "parallel wheel travel"), the roll centre and its lateral migration under
/// body roll (opposite wheel travel), and the steering geometry over rack travel. Each curve is solved by
/// continuation from the design position with the warm-started Newton solver of kinematic_solver.hpp.
///
/// Body roll phi (positive with the left side up, ISO 8855) moves the wheels by s_left = -y_C tan(phi) and
/// s_right = +y_C tan(phi) relative to the body, y_C the design half-track of the contact patches. The
/// right-hand corner of an independent axle is the mirror image of the left one: at wheel travel s and rack
/// travel r it is the left corner at s and -r, mirrored. A twist beam's heave moves both wheels together (its
/// rates are per unit heave), its roll centre is that of its roll mode (twist_beam.hpp).

#include <optional>
#include <string>
#include <vector>

#include "chassis/core/display.hpp"
#include "chassis/suspension/corner_geometry.hpp"
#include "chassis/suspension/kinematic_solver.hpp"
#include "chassis/suspension/suspension_parameters.hpp"

namespace chassis::suspension {

struct HeavePoint {
  double travel = 0.0;  ///< s in m, wheel-centre travel up from design
  CornerGeometry geometry;
  double roll_centre_height = 0.0;  ///< m above the ground (for a solid axle the roll-mode centre)
  double track_change = 0.0;        ///< m, change of the track at the contact patches (both wheels)
  double wheelbase_change = 0.0;    ///< m, change of the wheelbase from this axle's contact-patch motion in x
};

struct RollPoint {
  double roll_angle = 0.0;                       ///< phi in rad, left side up positive
  double travel_left = 0.0, travel_right = 0.0;  ///< m relative to the body
  std::optional<RollCentre> roll_centre;         ///< absent when the lines are parallel
  double camber_left = 0.0, camber_right = 0.0;  ///< rad relative to the ground (each negative: top inboard)
};

struct SteerPoint {
  double rack = 0.0;         ///< m, rack travel to the left
  double steer_left = 0.0;   ///< rad, road-wheel angle of the left wheel, positive turning left (= -toe)
  double steer_right = 0.0;  ///< rad, of the right wheel, positive turning left
  CornerGeometry left;       ///< the left wheel's geometry at this rack travel (rates are per wheel travel)
};

struct SweepOptions {
  int heave_points = 33;                                   ///< points over rebound..bump, [3, 10001]
  int roll_points = 13;                                    ///< points over -max_roll..max_roll, [3, 1001]
  double max_roll = 3.0 * kDegree;                         ///< rad, (0, 10 deg]
  int steer_points = 21;   ///< points over -rack_travel..rack_travel, [3, 1001]
  bool front_axle = true;  ///< sign of the wheelbase change: front x motion adds, rear subtracts
};

struct KinematicSweep {
  std::string label;  ///< "front double_wishbone"
  LinkageType type = LinkageType::kDoubleWishbone;
  CornerGeometry design;                   ///< at zero travel
  double design_roll_centre_height = 0.0;  ///< m
  /// Spring compression and drop-link travel per wheel travel when the wheels move oppositely (body roll), at
  /// design. For an independent axle they equal the heave ratios; a beam axle's springs sit inboard of the
  /// wheels and move less in roll than in heave.
  std::optional<double> roll_spring_motion_ratio, roll_bar_motion_ratio;
  std::vector<HeavePoint> heave;  ///< ascending travel, includes 0
  std::vector<RollPoint> roll;    ///< ascending roll angle
  std::vector<SteerPoint> steer;  ///< ascending rack travel; empty without a rack travel or steered link
};

/// All curves of one axle. Travel ranges from the axle's bump_travel, rebound_travel and rack_travel.
/// @throws chassis::InputError for options out of range or a lumped axle
/// @throws chassis::SolverError when a position cannot be reached or locks (the message names travel and
/// members)
KinematicSweep SweepKinematics(const AxleSuspension& s, const std::string& axle_name,
                               const SweepOptions& o = {});

/// The same for a solver already built (lets callers reuse it).
KinematicSweep SweepKinematics(const KinematicSolver& solver, const AxleSuspension& s,
                               const SweepOptions& o = {});

}  // namespace chassis::suspension
