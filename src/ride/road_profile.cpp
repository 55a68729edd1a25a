#include "chassis/ride/road_profile.hpp"

#include <algorithm>
#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::ride {

void CheckRoadProfile(const RoadProfile& p) {
  if (!(p.spacing > 0.0) || !std::isfinite(p.spacing))
    throw InputError("road profile spacing " + text::FormatNumber(p.spacing) + " m must be > 0");
  if (!std::isfinite(p.start)) throw InputError("road profile start distance must be finite");
  if (p.heights.size() < 2)
    throw InputError("road profile has " + std::to_string(p.heights.size()) + " samples; it needs at least two");
  for (std::size_t i = 0; i < p.heights.size(); ++i)
    if (!std::isfinite(p.heights[i]))
      throw InputError("road profile height at sample " + std::to_string(i) + " is not a finite number");
}

double ProfileLength(const RoadProfile& p) {
  return p.heights.empty() ? 0.0 : static_cast<double>(p.heights.size() - 1) * p.spacing;
}

double HeightAt(const RoadProfile& p, double x) {
  const double u = (x - p.start) / p.spacing;
  if (!(u > 0.0)) return p.heights.front();
  const auto last = p.heights.size() - 1;
  if (u >= static_cast<double>(last)) return p.heights.back();
  const auto i = static_cast<std::size_t>(u);
  const double t = u - static_cast<double>(i);
  return p.heights[i] + t * (p.heights[i + 1] - p.heights[i]);
}

RoadProfile FlatRoad(double length, double spacing) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw InputError("road spacing " + text::FormatNumber(spacing) + " m must be > 0");
  if (!(length > 0.0) || !std::isfinite(length))
    throw InputError("road length " + text::FormatNumber(length) + " m must be > 0");
  const double count = std::ceil(length / spacing - 1e-6) + 1.0;  // a millionth of a spacing is rounding
  if (count > 1e8)
    throw InputError("road of " + text::FormatNumber(length) + " m at " + text::FormatNumber(spacing) +
                     " m spacing would need more than 10^8 samples; use a coarser spacing or a shorter road");
  RoadProfile p;
  p.spacing = spacing;
  p.heights.assign(static_cast<std::size_t>(count), 0.0);
  return p;
}

RoadProfile ResampleProfile(const std::vector<double>& x, const std::vector<double>& z, double spacing) {
  if (x.size() != z.size()) throw InputError("road profile: distance and height columns differ in length");
  if (x.size() < 2) throw InputError("road profile has fewer than two points");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(z[i]))
      throw InputError("road profile point " + std::to_string(i + 1) + " is not a finite number");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw InputError("road profile distances must increase: point " + std::to_string(i + 1) + " at " +
                       text::FormatNumber(x[i]) + " m follows " + text::FormatNumber(x[i - 1]) + " m");
  }
  if (spacing == 0.0) {
    std::vector<double> d(x.size() - 1);
    for (std::size_t i = 1; i < x.size(); ++i) d[i - 1] = x[i] - x[i - 1];
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    spacing = d[d.size() / 2];
  }
  const double length = x.back() - x.front();
  RoadProfile p = FlatRoad(length, spacing);
  p.start = x.front();
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.heights.size(); ++i) {
    const double xi = std::min(SampleDistance(p, i), x.back());
    while (k + 2 < x.size() && x[k + 1] < xi) ++k;
    const double t = std::clamp((xi - x[k]) / (x[k + 1] - x[k]), 0.0, 1.0);
    p.heights[i] = z[k] + t * (z[k + 1] - z[k]);
  }
  return p;
}

ProfileStatistics Statistics(const RoadProfile& p) {
  ProfileStatistics s;
  if (p.heights.empty()) return s;
  double sum = 0.0;
  s.min = s.max = p.heights.front();
  for (double h : p.heights) {
    sum += h;
    s.min = std::min(s.min, h);
    s.max = std::max(s.max, h);
  }
  s.mean = sum / static_cast<double>(p.heights.size());
  double sq = 0.0;
  for (double h : p.heights) sq += (h - s.mean) * (h - s.mean);
  s.rms = std::sqrt(sq / static_cast<double>(p.heights.size()));
  return s;
}

}  // namespace chassis::ride
