#pragma once
/// @file
/// Front-wheel geometry of the steering axis (book section 2.6): kingpin (lateral) inclination lambda, castor
/// nu, kingpin offset at the ground d (scrub radius), castor trail n, and the offsets at the wheel-centre
/// height; their effect on returnability and on torque steer.
///   offset at the hub (lateral, wheel-centre height):  d_h = d + r tan(lambda)
///   disturbing-force lever arm:                         r_a = d_h cos(lambda)  (longitudinal forces at the
///   hub) castor offset at the hub (longitudinal):            n_h = r tan(nu) - n    (0 when the axis meets
///   the centre)
/// Returnability: after a low-speed turn the wheels return when the centring torque at the steering wheel
/// (the moving-vehicle moments of aligning_moments.hpp fed back with the reverse efficiency) exceeds the
/// friction torque of the column and gear; the angle below which it no longer does is the return dead band.
/// Torque steer (FWD): the drive torque T per wheel along an inclined driveshaft (front-view angle theta,
/// outer end low) has the component -s T sin(theta + lambda) about each steering axis; the two cancel for
/// equal shaft angles and leave T (sin(theta_R + lambda) - sin(theta_L + lambda)) otherwise (a simple model:
/// the constant-velocity joints' secondary couples are not resolved).

#include <optional>
#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/steering/steering_layout.hpp"

namespace chassis::steering {

struct ReturnPoint {
  double inner = 0.0;            ///< inner-wheel angle in rad
  double centring_moment = 0.0;  ///< N m about both kingpins together (returning positive)
  double return_torque = 0.0;    ///< N m at the steering wheel, reverse efficiency (returning positive)
};

struct TorqueSteer {
  double drive_torque_per_wheel = 0.0;                     ///< T in N m
  double shaft_angle_left = 0.0, shaft_angle_right = 0.0;  ///< rad
  double moment_left = 0.0, moment_right = 0.0;            ///< N m about each kingpin, positive anticlockwise
  double steering_wheel_torque = 0.0;  ///< N m felt at the wheel (reverse efficiency), positive: pulls left
};

struct GeometryOptions {
  double return_speed = 10.0 / 3.6;  ///< m/s of the low-speed turn for returnability, > 0
  double friction_torque = 1.0;      ///< N m of column and gear friction at the steering wheel, >= 0
  int points = 21;                   ///< [2, 10000]
};

struct GeometryResult {
  double kingpin_inclination = 0.0, castor = 0.0;  ///< rad
  double kingpin_offset = 0.0;                     ///< d, m
  double castor_trail = 0.0;                       ///< n, m
  double hub_offset = 0.0;                         ///< d_h, m
  double hub_lever = 0.0;                          ///< r_a, m
  double castor_offset_at_hub = 0.0;               ///< n_h, m
  std::vector<ReturnPoint> returning;
  std::optional<double> return_dead_band;   ///< rad of inner angle below which the wheel no longer returns
  std::optional<TorqueSteer> torque_steer;  ///< FWD with both driveshaft angles given
};

/// @throws chassis::InputError when an option is out of range
GeometryResult AnalyseGeometry(const SteeringLayout& layout, const GeometryOptions& o = {},
                               Explanation* explain = nullptr);

}  // namespace chassis::steering
