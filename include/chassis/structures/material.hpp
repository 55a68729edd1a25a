#pragma once
/// @file
/// Body materials (book section 4.2) and the light-weighting comparisons of one material against another.
///
/// Performance indices for least mass (Ashby, Materials Selection in Mechanical Design, 4th ed. 2011, Table 5.2 and
/// Chapter 5): a tie of given stiffness E / rho, a beam of given bending stiffness E^(1/2) / rho, a panel of given
/// bending stiffness E^(1/3) / rho; for given strength sigma_y / rho, sigma_y^(2/3) / rho, sigma_y^(1/2) / rho.
/// Substitution of a panel of the same span and width: equal bending stiffness E t^3 needs t2 = t1 (E1 / E2)^(1/3),
/// equal strength sigma t^2 needs t2 = t1 (sigma1 / sigma2)^(1/2); of a thin-walled tube of the same diameter:
/// EI ~ E t gives t2 = t1 E1 / E2, strength ~ sigma t gives t2 = t1 sigma1 / sigma2. Mass ratio rho2 t2 / (rho1 t1).

#include <string>
#include <string_view>
#include <vector>

namespace chassis::structures {

/// A structural material, SI.
struct Material {
  std::string name;               ///< key, e.g. "dp600"
  std::string description;        ///< e.g. "Dual-phase steel DP600 (HCT600X)"
  std::string family;             ///< "steel", "aluminium", "magnesium", "composite", "plastic"
  double youngs_modulus = 0.0;    ///< E in Pa, (0, 1000 GPa]
  double shear_modulus = 0.0;     ///< G in Pa, (0, E/2] (isotropic: E / (2 (1 + nu)))
  double density = 0.0;           ///< rho in kg/m^3, (0, 25000]
  double yield_strength = 0.0;    ///< sigma_y (0.2 % proof; the failure strength of a brittle composite) in Pa
  double tensile_strength = 0.0;  ///< sigma_u in Pa, >= sigma_y
  double fatigue_strength = 0.0;  ///< fully reversed, at 10^7 cycles (10^8 for the aluminium data) in Pa
  double cost_index = 0.0;        ///< price per kg relative to mild steel (indicative), > 0
  std::string source;             ///< the public source of the row's values
};

/// The body materials of book section 4.2 (mild, high-strength and advanced high-strength steels, aluminium sheet
/// and extrusion alloys, magnesium, glass- and carbon-fibre composites, engineering plastics), each row with its
/// source. Typical (not minimum) values of each grade.
const std::vector<Material>& BodyMaterials();

/// The row of BodyMaterials() named `name`.
/// @throws chassis::InputError naming the materials known (with a did-you-mean)
const Material& FindBodyMaterial(std::string_view name);

/// Checks a user's material (frame file, CLI).
/// @param where  prefix of the message, e.g. "frame.toml:12: [[material]] steel"
/// @throws chassis::InputError when E, G, rho or sigma_y is outside its range (above), naming it with its unit
void CheckMaterial(const Material& m, const std::string& where);

/// Shear modulus of an isotropic material, G = E / (2 (1 + nu)).
/// @param poisson_ratio  nu in [0, 0.5)
/// @throws chassis::InputError when nu is outside [0, 0.5)
double ShearModulusFromPoisson(double youngs_modulus, double poisson_ratio);

/// The least-mass performance indices of a material (bigger is lighter), SI units of each form.
struct LightweightIndices {
  double tie_stiffness = 0.0;    ///< E / rho, m^2/s^2
  double beam_stiffness = 0.0;   ///< E^(1/2) / rho
  double panel_stiffness = 0.0;  ///< E^(1/3) / rho
  double tie_strength = 0.0;     ///< sigma_y / rho
  double beam_strength = 0.0;    ///< sigma_y^(2/3) / rho
  double panel_strength = 0.0;   ///< sigma_y^(1/2) / rho
};
LightweightIndices Indices(const Material& m);

/// What a substitute part must be to match the original (see the file comment).
enum class SubstitutionPart { kPanel, kTube };
enum class SubstitutionCriterion { kBendingStiffness, kStrength };

struct Substitution {
  double thickness_ratio = 0.0;  ///< t2 / t1
  double mass_ratio = 0.0;       ///< m2 / m1 = rho2 t2 / (rho1 t1)
  double cost_ratio = 0.0;       ///< mass ratio x cost index ratio
};

/// Thickness and mass of a panel or thin tube of `substitute` matching one of `original`.
/// @throws chassis::InputError when either material fails CheckMaterial
Substitution Substitute(const Material& original, const Material& substitute, SubstitutionPart part,
                        SubstitutionCriterion criterion);

}  // namespace chassis::structures
