#pragma once
/// @file
/// Power assistance (book sections 2.4.4 and 2.4.5): the HPAS valve's boost characteristic and the EPAS
/// assist map, the driver's torque when either shares the load, and the EPAS motor's size (torque, speed,
/// power, current).
///
/// Without assistance the steering wheel needs T_m = K F for a force F at the rack, K = (dx/d theta) / eta_f.
///  - HPAS: the cylinder adds p(T_d) A at the rack, so the driver's torque solves T_d + K A p(T_d) = T_m
///    (steering_parameters.hpp gives p(T)); solved by bisection, the left side rising with T_d.
///  - EPAS (column or pinion assist): the motor adds T_a(T_d, v) at the column, so T_d + T_a(T_d, v) = T_m,
///  solved
///    in closed form on the map's pieces.
/// EPAS motor sizing: the assist torque at the column T_a needs a motor torque T_a / (n_m eta_g); steering
/// lock to lock in t_l turns the column at omega = 2 pi N / t_l, the motor at n_m omega; P_mech = T_motor
/// omega_motor, P_elec = P_mech / eta_m, I = P_elec / V. The mean power to move the rack lock to lock in t_l
/// against a force F is F (travel / t_l) (book section 2.7).

#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/steering/steering_parameters.hpp"

namespace chassis::steering {

/// HPAS boost pressure p(T) in Pa for a torsion-bar torque T in N m (either sign).
double BoostPressure(const HpasParameters& p, double torque);

/// EPAS assist torque T_a in N m at the column for a driver torque T_d (either sign; T_a has its sign) at
/// speed v in m/s.
double AssistTorque(const EpasParameters& p, double driver_torque, double speed);

/// The assist's speed factor f(v) in [0, 1] (1 without a table).
double AssistSpeedFactor(const EpasParameters& p, double speed);

struct AssistedTorque {
  double manual_torque = 0.0;  ///< T_m in N m, without assistance
  double driver_torque = 0.0;  ///< T_d in N m with it
  double assist_torque = 0.0;  ///< T_m - T_d in N m (the assist's share, at the steering wheel)
  double pressure = 0.0;       ///< HPAS pressure in Pa (0 for EPAS)
  double assist_force = 0.0;   ///< N the assist adds at the rack, (T_m - T_d) / K
};

/// @param manual_torque T_m in N m, >= 0
/// @param torque_per_force K in N m per N at the rack, > 0
AssistedTorque SolveHpas(const HpasParameters& p, double manual_torque, double torque_per_force,
                         Explanation* explain = nullptr);
AssistedTorque SolveEpas(const EpasParameters& p, double manual_torque, double torque_per_force, double speed,
                         Explanation* explain = nullptr);

struct MotorSizing {
  double assist_torque = 0.0;     ///< N m at the column
  double motor_torque = 0.0;      ///< N m
  double column_speed = 0.0;      ///< rad/s
  double motor_speed = 0.0;       ///< rad/s
  double mechanical_power = 0.0;  ///< W at the motor shaft
  double electrical_power = 0.0;  ///< W from the supply
  double current = 0.0;           ///< A
  double rack_power = 0.0;        ///< W, F v_rack to move the rack lock to lock in the given time
  bool within_map = true;         ///< the assist torque needed does not exceed the map's T_max
};

/// @param assist_torque  T_a in N m needed at the column (e.g. at parking)
/// @param turns_lock_to_lock  N, > 0
/// @param rack_force  F in N (mean or peak) and @param travel in m of the rack lock to lock, for the rack
/// power
MotorSizing SizeEpasMotor(const EpasParameters& p, double assist_torque, double turns_lock_to_lock,
                          double rack_force, double travel, Explanation* explain = nullptr);

}  // namespace chassis::steering
