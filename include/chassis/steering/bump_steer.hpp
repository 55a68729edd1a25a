#pragma once
/// @file
/// Bump steer and roll steer from the track-rod geometry (book section 2.5.3), in a simple front-view model
/// of the left wheel (steering_parameters.hpp, BumpSteerGeometry): the wheel carrier swings about the
/// front-view pivot P, turning by phi = z / (t/2 - P_y) for a wheel travel z (the contact centre at half the
/// front track); the track rod's outer joint O, carried with it, would move on an arc about P, while the rod
/// of fixed length r holds it on an arc about the inner joint I. The lateral mismatch Delta_y = I_y +
/// sqrt(r^2 - (O_z - I_z)^2) - O_y is taken up by the steering arm, which turns the wheel by delta = -sigma
/// Delta_y / (l cos(beta)) (sigma = +1 for rearward arms). With the joints on arcs of equal radius about the
/// same centre (the rod pointing at P) there is no bump steer. Roll steer follows from the two wheels moving
/// oppositely: body roll phi_b (right side down) puts the right wheel in bump by phi_b t/2 and the left in
/// rebound.

#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/steering/steering_layout.hpp"

namespace chassis::steering {

struct BumpSteerPoint {
  double travel = 0.0;  ///< z in m of the wheel, positive in bump (upwards)
  double toe_in = 0.0;  ///< rad of one wheel, positive toe-in (both sides alike by symmetry)
};

struct BumpSteerResult {
  std::vector<BumpSteerPoint> curve;
  double bump_steer_gradient = 0.0;  ///< rad of toe-in per m of bump at the static position
  double roll_steer = 0.0;           ///< rad of vehicle steer per rad of body roll (positive: into the turn)
};

/// Toe-in of one wheel (rad) at wheel travel z (m).
/// @throws chassis::InputError when the track rod cannot reach the joint at that travel
double BumpToeIn(const SteeringLayout& layout, const BumpSteerGeometry& geometry, double travel);

/// Empty when the layout has no steering.bump_steer.
/// @param travel  +/- wheel travel in m of the curve, (0, 0.3]
std::optional<BumpSteerResult> AnalyseBumpSteer(const SteeringLayout& layout, double travel = 0.08,
                                                int points = 17, Explanation* explain = nullptr);

}  // namespace chassis::steering
