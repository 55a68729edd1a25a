#pragma once
/// @file
/// Balance of a multi-cylinder reciprocating engine (book sections 5.10.1-5.10.2): any crank layout (inline, V of
/// any bank angle, flat/boxer, crossplane or flatplane) with the resultant shaking force and couple of each order.
///
/// Axes: the crankshaft lies along x; angles in the y-z plane are measured from +z (up) towards +y, the sense in
/// which the crank turns. Cylinder i sits at x_i, its axis at the bank angle beta_i, its crank pin at the angle
/// theta + phi_i (theta the crank angle of the engine). Its own crank angle from TDC is psi_i = theta + phi_i - beta_i,
/// its reciprocating force m r w^2 sum_k C_k cos(k psi_i) along its axis (piston_kinematics.hpp), and its
/// unbalanced rotating mass m_rot (1 - b) r w^2 along the crank pin.
///
/// Writing a vector of the y-z plane as the complex number z + i y, each order k of the resultant force is
///   F_k(theta) = P_k e^{i k theta} + Q_k e^{-i k theta},
///   P_k = (m r w^2 C_k / 2) sum_i e^{i (k (phi_i - beta_i) + beta_i)} (+ the rotating masses, order 1 only),
///   Q_k = (m r w^2 C_k / 2) sum_i e^{i (beta_i - k (phi_i - beta_i))}:
/// a forward-rotating part P_k (turning with the crank at k w) and a backward part Q_k. The largest resultant
/// is |P_k| + |Q_k|. A forward primary (k = 1, Q_1 = 0) is balanced by crankshaft counterweights; anything else
/// needs balance shafts (a pair of counter-rotating shafts at k w cancels a plane force: Lanchester). The couples
/// are the same sums weighted by x_i - x_c, about the centroid x_c of the cylinders (book section 5.10.2).

#include <string>
#include <vector>

#include "chassis/nvh/piston_kinematics.hpp"

namespace chassis::nvh {

struct Cylinder {
  double position = 0.0;     ///< x_i along the crankshaft in m, [-5, 5]
  double crank_angle = 0.0;  ///< phi_i of its crank pin in rad, [-4 pi, 4 pi]
  double bank_angle = 0.0;   ///< beta_i of its axis from vertical in rad, [-pi, pi]
};

struct Engine {
  std::string name;
  SliderCrank crank;
  double reciprocating_mass = 0.5;  ///< per cylinder, piston, pin, rings and the rod's small-end share, kg, (0, 100]
  double rotating_mass = 0.0;       ///< per cylinder at the crank radius (crank pin, big end), kg, [0, 100]
  double rotating_balance = 0.0;    ///< share of the rotating mass balanced by counterweights, [0, 1]
  std::vector<Cylinder> cylinders;  ///< 1 to 32
  std::vector<int> firing_order;    ///< cylinder numbers from 1, each once; empty: not given
};

/// @throws chassis::InputError naming the field (cylinders[i].bank_angle ...), its value and the allowed range,
///         or a firing order that is not a permutation of the cylinders
void CheckEngine(const Engine& e);

struct OrderBalance {
  int order = 1;
  double harmonic_coefficient = 0.0;  ///< C_k of the piston acceleration
  double force_forward = 0.0;         ///< |P_k| in N
  double force_backward = 0.0;        ///< |Q_k| in N
  double force_max = 0.0;             ///< |P_k| + |Q_k| in N, the largest resultant over a revolution
  double force_min = 0.0;             ///< ||P_k| - |Q_k|| in N
  double moment_forward = 0.0;        ///< N m, about the centroid
  double moment_backward = 0.0;       ///< N m
  double moment_max = 0.0;            ///< N m, the largest free couple
  double forward_unbalance = 0.0;   ///< m e = |P_k| / (k w)^2 in kg m of a mass turning with the crank at k w
                                    ///< that cancels P_k (k = 1: a counterweight on the crank itself)
  double backward_unbalance = 0.0;  ///< m e = |Q_k| / (k w)^2 in kg m of a balance shaft turning the other way
                                    ///< at k w that cancels Q_k (a plane force needs both: Lanchester's pair)
};

struct EngineBalance {
  double crank_speed = 0.0;  ///< rad/s
  double rod_ratio = 0.0;    ///< lambda = r / l
  double centroid = 0.0;     ///< x_c in m
  std::vector<OrderBalance> orders;  ///< orders 1..max_order (odd orders beyond 1 are zero for reciprocating)
  std::vector<double> firing_angles;  ///< crank angle theta in rad [0, 4 pi) at which each cylinder fires (by
                                      ///< cylinder index), from the firing order; empty without one
};

/// Resultant forces and couples of each order at the crank speed w.
/// @param crank_speed  w in rad/s, (0, 1e4]
/// @param max_order    [1, 24]
/// @throws chassis::InputError via CheckEngine, or a parameter out of range
EngineBalance AnalyseBalance(const Engine& e, double crank_speed, int max_order);

/// The crank angles at which the cylinders fire in a four-stroke cycle, in [0, 4 pi): the first of the firing order
/// at its TDC angle (beta - phi) mod 2 pi, each next at its own first TDC after the previous firing, all within one
/// cycle (720 deg) of the first.
/// @throws chassis::InputError via CheckEngine, or when the engine has no firing order
std::vector<double> FiringAngles(const Engine& e);

}  // namespace chassis::nvh
