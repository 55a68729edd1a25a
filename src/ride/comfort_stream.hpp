#pragma once
// Internal: the ISO 2631-1 comfort evaluation streamed beside a time-domain ride simulation. The acceleration at
// each output sample goes through the Wk filter into a VibrationMeter, so no history needs storing. It needs a
// sample rate above the filter's 100 Hz band limit (0.45 fs) and at least 1 s of record after the settling time;
// otherwise (or when not asked for) it stays inactive and Result() is absent.

#include <optional>

#include "chassis/core/explain.hpp"
#include "chassis/ride/frequency_weighting.hpp"
#include "chassis/ride/vibration_evaluation.hpp"

namespace chassis::ride::detail {

class ComfortStream {
 public:
  ComfortStream(bool wanted, double output_rate, double duration, double settle_time) {
    if (!(wanted && output_rate > 100.0 / 0.45 && duration >= settle_time + 1.0)) return;
    wk_.emplace(Weighting::kWk, output_rate);
    VibrationOptions vo;
    vo.settle_time = settle_time;
    vo.keep_running_rms = false;
    meter_.emplace(output_rate, vo);
  }
  bool active() const { return meter_.has_value(); }
  /// One unweighted acceleration sample in m/s^2.
  void Add(double acceleration) {
    if (meter_) meter_->Add(wk_->Step(acceleration));
  }
  /// The evaluation of the record, absent when inactive.
  std::optional<VibrationEvaluation> Result(Explanation* explain) const {
    if (!meter_) return std::nullopt;
    return meter_->Result(explain);
  }

 private:
  std::optional<WeightingFilter> wk_;
  std::optional<VibrationMeter> meter_;
};

}  // namespace chassis::ride::detail
