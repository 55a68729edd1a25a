#include "chassis/io/road_profile_file.hpp"

#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/io/csv.hpp"

namespace chassis::io {
namespace {

ride::RoadProfile FromTable(const CsvTable& t, double spacing) {
  const std::size_t npos = static_cast<std::size_t>(-1);
  const std::vector<std::string> distance_names = {"distance_m", "distance", "x_m", "x"};
  const std::vector<std::string> metre_names = {"height_m", "height", "z_m", "z", "elevation_m", "elevation"};
  const std::vector<std::string> mm_names = {"height_mm", "z_mm", "elevation_mm"};
  const std::size_t xc = t.FindColumn(distance_names);
  if (xc == npos)
    throw InputError(t.source + ": no distance column; name it one of " + text::Join(distance_names) +
                     " (the header has " + text::Join(t.header) + ")");
  std::size_t zc = t.FindColumn(metre_names);
  double scale = 1.0;
  if (zc == npos) {
    zc = t.FindColumn(mm_names);
    scale = 1e-3;
  }
  if (zc == npos)
    throw InputError(t.source + ": no elevation column; name it one of " + text::Join(metre_names) + " (m) or " +
                     text::Join(mm_names) + " (mm) (the header has " + text::Join(t.header) + ")");
  std::vector<double> x, z;
  x.reserve(t.rows.size());
  z.reserve(t.rows.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (!x.empty() && !(t.rows[i][xc] > x.back()))
      throw InputError(t.source + ":" + std::to_string(t.lines[i]) + ": distance " +
                       text::FormatNumber(t.rows[i][xc]) + " m does not increase (previous " +
                       text::FormatNumber(x.back()) + " m)");
    x.push_back(t.rows[i][xc]);
    z.push_back(t.rows[i][zc] * scale);
  }
  if (x.size() < 2) throw InputError(t.source + ": a road profile needs at least two points");
  if (!(spacing >= 0.0) || !std::isfinite(spacing))
    throw InputError("road profile spacing " + text::FormatNumber(spacing) + " m must be >= 0");
  try {
    return ride::ResampleProfile(x, z, spacing);
  } catch (const InputError& e) {
    throw InputError(t.source + ": " + e.what());
  }
}

}  // namespace

ride::RoadProfile ReadRoadProfileCsv(const std::string& path, double spacing) {
  return FromTable(ReadCsv(path), spacing);
}

ride::RoadProfile ParseRoadProfileCsv(std::string_view text, const std::string& source, double spacing) {
  return FromTable(ParseCsv(text, source), spacing);
}

}  // namespace chassis::io
