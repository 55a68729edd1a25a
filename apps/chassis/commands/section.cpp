// chassis section SHAPE --outer-diameter "25.4 mm" --wall "1.6 mm" [--material NAME]: the properties of a beam
// cross-section (area, second moments, principal axes, torsion constant, shear areas, section moduli, mass per
// metre) for the shapes of the frame file (book section 4.3).

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "analysis_options.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/structures/material.hpp"
#include "chassis/structures/section.hpp"
#include "command_registry.hpp"
#include "common.hpp"

namespace chassis::cli {
namespace {

using D = units::Dimension;
namespace st = structures;

struct Args {
  CommonArgs common;
  std::string shape;
  std::string outer_diameter, wall, diameter, width, height, side, flange_width, web, flange, leg_y, leg_z,
      thickness;
  std::string material = "mild_steel";
};

double Length(const std::string& option, const std::string& text, const std::string& shape) {
  if (text.empty()) throw InputError(shape + " needs " + option + ", e.g. " + option + " \"25 mm\"");
  return ParseBoundedOption(option, text, D::kLength, Range::Positive(10.0), "mm");
}

st::SectionProperties Make(const Args& a) {
  const std::string& s = a.shape;
  auto len = [&](const char* option, const std::string& text) { return Length(option, text, s); };
  if (s == "round_tube") return st::RoundTube(len("--outer-diameter", a.outer_diameter), len("--wall", a.wall));
  if (s == "solid_round") return st::SolidRound(len("--diameter", a.diameter));
  if (s == "rectangular_tube")
    return st::RectangularTube(len("--width", a.width), len("--height", a.height), len("--wall", a.wall));
  if (s == "square_tube") return st::SquareTube(len("--side", a.side), len("--wall", a.wall));
  if (s == "solid_rectangle") return st::SolidRectangle(len("--width", a.width), len("--height", a.height));
  if (s == "i_beam" || s == "channel") {
    const double h = len("--height", a.height), b = len("--flange-width", a.flange_width);
    const double tw = len("--web", a.web), tf = len("--flange", a.flange);
    return s == "i_beam" ? st::IBeam(h, b, tw, tf) : st::Channel(h, b, tw, tf);
  }
  if (s == "angle") return st::Angle(len("--leg-y", a.leg_y), len("--leg-z", a.leg_z), len("--thickness", a.thickness));
  const std::vector<std::string> shapes = {"round_tube", "solid_round", "rectangular_tube", "square_tube",
                                           "solid_rectangle", "i_beam", "channel", "angle"};
  throw InputError("unknown section shape '" + s + "'" + text::DidYouMean(s, shapes) + "; give one of " +
                   text::Join(shapes) + " (thin-walled and general sections go in a frame file)");
}

report::Report BuildReport(const Args& a) {
  const st::SectionProperties p = Make(a);
  const st::Material& m = st::FindBodyMaterial(a.material);
  // Second moments in mm^4 and moduli in mm^3, through core's length unit (the table has no m^4 dimension).
  const double mm = units::ToSiFactor("mm", D::kLength);
  const double mm4 = std::pow(mm, 4);
  report::Report rep;
  rep.title = "Section " + a.shape;
  auto& j = rep.data;
  j.Text("shape", p.shape)
      .Add("area", p.area, D::kArea, "mm^2", 6)
      .Number("iy_mm4", p.iy / mm4, 6)
      .Number("iz_mm4", p.iz / mm4, 6)
      .Number("iyz_mm4", p.iyz / mm4, 6)
      .Number("i1_mm4", p.i1 / mm4, 6)
      .Number("i2_mm4", p.i2 / mm4, 6)
      .Add("principal_angle", p.principal_angle, D::kAngle, "deg")
      .Number("j_mm4", p.j / mm4, 6)
      .Add("shear_area_y", p.shear_area_y, D::kArea, "mm^2")
      .Add("shear_area_z", p.shear_area_z, D::kArea, "mm^2")
      .Add("wy", p.wy, D::kVolume, "mm^3")
      .Add("wz", p.wz, D::kVolume, "mm^3")
      .Add("wt", p.wt, D::kVolume, "mm^3")
      .Text("material", m.name)
      .Add("mass_per_metre", st::MassPerMetre(p, m.density), D::kQuadraticDrag, "kg/m");
  rep.AddHeadline("Area", {"area"})
      .AddHeadline("Second moments I_y, I_z (mm^4)", {"iy_mm4", "iz_mm4"})
      .AddHeadline("Torsion constant J (mm^4)", {"j_mm4"},
                   p.shape.find("tube") != std::string::npos ? "(closed: Bredt-Batho or exact)" : "")
      .AddHeadline("Section moduli W_y, W_z", {"wy", "wz"})
      .AddHeadline("Mass per metre", {"mass_per_metre"}, "in " + m.description);
  rep.assumptions.push_back("thin-walled J by Bredt-Batho (closed) or Saint-Venant (open); shear areas as in "
                            "docs/frame-file.md");
  return rep;
}

void Register(CLI::App& app) {
  auto* c = app.add_subcommand("section",
                               "Cross-section properties of a beam: area, I, principal axes, J, shear areas, "
                               "section moduli, mass per metre (book section 4.3)");
  auto a = std::make_shared<Args>();
  c->add_option("shape", a->shape,
                "round_tube, solid_round, rectangular_tube, square_tube, solid_rectangle, i_beam, channel, angle")
      ->required();
  c->add_option("--outer-diameter", a->outer_diameter, "Outer diameter D (round_tube)");
  c->add_option("--wall", a->wall, "Wall thickness t (tubes)");
  c->add_option("--diameter", a->diameter, "Diameter (solid_round)");
  c->add_option("--width", a->width, "Width b along y (rectangles)");
  c->add_option("--height", a->height, "Height h along z (rectangles, i_beam, channel)");
  c->add_option("--side", a->side, "Side (square_tube)");
  c->add_option("--flange-width", a->flange_width, "Flange width (i_beam, channel)");
  c->add_option("--web", a->web, "Web thickness (i_beam, channel)");
  c->add_option("--flange", a->flange, "Flange thickness (i_beam, channel)");
  c->add_option("--leg-y", a->leg_y, "Leg along y (angle)");
  c->add_option("--leg-z", a->leg_z, "Leg along z (angle)");
  c->add_option("--thickness", a->thickness, "Thickness (angle)");
  c->add_option("--material", a->material, "Body material for the mass per metre (chassis material table)")
      ->capture_default_str();
  AddOutputOptions(c, a->common);
  c->callback([a] { Emit(BuildReport(*a), a->common); });
}

const CommandRegistration kRegistration(96, Register);

}  // namespace
}  // namespace chassis::cli
