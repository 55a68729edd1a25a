#include "chassis/structures/section.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "structures/section_sums.hpp"

namespace chassis::structures {
namespace {

using units::Dimension;

constexpr double kMaxSize = 10.0;  // m: no vehicle member is wider

void CheckLength(ParameterChecker& c, const std::string& key, double v, double max, bool max_inclusive = true) {
  c.InRange(key, v, Range{0.0, max, false, max_inclusive}, Dimension::kLength, "mm");
}

// Cowper's (1966) shear coefficient of a hollow circle at nu = 0.3, m = d / D.
double CowperRoundTube(double m) {
  constexpr double nu = 0.3;
  const double a = (1.0 + m * m) * (1.0 + m * m);
  return 6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m * m);
}

}  // namespace

SectionProperties RoundTube(double outer_diameter, double wall) {
  ParameterChecker c;
  CheckLength(c, "round_tube outer_diameter", outer_diameter, kMaxSize);
  c.ThrowIfAny();
  CheckLength(c, "round_tube wall", wall, outer_diameter / 2);
  c.ThrowIfAny();
  const double d = outer_diameter - 2.0 * wall;
  const double d4 = std::pow(outer_diameter, 4) - std::pow(d, 4);
  SectionProperties s;
  s.shape = d > 0.0 ? "round_tube" : "solid_round";
  s.area = kPi / 4.0 * (outer_diameter * outer_diameter - d * d);
  s.iy = s.iz = kPi / 64.0 * d4;
  s.j = kPi / 32.0 * d4;
  const double k = d > 0.0 ? CowperRoundTube(d / outer_diameter) : 0.9;
  s.shear_area_y = s.shear_area_z = k * s.area;
  const double r = outer_diameter / 2;
  s.round = true;
  s.fibres = {{r, 0.0}, {0.0, r}, {-r, 0.0}, {0.0, -r}};
  s.wt = s.j / r;
  FinishSection(s);
  return s;
}

SectionProperties SolidRound(double diameter) {
  ParameterChecker c;
  CheckLength(c, "solid_round diameter", diameter, kMaxSize);
  c.ThrowIfAny();
  return RoundTube(diameter, diameter / 2);
}

SectionProperties RectangularTube(double width, double height, double wall) {
  ParameterChecker c;
  CheckLength(c, "rectangular_tube width", width, kMaxSize);
  CheckLength(c, "rectangular_tube height", height, kMaxSize);
  c.ThrowIfAny();
  CheckLength(c, "rectangular_tube wall", wall, std::min(width, height) / 2, false);
  c.ThrowIfAny();
  RectangleSums sums;
  sums.Add(0.0, 0.0, width, height, +1.0);
  sums.Add(0.0, 0.0, width - 2 * wall, height - 2 * wall, -1.0);
  SectionProperties s = sums.Properties("rectangular_tube");
  const double am = (width - wall) * (height - wall);
  s.j = 4.0 * am * am * wall / (2.0 * (width - wall) + 2.0 * (height - wall));
  s.wt = 2.0 * am * wall;
  s.shear_area_z = 2.0 * (height - 2 * wall) * wall;
  s.shear_area_y = 2.0 * (width - 2 * wall) * wall;
  s.fibres = {{width / 2, height / 2}, {-width / 2, height / 2}, {-width / 2, -height / 2}, {width / 2, -height / 2}};
  FinishSection(s);
  return s;
}

SectionProperties SquareTube(double side, double wall) {
  SectionProperties s = RectangularTube(side, side, wall);
  s.shape = "square_tube";
  return s;
}

SectionProperties SolidRectangle(double width, double height) {
  ParameterChecker c;
  CheckLength(c, "solid_rectangle width", width, kMaxSize);
  CheckLength(c, "solid_rectangle height", height, kMaxSize);
  c.ThrowIfAny();
  RectangleSums sums;
  sums.Add(0.0, 0.0, width, height, +1.0);
  SectionProperties s = sums.Properties("solid_rectangle");
  const double a = std::max(width, height), b = std::min(width, height);
  const double ratio = b / a;
  s.j = a * b * b * b * (1.0 / 3.0 - 0.21 * ratio * (1.0 - std::pow(ratio, 4) / 12.0));
  const double ha = a / 2, hb = b / 2;
  const double tau_factor = 3.0 / (8.0 * ha * hb * hb) *
                            (1.0 + 0.6095 * ratio + 0.8865 * ratio * ratio - 1.8023 * std::pow(ratio, 3) +
                             0.9100 * std::pow(ratio, 4));
  s.wt = 1.0 / tau_factor;
  s.shear_area_y = s.shear_area_z = 5.0 / 6.0 * s.area;
  s.fibres = {{width / 2, height / 2}, {-width / 2, height / 2}, {-width / 2, -height / 2}, {width / 2, -height / 2}};
  FinishSection(s);
  return s;
}

namespace {

void CheckFlanged(const std::string& shape, double h, double b, double tw, double tf) {
  ParameterChecker c;
  CheckLength(c, shape + " height", h, kMaxSize);
  CheckLength(c, shape + " flange_width", b, kMaxSize);
  c.ThrowIfAny();
  CheckLength(c, shape + " web", tw, b, false);
  CheckLength(c, shape + " flange", tf, h / 2, false);
  c.ThrowIfAny();
}

}  // namespace

