#include "chassis/ride/vibration_evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::ride {

std::vector<std::string> ComfortReactions(double a) {
  if (!(a >= 0.0) || !std::isfinite(a))
    throw InputError("weighted acceleration " + text::FormatNumber(a) + " m/s^2 must be >= 0 and finite");
  struct Band {
    double lo, hi;
    const char* label;
  };
  static const Band bands[] = {{0.0, 0.315, "not uncomfortable"},    {0.315, 0.63, "a little uncomfortable"},
                               {0.5, 1.0, "fairly uncomfortable"},   {0.8, 1.6, "uncomfortable"},
                               {1.25, 2.5, "very uncomfortable"},    {2.0, 1e300, "extremely uncomfortable"}};
  std::vector<std::string> out;
  for (const auto& b : bands)
    if (a >= b.lo && a < b.hi) out.emplace_back(b.label);
  return out;
}

VibrationMeter::VibrationMeter(double fs, const VibrationOptions& o) : fs_(fs), o_(o) {
  if (!(fs > 0.0) || !std::isfinite(fs))
    throw InputError("sample rate " + text::FormatNumber(fs) + " Hz must be > 0");
  if (!(o.integration_time > 0.0) || o.integration_time > 3600.0)
    throw InputError("running r.m.s. integration time " + text::FormatNumber(o.integration_time) +
                     " s is outside (0, 3600] s");
  if (!(o.multiplying_factor > 0.0) || o.multiplying_factor > 10.0)
    throw InputError("multiplying factor k = " + text::FormatNumber(o.multiplying_factor) + " is outside (0, 10]");
  if (!(o.settle_time >= 0.0) || !std::isfinite(o.settle_time))
    throw InputError("settling time " + text::FormatNumber(o.settle_time) + " s must be >= 0");
  first_ = static_cast<std::size_t>(std::llround(o.settle_time * fs));
  window_size_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(o.integration_time * fs)));
  window_.assign(window_size_, 0.0);
}

void VibrationMeter::Add(double a) {
  const std::size_t i = seen_++;
  if (!std::isfinite(a)) throw InputError("acceleration sample " + std::to_string(i) + " is not a finite number");
  if (i < first_) return;
  const std::size_t j = i - first_;  // samples counted before this one
  // Sums with the rectangle rule on the samples: a_w^2 and a_w^4 integrals (ISO 2631-1 6.1 and 6.3.2).
  const double a2 = a * a;
  sum2_ += a2;
  sum4_ += a2 * a2;
  peak_ = std::max(peak_, std::abs(a));
  // Running r.m.s. with linear integration over the last tau (6.3.1); before a full window, over the samples so far.
  double& slot = window_[j % window_size_];
  window_sum_ += a2 - slot;
  slot = a2;
  const std::size_t count = std::min(window_size_, j + 1);
  const double running = o_.multiplying_factor * std::sqrt(std::max(0.0, window_sum_) / static_cast<double>(count));
  if (o_.keep_running_rms) running_.push_back(running);
  if (j + 1 >= window_size_ && running > mtvv_) {
    mtvv_ = running;
    mtvv_time_ = static_cast<double>(i) / fs_;
  }
}

VibrationEvaluation VibrationMeter::Result(Explanation* explain) const {
  if (seen_ < first_ + window_size_)
    throw InputError("vibration signal of " + text::FormatNumber(static_cast<double>(seen_) / fs_) +
                     " s is shorter than the settling time plus one integration time (" +
                     text::FormatNumber(o_.settle_time + o_.integration_time) + " s)");
  const double k = o_.multiplying_factor;
  const double dt = 1.0 / fs_;
  VibrationEvaluation r;
  r.duration = static_cast<double>(seen_ - first_) * dt;
  r.peak = k * peak_;
  r.mtvv = mtvv_;
  r.mtvv_time = mtvv_time_;
  r.running_rms = running_;
  r.weighted_rms = k * std::sqrt(sum2_ * dt / r.duration);
  r.vdv = k * std::pow(sum4_ * dt, 0.25);
  r.crest_factor = r.weighted_rms > 0.0 ? r.peak / r.weighted_rms : 0.0;
  r.mtvv_ratio = r.weighted_rms > 0.0 ? r.mtvv / r.weighted_rms : 0.0;
  r.vdv_ratio = r.weighted_rms > 0.0 ? r.vdv / (r.weighted_rms * std::pow(r.duration, 0.25)) : 0.0;
  r.additional_methods = r.crest_factor > 9.0 || r.mtvv_ratio > 1.5 || r.vdv_ratio > 1.75;
  r.comfort = ComfortReactions(r.weighted_rms);
  if (explain) {
    explain->Section("Evaluation of the weighted acceleration (ISO 2631-1:1997)");
    explain->Add({"Weighted r.m.s. acceleration", "ISO 2631-1 6.1, Eq. 1", "a_w = k [1/T integral a_w(t)^2 dt]^1/2",
                  {{"T", r.duration, "s"}, {"k", k, ""}, {"fs", fs_, "Hz"}}, {"a_w", r.weighted_rms, "m/s^2"},
                  "comfort (Annex C.2.3): " + text::Join(r.comfort, " / ")});
    explain->Add({"Crest factor", "ISO 2631-1 section 6.2.1", "CF = max |a_w| / a_w", {{"max |a_w|", r.peak, "m/s^2"}},
                  {"CF", r.crest_factor, ""}, "the basic method suffices for CF <= 9"});
    explain->Add({"Maximum transient vibration value", "ISO 2631-1 6.3.1, 6.3.3",
                  "MTVV = max over t0 of [1/tau integral from t0 - tau to t0 of a_w^2 dt]^1/2",
                  {{"tau", o_.integration_time, "s"}, {"MTVV / a_w", r.mtvv_ratio, ""}}, {"MTVV", r.mtvv, "m/s^2"},
                  "additional methods when MTVV / a_w > 1.5"});
    explain->Add({"Vibration dose value", "ISO 2631-1 6.3.2, 6.3.3", "VDV = k [integral a_w(t)^4 dt]^1/4",
                  {{"VDV / (a_w T^1/4)", r.vdv_ratio, ""}}, {"VDV", r.vdv, "m/s^1.75"},
                  "additional methods when VDV / (a_w T^1/4) > 1.75"});
  }
  return r;
}

VibrationEvaluation EvaluateWeighted(const std::vector<double>& aw, double fs, const VibrationOptions& o,
                                     Explanation* explain) {
  VibrationMeter meter(fs, o);
  for (double a : aw) meter.Add(a);
  return meter.Result(explain);
}

VibrationEvaluation EvaluateVibration(const std::vector<double>& acceleration, double fs, Weighting w,
                                      const VibrationOptions& o, Explanation* explain) {
  const std::vector<double> aw = ApplyWeighting(acceleration, fs, w);
  if (explain) {
    explain->Section("Frequency weighting");
    explain->Add({"Weighted acceleration", Parameters(w).source, "a_w(t) = W(s) a(t), bilinear biquads",
                  {{"fs", fs, "Hz"}}, {"samples", static_cast<double>(aw.size()), ""}, WeightingName(w) + ": " +
                  Parameters(w).use});
  }
  return EvaluateWeighted(aw, fs, o, explain);
}

}  // namespace chassis::ride
