#include "chassis/nvh/time_weighting.hpp"

#include <cmath>
#include <string>

#include "chassis/core/error.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

std::string_view TimeWeightingName(TimeWeighting w) {
  switch (w) {
    case TimeWeighting::kFast: return "F";
    case TimeWeighting::kSlow: return "S";
    case TimeWeighting::kImpulse: return "I";
  }
  return "F";
}

TimeWeighting ParseTimeWeighting(std::string_view t) {
  if (t == "F" || t == "f" || t == "fast") return TimeWeighting::kFast;
  if (t == "S" || t == "s" || t == "slow") return TimeWeighting::kSlow;
  if (t == "I" || t == "i" || t == "impulse") return TimeWeighting::kImpulse;
  throw InputError("time weighting \"" + std::string(t) + "\": give F (fast, 125 ms), S (slow, 1 s) or I (impulse)");
}

double TimeConstant(TimeWeighting w) {
  switch (w) {
    case TimeWeighting::kFast: return 0.125;
    case TimeWeighting::kSlow: return 1.0;
    case TimeWeighting::kImpulse: return 0.035;
  }
  return 0.125;
}

std::vector<double> TimeWeightedMeanSquare(const std::vector<double>& p, double sample_rate, TimeWeighting w) {
  std::vector<double> y;
  TimeWeightedMeanSquare(p, sample_rate, w, y);
  return y;
}

void TimeWeightedMeanSquare(const std::vector<double>& p, double sample_rate, TimeWeighting w,
                            std::vector<double>& y) {
  detail::CheckRange("sample rate", sample_rate, 100.0, 1e6, "Hz");
  const double dt = 1.0 / sample_rate;
  const double decay = std::exp(-dt / TimeConstant(w));
  const double gain = -std::expm1(-dt / TimeConstant(w));
  y.resize(p.size());
  double state = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p[i]))
      throw InputError("pressure sample " + std::to_string(i) + " is not a finite number");
    state = state * decay + gain * p[i] * p[i];
    y[i] = state;
  }
  if (w == TimeWeighting::kImpulse) {
    // Peak detector: follows a rising mean square at once, falls with the 1.5 s time constant.
    const double fall = std::exp(-dt / 1.5);
    double held = 0.0;
    for (double& v : y) {
      held = v > held * fall ? v : held * fall;
      v = held;
    }
  }
}

}  // namespace chassis::nvh
