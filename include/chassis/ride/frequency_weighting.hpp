#pragma once
/// @file
/// Frequency weightings for human exposure to whole-body vibration (book section 3.12.2), as the products of
/// filters that ISO 2631-1:1997 Annex A defines (and BS 6841:1987 before it):
///   band limiting, high pass   H_h(s) = s^2 / (s^2 + w1 s / Q1 + w1^2)
///   band limiting, low pass    H_l(s) = w2^2 / (s^2 + w2 s / Q2 + w2^2)
///   a-v transition             H_t(s) = (1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2)
///   upward step                H_s(s) = (w5/w6)^2 (1 + s / (Q5 w5) + s^2 / w5^2) / (1 + s / (Q6 w6) + s^2 / w6^2)
///   W(s) = K H_h H_l H_t H_s,  w_i = 2 pi f_i,  Q1 = Q2 = 1/sqrt(2),
/// with the parameters of ISO 2631-1:1997 Table A.2 (f in Hz):
///   Wk (vertical, seat, comfort/health): f1 0.4, f2 100, f3 12.5, f4 12.5, Q4 0.63, f5 2.37, Q5 0.91, f6 3.35, Q6 0.91
///   Wd (horizontal x, y):               f1 0.4, f2 100, f3 2,    f4 2,    Q4 0.63
///   Wf (vertical, motion sickness):     f1 0.08, f2 0.63, f3 -,  f4 0.25, Q4 0.86, f5 0.0625, Q5 0.80, f6 0.1, Q6 0.80
///   Wc (seat-back x):                   f1 0.4, f2 100, f3 8,    f4 8,    Q4 0.63
///   We (rotational):                    f1 0.4, f2 100, f3 1,    f4 1,    Q4 0.63
///   Wj (vertical, head, recumbent):     f1 0.4, f2 100, f5 3.75, Q5 0.91, f6 5.32, Q6 0.91
/// ("-": the factor is absent, f = infinity), K = 1 for all of them. BS 6841:1987 gives Wb (vertical, seat) with
/// f1 0.4, f2 100, f3 16, f4 16, Q4 0.55, f5 2.5, Q5 0.9, f6 4, Q6 0.95, K 0.4 and Wg (vertical, activity
/// interference) with f1 0.8, f2 100, f3 1.5, f4 5.3, Q4 0.68, K 0.42, its band limits Q1 = Q2 = 0.71 and its
/// upward step without the (w5/w6)^2 normalisation (so K 0.4 times a step from 1 to (f6/f5)^2).

#include <complex>
#include <string>
#include <string_view>
#include <vector>

#include "chassis/core/explain.hpp"

namespace chassis::ride {

enum class Weighting { kWk, kWd, kWf, kWc, kWe, kWj, kWb, kWg };

/// The parameters of one weighting; a frequency of infinity means its factor is absent.
struct WeightingParameters {
  Weighting weighting;
  std::string name;    ///< "Wk"
  std::string use;     ///< what it weights, e.g. "vertical (z) acceleration, seated, for comfort and health"
  std::string source;  ///< "ISO 2631-1:1997 Table A.2" or "BS 6841:1987"
  double f1, f2, q1;   ///< band limits in Hz and their Q (Q2 = Q1)
  double f3, f4, q4;   ///< a-v transition in Hz
  double f5, q5, f6, q6;  ///< upward step in Hz
  double gain;            ///< K
  bool normalised_step;   ///< the ISO step (times (w5/w6)^2) or the BS 6841 one (without)
};

/// The parameters of a weighting.
const WeightingParameters& Parameters(Weighting w);

/// All weightings, ISO 2631-1 first.
const std::vector<Weighting>& AllWeightings();

/// "Wk", "Wd", ...
std::string WeightingName(Weighting w);

/// Parses "Wk", "wk", "k", "Wb", ...
/// @throws chassis::InputError listing the weightings there are
Weighting ParseWeighting(std::string_view text);

/// The complex frequency response W(j 2 pi f) of the analogue weighting (the definition of the standard).
/// @param f  Hz, >= 0 (W(0) = 0: every weighting has the high-pass band limit)
/// @throws chassis::InputError when f is negative or not finite
std::complex<double> WeightingResponse(Weighting w, double f);

/// The weighting factor |W(j 2 pi f)| (the numbers of ISO 2631-1 Tables 3 and 4 divided by 1000).
double WeightingFactor(Weighting w, double f);

/// A digital realisation of a weighting for signals sampled at fs: each of the four factors becomes a biquad by the
/// bilinear transform, pre-warped at its own characteristic frequency (w1, w2, w4, sqrt(w5 w6)), as ISO 8041
/// instruments do. It filters sample by sample from rest.
class WeightingFilter {
 public:
  /// @param sample_rate  fs in Hz; every finite filter frequency of the weighting must lie below 0.45 fs
  /// @throws chassis::InputError when the sample rate is too low for the weighting
  WeightingFilter(Weighting w, double sample_rate);
  /// Filters one sample.
  double Step(double x);
  /// Back to rest.
  void Reset();

 private:
  struct Biquad {
    double b0, b1, b2, a1, a2;
    double z1 = 0.0, z2 = 0.0;
  };
  std::vector<Biquad> sections_;
  double gain_ = 1.0;
};

/// The weighted signal a_w(t) of a(t) sampled at fs.
/// @throws chassis::InputError as WeightingFilter, or on a non-finite sample
std::vector<double> ApplyWeighting(const std::vector<double>& signal, double sample_rate, Weighting w);

/// Records the weighting's filter parameters and its factor at the given frequencies in a calculation note.
void ExplainWeighting(Weighting w, const std::vector<double>& frequencies, Explanation& explain);

}  // namespace chassis::ride
