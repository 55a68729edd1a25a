#include "chassis/nvh/band_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/ride/spectral_estimate.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

BandSpectrum FftBandLevels(const std::vector<double>& signal, double sample_rate, const std::vector<OctaveBand>& bands,
                           double resolution) {
  detail::CheckRange("sample rate", sample_rate, 1000.0, 1e6, "Hz");
  if (signal.size() < 64)
    throw InputError("band spectrum: the signal has " + std::to_string(signal.size()) + " samples; give at least 64");
  double narrowest = 1e300;
  for (const OctaveBand& b : bands) {
    if (b.upper >= 0.5 * sample_rate)
      throw InputError("band spectrum: the band at " + text::FormatNumber(b.nominal) + " Hz reaches above the Nyquist "
                       "frequency " + text::FormatNumber(0.5 * sample_rate) + " Hz");
    narrowest = std::min(narrowest, b.upper - b.lower);
  }
  const double wanted = resolution > 0.0 ? resolution : narrowest / 4.0;
  if (resolution != 0.0) detail::CheckPositive("resolution", resolution, 0.5 * sample_rate, "Hz");
  // Segment length: the smallest power of two with fs / M <= wanted, capped so that 4 segments fit (N >= 2.5 M).
  std::size_t m = 16;
  while (sample_rate / static_cast<double>(m) > wanted && 5 * (2 * m) <= 2 * signal.size() && m < (1u << 24)) m *= 2;
  while (m > 16 && 5 * m > 2 * signal.size()) m /= 2;
  const ride::PsdEstimate e = ride::WelchPsd(signal, 1.0 / sample_rate, m);
  BandSpectrum s;
  s.resolution = e.resolution;
  s.segments = e.segments;
  s.mean_square.assign(bands.size(), 0.0);
  const double df = e.resolution;
  for (std::size_t i = 0; i < bands.size(); ++i) {
    // Bins k with [f_k - df/2, f_k + df/2] touching the band; bin k is at index k - 1 of the estimate.
    const auto first = static_cast<std::size_t>(std::max(1.0, std::floor(bands[i].lower / df - 0.5)));
    const auto last = static_cast<std::size_t>(std::ceil(bands[i].upper / df + 0.5));
    double sum = 0.0;
    for (std::size_t k = first; k <= last && k <= e.psd.size(); ++k) {
      const double f = static_cast<double>(k) * df;
      const double overlap = std::min(f + df / 2, bands[i].upper) - std::max(f - df / 2, bands[i].lower);
      if (overlap > 0.0) sum += e.psd[k - 1] * overlap;
    }
    s.mean_square[i] = sum;
  }
  s.frequency = e.frequency;
  s.psd = e.psd;
  return s;
}

}  // namespace chassis::nvh
