#include "chassis/steering/bump_steer.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::steering {
namespace {}

double BumpToeIn(const SteeringLayout& l, const BumpSteerGeometry& b, double z) {
  const double lever = l.track_front / 2.0 - b.pivot_y;  // contact centre about the pivot
  if (!(std::abs(lever) > 1e-3))
    throw InputError("steering.bump_steer.arm_pivot lies under the contact centre");
  const double phi = z / lever;
  // O rotated about P by phi in the (y, z) plane.
  const double oy = b.outer_y - b.pivot_y, oz = b.outer_z - b.pivot_z;
  const double Oy = b.pivot_y + oy * std::cos(phi) - oz * std::sin(phi);
  const double Oz = b.pivot_z + oy * std::sin(phi) + oz * std::cos(phi);
  const double r = std::hypot(b.outer_y - b.inner_y, b.outer_z - b.inner_z);
  const double dz = Oz - b.inner_z;
  if (!(r * r - dz * dz > 0.0))
    throw InputError("the track rod cannot reach its outer joint at a wheel travel of " +
                     text::FormatNumber(z * 1000.0, 4) + " mm");
  const double branch = b.outer_y >= b.inner_y ? 1.0 : -1.0;
  const double dy = b.inner_y + branch * std::sqrt(r * r - dz * dz) - Oy;
  const auto& g = l.linkage.trapezoid();
  const double sigma = g.position == ArmPosition::kRearward ? 1.0 : -1.0;
  const double steer_left = -sigma * dy / (g.arm_length * std::cos(g.arm_angle));
  return -steer_left;  // toe-in of the left wheel: its front turned towards the centreline (clockwise)
}

std::optional<BumpSteerResult> AnalyseBumpSteer(const SteeringLayout& l, double travel, int points,
                                                Explanation* explain) {
  if (!l.params.bump_steer) return std::nullopt;
  if (!(travel > 0.0 && travel <= 0.3)) throw InputError("the bump-steer travel must lie in (0, 300] mm");
  if (points < 3 || points > 10000) throw InputError("the bump-steer curve needs 3 to 10000 points");
  const auto& b = *l.params.bump_steer;
  BumpSteerResult r;
  for (int i = 0; i < points; ++i) {
    const double z = -travel + 2.0 * travel * i / (points - 1);
    r.curve.push_back({z, BumpToeIn(l, b, z)});
  }
  const double h = 1e-4;  // m; central differences, truncation O(h^2) far below the printed digits
  r.bump_steer_gradient = (BumpToeIn(l, b, h) - BumpToeIn(l, b, -h)) / (2.0 * h);
  // Roll phi (right side down): right wheel z = +phi t/2 (bump), left z = -phi t/2. Left steer =
  // -toe-in(z_L), right steer = +toe-in(z_R); the vehicle's steer is their mean.
  const double phi = 1e-4, half = l.track_front / 2.0;
  auto steer = [&](double roll) {
    return 0.5 * (-BumpToeIn(l, b, -roll * half) + BumpToeIn(l, b, roll * half));
  };
  r.roll_steer = (steer(phi) - steer(-phi)) / (2.0 * phi);
  if (explain) {
    explain->Section("Bump and roll steer (book section 2.5.3)");
    explain->Add({"Bump steer gradient",
                  "front-view arcs of the carrier and the track rod",
                  "d(toe-in)/dz at z = 0, delta = -Delta_y / (l cos(beta))",
                  {{"track rod", std::hypot(b.outer_y - b.inner_y, b.outer_z - b.inner_z) * 1000.0, "mm"},
                   {"l", l.params.steering_arm_length * 1000.0, "mm"}},
                  Shown("d toe/dz", r.bump_steer_gradient, units::Dimension::kAnglePerLength, "deg/mm"),
                  ""});
    explain->Add({"Roll steer coefficient",
                  "opposite wheel travel z = +/- phi t/2",
                  "d delta / d phi",
                  {{"t", l.track_front, "m"}},
                  {"roll steer", r.roll_steer, "deg/deg"},
                  "positive steers into the turn (oversteer)"});
  }
  return r;
}

}  // namespace chassis::steering
