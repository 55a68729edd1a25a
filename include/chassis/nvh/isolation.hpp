#pragma once
/// @file
/// Vibration isolation (book section 5.9.1-5.9.2): force and motion transmissibility of a mass on a resilient mount,
/// isolation efficiency E = 1 - T (book Eq. 5.34), the mount stiffness that reaches a target efficiency at a
/// forcing frequency (the book's "90 % isolation at idle"), and two-stage isolation (the source on a first mount, an
/// intermediate mass, a second mount to the base). A flexible base modelled as a mass on a spring is the same chain.
/// Transmissibility of one stage (book Eq. 5.33, ride::Transmissibility):
///   T = sqrt(1 + (2 zeta r)^2) / sqrt((1 - r^2)^2 + (2 zeta r)^2),  r = f / f_n;  T < 1 only for r > sqrt 2.

#include <vector>

namespace chassis::nvh {

/// Isolation efficiency E = 1 - T (book Eq. 5.34); negative where the mount amplifies (r < sqrt 2).
/// @param frequency_ratio  r = f / f_n, [0, 1e6]
/// @param damping_ratio    zeta, [0, 2]
/// @throws chassis::InputError for a parameter out of range, or zeta = 0 at r = 1 (unbounded)
double IsolationEfficiency(double frequency_ratio, double damping_ratio);

/// The frequency ratio r > sqrt 2 at which the transmissibility falls to T: the positive root u = r^2 of
/// T^2 u^2 + (4 zeta^2 (T^2 - 1) - 2 T^2) u + T^2 - 1 = 0. Undamped: r^2 = 1 + 1 / T.
/// @param transmissibility  T, (0, 1)
/// @param damping_ratio     zeta, [0, 2]
/// @throws chassis::InputError for a parameter out of range
double FrequencyRatioForTransmissibility(double transmissibility, double damping_ratio);

/// The mounts that isolate a mass at a forcing frequency to a target efficiency.
struct IsolatorDesign {
  double frequency_ratio = 0.0;      ///< r needed, > sqrt 2
  double natural_frequency = 0.0;    ///< highest mounted natural frequency f_n = f / r in Hz
  double total_stiffness = 0.0;      ///< k = m (2 pi f_n)^2 in N/m, the largest that reaches the target
  double stiffness_per_mount = 0.0;  ///< k / n in N/m
  double static_deflection = 0.0;    ///< m g / k in m
  double damping_per_mount = 0.0;    ///< c / n in N s/m for the given zeta
};

/// Mounts for a target isolation efficiency E at the forcing frequency f (book section 5.9.2: a mount system
/// giving 90 % isolation at idle). The n mounts share the load equally and act in parallel on one degree of freedom.
/// @param mass           m in kg, (0, 1e6]
/// @param frequency      f in Hz, (0, 1e5]: at idle, the firing frequency (cylinders / 2) x rev/s for a 4-stroke
/// @param efficiency     E, (0, 1)
/// @param damping_ratio  zeta of the mounts, [0, 2]
/// @param mounts         n, [1, 100]
/// @throws chassis::InputError for a parameter out of range
IsolatorDesign DesignIsolator(double mass, double frequency, double efficiency, double damping_ratio, int mounts);

/// Two-stage isolation: force F0 on m1, mount 1 (k1, c1) to m2, mount 2 (k2, c2) to a rigid base.
struct TwoStageIsolator {
  double mass1 = 1.0;        ///< m1 in kg, (0, 1e6]
  double stiffness1 = 1.0;   ///< k1 in N/m, (0, 1e10]
  double damping1 = 0.0;     ///< c1 in N s/m, [0, 1e8]
  double mass2 = 1.0;        ///< m2 in kg, (0, 1e6]
  double stiffness2 = 1.0;   ///< k2 in N/m, (0, 1e10]
  double damping2 = 0.0;     ///< c2 in N s/m, [0, 1e8]
};

/// @throws chassis::InputError naming the field, its value and the allowed range
void CheckTwoStage(const TwoStageIsolator& s);

/// Force transmissibility |F_T / F0| of the two-stage chain at f: with Z_i = k_i + i w c_i,
/// det = (Z1 - w^2 m1)(Z1 + Z2 - w^2 m2) - Z1^2 and F_T / F0 = Z1 Z2 / det. The same modulus is the motion
/// transmissibility from the base to m1. At high frequency it falls as 1 / f^4 (one stage: 1 / f^2).
/// @param frequency  Hz, [0, 1e6]
/// @throws chassis::InputError for a parameter out of range, or at an undamped natural frequency
double TwoStageTransmissibility(const TwoStageIsolator& s, double frequency);

/// The two undamped natural frequencies of the chain in Hz, ascending (roots of det = 0 with c = 0).
/// @throws chassis::InputError via CheckTwoStage
std::vector<double> TwoStageNaturalFrequencies(const TwoStageIsolator& s);

}  // namespace chassis::nvh
