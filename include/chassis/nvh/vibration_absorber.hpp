#pragma once
/// @file
/// Tuned vibration absorbers (book section 5.9.3): a main system m1, k1 (c1) forced by F0 sin(w t) carrying an
/// absorber m2, k2, c2. The same equations hold for a torsional absorber with inertias for masses and torsional
/// stiffnesses for springs. Den Hartog's notation (Mechanical Vibrations, 4th ed. 1956, section 3.3):
///   mu = m2 / m1 (mass ratio), w_n = sqrt(k1 / m1), w_a = sqrt(k2 / m2), f = w_a / w_n (tuning ratio),
///   g = w / w_n (forcing ratio), zeta = c2 / (2 m2 w_n) (absorber damping ratio), X_st = F0 / k1.
/// With c1 = 0 the main mass's amplitude is
///   X1 / X_st = sqrt((2 zeta g)^2 + (g^2 - f^2)^2) /
///               sqrt((2 zeta g)^2 (g^2 - 1 + mu g^2)^2 + (mu f^2 g^2 - (g^2 - 1)(g^2 - f^2))^2).
/// Every curve of one f passes through two fixed points; Den Hartog's optimum makes them equal in height
/// (f = 1 / (1 + mu)) and puts the curve's maxima near them (zeta^2 = 3 mu / (8 (1 + mu)^3)), giving
/// X1 / X_st = sqrt(1 + 2 / mu) at both.

#include <vector>

namespace chassis::nvh {

/// Dimensionless absorber: mass ratio, tuning and damping (main system undamped).
struct AbsorberTuning {
  double mass_ratio = 0.1;     ///< mu = m2 / m1, (0, 10]
  double tuning_ratio = 1.0;   ///< f = w_a / w_n, (0, 10]
  double damping_ratio = 0.0;  ///< zeta = c2 / (2 m2 w_n), [0, 10]
};

/// @throws chassis::InputError naming the field, its value and the allowed range
void CheckAbsorberTuning(const AbsorberTuning& a);

/// Main-mass magnification X1 / X_st at g = w / w_n (Den Hartog's closed form above).
/// @param forcing_ratio  g, [0, 1e3]
/// @throws chassis::InputError for a parameter out of range, or at a natural frequency of the undamped system
double AbsorberMagnification(const AbsorberTuning& a, double forcing_ratio);

/// Absorber-mass amplitude X2 / X_st at g: |f^2 + 2 i zeta g| / |denominator| (same denominator as above).
/// @throws chassis::InputError as AbsorberMagnification
double AbsorberMassMagnification(const AbsorberTuning& a, double forcing_ratio);

/// Den Hartog's optimum for a mass ratio mu: f = 1 / (1 + mu), zeta = sqrt(3 mu / (8 (1 + mu)^3)), and the
/// fixed points g^2 = (1 -+ sqrt(mu / (2 + mu))) / (1 + mu) where X1 / X_st = sqrt(1 + 2 / mu).
struct OptimumAbsorber {
  AbsorberTuning tuning;
  double fixed_point_lower = 0.0;  ///< g of the lower fixed point
  double fixed_point_upper = 0.0;  ///< g of the upper fixed point
  double peak_magnification = 0.0;  ///< sqrt(1 + 2 / mu)
};
/// @param mass_ratio  mu, (0, 10]
/// @throws chassis::InputError for mu out of range
OptimumAbsorber DenHartogOptimum(double mass_ratio);

/// The undamped absorber (zeta = 0): the two natural frequencies of the coupled system, roots of
/// g^4 - g^2 (1 + f^2 (1 + mu)) + f^2 = 0, as ratios g to w_n, ascending. Tuned (f = 1) it splits the single
/// resonance into g^2 = 1 + mu / 2 -+ sqrt(mu + mu^2 / 4).
/// @throws chassis::InputError via CheckAbsorberTuning
std::vector<double> UndampedAbsorberFrequencies(const AbsorberTuning& a);

/// Largest X1 / X_st over g in [g_min, g_max], located on a grid of `points` and refined by golden-section search
/// in the best grid cell; with its g. The grid is fine enough to separate the two peaks when points >= 400.
struct AbsorberPeak {
  double forcing_ratio = 0.0;
  double magnification = 0.0;
};
/// @param g_min, g_max  0 <= g_min < g_max <= 1e3
/// @param points        grid points, [16, 1e6]
/// @throws chassis::InputError for a range out of bounds, or zeta = 0 (unbounded peaks)
AbsorberPeak AbsorberPeakMagnification(const AbsorberTuning& a, double g_min, double g_max, int points = 2000);

/// A dimensional two-mass system under F0 sin(w t) on m1, for any damping of both: the complex 2x2 solve
/// [k1 + k2 - w^2 m1 + i w (c1 + c2), -(k2 + i w c2); -(k2 + i w c2), k2 - w^2 m2 + i w c2] X = [F0, 0].
struct AbsorberSystem {
  double main_mass = 1.0;           ///< m1 in kg (or kg m^2), (0, 1e6]
  double main_stiffness = 1.0;      ///< k1 in N/m (or N m/rad), (0, 1e10]
  double main_damping = 0.0;        ///< c1 in N s/m, [0, 1e8]
  double absorber_mass = 0.1;       ///< m2, (0, 1e6]
  double absorber_stiffness = 0.1;  ///< k2, (0, 1e10]
  double absorber_damping = 0.0;    ///< c2, [0, 1e8]
};
struct AbsorberResponse {
  double main_amplitude = 0.0;      ///< |X1| in m (rad) per the force amplitude given
  double absorber_amplitude = 0.0;  ///< |X2|
  double relative_amplitude = 0.0;  ///< |X2 - X1|, the absorber spring's stroke
};
/// @param force_amplitude  F0 in N (N m), [0, 1e9]
/// @param frequency        Hz, [0, 1e6]
/// @throws chassis::InputError for a parameter out of range, or at an undamped natural frequency
AbsorberResponse AbsorberSystemResponse(const AbsorberSystem& s, double force_amplitude, double frequency);

}  // namespace chassis::nvh
