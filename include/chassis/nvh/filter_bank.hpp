#pragma once
/// @file
/// A time-domain bank of 1/b-octave band filters (IEC 61260-1; book section 5.4): one Butterworth band-pass of order
/// N per band (2N poles), designed from the analogue low-pass prototype by the low-pass to band-pass map
/// s -> (s^2 + w0^2) / (B s) and the bilinear transform with both band edges pre-warped,
///   w_1,2 = 2 fs tan(pi f_1,2 / fs),  w0 = sqrt(w1 w2),  B = w2 - w1,
/// so that the digital filter is exactly -3.01 dB at the band edges and 0 dB at the (warped) mid-band. Each pole
/// pair is one second-order section B s / (s^2 - 2 Re(q) s + |q|^2). Order 3 meets the class 1 mask of
/// octave_bands.hpp for third octaves and octaves (tests/nvh/filter_bank_test.cpp) except near the Nyquist
/// frequency, where the bilinear map widens a band's lower skirt in relative terms: there the design raises the
/// order of that band (to 4 for the 10 kHz third octave at 48 kHz) until the mask is met below 0.45 fs.
/// Multirate: each band runs at the lowest rate fs / 2^k at which its upper edge is at most 0.2 of the rate
/// (three third octaves per octave stage, the top seven at fs), the stages linked by low-pass and decimate-by-2
/// steps (Butterworth order 8 at 0.16 of the stage rate, pre-warped: -0.001 dB at the top band edge of the next
/// stage, 120 dB down where aliases would fold into it). This keeps every filter's poles well inside the unit
/// circle and costs about a third of a full-rate bank. The band levels are the mean squares of the filter outputs
/// over the whole signal (Leq per band), in double precision, the filters starting from rest; the signal goes
/// through in blocks, so no copy of it is made.

#include <vector>

#include "chassis/nvh/digital_filter.hpp"
#include "chassis/nvh/octave_bands.hpp"

namespace chassis::nvh {

struct FilterBankOptions {
  int bands_per_octave = 3;  ///< b, 1 or 3 (any in [1, 24] is designed the same way)
  double lowest = 20.0;      ///< Hz, nominal lowest band (its mid within half a band)
  double highest = 20000.0;  ///< Hz, nominal highest band; its upper edge must be below 0.5 fs
  int order = 3;             ///< N of the Butterworth prototype, in [1, 8] (raised per band where the mask needs it)
};

/// The designed bank.
struct FilterBank {
  double sample_rate = 0.0;
  std::vector<OctaveBand> bands;
  std::vector<std::vector<Biquad>> filters;  ///< one cascade of N sections per band, at its stage's rate
  std::vector<int> stages;                   ///< per band: k, it runs at fs / 2^k
  std::vector<Biquad> decimator;             ///< the low-pass before each decimation, at a rate of 1 (normalised)
};

/// Designs the bank.
/// @param sample_rate  fs in Hz, in [1000, 1e6]
/// @throws chassis::InputError on bad options or a band whose upper edge reaches 0.49 fs (the message names it)
FilterBank DesignFilterBank(double sample_rate, const FilterBankOptions& options = {});

/// The gain in dB of band `band` for a tone of f Hz at the input: the decimators' low-passes and the band filter,
/// each at the frequency the tone has (after folding) at its rate.
double BandResponseDb(const FilterBank& bank, std::size_t band, double frequency);

/// The mean square of each band's output over the signal, in the signal's unit squared.
/// @param signal  samples, finite (not checked again here: the meter checks its input)
std::vector<double> BandMeanSquares(const FilterBank& bank, const std::vector<double>& signal);

}  // namespace chassis::nvh
