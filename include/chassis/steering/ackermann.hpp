#pragma once
/// @file
/// Ideal Ackermann steering geometry and the turning circle (book section 2.3.2). At low speed, without tyre
/// slip, every wheel rolls about one centre on the extension of the rear axle; the front wheels then satisfy
///   cot(delta_o) - cot(delta_i) = t / L
/// with the inner and outer steer angles delta_i > delta_o, the distance t between the kingpin axes at the
/// ground and the wheelbase L.

#include <optional>

namespace chassis::steering {

/// Ideal outer-wheel angle for an inner-wheel angle: delta_o = atan(1 / (cot(delta_i) + t / L)).
/// @param inner      delta_i in rad, [0, pi/2)
/// @param kingpin_track  t in m, > 0
/// @param wheelbase  L in m, > 0
/// @return delta_o in rad, 0 for delta_i = 0
/// @throws chassis::InputError when a parameter is outside its range
double IdealOuterAngle(double inner, double kingpin_track, double wheelbase);

/// Ideal inner-wheel angle for an outer-wheel angle: delta_i = atan(1 / (cot(delta_o) - t / L)), the inverse
/// of IdealOuterAngle. @param outer delta_o in rad, [0, atan(L / t)) (beyond it the inner wheel would pass 90
/// deg)
/// @throws chassis::InputError when a parameter is outside its range
double IdealInnerAngle(double outer, double kingpin_track, double wheelbase);

/// Ackermann percentage of a real pair of angles: 100 (delta_i - delta_o) / (delta_i - delta_o,ideal); 100 %
/// is ideal Ackermann, 0 % parallel steer, negative is anti-Ackermann. Requires delta_i > 0.
double AckermannPercentage(double inner, double outer, double kingpin_track, double wheelbase);

/// Turning circle diameters at low speed (no tyre slip) for the outer-wheel angle, the turn centre lying on
/// the rear axle line (SAE J695 definitions):
///  - kerb to kerb: the circle traced by the outer front tyre's contact centre, D_k = 2 (L / sin(delta_o) +
///  d),
///    the kingpin's ground point lying on the outer wheel's axis at L / sin(delta_o) from the centre and the
///    contact centre a further kingpin offset d outboard;
///  - wall to wall: the circle traced by the outer front corner of the body (front overhang f ahead of the
///  front
///    axle, half the overall width w out from the centreline),
///    D_w = 2 sqrt((L + f)^2 + (L / tan(delta_o) - t / 2 + w / 2)^2).
struct TurningCircle {
  double kerb_to_kerb = 0.0;             ///< D_k in m
  std::optional<double> wall_to_wall;    ///< D_w in m when the overhang and width are known
  double centre_to_axle_midpoint = 0.0;  ///< m from the turn centre to the rear axle's midpoint
};

/// @param outer          delta_o in rad, (0, pi/2)
/// @param kingpin_offset d in m (scrub radius, outboard positive)
/// @throws chassis::InputError when the angle or a length is outside its range
TurningCircle TurningCircleFor(double outer, double kingpin_track, double wheelbase, double kingpin_offset,
                               std::optional<double> front_overhang = std::nullopt,
                               std::optional<double> overall_width = std::nullopt);

}  // namespace chassis::steering