SectionProperties IBeam(double height, double flange_width, double web, double flange) {
  CheckFlanged("i_beam", height, flange_width, web, flange);
  RectangleSums sums;
  sums.Add(0.0, (height - flange) / 2, flange_width, flange, 1.0);
  sums.Add(0.0, -(height - flange) / 2, flange_width, flange, 1.0);
  sums.Add(0.0, 0.0, web, height - 2 * flange, 1.0);
  SectionProperties s = sums.Properties("i_beam");
  s.j = (2.0 * flange_width * std::pow(flange, 3) + (height - 2 * flange) * std::pow(web, 3)) / 3.0;
  s.wt = s.j / std::max(web, flange);
  s.shear_area_z = height * web;
  s.shear_area_y = 5.0 / 3.0 * flange_width * flange;
  const double y = flange_width / 2, z = height / 2;
  s.fibres = {{y, z}, {-y, z}, {-y, -z}, {y, -z}};
  FinishSection(s);
  return s;
}

SectionProperties Channel(double height, double flange_width, double web, double flange) {
  CheckFlanged("channel", height, flange_width, web, flange);
  RectangleSums sums;
  sums.Add(flange_width / 2, (height - flange) / 2, flange_width, flange, 1.0);
  sums.Add(flange_width / 2, -(height - flange) / 2, flange_width, flange, 1.0);
  sums.Add(web / 2, 0.0, web, height - 2 * flange, 1.0);
  SectionProperties s = sums.Properties("channel");
  s.j = (2.0 * flange_width * std::pow(flange, 3) + (height - 2 * flange) * std::pow(web, 3)) / 3.0;
  s.wt = s.j / std::max(web, flange);
  s.shear_area_z = height * web;
  s.shear_area_y = 5.0 / 3.0 * flange_width * flange;
  const double yc = sums.CentroidY(), z = height / 2;
  s.fibres = {{-yc, z}, {flange_width - yc, z}, {flange_width - yc, -z}, {-yc, -z}};
  FinishSection(s);
  return s;
}

SectionProperties Angle(double leg_y, double leg_z, double thickness) {
  ParameterChecker c;
  CheckLength(c, "angle leg_y", leg_y, kMaxSize);
  CheckLength(c, "angle leg_z", leg_z, kMaxSize);
  c.ThrowIfAny();
  CheckLength(c, "angle thickness", thickness, std::min(leg_y, leg_z), false);
  c.ThrowIfAny();
  RectangleSums sums;
  sums.Add(leg_y / 2, thickness / 2, leg_y, thickness, 1.0);
  sums.Add(thickness / 2, thickness + (leg_z - thickness) / 2, thickness, leg_z - thickness, 1.0);
  SectionProperties s = sums.Properties("angle");
  s.j = (leg_y + leg_z - thickness) * std::pow(thickness, 3) / 3.0;
  s.wt = s.j / thickness;
  s.shear_area_y = leg_y * thickness;
  s.shear_area_z = leg_z * thickness;
  const double yc = sums.CentroidY(), zc = sums.CentroidZ();
  s.fibres = {{-yc, -zc}, {leg_y - yc, -zc}, {leg_y - yc, thickness - zc}, {-yc, leg_z - zc},
              {thickness - yc, leg_z - zc}};
  FinishSection(s);
  return s;
}

SectionProperties GeneralSection(double area, double iy, double iz, double j, double shear_area_y,
                                 double shear_area_z, double depth_z, double width_y) {
  ParameterChecker c;
  c.InRange("general area", area, Range::Positive(100.0), Dimension::kArea, "mm^2");
  for (const auto& [key, v] : {std::pair<const char*, double>{"general iy", iy}, {"general iz", iz}, {"general j", j}})
    c.Require(std::isfinite(v) && v > 0.0 && v <= 100.0, key,
              std::string(key) + " must be positive and at most 100 m^4");
  c.InRange("general shear_area_y", shear_area_y, Range::Positive(area), Dimension::kArea, "mm^2");
  c.InRange("general shear_area_z", shear_area_z, Range::Positive(area), Dimension::kArea, "mm^2");
  CheckLength(c, "general depth", depth_z, kMaxSize);
  CheckLength(c, "general width", width_y, kMaxSize);
  c.ThrowIfAny();
  SectionProperties s;
  s.shape = "general";
  s.area = area;
  s.iy = iy;
  s.iz = iz;
  s.j = j;
  s.shear_area_y = shear_area_y;
  s.shear_area_z = shear_area_z;
  const double y = width_y / 2, z = depth_z / 2;
  s.fibres = {{y, z}, {-y, z}, {-y, -z}, {y, -z}};
  s.wt = j / std::min(y, z);  // a thin-wall estimate; a solid section's torsion modulus is larger
  FinishSection(s);
  return s;
}

double MassPerMetre(const SectionProperties& section, double density) {
  ParameterChecker c;
  c.InRange("density", density, Range::Positive(25000.0), Dimension::kDensity, "kg/m^3");
  c.ThrowIfAny();
  return density * section.area;
}

}  // namespace chassis::structures
