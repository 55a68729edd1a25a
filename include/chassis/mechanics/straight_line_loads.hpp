#pragma once
/// @file
/// The forces on a vehicle in straight-line motion solved the Newtonian way (book sections 1.5.1-1.5.2, Eqs.
/// 1.13-1.24): the axle loads N_1, N_2 and the longitudinal tyre force F as the unknowns of the three
/// equations of motion of a rigid body, on a grade, with aerodynamic drag at the centre-of-pressure height,
/// aerodynamic lift at each axle and rolling resistance at each axle. The d'Alembert form of the same problem
/// is in dalembert_loads.hpp; the tests check that both give one answer.

#include "chassis/core/explain.hpp"
#include "chassis/mechanics/resistance.hpp"
#include "chassis/mechanics/vehicle.hpp"

namespace chassis::mechanics {

/// What the vehicle is doing and where.
struct StraightLineCase {
  double acceleration = 0.0;  ///< a in m/s^2 along the road, positive forwards (braking negative), |a| <= 30
  double speed = 0.0;         ///< road speed v in m/s, [0, 150], for drag and lift
  RoadConditions road;        ///< grade theta in rad (positive uphill) and headwind in m/s
  /// Rolling resistance acts (true) or the vehicle is parked (false: with a = 0 and v = 0 there is neither
  /// drag nor rolling resistance, book section 1.5.1). At v = 0 the starting resistance coefficient applies.
  bool rolling = true;
};

/// The solution, forces in N: normal loads perpendicular to the road, longitudinal forces along it.
struct StraightLineLoads {
  double front = 0.0;         ///< N_1, front axle normal load
  double rear = 0.0;          ///< N_2, rear axle normal load
  double ground_force = 0.0;  ///< F, the tyres' total longitudinal force: positive tractive, negative braking
  double rolling_front = 0.0;  ///< R_1 = C_R N_1
  double rolling_rear = 0.0;   ///< R_2 = C_R N_2
  double drag = 0.0;           ///< D = 1/2 rho C_D A (v + v_w)^2 at the centre-of-pressure height
  double lift_front = 0.0;     ///< L_f = 1/2 rho C_Lf A (v + v_w)^2, positive up
  double lift_rear = 0.0;      ///< L_r
  double gradient = 0.0;       ///< m g sin(theta)
  double static_front = 0.0;   ///< m g b / L, the front load parked on the level
  double static_rear = 0.0;    ///< m g a / L
  /// Load moved from the front to the rear axle against the level static loads, static_front - front, and its
  /// parts (they add up to it): acceleration m a h / L, grade m g [b (1 - cos(theta)) + h sin(theta)] / L,
  /// drag D h_a / L and front lift L_f.
  double transfer = 0.0;
  double transfer_acceleration = 0.0;
  double transfer_grade = 0.0;
  double transfer_drag = 0.0;
  double transfer_lift = 0.0;
  bool front_lifts = false;  ///< N_1 < 0: the rigid-body answer has the front wheels off the ground
  bool rear_lifts = false;   ///< N_2 < 0
};

/// Solves the Newtonian equations of motion about the centre of gravity, as simultaneous equations:
///   sum F_x = m a:  F - R_1 - R_2 - D - m g sin(theta) = m a              (book Eq. 1.18 with the grade)
///   sum F_z = 0:    N_1 + N_2 + L_f + L_r - m g cos(theta) = 0             (Eq. 1.19)
///   sum M_G = 0:    N_1 a - N_2 b + (F - R_1 - R_2) h + D (h_a - h) + L_f a - L_r b = 0   (Eq. 1.20)
/// with R_i = C_R N_i (C_R + dC_R in a turn, the starting value at v = 0, none when parked). The 3 x 3 system
/// is solved by LU decomposition. With a = 0 it is the slope case of Eqs. 1.13-1.14; on the level it reduces
/// to Eqs. 1.22-1.24. Loads may come out negative (an axle lifts); the flags say so.
/// @param v  a validated vehicle
/// @throws chassis::InputError when the case is out of range (speed < 0, |a| > 30 m/s^2, |theta| >= 90 deg)
StraightLineLoads SolveStraightLineLoads(const Vehicle& v, const StraightLineCase& c,
                                         Explanation* explain = nullptr);

/// Static axle loads on a slope (book Eqs. 1.13-1.14 with no drag): parked (no rolling resistance) with a =
/// 0.
/// @param grade  theta in rad, positive with the front uphill, |theta| < pi/2
StraightLineLoads StaticLoadsOnSlope(const Vehicle& v, double grade, Explanation* explain = nullptr);

}  // namespace chassis::mechanics
