#pragma once
/// @file
/// The Ackermann error of a real steering linkage over its lock range, and the steering-arm angle that
/// minimises it (book section 2.3). The linkage (linkage.hpp) gives the actual outer angle for each inner
/// angle; the ideal outer angle follows from cot(delta_o) - cot(delta_i) = t / L (ackermann.hpp).
///
/// On centre the trapezoid of a one-piece track rod gives delta_i - delta_o = (t tan(beta) / r) delta^2 to
/// second order (r = t - 2 l sin(beta), the track rod's length), against the ideal t delta^2 / L: it is
/// exactly Ackermann on centre when tan(beta) = r / L; the mirror symmetry of the linkage and of the ideal
/// relation then matches the third order too, leaving an error of fourth order. (Chassis derivation from the
/// loop-closure equation; checked numerically in tests/steering/ackermann_analysis_test.cpp.) The simple rule
/// that the arm lines meet at the rear axle's centre, tan(beta) = t / (2 L), gives about half of the ideal
/// difference on centre.

#include <optional>
#include <string>
#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/steering/ackermann.hpp"
#include "chassis/steering/steering_layout.hpp"

namespace chassis::steering {

struct AckermannOptions {
  int points = 41;  ///< samples of the error curve from straight ahead to the lock, [2, 10000]
  /// Inner-angle range in rad over which the arm angle is optimised, (0, lock]; empty: the whole lock range.
  std::optional<double> optimise_range;
  bool optimise = true;  ///< search for the arm angle of least RMS error
};

struct AckermannPoint {
  double inner = 0.0;           ///< delta_i in rad
  double outer_ideal = 0.0;     ///< rad
  double outer_actual = 0.0;    ///< rad, from the linkage
  double error = 0.0;           ///< outer_actual - outer_ideal in rad (positive: the outer wheel over-steers)
  double steering_wheel = 0.0;  ///< theta in rad
  double input = 0.0;           ///< x in m (rack or link travel)
};

struct ArmAngleOptimum {
  double arm_angle = 0.0;          ///< beta in rad of least RMS error over the range
  double rms_error = 0.0;          ///< rad at that angle
  double current_rms_error = 0.0;  ///< rad with the vehicle's arm angle
  double range = 0.0;              ///< the inner-angle range in rad
  int evaluations = 0;             ///< linkage evaluations of the search
};

struct AckermannResult {
  std::vector<AckermannPoint> curve;
  double lock_inner = 0.0;              ///< rad
  double lock_outer_actual = 0.0;       ///< rad
  double lock_outer_ideal = 0.0;        ///< rad
  double ackermann_pct = 0.0;           ///< at the lock
  double max_abs_error = 0.0;           ///< rad over the lock range
  double rms_error = 0.0;               ///< rad over the lock range
  TurningCircle turning_circle;         ///< with the linkage's outer angle at lock
  TurningCircle turning_circle_ideal;   ///< with the ideal outer angle at lock
  double track_rod_length = 0.0;        ///< m (each rod of a six-bar)
  double max_inner_reach = 0.0;         ///< rad: the inner angle at the linkage's dead centre
  double min_transmission_angle = 0.0;  ///< rad over the lock range (90 deg is ideal)
  std::optional<ArmAngleOptimum> optimum;
};

/// RMS Ackermann error in rad of a layout's linkage with another steering-arm angle, over [0, range] of the
/// inner angle (`points` samples); empty when that linkage cannot reach the range.
std::optional<double> RmsAckermannError(const SteeringLayout& layout, double arm_angle, double range,
                                        int points = 31);

/// The error curve, the lock figures, the turning circles and (optionally) the optimum arm angle, found by a
/// 1 deg scan of beta in [-10, 40] deg refined by Brent's method (Boost.Math brent_find_minima) to 1e-6 rad.
/// @throws chassis::InputError when an option is out of range
AckermannResult AnalyseAckermann(const SteeringLayout& layout, const AckermannOptions& options = {},
                                 Explanation* explain = nullptr);

}  // namespace chassis::steering
