#include "chassis/structures/material.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "chassis/core/error.hpp"

namespace chassis::structures {
namespace {

TEST(BodyMaterials, EveryRowIsPlausibleAndCitesASource) {
  // Property: every row passes the range check, has sigma_y <= sigma_u, G <= E/2, fatigue below tensile strength,
  // a unique name and a source; the families of book section 4.2 are all there.
  std::set<std::string> names, families;
  for (const auto& m : BodyMaterials()) {
    EXPECT_NO_THROW(CheckMaterial(m, m.name));
    EXPECT_LE(m.yield_strength, m.tensile_strength) << m.name;
    EXPECT_LT(m.fatigue_strength, m.tensile_strength) << m.name;
    EXPECT_GT(m.cost_index, 0.0) << m.name;
    EXPECT_GT(m.source.size(), 10u) << m.name;
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    families.insert(m.family);
  }
  for (const char* f : {"steel", "aluminium", "magnesium", "composite", "plastic"}) EXPECT_TRUE(families.count(f)) << f;
  EXPECT_DOUBLE_EQ(FindBodyMaterial("mild_steel").youngs_modulus, 210e9);
}

TEST(BodyMaterials, UnknownNameListsTheTable) {
  try {
    FindBodyMaterial("dp6000");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown material 'dp6000' (did you mean 'dp600'?)"), std::string::npos)
        << e.what();
  }
}

TEST(Lightweighting, AluminiumPanelOfEqualStiffnessWeighsHalf) {
  // Closed form: equal bending stiffness of a panel, t_Al / t_St = (E_St / E_Al)^(1/3) = (210/70)^(1/3) = 1.4422;
  // mass ratio 1.4422 x 2670 / 7850 = 0.4905 (the "about half the mass" of aluminium panels, book section 4.2).
  // A tube of the same diameter needs t ratio 3 and weighs 3 x 2670/7850 = 1.020: no saving in stiffness.
  const Material& st = FindBodyMaterial("mild_steel");
  const Material& al = FindBodyMaterial("al_5754");
  const Substitution panel = Substitute(st, al, SubstitutionPart::kPanel, SubstitutionCriterion::kBendingStiffness);
  EXPECT_NEAR(panel.thickness_ratio, std::cbrt(3.0), 1e-12);
  EXPECT_NEAR(panel.mass_ratio, std::cbrt(3.0) * 2670 / 7850, 1e-12);
  const Substitution tube = Substitute(st, al, SubstitutionPart::kTube, SubstitutionCriterion::kBendingStiffness);
  EXPECT_NEAR(tube.mass_ratio, 3.0 * 2670 / 7850, 1e-12);
  // Equal strength of a panel: t ratio (sigma_St / sigma_Al)^(1/2) = (175/100)^(1/2).
  const Substitution strong = Substitute(st, al, SubstitutionPart::kPanel, SubstitutionCriterion::kStrength);
  EXPECT_NEAR(strong.thickness_ratio, std::sqrt(1.75), 1e-12);
  // Indices: the panel index E^(1/3)/rho ranks aluminium above steel and CFRP above both (Ashby's chart).
  EXPECT_GT(Indices(al).panel_stiffness, Indices(st).panel_stiffness);
  EXPECT_GT(Indices(FindBodyMaterial("cfrp_qi")).panel_stiffness, Indices(al).panel_stiffness);
  // The tie index E/rho is nearly the same for steel and aluminium (26.8 and 26.2 MJ/kg).
  EXPECT_NEAR(Indices(st).tie_stiffness / Indices(al).tie_stiffness, (210.0 / 7850) / (70.0 / 2670), 1e-12);
}

TEST(Lightweighting, PoissonAndBadMaterial) {
  EXPECT_NEAR(ShearModulusFromPoisson(210e9, 0.3), 210e9 / 2.6, 1e-3);
  EXPECT_THROW(ShearModulusFromPoisson(210e9, 0.5), InputError);
  Material bad = FindBodyMaterial("mild_steel");
  bad.density = -1.0;
  try {
    CheckMaterial(bad, "frame.toml:3: material steel");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "frame.toml:3: material steel: density = -1 kg/m^3 is outside the allowed range (0, 25000] kg/m^3");
  }
}

}  // namespace
}  // namespace chassis::structures
