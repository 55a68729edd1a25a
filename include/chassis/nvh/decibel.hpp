#pragma once
/// @file
/// Decibel scales and their arithmetic (book sections 5.2.7-5.2.8). Definitions (book Eqs. 5.11-5.13):
///   Lp = 20 log10(p_rms / p_ref),  LI = 10 log10(I / I_ref),  LW = 10 log10(W / W_ref)
/// with the references of sound_field.hpp. Since I = p_rms^2 / (rho c) and p_ref^2 / I_ref = 400 Pa s/m,
///   LI = Lp + 10 log10(400 / (rho c))                                                  (book Eq. 5.14)
/// which is the book's -0.16 dB for rho c = 415 Pa s/m and -0.14 dB at 20 degC, 101.325 kPa (rho c = 413.3).
/// A point source of power W radiating into the solid angle 4 pi / Q (directivity factor Q: 1 free field,
/// 2 on a reflecting plane, 4 at an edge, 8 in a corner; directivity index DI = 10 log10 Q) gives at distance r
///   LW = Lp + 20 log10 r + 10 log10(4 pi) - DI + 10 log10(400 / (rho c))                (book Eqs. 5.15, 5.18)
/// i.e. LW = Lp + 20 log r + 11 - DI with the 400 rayl approximation. Levels are in dB; a level is accepted in
/// [-100, 250] dB (the threshold of hearing is 0 dB, 194 dB is an rms pressure of one atmosphere).

#include <vector>

namespace chassis::nvh {

/// Lp = 20 log10(p_rms / 20 uPa) in dB.
/// @param rms_pressure  p_rms in Pa, in (0, 1e6]
/// @throws chassis::InputError when out of range (a zero pressure has no level)
double PressureLevel(double rms_pressure);
/// p_rms = 20 uPa 10^(Lp / 20) in Pa.
/// @param level  Lp in dB, in [-100, 250]
double PressureFromLevel(double level);
/// LI = 10 log10(I / 1e-12 W/m^2); I in W/m^2, in (0, 1e12].
double IntensityLevel(double intensity);
/// LW = 10 log10(W / 1e-12 W); W in W, in (0, 1e12].
double PowerLevel(double power);
/// W = 1e-12 W 10^(LW / 10).
double PowerFromLevel(double level);

/// LI - Lp = 10 log10(400 / (rho c)) in dB (book Eq. 5.14).
/// @param impedance  rho c in Pa s/m, in (0, 1e4]
double IntensityMinusPressureLevel(double impedance);

/// Incoherent (energy) sum of levels, L = 10 log10(sum 10^(L_i / 10)): uncorrelated sources, bands into an overall
/// level. Two equal levels add 3.01 dB.
/// @param levels  L_i in dB, each in [-100, 250]; at least one
/// @throws chassis::InputError on an empty list or a level out of range
double AddLevels(const std::vector<double>& levels);

/// A tone of one frequency: its level and its phase.
struct Tone {
  double level = 0.0;  ///< Lp in dB, in [-100, 250]
  double phase = 0.0;  ///< rad
};

/// Coherent sum of tones of one frequency: p = |sum p_i e^(j phi_i)|, Lp = 20 log10(p / p_ref). Two equal tones in
/// phase add 6.02 dB; in antiphase they cancel (the result is then the -100 dB floor: no level is -inf).
double AddCoherent(const std::vector<Tone>& tones);

/// The level of a source measured over background noise: Ls = 10 log10(10^(Lt/10) - 10^(Lb/10)).
struct BackgroundCorrection {
  double source_level = 0.0;  ///< Ls in dB
  double correction = 0.0;    ///< Lt - Ls in dB, > 0
  double difference = 0.0;    ///< Lt - Lb in dB
  /// ISO 3744:2010 clause 8.2.3: the correction is valid for a difference of at least 6 dB (at most 1.26 dB of
  /// correction); at 15 dB and more none is needed. Below 6 dB the result is an upper bound only.
  bool valid = false;
};

/// Subtracts a background level from a total level.
/// @param total       Lt in dB, in [-100, 250]
/// @param background  Lb in dB, < Lt (a background at or above the total leaves no source to measure)
/// @throws chassis::InputError when the background is not below the total
BackgroundCorrection SubtractBackground(double total, double background);

/// Energy average of levels, 10 log10(1/n sum 10^(L_i / 10)) (several positions or repeated measurements of one
/// source; ISO 3744 averages so over the measurement surface).
double AverageLevel(const std::vector<double>& levels);

/// Inverse square law of a point source in the free field: L2 = L1 - 20 log10(r2 / r1) (-6.02 dB per doubling).
/// @param level   L1 in dB at r1
/// @param r1, r2  distances in m, in (0, 1e5]
double InverseSquareLaw(double level, double r1, double r2);

/// Directivity index DI = 10 log10 Q in dB.
/// @param q  directivity factor Q, in [1, 100] (1, 2, 4 or 8 for a source in the open, on a plane, at an edge, in a
///           corner)
double DirectivityIndex(double q);

/// Sound power level of a point source from a pressure level at distance r (book Eq. 5.18):
///   LW = Lp + 10 log10(4 pi r^2 / Q) + 10 log10(400 / (rho c)).
/// @param pressure_level  Lp in dB at r
/// @param distance        r in m, in (0, 1e5], in the far field
/// @param q               directivity factor, in [1, 100]
/// @param impedance       rho c in Pa s/m, in (0, 1e4] (400 reproduces the book's "+ 11 dB" form)
double PowerLevelFromPressureLevel(double pressure_level, double distance, double q, double impedance);

/// The inverse: Lp = LW - 10 log10(4 pi r^2 / Q) - 10 log10(400 / (rho c)).
double PressureLevelFromPowerLevel(double power_level, double distance, double q, double impedance);

/// The equivalent level of a sequence of levels held for given durations (book Eq. 5.19 in its discrete form):
///   Leq,T = 10 log10(1/T sum t_i 10^(L_i / 10)),  T = sum t_i.
/// @param levels     L_i in dB
/// @param durations  t_i in s, each >= 0 and at least one > 0; as many as levels
double EquivalentLevel(const std::vector<double>& levels, const std::vector<double>& durations);

/// Sound exposure level of an event of level Leq,T lasting T: SEL = Leq,T + 10 log10(T / 1 s).
/// @param duration  T in s, in (0, 1e7]
double SoundExposureLevel(double equivalent_level, double duration);

}  // namespace chassis::nvh
