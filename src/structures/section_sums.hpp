#pragma once
// Private to the structures domain: sums of area moments over rectangles and thin strips, and the properties that
// follow from the second moments (principal axes, section moduli).

#include <algorithm>
#include <cmath>
#include <string>

#include "chassis/structures/section.hpp"

namespace chassis::structures {

/// Area, first and second moments summed about the section's origin, then moved to the centroid (parallel axes).
class RectangleSums {
 public:
  /// A rectangle of width b (y) and height h (z) centred at (yc, zc); sign -1 removes it (a hole).
  void Add(double yc, double zc, double b, double h, double sign) {
    const double a = sign * b * h;
    area_ += a;
    sy_ += a * yc;
    sz_ += a * zc;
    yy_ += sign * h * b * b * b / 12.0 + a * yc * yc;
    zz_ += sign * b * h * h * h / 12.0 + a * zc * zc;
    yz_ += a * yc * zc;
  }
  /// A strip of thickness t centred on the segment p -> q (a rectangle l x t; overlaps at corners are not removed).
  void AddStrip(const SectionPoint& p, const SectionPoint& q, double t) {
    const double dy = q.y - p.y, dz = q.z - p.z;
    const double l = std::hypot(dy, dz);
    const double a = l * t, yc = (p.y + q.y) / 2, zc = (p.z + q.z) / 2;
    area_ += a;
    sy_ += a * yc;
    sz_ += a * zc;
    const double c = dy / l, s = dz / l;  // the strip's own rectangle l x t, turned to (c, s): exact
    yy_ += a * ((c * c * l * l + s * s * t * t) / 12.0 + yc * yc);
    zz_ += a * ((s * s * l * l + c * c * t * t) / 12.0 + zc * zc);
    yz_ += a * (c * s * (l * l - t * t) / 12.0 + yc * zc);
  }
  double CentroidY() const { return sy_ / area_; }
  double CentroidZ() const { return sz_ / area_; }
  /// Area and second moments about the centroid; the rest is left to the shape.
  SectionProperties Properties(const std::string& shape) const {
    SectionProperties s;
    s.shape = shape;
    s.area = area_;
    const double yc = CentroidY(), zc = CentroidZ();
    s.iy = zz_ - area_ * zc * zc;
    s.iz = yy_ - area_ * yc * yc;
    s.iyz = yz_ - area_ * yc * zc;
    if (std::abs(s.iyz) < 1e-12 * (s.iy + s.iz)) s.iyz = 0.0;  // symmetric shapes: rounding only
    return s;
  }

 private:
  double area_ = 0.0, sy_ = 0.0, sz_ = 0.0, yy_ = 0.0, zz_ = 0.0, yz_ = 0.0;
};

/// Principal axes (tan 2a = 2 I_yz / (I_y - I_z)) and the section moduli from the extreme fibres.
inline void FinishSection(SectionProperties& s) {
  const double mean = (s.iy + s.iz) / 2, half = (s.iy - s.iz) / 2;
  const double radius = std::hypot(half, s.iyz);
  s.i1 = mean + radius;
  s.i2 = mean - radius;
  s.principal_angle = radius > 1e-12 * mean ? 0.5 * std::atan2(-2.0 * s.iyz, s.iy - s.iz) : 0.0;
  double ymax = 0.0, zmax = 0.0;
  for (const auto& p : s.fibres) {
    ymax = std::max(ymax, std::abs(p.y));
    zmax = std::max(zmax, std::abs(p.z));
  }
  s.wy = zmax > 0.0 ? s.iy / zmax : 0.0;
  s.wz = ymax > 0.0 ? s.iz / ymax : 0.0;
}

}  // namespace chassis::structures
