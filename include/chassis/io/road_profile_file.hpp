#pragma once
/// @file
/// Measured road profiles from CSV (book section 3.12.1): one column of distance along the track and one of
/// elevation, with a header row naming them. Accepted names: distance as `distance_m`, `distance`, `x_m`, `x`;
/// elevation as `height_m`, `height`, `z_m`, `z`, `elevation_m`, `elevation` (metres), or `height_mm`, `z_mm`,
/// `elevation_mm` (millimetres). Distances must increase; the points are resampled to a uniform spacing by linear
/// interpolation (ride::ResampleProfile).

#include <string>
#include <string_view>

#include "chassis/ride/road_profile.hpp"

namespace chassis::io {

/// Reads a profile file.
/// @param spacing  m between resampled points, > 0; 0 keeps the median spacing of the file
/// @throws chassis::InputError naming file:line for a bad cell, the columns there are when a column is missing,
///         and the point where distances stop increasing
ride::RoadProfile ReadRoadProfileCsv(const std::string& path, double spacing = 0.0);

/// The same from CSV text; `source` names it in messages.
ride::RoadProfile ParseRoadProfileCsv(std::string_view text, const std::string& source, double spacing = 0.0);

}  // namespace chassis::io
