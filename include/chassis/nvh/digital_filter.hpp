#pragma once
/// @file
/// Second-order sections (biquads) for the sampled-signal weightings and band filters of the acoustics code:
///   H(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2),
/// cascaded, run in the transposed direct form II (numerically the best-behaved of the direct forms in double
/// precision). Analogue sections are mapped by the bilinear transform s = 2 fs (1 - z^-1) / (1 + z^-1), with
/// pre-warping where a design says so (omega_a = 2 fs tan(omega_d / (2 fs))).

#include <complex>
#include <cstddef>
#include <vector>

namespace chassis::nvh {

struct Biquad {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0;
  double a1 = 0.0, a2 = 0.0;
};

/// An analogue second-order section (n2 s^2 + n1 s + n0) / (d2 s^2 + d1 s + d0), s in rad/s.
struct AnalogueSection {
  double n2 = 0.0, n1 = 0.0, n0 = 1.0;
  double d2 = 0.0, d1 = 0.0, d0 = 1.0;
};

/// The bilinear transform of an analogue section at sampling rate fs (Hz, > 0). No pre-warping: pre-warp the
/// section's frequencies before when a design needs it.
Biquad Bilinear(const AnalogueSection& section, double sample_rate);

/// Frequency response of a cascade at f Hz: prod H_k(e^(j 2 pi f / fs)).
std::complex<double> Response(const std::vector<Biquad>& cascade, double frequency, double sample_rate);

/// Gain of a cascade in dB at f Hz, 20 log10 |H| (the -400 dB floor for an exact zero).
double ResponseDb(const std::vector<Biquad>& cascade, double frequency, double sample_rate);

/// Frequency response of an analogue section at f Hz.
std::complex<double> Response(const AnalogueSection& section, double frequency);

/// Filters x through the cascade from rest, in place.
void FilterInPlace(const std::vector<Biquad>& cascade, std::vector<double>& x);

}  // namespace chassis::nvh
