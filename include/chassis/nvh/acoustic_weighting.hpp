#pragma once
/// @file
/// The frequency weightings A, C and Z of sound level meters (IEC 61672-1:2013, clause 5.5 and Annex E; book
/// section 5.4), as the analogue responses the standard defines and as digital filters for a sampled signal.
/// Analogue (Annex E, Eqs. E.1-E.6), with the pole frequencies derived as the standard derives them:
///   C(f) = 20 log10[f4^2 f^2 / ((f^2 + f1^2)(f^2 + f4^2))] - C1000
///   A(f) = 20 log10[f4^2 f^4 / ((f^2 + f1^2)(f^2 + f2^2)^(1/2)(f^2 + f3^2)^(1/2)(f^2 + f4^2))] - A1000
///   f1, f4 = roots from fr = 1 kHz, fL = 10^1.5 Hz, fH = 10^3.9 Hz, D^2 = 1/2  (20.599 Hz, 12194.2 Hz)
///   f2 = (3 - sqrt 5)/2 fA, f3 = (3 + sqrt 5)/2 fA, fA = 10^2.45 Hz            (107.65 Hz, 737.86 Hz)
/// C1000 and A1000 (-0.062 dB and -2.000 dB rounded) make the weightings exactly 0 dB at 1 kHz. Z is flat.
/// Digital: the analogue sections through the bilinear transform. The low poles (f1, f2, f3) are far below the
/// Nyquist frequency and map almost exactly; the high double pole f4 is placed (once, at design) where the
/// cascade's worst error against the analogue response over the exact third-octave frequencies 1 kHz to
/// min(10 kHz, 0.21 fs) is least (a minimax placement between the analogue pole and its pre-warped value), which
/// spreads the compression of the bilinear map near the Nyquist frequency better than pre-warping at f4 alone
/// (that leaves +1.2 dB at 10 kHz at 48 kHz; no pre-warping leaves -2.4 dB). At 48 kHz the result is within
/// 0.25 dB of the analogue A and C responses to 10 kHz and -1.4 dB at 12.5 kHz (tests/nvh/acoustic_weighting_test.cpp),
/// inside the class 1 limits of IEC 61672-1:2013 to 12.5 kHz.

#include <string>
#include <string_view>
#include <vector>

#include "chassis/nvh/digital_filter.hpp"

namespace chassis::nvh {

enum class FrequencyWeighting { kA, kC, kZ };

/// "A", "C" or "Z".
std::string_view WeightingName(FrequencyWeighting w);

/// Parses "A", "C" or "Z" (either case).
/// @throws chassis::InputError naming the accepted letters
FrequencyWeighting ParseFrequencyWeighting(std::string_view text);

/// The pole frequencies of Annex E in Hz, derived as the standard derives them.
struct WeightingPoles {
  double f1, f2, f3, f4;
};
WeightingPoles Iec61672Poles();

/// Analogue weighting in dB at f Hz (0 dB at 1 kHz; Z is 0 everywhere).
/// @param frequency  f in Hz, in (0, 1e6]
/// @throws chassis::InputError when f is out of range
double AnalogueWeightingDb(FrequencyWeighting w, double frequency);

/// The digital weighting filter at sampling rate fs: a cascade of biquads, 0 dB at 1 kHz. Z is an empty cascade.
/// @param sample_rate  fs in Hz, in [8000, 1e6]
/// @throws chassis::InputError when fs is out of range
std::vector<Biquad> DigitalWeighting(FrequencyWeighting w, double sample_rate);

/// Applies the digital weighting to a sampled signal (from rest) and returns the weighted signal.
std::vector<double> ApplyWeighting(FrequencyWeighting w, const std::vector<double>& signal, double sample_rate);

}  // namespace chassis::nvh
