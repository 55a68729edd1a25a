// Thin-walled sections given by the mid-lines of their walls (section.hpp): closed cells by Bredt-Batho, open
// sections by Saint-Venant.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/core/text.hpp"
#include "chassis/structures/section.hpp"
#include "structures/section_sums.hpp"

namespace chassis::structures {
namespace {

constexpr std::size_t kMaxWalls = 10000;

// Every wall finite, of positive length and of a thickness in (0, a quarter of the walls' total length] (thin
// against the section); the sums of its strips.
RectangleSums SumWalls(const std::string& shape, const std::vector<ThinWall>& walls, std::size_t min_walls) {
  if (walls.size() < min_walls || walls.size() > kMaxWalls)
    throw InputError(shape + ": " + std::to_string(walls.size()) + " walls; give between " +
                     std::to_string(min_walls) + " and " + std::to_string(kMaxWalls));
  double total = 0.0;
  for (const auto& w : walls) total += std::hypot(w.to.y - w.from.y, w.to.z - w.from.z);
  RectangleSums sums;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const ThinWall& w = walls[i];
    const double l = std::hypot(w.to.y - w.from.y, w.to.z - w.from.z);
    const std::string which = shape + " wall " + std::to_string(i + 1);
    for (double v : {w.from.y, w.from.z, w.to.y, w.to.z})
      if (!std::isfinite(v) || std::abs(v) > 10.0)
        throw InputError(which + ": a point is not finite or lies beyond 10 m from the origin");
    if (!(l > 0.0)) throw InputError(which + " has zero length (its two points coincide)");
    ParameterChecker c;
    c.InRange(which + " thickness", w.thickness, Range{0.0, total / 4, false, true}, units::Dimension::kLength, "mm");
    c.ThrowIfAny();
    sums.AddStrip(w.from, w.to, w.thickness);
  }
  return sums;
}

// Shear areas of thin walls: each carries the shear along its own direction, sum(t l cos^2).
void ShearAreas(SectionProperties& s, const std::vector<ThinWall>& walls) {
  s.shear_area_y = s.shear_area_z = 0.0;
  for (const auto& w : walls) {
    const double dy = w.to.y - w.from.y, dz = w.to.z - w.from.z;
    const double l = std::hypot(dy, dz);
    s.shear_area_y += w.thickness * dy * dy / l;
    s.shear_area_z += w.thickness * dz * dz / l;
  }
  // A wall set with no wall along one direction (a flat strip) still shears a little: the thin-line model has no
  // stiffness there, so the shear area falls back to the 5/6 A of a solid strip rather than zero.
  if (s.shear_area_y <= 1e-9 * s.area) s.shear_area_y = 5.0 / 6.0 * s.area;
  if (s.shear_area_z <= 1e-9 * s.area) s.shear_area_z = 5.0 / 6.0 * s.area;
}

void Fibres(SectionProperties& s, const std::vector<ThinWall>& walls, const RectangleSums& sums) {
  const double yc = sums.CentroidY(), zc = sums.CentroidZ();
  for (const auto& w : walls) {
    s.fibres.push_back({w.from.y - yc, w.from.z - zc});
    s.fibres.push_back({w.to.y - yc, w.to.z - zc});
  }
}

}  // namespace

SectionProperties ThinWalledClosed(const std::vector<ThinWall>& walls) {
  const std::string shape = "thin_walled_closed";
  const RectangleSums sums = SumWalls(shape, walls, 3);
  // One closed cell: each wall starts where the one before it ends, the last returns to the first.
  double size = 0.0, enclosed = 0.0, path = 0.0, t_min = walls.front().thickness;
  for (const auto& w : walls) size = std::max({size, std::abs(w.from.y), std::abs(w.from.z)});
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const ThinWall& w = walls[i];
    const ThinWall& next = walls[(i + 1) % walls.size()];
    if (std::hypot(next.from.y - w.to.y, next.from.z - w.to.z) > 1e-9 * std::max(size, 1e-3))
      throw InputError(shape + ": wall " + std::to_string(i + 1) + " ends at (" + text::FormatNumber(w.to.y * 1e3) +
                       ", " + text::FormatNumber(w.to.z * 1e3) + ") mm but wall " +
                       std::to_string((i + 1) % walls.size() + 1) + " begins at (" +
                       text::FormatNumber(next.from.y * 1e3) + ", " + text::FormatNumber(next.from.z * 1e3) +
                       ") mm: the walls must form one closed cell, in order");
    enclosed += w.from.y * w.to.z - w.to.y * w.from.z;  // shoelace
    path += std::hypot(w.to.y - w.from.y, w.to.z - w.from.z) / w.thickness;
    t_min = std::min(t_min, w.thickness);
  }
  const double am = std::abs(enclosed) / 2;
  if (!(am > 1e-12 * size * size + 1e-15))
    throw InputError(shape + ": the walls enclose no area; a closed section needs a cell (use thin_walled_open for "
                             "a section without one)");
  SectionProperties s = sums.Properties(shape);
  s.j = 4.0 * am * am / path;  // Bredt-Batho
  s.wt = 2.0 * am * t_min;     // tau_max = T / (2 A_m t_min)
  ShearAreas(s, walls);
  Fibres(s, walls, sums);
  FinishSection(s);
  return s;
}

SectionProperties ThinWalledOpen(const std::vector<ThinWall>& walls) {
  const std::string shape = "thin_walled_open";
  const RectangleSums sums = SumWalls(shape, walls, 1);
  SectionProperties s = sums.Properties(shape);
  double t_max = 0.0;
  for (const auto& w : walls) {
    s.j += std::hypot(w.to.y - w.from.y, w.to.z - w.from.z) * std::pow(w.thickness, 3) / 3.0;  // Saint-Venant
    t_max = std::max(t_max, w.thickness);
  }
  s.wt = s.j / t_max;  // tau_max = T t_max / J
  ShearAreas(s, walls);
  Fibres(s, walls, sums);
  FinishSection(s);
  return s;
}

}  // namespace chassis::structures
