#pragma once
/// @file
/// Nonlinear wheel rate and the spring curve that realises a target wheel-rate curve (book Sect. 3.9), for a
/// motion ratio that changes with wheel travel (the kinematic curve of kinematic_sweep.hpp).
///
/// Wheel travel z (m, bump positive, 0 at design) compresses the spring by s(z), with the motion ratio
/// MR(z) = ds/dz, so s(z) = integral from 0 to z of MR. Virtual work of the spring force F_s and the wheel
/// force F_w it holds up (F_w dz = F_s ds) gives the force and, differentiating F_w = F_s MR along z, the
/// rate:
///   F_w = F_s MR,      k_w = dF_w/dz = k_s MR^2 + F_s dMR/dz          (k_s = dF_s/ds)
/// The first term is wheel_rate.hpp's k_w = k_s MR^2; the second is the lever's own change, which a rising
/// motion ratio makes stiffer even with a linear spring. Inverted, for a target wheel force and rate:
///   F_s = F_w / MR,    k_s = (k_w - F_s dMR/dz) / MR^2
/// With MR constant this is k_s = k_w / MR^2 exactly. F_w is the part of the corner's load the road spring
/// carries: the static load at design (the sprung corner weight) plus the integral of the wheel rate.
///
/// A motion-ratio table is interpolated linearly in z and s(z) integrates that interpolant exactly; dMR/dz at
/// the table's points is the three-point (second-order) difference of its neighbours (one-sided at its ends),
/// interpolated linearly between them. A one-point table is a constant motion ratio.

#include <vector>

#include "chassis/core/explain.hpp"

namespace chassis::suspension {

/// One point of a motion-ratio curve.
struct MotionRatioPoint {
  double travel = 0.0;  ///< z in m of wheel travel from design, bump positive
  double ratio = 0.0;   ///< MR = ds/dz, spring compression per wheel travel, [0.05, 3]
};

/// One point of the force curve at the wheel that the spring must give.
struct WheelTargetPoint {
  double travel = 0.0;  ///< z in m from design, bump positive
  double force = 0.0;   ///< F_w in N at the wheel, [0, 1e6]
  double rate = 0.0;    ///< k_w = dF_w/dz in N/m, (0, 1e8]
};

/// One point of a spring's own curve.
struct SpringForcePoint {
  double compression = 0.0;  ///< s in m from design
  double force = 0.0;        ///< F_s in N
  double rate = 0.0;         ///< k_s = dF_s/ds in N/m
};

/// One point of the spring curve found for a wheel target, at the target's travel.
struct SpringCurvePoint {
  double travel = 0.0;              ///< z in m
  double motion_ratio = 0.0;        ///< MR(z)
  double motion_ratio_slope = 0.0;  ///< dMR/dz in 1/m
  double compression = 0.0;         ///< s(z) in m from design
  double wheel_force = 0.0;         ///< F_w in N (the target)
  double wheel_rate = 0.0;          ///< k_w in N/m (the target)
  double spring_force = 0.0;        ///< F_s = F_w / MR in N
  double spring_rate = 0.0;         ///< k_s = (k_w - F_s dMR/dz) / MR^2 in N/m; may be <= 0 (no real spring)
};

struct SpringCurveResult {
  std::vector<SpringCurvePoint> points;  ///< in the order of the target's travels
  Explanation explanation;               ///< the steps at the target point nearest to design
};

/// A constant wheel rate k_w over [-rebound, bump], through the static wheel load F_0 at design:
/// F_w = F_0 + k_w z.
/// @param rate         k_w in N/m, (0, 1e7]
/// @param static_load  F_0 in N, [0, 1e6] (0: the spring force is counted from design)
/// @param rebound, bump  m of travel each way, [0, 0.5], not both 0;  @param points  [2, 10001]
/// @throws chassis::InputError when a parameter is outside its range
std::vector<WheelTargetPoint> ConstantWheelRateTarget(double rate, double static_load, double rebound,
                                                      double bump, int points);

/// The wheel curve for a natural frequency f independent of the load (book Sect. 3.9.1, Eq. 3.22-3.28; the
/// tyre in series not included): F_w = m g exp((2 pi f)^2 z / g), k_w = F_w (2 pi f)^2 / g, the curve of
/// spring_types.hpp's ConstantFrequencySpringCurve applied at the wheel.
/// @param corner_mass  m in kg of sprung mass on the wheel, (0, 1e5];  @param frequency  f in Hz, (0, 5]
/// @throws chassis::InputError when a parameter is outside its range
std::vector<WheelTargetPoint> ConstantFrequencyWheelTarget(double corner_mass, double frequency,
                                                           double rebound, double bump, int points);

/// The spring curve that gives the target at the wheel through the motion-ratio curve (equations above).
/// @param target        at least one point, travels strictly increasing, inside the motion-ratio table's
/// range
///                      (a one-point table: any travel)
/// @param motion_ratio  at least one point, travels strictly increasing
/// @throws chassis::InputError when a table is empty, unordered, out of range or not finite, or a target
///         travel lies outside the motion-ratio table
SpringCurveResult SpringCurveForWheelTarget(const std::vector<WheelTargetPoint>& target,
                                            const std::vector<MotionRatioPoint>& motion_ratio);

/// The forward direction: the wheel force and rate that a spring curve gives through the motion-ratio curve,
/// F_w = F_s MR and k_w = k_s MR^2 + F_s dMR/dz at each travel, with F_s and k_s interpolated linearly in s.
/// @param spring   at least two points, compressions strictly increasing, covering s(z) of every travel
/// @param travels  m, each inside the motion-ratio table's range
/// @throws chassis::InputError as SpringCurveForWheelTarget, or when s(z) lies outside the spring's table
std::vector<WheelTargetPoint> WheelCurveFromSpring(const std::vector<SpringForcePoint>& spring,
                                                   const std::vector<MotionRatioPoint>& motion_ratio,
                                                   const std::vector<double>& travels);

}  // namespace chassis::suspension
