#pragma once
/// @file
/// Intake and exhaust silencers by the transfer-matrix (four-pole) method with mean flow (book section 5.6;
/// Munjal, Acoustics of Ducts and Mufflers, 1987, ch. 2-3). The state at a section is the acoustic pressure p and
/// the mass velocity v = rho0 S u; each element relates its inlet state to its outlet state, [p1 v1] = T [p2 v2],
/// and the silencer is the product of its elements' matrices.
///   pipe of length L, area S, Mach M (convected plane waves, k = omega/c, kc = k/(1 - M^2), Y = c/S):
///     T = e^(-j M kc L) [[cos kc L, j Y sin kc L], [j sin(kc L) / Y, cos kc L]]
///   side branch of impedance Z = p / v_branch at a junction (p continuous, v1 = v2 + p/Z): [[1, 0], [1/Z, 1]]
///     extended inlet or outlet (the closed annulus of length l around the tube, area S_a): Z = -j (c/S_a) cot(k l)
///     quarter-wave tube (closed, length l, area S_b):                                   Z = -j (c/S_b) cot(k l)
///     Helmholtz resonator (neck area S_n, effective neck length l: the neck plus its end corrections, about
///       1.7 r for a flanged neck; cavity volume V):                                     Z = j (omega l / S_n - c^2/(omega V))
///       resonant, Z = 0, at f = c / (2 pi) sqrt(S_n / (l V))
/// A change of area between consecutive pipes keeps p and v continuous (the acoustic losses of a sudden area change
/// with flow are neglected; the mean flow's convection in the pipes is kept). The mean flow speed scales with
/// 1/S along the pipes (incompressible continuity); the branches hold no mean flow.
/// Transmission loss into an anechoic outlet pipe (Munjal Eq. 3.14 with the flow factor):
///   TL = 20 log10[ (1 + M1)/(1 + Mn) sqrt(Yn / Y1) |T11 + T12/Yn + Y1 T21 + (Y1/Yn) T22| / 2 ].
/// Insertion loss against a straight pipe of the inlet's area and the silencer's length, with an anechoic source
/// (Z_s = Y1) and the radiation impedance of an unflanged pipe end Z_r = Y (0.25 (k a)^2 + j 0.61 k a) (Levine and
/// Schwinger): IL = 20 log10 |(A' Z_r + B' + C' Z_s Z_r + D' Z_s) / (A Z_r + B + C Z_s Z_r + D Z_s)|.
/// Check: a simple expansion chamber of area ratio m and length L without flow gives
///   TL = 10 log10(1 + 1/4 (m - 1/m)^2 sin^2 kL).

#include <string>
#include <vector>

namespace chassis::nvh {

enum class SilencerElementKind { kPipe, kExtendedTube, kHelmholtz, kQuarterWave };

struct SilencerElement {
  SilencerElementKind kind = SilencerElementKind::kPipe;
  std::string name;       ///< for messages and reports
  double length = 0.1;    ///< m, in (0, 20]: the pipe, the annulus of an extended tube, a quarter-wave tube, a neck
  double diameter = 0.05; ///< m, in (0, 5]: the pipe, the quarter-wave tube or the neck
  double outer_diameter = 0.0;  ///< m: extended tube, the chamber's diameter (> diameter, the tube's outside)
  double volume = 0.0;    ///< m^3: Helmholtz cavity, in (0, 10]
};

struct SilencerOptions {
  double sound_speed = 343.2;   ///< c in m/s (of the gas: hot exhaust is faster), in (0, 2000]
  double density = 1.204;       ///< rho0 in kg/m^3, in (0, 100]
  double inlet_flow_speed = 0;  ///< mean flow in the first pipe in m/s, [0, 0.3 c) (Mach below 0.3 everywhere)
  double lowest = 10.0;         ///< Hz, > 0
  double highest = 3000.0;      ///< Hz, > lowest, at most 1e5
  int points = 600;             ///< frequencies, log-spaced, in [2, 20000]
};

struct SilencerResult {
  std::vector<double> frequency;          ///< Hz
  std::vector<double> transmission_loss;  ///< dB
  std::vector<double> insertion_loss;     ///< dB
  double inlet_mach = 0.0, outlet_mach = 0.0;
  double cut_on_frequency = 0.0;  ///< Hz: 1.84 c / (pi D) of the widest pipe; plane waves only below it
  double max_transmission_loss = 0.0, frequency_of_max = 0.0;  ///< dB, Hz
};

/// The silencer's TL and IL against frequency. The chain must begin and end with a pipe.
/// @throws chassis::InputError naming the element and its field when a value is out of range, on a chain that does
///         not begin and end with a pipe, or on a Mach number of 0.3 or more in a pipe
SilencerResult AnalyseSilencer(const std::vector<SilencerElement>& chain, const SilencerOptions& options = {});

/// The closed form of a simple expansion chamber without flow, in dB.
/// @param area_ratio  m = S_chamber / S_pipe, in (0, 1e4]
/// @param wavenumber_length  k L
double ExpansionChamberTransmissionLoss(double area_ratio, double wavenumber_length);

}  // namespace chassis::nvh
