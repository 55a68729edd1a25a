#pragma once
/// @file
/// One-sided power spectral density of a sampled signal by Welch's method (Welch, IEEE Trans. Audio
/// Electroacoust. 15, 1967): the signal is cut into segments of M samples overlapping by half, each segment has its
/// mean removed and a Hann window applied, and the periodograms are averaged:
///   G(f_k) = 2 dt |sum_j w_j x_j e^(-2 pi i j k / M)|^2 / sum_j w_j^2,   f_k = k / (M dt),  0 < k < M/2.
/// The same function serves road profiles (dt = spacing in m, f in cycles/m, G in m^3) and time signals
/// (dt in s, f in Hz). With K independent segments each estimate has a relative standard deviation of about
/// 1/sqrt(K) (chi-square with 2K degrees of freedom; half-overlap Hann segments are nearly independent).

#include <cstddef>
#include <vector>

namespace chassis::ride {

struct PsdEstimate {
  std::vector<double> frequency;  ///< f_k, cycles per unit of dt (cycles/m or Hz)
  std::vector<double> psd;        ///< G(f_k), unit^2 per (cycle per unit of dt)
  double resolution = 0.0;        ///< 1 / (M dt)
  std::size_t segments = 0;       ///< K, the number of averaged segments
  std::size_t segment_samples = 0;  ///< M
};

/// Welch PSD of x sampled every dt.
/// @param x                samples, at least `segment_samples` (and at least 16) of them, finite
/// @param dt               sample interval, > 0
/// @param segment_samples  M, even, >= 16 and <= x.size(); 0 picks the largest power of two giving >= 8 segments
/// @throws chassis::InputError on too few samples, a non-finite sample or a bad segment length
PsdEstimate WelchPsd(const std::vector<double>& x, double dt, std::size_t segment_samples = 0);

}  // namespace chassis::ride
