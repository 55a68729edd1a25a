#include "chassis/nvh/sound_level_meter.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/nvh/sound_field.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

double MeanSquareLevel(double mean_square) {
  const double floor = kReferencePressure * kReferencePressure * 1e-10;  // -100 dB
  return 10.0 * std::log10(std::max(mean_square, floor) / (kReferencePressure * kReferencePressure));
}

namespace {

double MeanSquare(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return s / static_cast<double>(x.size());
}

// The level exceeded for `percent` % of the values (nth_element on a copy: O(n)).
double Exceeded(std::vector<double> ms, double percent) {
  const std::size_t k = static_cast<std::size_t>(std::floor((1.0 - percent / 100.0) * static_cast<double>(ms.size() - 1)));
  std::nth_element(ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(k), ms.end());
  return MeanSquareLevel(ms[k]);
}

}  // namespace

SoundLevels MeasureSoundLevels(const std::vector<double>& pressure, double sample_rate,
                               const SoundLevelOptions& o) {
  detail::CheckRange("sample rate", sample_rate, 8000.0, 1e6, "Hz");
  const double duration = static_cast<double>(pressure.size()) / sample_rate;
  if (duration < 0.01)
    throw InputError("the signal lasts " + text::FormatNumber(duration) + " s (" + std::to_string(pressure.size()) +
                     " samples at " + text::FormatNumber(sample_rate) + " Hz): give at least 0.01 s");
  detail::CheckRange("level interval", o.level_interval, 1.0 / sample_rate, 10.0, "s");
  for (std::size_t i = 0; i < pressure.size(); ++i)
    if (!std::isfinite(pressure[i])) throw InputError("pressure sample " + std::to_string(i) + " is not a finite number");

  SoundLevels r;
  r.duration = duration;
  const std::vector<double> weighted = ApplyWeighting(o.frequency, pressure, sample_rate);
  r.leq = MeanSquareLevel(MeanSquare(weighted));
  r.leq_z = MeanSquareLevel(MeanSquare(pressure));
  r.leq_c = o.frequency == FrequencyWeighting::kC ? r.leq
                                                  : MeanSquareLevel(MeanSquare(ApplyWeighting(FrequencyWeighting::kC,
                                                                                              pressure, sample_rate)));
  r.sel = r.leq + 10.0 * std::log10(duration);
  {
    const std::vector<double> pk = o.peak == o.frequency ? weighted : ApplyWeighting(o.peak, pressure, sample_rate);
    double m = 0.0;
    for (double v : pk) m = std::max(m, std::abs(v));
    r.peak = MeanSquareLevel(m * m);
  }
  std::vector<double> ms = TimeWeightedMeanSquare(weighted, sample_rate, o.time);
  // The level against time, sampled at the end of each interval.
  const std::size_t step = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(o.level_interval * sample_rate)));
  for (std::size_t i = step - 1; i < ms.size(); i += step) {
    r.time.push_back(static_cast<double>(i + 1) / sample_rate);
    r.level.push_back(MeanSquareLevel(ms[i]));
  }
  // L_max over every sample (starting from rest can only lower a reading); L_min and the percentiles after the
  // settling of the meter.
  r.max = MeanSquareLevel(*std::max_element(ms.begin(), ms.end()));
  const double tau = TimeConstant(o.time == TimeWeighting::kImpulse ? TimeWeighting::kFast : o.time);
  const std::size_t skip = duration > 15.0 * tau ? static_cast<std::size_t>(10.0 * tau * sample_rate) : 0;
  ms.erase(ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(skip));
  r.min = MeanSquareLevel(*std::min_element(ms.begin(), ms.end()));
  r.l10 = Exceeded(ms, 10.0);
  r.l50 = Exceeded(ms, 50.0);
  r.l90 = Exceeded(ms, 90.0);
  return r;
}

}  // namespace chassis::nvh
