#pragma once
/// @file
/// The indicators of a sound level meter from a calibrated pressure signal (IEC 61672-1:2013; book section 5.4):
///   Leq,T = 10 log10(1/T integral p_W^2 dt / p_ref^2)     (LAeq,T with the A weighting, book Eq. 5.19)
///   SEL = LE = Leq,T + 10 log10(T / 1 s)
///   L_max, L_min: extremes of the time-weighted level (LAFmax with A and F)
///   L_peak: 20 log10(max |p_W| / p_ref) of the peak weighting's signal (LCpeak with C)
///   L_N: the level exceeded for N % of the time (L10, L50, L90) of the time-weighted level.
/// L_min and the percentiles skip the meter's first 10 tau (its settling from rest, to 0.0002 dB) when the
/// signal is longer than 15 tau; Leq, SEL, L_max and the peak use every sample. Levels have a floor of -100 dB (silence).

#include <vector>

#include "chassis/nvh/acoustic_weighting.hpp"
#include "chassis/nvh/time_weighting.hpp"

namespace chassis::nvh {

struct SoundLevelOptions {
  FrequencyWeighting frequency = FrequencyWeighting::kA;
  TimeWeighting time = TimeWeighting::kFast;
  FrequencyWeighting peak = FrequencyWeighting::kC;  ///< weighting of the peak level (C: LCpeak)
  double level_interval = 0.1;  ///< s between points of the level-against-time curve, in [1/fs, 10]
};

struct SoundLevels {
  double duration = 0.0;    ///< T in s
  double leq = 0.0;         ///< Leq,T of the frequency weighting in dB
  double leq_z = 0.0;       ///< LZeq,T in dB
  double leq_c = 0.0;       ///< LCeq,T in dB
  double sel = 0.0;         ///< SEL of the frequency weighting in dB
  double max = 0.0;         ///< L_max (time-weighted) in dB
  double min = 0.0;         ///< L_min (time-weighted) in dB
  double peak = 0.0;        ///< L_peak of the peak weighting in dB
  double l10 = 0.0, l50 = 0.0, l90 = 0.0;  ///< percentile levels in dB
  std::vector<double> time;   ///< s, the end of each level interval
  std::vector<double> level;  ///< the time-weighted level at those times in dB
};

/// Measures a pressure signal.
/// @param pressure     samples in Pa, finite, at least 0.01 s of them
/// @param sample_rate  fs in Hz, in [8000, 1e6]
/// @throws chassis::InputError on too short a signal, a bad option or a non-finite sample
SoundLevels MeasureSoundLevels(const std::vector<double>& pressure, double sample_rate,
                               const SoundLevelOptions& options = {});

/// The level 10 log10(mean square / p_ref^2) with the -100 dB floor.
double MeanSquareLevel(double mean_square);

}  // namespace chassis::nvh
