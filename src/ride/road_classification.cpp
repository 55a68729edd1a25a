#include "chassis/ride/road_classification.hpp"

#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/ride/spectral_estimate.hpp"

namespace chassis::ride {

RoadClassification ClassifyProfile(const RoadProfile& p, const ClassificationOptions& o, Explanation* explain) {
  CheckRoadProfile(p);
  if (!(o.n_min > 0.0) || !(o.n_max > o.n_min))
    throw InputError("classification band [" + text::FormatNumber(o.n_min) + ", " + text::FormatNumber(o.n_max) +
                     "] cycles/m must satisfy 0 < n_min < n_max");
  const std::size_t n = p.heights.size();
  // Segment: a power of two of about 2 / n_min metres (two cycles of the longest wave), shortened until at least
  // 8 half-overlapping segments fit, but never below 16 samples.
  std::size_t m = 16;
  const double wanted = o.segment_length > 0.0 ? o.segment_length : 2.0 / o.n_min;
  while (static_cast<double>(m) * p.spacing < wanted) m *= 2;
  while (m > 16 && 9 * m > 2 * n) m /= 2;
  if (m > n) throw InputError("road profile of " + std::to_string(n) + " samples is too short to classify");
  const PsdEstimate e = WelchPsd(p.heights, p.spacing, m);

  RoadClassification r;
  r.frequency = e.frequency;
  r.psd = e.psd;
  r.segments = e.segments;
  r.rms_elevation = Statistics(p).rms;
  // One-third-octave bands centred on n0 2^(j/3). Bins below 2 resolutions are distorted by the window and the
  // mean removal, and the top of the estimate by aliasing of unresolved roughness; both are left out.
  const double lo_limit = std::max(o.n_min, 2.0 * e.resolution);
  const double hi_limit = std::min(o.n_max, 0.5 * e.frequency.back());
  for (int j = -40; j <= 40; ++j) {
    const double centre = kIsoReferenceSpatialFrequency * std::pow(2.0, j / 3.0);
    const double lo = centre * std::pow(2.0, -1.0 / 6.0), hi = centre * std::pow(2.0, 1.0 / 6.0);
    if (centre < lo_limit || centre > hi_limit) continue;
    SpectrumBand b{centre, 0.0, 0};
    for (std::size_t k = 0; k < e.frequency.size(); ++k)
      if (e.frequency[k] >= lo && e.frequency[k] < hi) {
        b.psd += e.psd[k];
        ++b.bins;
      }
    if (b.bins == 0) continue;
    b.psd /= static_cast<double>(b.bins);
    r.bands.push_back(b);
  }
  if (r.bands.size() < 3)
    throw InputError("road profile of " + text::FormatNumber(ProfileLength(p)) + " m at " +
                     text::FormatNumber(p.spacing) + " m spacing covers fewer than three one-third-octave bands of [" +
                     text::FormatNumber(o.n_min) + ", " + text::FormatNumber(o.n_max) +
                     "] cycles/m; classify a longer profile (at least " + text::FormatNumber(18.0 / o.n_min) +
                     " m) with a spacing of at most " + text::FormatNumber(0.25 / o.n_max) + " m");

  for (const auto& b : r.bands)
    if (!(b.psd > 0.0))
      throw InputError("road profile has no roughness at " + text::FormatNumber(b.centre) +
                       " cycles/m (a flat or constant profile cannot be classified)");

  // Least squares in log10: y = log G, u = log(n / n0). With w = 2: log G_d(n0) = mean(y + 2 u).
  double su = 0.0, sy = 0.0, suu = 0.0, suy = 0.0, s2 = 0.0;
  const double count = static_cast<double>(r.bands.size());
  for (const auto& b : r.bands) {
    const double u = std::log10(b.centre / kIsoReferenceSpatialFrequency), y = std::log10(b.psd);
    su += u;
    sy += y;
    suu += u * u;
    suy += u * y;
    s2 += y + kIsoWaviness * u;
  }
  r.gd_n0 = std::pow(10.0, s2 / count);
  const double slope = (count * suy - su * sy) / (count * suu - su * su);
  r.fitted_waviness = -slope;
  r.fitted_gd_n0 = std::pow(10.0, (sy - slope * su) / count);
  r.road_class = ClassifyRoughness(r.gd_n0);

  if (explain) {
    explain->Section("Road classification (ISO 8608)");
    explain->Add({"Displacement PSD of the profile", "Welch 1967, Hann window, half overlap",
                  "G(n_k) = 2 dx |sum w_j z_j e^(-2 pi i j k / M)|^2 / sum w_j^2, averaged over K segments",
                  {{"dx", p.spacing, "m"}, {"M dx", static_cast<double>(m) * p.spacing, "m"},
                   {"K", static_cast<double>(e.segments), ""}},
                  {"sigma_z", r.rms_elevation * 1e3, "mm"}, "r.m.s. elevation of the whole profile"});
    explain->Add({"Fit with the ISO waviness", "ISO 8608, w = 2",
                  "log G_d(n0) = mean over bands of [log G_j + w log(n_j / n0)]",
                  {{"bands", count, ""}, {"n low", r.bands.front().centre, "cycles/m"},
                   {"n high", r.bands.back().centre, "cycles/m"}},
                  {"G_d(n0)", r.gd_n0 * 1e6, "1e-6 m^3"}, "class " + RoadClassName(r.road_class)});
    explain->Add({"Fit with free waviness", "least squares in log-log", "log G_j = log G_d(n0) - w log(n_j / n0)",
                  {{"G_d(n0)", r.fitted_gd_n0 * 1e6, "1e-6 m^3"}}, {"w", r.fitted_waviness, ""}, ""});
  }
  return r;
}

}  // namespace chassis::ride
