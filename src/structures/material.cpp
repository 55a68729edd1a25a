#include "chassis/structures/material.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/core/text.hpp"

namespace chassis::structures {
namespace {

constexpr double GPa = 1e9, MPa = 1e6;

Material Row(const char* name, const char* description, const char* family, double e_gpa, double g_gpa,
             double rho, double yield_mpa, double uts_mpa, double fatigue_mpa, double cost, const char* source) {
  return Material{name, description, family, e_gpa * GPa, g_gpa * GPa, rho, yield_mpa * MPa, uts_mpa * MPa,
                  fatigue_mpa * MPa, cost, source};
}

// Typical values of each grade. Strengths of the sheet steels are the middle of the standard's ranges; fatigue
// strengths of the steels are about 0.45 of the tensile strength (the fully reversed endurance of polished
// specimens, book section 4.5) unless the source gives one. Cost index: price per kg relative to mild steel, the
// order of magnitude of Ashby's price ranges (Materials Selection in Mechanical Design, 4th ed., Appendix C) and of
// the light-weighting literature; indicative only.
std::vector<Material> MakeTable() {
  return {
      Row("mild_steel", "Mild steel, cold-rolled forming grade DC04", "steel", 210, 81, 7850, 175, 310, 140, 1.0,
          "EN 10130:2006 Table 2 (DC04: Re 140-210 MPa, Rm 270-350 MPa); E, G, rho: EN 1993-1-1 3.2.6"),
      Row("hsla_steel", "High-strength low-alloy steel HC340LA", "steel", 210, 81, 7850, 380, 460, 210, 1.15,
          "EN 10268:2006 Table 2 (HC340LA: Rp0.2 340-420 MPa, Rm 410-510 MPa)"),
      Row("dp600", "Dual-phase advanced high-strength steel DP600 (HCT600X)", "steel", 210, 81, 7850, 400, 620, 280,
          1.3, "WorldAutoSteel AHSS Application Guidelines 7.0 (2021), DP 350/600; EN 10338:2015 HCT600X"),
      Row("dp980", "Dual-phase advanced high-strength steel DP980 (HCT980X)", "steel", 210, 81, 7850, 650, 1000,
          420, 1.6, "WorldAutoSteel AHSS Application Guidelines 7.0 (2021), DP 700/1000; EN 10338:2015 HCT980X"),
      Row("boron_steel", "Press-hardened boron steel 22MnB5 (PHS1500)", "steel", 210, 81, 7850, 1150, 1500, 600, 2.0,
          "WorldAutoSteel AHSS Application Guidelines 7.0 (2021), PHS 1200/1500 (22MnB5 hot-stamped)"),
      Row("al_5754", "Aluminium sheet 5754-O (inner panels, structure)", "aluminium", 70, 26.3, 2670, 100, 215, 95,
          3.5, "EN 485-2:2016 (5754-O: Rp0.2 80-140 MPa, Rm 190-240 MPa); Aluminum Association AA 5754 data"),
      Row("al_6016", "Aluminium sheet 6016-T4 (outer panels)", "aluminium", 70, 26.3, 2700, 120, 230, 90, 4.0,
          "EN 485-2:2016 (6016-T4: Rp0.2 80-140 MPa, Rm 170-250 MPa); EN 573-3 composition"),
      Row("al_6061_t6", "Aluminium extrusion 6061-T6", "aluminium", 68.9, 26, 2700, 276, 310, 96.5, 4.0,
          "ASM Handbook Vol. 2 (1990), 6061-T6: Rp0.2 276 MPa, Rm 310 MPa, fatigue 96.5 MPa at 5e8 cycles"),
      Row("al_6082_t6", "Aluminium extrusion 6082-T6", "aluminium", 70, 26.3, 2700, 280, 320, 95, 4.0,
          "EN 755-2:2016 (6082-T6 extrusions: Rp0.2 >= 250 MPa, Rm >= 290 MPa); EN 1999-1-1 Table 3.2b"),
      Row("mg_az91d", "Magnesium die casting AZ91D", "magnesium", 45, 17, 1810, 160, 240, 70, 5.0,
          "ASTM B94-18 (AZ91D die castings, typical: TYS 160 MPa, UTS 240 MPa); fatigue 70 MPa at 5e8 cycles"),
      Row("mg_am60b", "Magnesium die casting AM60B (ductile: cross-car beams)", "magnesium", 45, 17, 1790, 130, 220,
          70, 5.0, "ASTM B94-18 (AM60B die castings, typical: TYS 130 MPa, UTS 220 MPa)"),
      Row("gfrp_smc", "Glass-fibre sheet moulding compound (SMC, 30 % glass)", "composite", 12, 4.5, 1850, 80, 80, 30,
          3.0, "European Alliance for SMC/BMC, Design for Success (2016), SMC typical: E 9-13 GPa, strength 60-90 MPa"),
      Row("cfrp_qi", "Carbon-fibre epoxy, quasi-isotropic laminate (T300-class, Vf 0.6)", "composite", 50, 19, 1550,
          550, 550, 250, 20.0,
          "MIL-HDBK-17-2F (2002), T300/epoxy laminae combined [0/+-45/90]s by classical laminate theory"),
      Row("pp_gf30", "Polypropylene, 30 % short glass fibre (PP-GF30)", "plastic", 6.5, 2.3, 1120, 75, 75, 20, 1.5,
          "ISO 1043 PP-GF30; typical supplier data (E 6-7 GPa, tensile strength 70-80 MPa at 23 degC)"),
      Row("pa66_gf30", "Polyamide 66, 30 % short glass fibre (PA66-GF30, dry)", "plastic", 9.5, 3.4, 1360, 180, 180,
          45, 2.5, "ISO 1043 PA66-GF30; typical supplier data, dry as moulded (E 9-10 GPa, strength 170-190 MPa)"),
  };
}

}  // namespace

const std::vector<Material>& BodyMaterials() {
  static const std::vector<Material> table = MakeTable();
  return table;
}

const Material& FindBodyMaterial(std::string_view name) {
  std::vector<std::string> names;
  for (const auto& m : BodyMaterials()) {
    if (m.name == name) return m;
    names.push_back(m.name);
  }
  throw InputError("unknown material '" + std::string(name) + "'" + text::DidYouMean(name, names) +
                   "; the body materials are " + text::Join(names));
}

void CheckMaterial(const Material& m, const std::string& where) {
  using units::Dimension;
  ParameterChecker c;
  c.InRange("youngs_modulus", m.youngs_modulus, Range::Positive(1000 * GPa), Dimension::kPressure, "GPa");
  c.InRange("shear_modulus", m.shear_modulus, Range::Positive(m.youngs_modulus / 2), Dimension::kPressure, "GPa");
  c.InRange("density", m.density, Range::Positive(25000.0), Dimension::kDensity, "kg/m^3");
  c.InRange("yield_strength", m.yield_strength, Range::Positive(10000 * MPa), Dimension::kPressure, "MPa");
  if (!c.ok()) throw InputError(where + ": " + c.issues().front().message);
}

double ShearModulusFromPoisson(double youngs_modulus, double poisson_ratio) {
  ParameterChecker c;
  c.InRange("poisson_ratio", poisson_ratio, Range{0.0, 0.5, true, false}, units::Dimension::kDimensionless, "");
  c.ThrowIfAny();
  return youngs_modulus / (2.0 * (1.0 + poisson_ratio));
}

LightweightIndices Indices(const Material& m) {
  CheckMaterial(m, m.name);
  LightweightIndices x;
  x.tie_stiffness = m.youngs_modulus / m.density;
  x.beam_stiffness = std::sqrt(m.youngs_modulus) / m.density;
  x.panel_stiffness = std::cbrt(m.youngs_modulus) / m.density;
  x.tie_strength = m.yield_strength / m.density;
  x.beam_strength = std::pow(m.yield_strength, 2.0 / 3.0) / m.density;
  x.panel_strength = std::sqrt(m.yield_strength) / m.density;
  return x;
}

Substitution Substitute(const Material& original, const Material& substitute, SubstitutionPart part,
                        SubstitutionCriterion criterion) {
  CheckMaterial(original, original.name);
  CheckMaterial(substitute, substitute.name);
  const bool stiffness = criterion == SubstitutionCriterion::kBendingStiffness;
  const double ratio = stiffness ? original.youngs_modulus / substitute.youngs_modulus
                                 : original.yield_strength / substitute.yield_strength;
  Substitution s;
  if (part == SubstitutionPart::kPanel)
    s.thickness_ratio = stiffness ? std::cbrt(ratio) : std::sqrt(ratio);
  else
    s.thickness_ratio = ratio;
  s.mass_ratio = s.thickness_ratio * substitute.density / original.density;
  const double cost1 = original.cost_index > 0 ? original.cost_index : 1.0;
  s.cost_ratio = s.mass_ratio * (substitute.cost_index > 0 ? substitute.cost_index : 1.0) / cost1;
  return s;
}

}  // namespace chassis::structures
