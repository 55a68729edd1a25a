#pragma once
/// @file
/// Band levels from a narrow-band spectrum, the second method beside the time-domain filter bank: the one-sided
/// power spectral density G(f) by Welch's method (ride/spectral_estimate.hpp: Hann window, half overlap, FFTW),
/// integrated over each band between its edges, every bin counted with the part of its width [f_k - df/2,
/// f_k + df/2] inside the band:
///   <p^2>_band = sum_k G(f_k) |[f_k - df/2, f_k + df/2] n [f1, f2]|.
/// This is an ideal (brick-wall) band; a class 1 filter passes a little more of a broadband signal (order 3
/// Butterworth: an equivalent noise bandwidth 1.047 times the band, +0.2 dB), so the two methods agree to a few
/// tenths of a dB on noise and differ more on tones near a band edge.

#include <vector>

#include "chassis/nvh/octave_bands.hpp"

namespace chassis::nvh {

struct BandSpectrum {
  std::vector<double> mean_square;  ///< per band, signal unit squared
  std::vector<double> frequency;    ///< Hz, the narrow-band spectrum's bins
  std::vector<double> psd;          ///< G(f_k) in unit^2/Hz
  double resolution = 0.0;          ///< df in Hz
  std::size_t segments = 0;         ///< Welch segments averaged
};

/// Band mean squares and the narrow-band spectrum of a signal.
/// @param signal       samples, finite; at least 64 of them
/// @param sample_rate  fs in Hz, in [1000, 1e6]
/// @param bands        the bands, each below 0.5 fs
/// @param resolution   df in Hz; 0 chooses the coarsest power-of-two segment with df <= a quarter of the narrowest
///                     band's width that leaves at least 4 segments (else the finest that does)
/// @throws chassis::InputError on a short signal, a band above the Nyquist frequency or a bad resolution
BandSpectrum FftBandLevels(const std::vector<double>& signal, double sample_rate, const std::vector<OctaveBand>& bands,
                           double resolution = 0.0);

}  // namespace chassis::nvh
