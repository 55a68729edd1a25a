#pragma once
/// @file
/// Road-load coefficients from a coast-down test (book section 1.3.2.2: the drag coefficient "can also be estimated
/// from a coast-down test"). A least-squares fit of the speed-time trace of a vehicle coasting in neutral.

#include <string>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/explain.hpp"

namespace chassis::mechanics {

struct CoastDownSample {
  double time = 0.0;   ///< s, strictly increasing
  double speed = 0.0;  ///< m/s, > 0
};

struct CoastDownFitOptions {
  double effective_mass = 0.0;  ///< m_eff in kg of the coasting vehicle (wheels' inertia included), > 0
  double mass = 0.0;            ///< m in kg, for C_R = F0 / (m g), > 0
  double air_density = kSeaLevelAirDensity;  ///< rho in kg/m^3, for C_D A = 2 F2 / rho, > 0
  double frontal_area = 0.0;    ///< A in m^2 to report C_D = C_D A / A; 0 to skip
  int max_iterations = 100;     ///< of Levenberg-Marquardt, [1, 10000]
};

/// One fitted parameter with its standard error from the covariance sigma^2 (J^T J)^-1.
struct FittedValue {
  double value = 0.0;
  double standard_error = 0.0;
  /// Half-width of the approximate 95 % confidence interval, 1.96 standard errors.
  double confidence_95() const { return 1.96 * standard_error; }
};

struct CoastDownFit {
  // Three-term road load F = F0 + F1 v + F2 v^2 (the form used for chassis-dynamometer settings).
  FittedValue f0;  ///< N
  FittedValue f1;  ///< N s/m
  FittedValue f2;  ///< N s^2/m^2
  double rms_residual_3term = 0.0;  ///< m/s, of the speed
  // Physical two-term model F = m g C_R + 1/2 rho C_D A v^2 (book Eq. 1.6 and 1.4 on the level).
  FittedValue rolling_resistance;  ///< C_R
  FittedValue drag_area;           ///< C_D A in m^2
  FittedValue drag_coefficient;    ///< C_D, when a frontal area was given
  double rms_residual_2term = 0.0;  ///< m/s
  std::vector<double> fitted_speed;  ///< m/s of the two-term model at each sample time
  int iterations = 0;
  Explanation explanation;
};

/// Fits m_eff dv/dt = -(F0 + F1 v + F2 v^2) to the measured speeds by Levenberg-Marquardt on the integrated
/// trajectory (classical RK4 between samples, with the sensitivity equations for an exact Jacobian); the initial
/// speed is a fitted parameter too. The start values come from a linear regression of the finite-difference
/// deceleration. Assumes a level road in still air.
/// @throws chassis::InputError for fewer than 6 samples, non-increasing times, speeds <= 0, or a trace that does not
///         slow down; chassis::SolverError when the fit does not converge
CoastDownFit FitCoastDown(const std::vector<CoastDownSample>& samples, const CoastDownFitOptions& options);

}  // namespace chassis::mechanics
