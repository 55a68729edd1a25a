#pragma once
/// @file
/// The quarter-vehicle ride model (book section 3.13.1): a sprung mass M_s on the suspension spring K_s and damper
/// C_s, an unsprung mass M_u on the tyre spring K_t (and, optionally, tyre damping C_t), excited by the road z_r.
/// z_s and z_u are measured up from the static equilibrium:
///   M_s z_s'' = -K_s (z_s - z_u) - C_s (z_s' - z_u')
///   M_u z_u'' =  K_s (z_s - z_u) + C_s (z_s' - z_u') - K_t (z_u - z_r) - C_t (z_u' - z_r')
/// Undamped free vibration z = Z e^(i w t) gives the frequency determinant (book Eqs. 3.82-3.84)
///   | K_s - M_s w^2        -K_s          |
///   | -K_s          K_s + K_t - M_u w^2  | = 0
///   M_s M_u w^4 - [M_s (K_s + K_t) + M_u K_s] w^2 + K_s K_t = 0,
/// a quadratic in w^2 whose roots are the body (bounce) and wheel-hop frequencies, with the mode
/// shapes Z_u / Z_s = (K_s - M_s w^2) / K_s.

#include <array>
#include <complex>
#include <vector>

#include "chassis/core/explain.hpp"

namespace chassis::ride {

struct QuarterCarParameters {
  double sprung_mass = 317.5;      ///< M_s in kg, (0, 5000]  (book example: 317.5 kg)
  double unsprung_mass = 45.4;     ///< M_u in kg, (0, 1000]  (45.4 kg)
  double spring_stiffness = 22e3;  ///< K_s in N/m, (0, 1e7]  (22 kN/m)
  double tyre_stiffness = 192e3;   ///< K_t in N/m, (0, 1e8]  (192 kN/m)
  double damping = 0.0;            ///< C_s in N s/m, [0, 1e6]
  double tyre_damping = 0.0;       ///< C_t in N s/m, [0, 1e5]
};

/// @throws chassis::InputError naming the parameter, e.g. "spring_stiffness = -22000 N/m is outside the allowed
///         range (0, 1e+07] N/m"
void CheckQuarterCar(const QuarterCarParameters& p);

/// One undamped mode: w^2 root of the frequency determinant and its shape.
struct UndampedMode {
  double angular_frequency = 0.0;  ///< w in rad/s
  double frequency = 0.0;          ///< f = w / (2 pi) in Hz
  double amplitude_ratio = 0.0;    ///< Z_u / Z_s = (K_s - M_s w^2) / K_s
  std::array<double, 2> shape{};   ///< {Z_s, Z_u} scaled so the larger magnitude is 1
};

/// The two undamped modes, body (bounce) first, then wheel hop (book Eqs. 3.83-3.84).
struct QuarterCarModes {
  UndampedMode body;
  UndampedMode wheel_hop;
  double uncoupled_body = 0.0;       ///< Hz, sqrt(K_s K_t / (K_s + K_t) / M_s) / (2 pi): the ride rate on M_s
  double uncoupled_wheel_hop = 0.0;  ///< Hz, sqrt((K_s + K_t) / M_u) / (2 pi): the body held still
};

/// @throws chassis::InputError via CheckQuarterCar
QuarterCarModes UndampedModes(const QuarterCarParameters& p, Explanation* explain = nullptr);

/// One damped mode: a complex-conjugate pair lambda = -zeta w_n +- i w_d of the state matrix.
struct DampedMode {
  std::complex<double> eigenvalue;  ///< lambda with Im >= 0, 1/s
  double natural_frequency = 0.0;   ///< |lambda| / (2 pi), Hz
  double damped_frequency = 0.0;    ///< Im(lambda) / (2 pi), Hz (0 for an over-damped, real root)
  double damping_ratio = 0.0;       ///< -Re(lambda) / |lambda|
  std::array<std::complex<double>, 2> shape{};  ///< {Z_s, Z_u}, the larger magnitude scaled to 1 (real)
  bool oscillatory = true;          ///< false for an over-damped (real) root
};

/// The damped modes: eigenvalues of the 4x4 state matrix [0 I; -M^-1 K  -M^-1 C] by Eigen, sorted by natural
/// frequency. Under-damped suspensions give two pairs (body, wheel hop); heavy damping can give real roots, which are
/// listed once each with oscillatory = false.
/// @throws chassis::InputError via CheckQuarterCar
std::vector<DampedMode> DampedModes(const QuarterCarParameters& p, Explanation* explain = nullptr);

}  // namespace chassis::ride
