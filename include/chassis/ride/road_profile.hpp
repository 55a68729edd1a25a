#pragma once
/// @file
/// A road profile: elevation against distance along one wheel track, sampled at a uniform spacing. Generated
/// profiles (road_synthesis.hpp), discrete events (road_events.hpp) and measured profiles (io/road_profile_file.hpp)
/// all arrive in this form; the ride models read it through HeightAt.

#include <vector>

namespace chassis::ride {

/// Elevation z(x) of one track, z up (ISO 8855), at x = start + i spacing, i = 0..heights.size()-1.
struct RoadProfile {
  double start = 0.0;           ///< m, distance of the first sample
  double spacing = 0.05;        ///< m between samples, > 0
  std::vector<double> heights;  ///< m, at least two samples, finite
};

/// Checks spacing and samples.
/// @throws chassis::InputError when the spacing is not positive, there are fewer than two samples, or a height is
///         not finite
void CheckRoadProfile(const RoadProfile& p);

/// Length covered by the samples, (size - 1) spacing, in m.
double ProfileLength(const RoadProfile& p);

/// Distance of sample i, start + i spacing, in m.
inline double SampleDistance(const RoadProfile& p, std::size_t i) { return p.start + static_cast<double>(i) * p.spacing; }

/// Elevation at x by linear interpolation between samples; held at the end values outside the profile.
/// No range check (it is called in the integration loop); the profile must have passed CheckRoadProfile.
double HeightAt(const RoadProfile& p, double x);

/// A flat road of the given length.
/// @throws chassis::InputError when length or spacing is not positive, or there would be more than 10^8 samples
RoadProfile FlatRoad(double length, double spacing);

/// Resamples scattered points (x strictly increasing) to a uniform spacing by linear interpolation, from x.front()
/// to x.back(). Used for measured profiles.
/// @param spacing  m, > 0; when 0, the median spacing of the points is used
/// @throws chassis::InputError on fewer than two points, x not increasing, or a non-finite value
RoadProfile ResampleProfile(const std::vector<double>& x, const std::vector<double>& z, double spacing = 0.0);

/// Mean and r.m.s. about the mean of the heights, in m.
struct ProfileStatistics {
  double mean = 0.0;
  double rms = 0.0;
  double min = 0.0;
  double max = 0.0;
};
ProfileStatistics Statistics(const RoadProfile& p);

}  // namespace chassis::ride
