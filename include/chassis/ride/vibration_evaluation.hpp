#pragma once
/// @file
/// Evaluation of whole-body vibration by ISO 2631-1:1997 (book section 3.12.2): the weighted r.m.s. acceleration
/// (section 6.1, Eq. 1), the crest factor (6.2.1), the running r.m.s. with linear integration over tau = 1 s and its
/// maximum, the MTVV (6.3.1), the fourth-power vibration dose value VDV (6.3.2), the ratios that call for these
/// additional methods (MTVV / a_w > 1.5, VDV / (a_w T^1/4) > 1.75; 6.3.3) and the comfort reactions of Annex C.2.3.

#include <string>
#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/ride/frequency_weighting.hpp"

namespace chassis::ride {

struct VibrationOptions {
  double integration_time = 1.0;  ///< tau in s for the running r.m.s., > 0 (ISO 2631-1 recommends 1 s)
  double multiplying_factor = 1.0;  ///< k of ISO 2631-1 section 8.2 (1 for z at the seat, 1.4 for x, y health)
  double settle_time = 0.0;       ///< s at the start left out of the statistics (filter and model transients), >= 0
  bool keep_running_rms = true;   ///< store the running r.m.s. history (one value per sample)
};

struct VibrationEvaluation {
  double duration = 0.0;       ///< T in s, after the settling time
  double weighted_rms = 0.0;   ///< a_w in m/s^2, k [1/T integral a_w^2 dt]^1/2
  double peak = 0.0;           ///< max |a_w| in m/s^2
  double crest_factor = 0.0;   ///< peak / a_w
  double mtvv = 0.0;           ///< maximum transient vibration value, max of the running r.m.s., m/s^2
  double mtvv_time = 0.0;      ///< s at which it occurs
  double vdv = 0.0;            ///< vibration dose value, k [integral a_w^4 dt]^1/4, m/s^1.75
  double mtvv_ratio = 0.0;     ///< MTVV / a_w
  double vdv_ratio = 0.0;      ///< VDV / (a_w T^1/4)
  bool additional_methods = false;  ///< the crest factor exceeds 9 or a ratio its limit (1.5, 1.75): use MTVV/VDV
  std::vector<std::string> comfort;  ///< the comfort reactions of ISO 2631-1 Annex C.2.3 whose range holds a_w
  std::vector<double> running_rms;   ///< m/s^2, one value per sample after the settling time
};

/// The comfort reactions of ISO 2631-1:1997 Annex C.2.3 for an overall weighted acceleration a_w (m/s^2): less than
/// 0.315 "not uncomfortable"; 0.315-0.63 "a little uncomfortable"; 0.5-1 "fairly uncomfortable"; 0.8-1.6
/// "uncomfortable"; 1.25-2.5 "very uncomfortable"; greater than 2 "extremely uncomfortable". The ranges overlap, so
/// a value may fall in two.
/// @throws chassis::InputError when a_w is negative or not finite
std::vector<std::string> ComfortReactions(double weighted_rms);

/// The evaluation as a stream: samples of a_w go in one at a time (a ring buffer of one integration time holds the
/// running r.m.s. window), so a long simulation needs no stored history.
class VibrationMeter {
 public:
  /// @throws chassis::InputError on a bad sample rate or options
  VibrationMeter(double sample_rate, const VibrationOptions& o = {});
  /// Adds the next weighted sample a_w (m/s^2); samples within the settling time are skipped.
  /// @throws chassis::InputError on a non-finite sample
  void Add(double weighted);
  /// The evaluation of the samples so far.
  /// @throws chassis::InputError when fewer than one integration time of samples follow the settling time
  VibrationEvaluation Result(Explanation* explain = nullptr) const;

 private:
  double fs_;
  VibrationOptions o_;
  std::size_t first_, window_size_, seen_ = 0;
  std::vector<double> window_;  // squares of the last window_size_ samples
  double sum2_ = 0.0, sum4_ = 0.0, window_sum_ = 0.0, peak_ = 0.0, mtvv_ = 0.0, mtvv_time_ = 0.0;
  std::vector<double> running_;
};

/// Evaluates an already weighted acceleration a_w sampled at fs.
/// @param weighted   a_w in m/s^2, finite; at least one integration time after the settling time
/// @param sample_rate  fs in Hz, > 0
/// @throws chassis::InputError on bad options, too short a signal or a non-finite sample
VibrationEvaluation EvaluateWeighted(const std::vector<double>& weighted, double sample_rate,
                                     const VibrationOptions& o = {}, Explanation* explain = nullptr);

/// Weights the acceleration a(t) (frequency_weighting.hpp) and evaluates it.
VibrationEvaluation EvaluateVibration(const std::vector<double>& acceleration, double sample_rate, Weighting w,
                                      const VibrationOptions& o = {}, Explanation* explain = nullptr);

}  // namespace chassis::ride
