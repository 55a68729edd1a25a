#pragma once
/// @file
/// Torsional vibration of a crankshaft and driveline as a free-free chain of inertias J_1..J_n joined by shaft
/// stiffnesses k_1..k_(n-1) (book section 5.9.4 and 5.10): the natural frequencies and mode shapes by the generalised
/// symmetric eigenproblem K phi = w^2 J phi (Eigen), and by Holzer's method as a check: with theta_1 = 1,
///   T_i = T_(i-1) + J_i w^2 theta_i,   theta_(i+1) = theta_i - T_i / k_i,
/// a natural frequency makes the residual torque T_n beyond the free end vanish. The critical speeds are where an
/// engine order q excites a mode: n_crit = f / q rev/s.

#include <vector>

namespace chassis::nvh {

struct TorsionalChain {
  std::vector<double> inertias;     ///< J_i in kg m^2, each (0, 1e4]; 2 to 500 of them
  std::vector<double> stiffnesses;  ///< k_i in N m/rad between J_i and J_(i+1), each (0, 1e10]; n - 1 of them
};

/// @throws chassis::InputError naming the entry (inertias[i] ...), its value and the allowed range
void CheckTorsionalChain(const TorsionalChain& c);

struct TorsionalMode {
  double frequency = 0.0;      ///< Hz (the first, rigid-body mode: 0)
  std::vector<double> shape;   ///< twist of each inertia, the largest magnitude 1 (positive)
  int nodes = 0;               ///< sign changes of the shape: the mode's number of nodes
};

/// All n modes, ascending.
/// @throws chassis::InputError via CheckTorsionalChain
std::vector<TorsionalMode> TorsionalModes(const TorsionalChain& c);

/// One row of Holzer's table at a trial frequency.
struct HolzerRow {
  double inertia = 0.0;        ///< J_i
  double twist = 0.0;          ///< theta_i (theta_1 = 1 rad)
  double inertia_torque = 0.0;  ///< J_i w^2 theta_i in N m
  double shaft_torque = 0.0;   ///< T_i, the sum so far: the torque in shaft i (the residual for the last row)
};

/// Holzer's table at f (Hz, [0, 1e5]).
/// @throws chassis::InputError via CheckTorsionalChain, or f out of range
std::vector<HolzerRow> HolzerTable(const TorsionalChain& c, double frequency);

/// The natural frequencies below f_max (Hz, (0, 1e5]) as the roots of Holzer's residual torque: a scan of `steps`
/// intervals ([100, 1e6]) and bisection to 1e-12 relative in each bracket. The rigid-body mode (0 Hz) included.
/// @throws chassis::InputError for a parameter out of range
std::vector<double> HolzerFrequencies(const TorsionalChain& c, double max_frequency, int steps = 20000);

/// The crank speed in rad/s at which engine order q ((0, 48]) excites a natural frequency f (Hz, > 0):
/// 2 pi f / q.
/// @throws chassis::InputError for a parameter out of range
double CriticalSpeed(double frequency, double order);

}  // namespace chassis::nvh
