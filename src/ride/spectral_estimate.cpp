#include "chassis/ride/spectral_estimate.hpp"

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "ride/fft.hpp"

namespace chassis::ride {

PsdEstimate WelchPsd(const std::vector<double>& x, double dt, std::size_t m) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InputError("PSD estimate: sample interval " + text::FormatNumber(dt) + " must be > 0");
  if (x.size() < 16)
    throw InputError("PSD estimate needs at least 16 samples; the signal has " + std::to_string(x.size()));
  for (double v : x)
    if (!std::isfinite(v)) throw InputError("PSD estimate: the signal has a non-finite sample");
  if (m == 0) {
    // The largest power of two with at least 8 half-overlapping segments: K = floor(2 (N - M) / M) + 1 >= 8,
    // that is N >= 4.5 M.
    m = 16;
    while (9 * (2 * m) <= 2 * x.size()) m *= 2;
  }
  if (m < 16 || m % 2 || m > x.size())
    throw InputError("PSD estimate: segment of " + std::to_string(m) + " samples must be even, >= 16 and at most the " +
                     std::to_string(x.size()) + " samples of the signal");

  std::vector<double> window(m);
  double window_power = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    window[j] = 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(j) / static_cast<double>(m)));
    window_power += window[j] * window[j];
  }
  PsdEstimate e;
  e.segment_samples = m;
  e.resolution = 1.0 / (static_cast<double>(m) * dt);
  const std::size_t bins = m / 2 - 1;
  e.frequency.resize(bins);
  e.psd.assign(bins, 0.0);
  for (std::size_t k = 1; k <= bins; ++k) e.frequency[k - 1] = static_cast<double>(k) * e.resolution;

  detail::ForwardPlan plan(m);
  std::vector<double> segment(m);
  const std::size_t hop = m / 2;
  for (std::size_t start = 0; start + m <= x.size(); start += hop) {
    double mean = 0.0;
    for (std::size_t j = 0; j < m; ++j) mean += x[start + j];
    mean /= static_cast<double>(m);
    for (std::size_t j = 0; j < m; ++j) segment[j] = (x[start + j] - mean) * window[j];
    const auto& X = plan.Execute(segment);
    for (std::size_t k = 1; k <= bins; ++k) e.psd[k - 1] += std::norm(X[k]);
    ++e.segments;
  }
  const double scale = 2.0 * dt / window_power / static_cast<double>(e.segments);
  for (double& g : e.psd) g *= scale;
  return e;
}

}  // namespace chassis::ride
