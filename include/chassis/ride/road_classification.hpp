#pragma once
/// @file
/// Classification of a measured (or generated) road profile into the ISO 8608 classes: the displacement PSD is
/// estimated by Welch's method, averaged in one-third-octave bands of spatial frequency inside the ISO band
/// 0.011-2.83 cycles/m, and fitted in log-log coordinates by the ISO form G_d(n) = G_d(n0) (n/n0)^-w, both with
/// w fixed at 2 (which gives the class) and with w free (the road's own waviness).

#include <vector>

#include "chassis/core/explain.hpp"
#include "chassis/ride/road_profile.hpp"
#include "chassis/ride/road_roughness.hpp"

namespace chassis::ride {

struct ClassificationOptions {
  double n_min = kIsoBandLow;    ///< cycles/m, lowest band used, > 0
  double n_max = kIsoBandHigh;   ///< cycles/m, highest band used
  double segment_length = 0.0;   ///< m per Welch segment; 0 picks about 2 / n_min (at least 8 segments if it can)
};

/// One one-third-octave band of the estimate.
struct SpectrumBand {
  double centre = 0.0;     ///< cycles/m, n0 2^(j/3)
  double psd = 0.0;        ///< m^3, mean of the estimate in the band
  std::size_t bins = 0;    ///< estimate bins averaged
};

struct RoadClassification {
  RoadClass road_class = RoadClass::kA;  ///< from G_d(n0) with w = 2
  double gd_n0 = 0.0;                    ///< m^3, fitted with w = 2
  double fitted_gd_n0 = 0.0;             ///< m^3, fitted with w free
  double fitted_waviness = 0.0;          ///< w of the free fit
  double rms_elevation = 0.0;            ///< m, r.m.s. of the profile about its mean
  std::vector<SpectrumBand> bands;       ///< the bands fitted
  std::vector<double> frequency;         ///< cycles/m, the Welch estimate
  std::vector<double> psd;               ///< m^3
  std::size_t segments = 0;              ///< Welch segments averaged
};

/// Classifies a profile.
/// @throws chassis::InputError when the profile is too short or too coarse to cover at least three bands of the
///         requested range (the message says which length or spacing it needs)
RoadClassification ClassifyProfile(const RoadProfile& p, const ClassificationOptions& o = {},
                                   Explanation* explain = nullptr);

}  // namespace chassis::ride
