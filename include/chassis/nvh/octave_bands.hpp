#pragma once
/// @file
/// Octave and fractional-octave bands of IEC 61260-1:2014 (base-10 system, clause 5): the octave ratio
/// G = 10^(3/10), the reference frequency fr = 1000 Hz and, for 1/b-octave bands,
///   exact mid-band  fm = fr G^(x/b) (b odd)  or  fr G^((2x + 1)/(2b)) (b even),  x an integer;
///   band edges      f1 = fm G^(-1/(2b)),  f2 = fm G^(1/(2b)).
/// Nominal mid-band frequencies (Annex E) are the R10 preferred numbers 1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8
/// times a power of ten for octaves and third octaves.
/// The class 1 acceptance mask of the relative attenuation, as in IEC 61260 (1995, Table 1): at the normalised
/// frequencies Omega = f/fm of an octave filter G^(k/8), k = 0..4 (4 = the band edge), and G^1..G^4, with
/// limits [-0.3, +0.3], [-0.3, +0.4], [-0.3, +0.6], [-0.3, +1.3], [+2, +5] dB and at least 17.5, 42, 61, 70 dB;
/// for 1/b-octave filters Omega_b = 1 + (G^(1/(2b)) - 1) / (G^(1/2) - 1) (Omega_1 - 1) above the mid-band and
/// 1/Omega_b below it.

#include <vector>

namespace chassis::nvh {

struct OctaveBand {
  int index = 0;           ///< x
  double nominal = 0.0;    ///< nominal mid-band frequency in Hz (for b = 1 or 3; else the exact value rounded)
  double mid = 0.0;        ///< exact mid-band frequency fm in Hz
  double lower = 0.0;      ///< f1 in Hz
  double upper = 0.0;      ///< f2 in Hz
};

/// The octave ratio G = 10^(3/10).
double OctaveRatio();

/// The band of index x for 1/b-octave bands.
/// @param bands_per_octave  b, in [1, 24]
OctaveBand FractionalOctaveBand(int bands_per_octave, int index);

/// The bands whose exact mid-band frequency lies in [lowest / G^(1/(2b)), highest * G^(1/(2b))] (so that nominal
/// limits such as 20 Hz and 20 kHz include their bands): 31 third-octave bands for 20 Hz .. 20 kHz.
/// @param lowest, highest  Hz, 0 < lowest <= highest <= 1e6; at most 400 bands
/// @throws chassis::InputError on bad limits
std::vector<OctaveBand> FractionalOctaveBands(int bands_per_octave, double lowest, double highest);

/// A point of the class 1 mask: at Omega = f/fm, the allowed relative attenuation in dB (min, max; max = 1e9 for
/// no upper bound).
struct MaskPoint {
  double omega = 1.0;
  double min_attenuation = 0.0;
  double max_attenuation = 0.0;
};

/// The class 1 mask of 1/b-octave filters, both sides of the mid-band, ascending Omega.
std::vector<MaskPoint> ClassOneMask(int bands_per_octave);

}  // namespace chassis::nvh
