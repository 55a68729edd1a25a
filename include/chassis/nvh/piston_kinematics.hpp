#pragma once
/// @file
/// Piston kinematics of the slider-crank (book section 5.10.1): crank radius r (half the stroke), connecting rod l,
/// rod ratio lambda = r / l (the book's n = l / r = 1 / lambda), crank angle theta from top dead centre, constant
/// crank speed w. Measured from TDC towards the crank:
///   x = r (1 - cos theta) + l (1 - sqrt(1 - lambda^2 sin^2 theta))
///   v = r w (sin theta + lambda sin theta cos theta / s),   s = sqrt(1 - lambda^2 sin^2 theta)
///   a = r w^2 (cos theta + lambda (cos 2 theta s^2 + lambda^2 sin^2 theta cos^2 theta) / s^3)
/// and as the harmonic series a = r w^2 sum_k C_k cos(k theta), C_1 = 1 and only even k beyond it:
///   C_2 = lambda + lambda^3 / 4 + 15 lambda^5 / 128 + ...,  C_4 = -(lambda^3 / 4 + 3 lambda^5 / 16 + ...),
///   C_6 = 9 lambda^5 / 128 + ...
/// The reciprocating force of a piston of mass m is F = m a along the cylinder axis: the primary m r w^2 cos theta,
/// the secondary m r w^2 C_2 cos 2 theta (~ m r w^2 cos 2 theta / n), and the higher orders.

#include <vector>

namespace chassis::nvh {

struct SliderCrank {
  double crank_radius = 0.043;  ///< r = stroke / 2 in m, (0, 1]
  double rod_length = 0.143;    ///< l in m, > r / 0.9 (lambda < 0.9) and <= 5
};

/// @throws chassis::InputError naming the field, its value and the allowed range (lambda < 0.9)
void CheckSliderCrank(const SliderCrank& g);

struct PistonState {
  double displacement = 0.0;  ///< x from TDC in m
  double velocity = 0.0;      ///< m/s, positive away from TDC
  double acceleration = 0.0;  ///< m/s^2, positive away from TDC
  double dx_dtheta = 0.0;     ///< m/rad: the torque arm (crank torque = piston force x dx/dtheta)
};

/// The exact kinematics at crank angle theta (rad, any finite value) and crank speed w (rad/s, [0, 1e5]).
/// @throws chassis::InputError for a parameter out of range
PistonState PistonKinematics(const SliderCrank& g, double crank_angle, double crank_speed);

/// The harmonic coefficients C_0..C_max_order of the normalised acceleration a / (r w^2) = sum C_k cos(k theta),
/// from the discrete Fourier transform of the exact expression on 256 points (the series converges like lambda^k,
/// so aliasing is below rounding for lambda < 0.9 and order <= 24). C_0 is zero and the odd ones beyond 1 vanish.
/// @param max_order  [1, 24]
/// @throws chassis::InputError for a parameter out of range
std::vector<double> AccelerationHarmonics(const SliderCrank& g, int max_order);

}  // namespace chassis::nvh
