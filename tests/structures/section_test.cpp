#include "chassis/structures/section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::structures {
namespace {

constexpr double mm = 1e-3;

TEST(Section, RoundTubeClosedForms) {
  // 25.4 x 1.6 mm tube (1 in x 16 gauge, the classic spaceframe tube): A = pi/4 (D^2 - d^2), I = pi/64 (D^4 - d^4),
  // J = 2 I for a circle (exact). d = 22.2 mm: A = 119.63 mm^2.
  const SectionProperties s = RoundTube(25.4 * mm, 1.6 * mm);
  const double d = 22.2 * mm, big = 25.4 * mm;
  EXPECT_NEAR(s.area, kPi / 4 * (big * big - d * d), 1e-18);
  EXPECT_NEAR(s.area / (mm * mm), 119.63, 0.005);
  EXPECT_NEAR(s.iy, kPi / 64 * (std::pow(big, 4) - std::pow(d, 4)), 1e-22);
  EXPECT_DOUBLE_EQ(s.iz, s.iy);
  EXPECT_DOUBLE_EQ(s.j, 2 * s.iy);
  EXPECT_DOUBLE_EQ(s.wy, s.iy / (big / 2));
  EXPECT_DOUBLE_EQ(s.wt, s.j / (big / 2));
  EXPECT_TRUE(s.round);
  // Cowper's shear coefficient (1/2 for a very thin tube): m = d/D = 0.874, (1 + m^2)^2 = 3.1123, so
  // k = 7.8 * 3.1123 / (8.8 * 3.1123 + 23.6 * 0.7639) = 0.5345 at nu = 0.3.
  EXPECT_NEAR(s.shear_area_z / s.area, 0.5345, 0.0001);
  // A solid bar: Cowper 6(1 + nu)/(7 + 6 nu) = 0.886, taken as the customary 0.9.
  EXPECT_DOUBLE_EQ(SolidRound(20 * mm).shear_area_y / SolidRound(20 * mm).area, 0.9);
  EXPECT_EQ(SolidRound(20 * mm).shape, "solid_round");
}

TEST(Section, BredtBathoOfAThinRoundTubeAgreesWithTheExactTorsionConstant) {
  // Second method: the tube as a 256-sided closed thin-walled polygon on its mid-line (r_m = 12.7 - 0.8 mm):
  // J = 4 A_m^2 / (perimeter / t) = 2 pi r_m^3 t; the exact pi (D^4 - d^4) / 32 differs by (t/D)^2 / 4 terms:
  // (1.6/25.4)^2 ~ 0.4 %, tolerance 0.5 %. Area and I from the strips agree to the same order.
  const double rm = 11.9 * mm, t = 1.6 * mm;
  std::vector<ThinWall> walls;
  const int n = 256;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * kPi * i / n, a1 = 2 * kPi * (i + 1) / n;
    walls.push_back({{rm * std::cos(a0), rm * std::sin(a0)}, {rm * std::cos(a1), rm * std::sin(a1)}, t});
  }
  const SectionProperties polygon = ThinWalledClosed(walls);
  const SectionProperties exact = RoundTube(25.4 * mm, t);
  EXPECT_NEAR(polygon.j / exact.j, 1.0, 0.005);
  EXPECT_NEAR(polygon.area / exact.area, 1.0, 0.001);
  EXPECT_NEAR(polygon.iy / exact.iy, 1.0, 0.005);
  EXPECT_NEAR(polygon.shear_area_z / polygon.area, 0.5, 0.001);  // sum t l sin^2 = A / 2
}

TEST(Section, RectangularTubeByHand) {
  // 50 x 30 x 2 mm RHS: A = 50*30 - 46*26 = 304 mm^2; I_y = (50*30^3 - 46*26^3)/12 = 45125.33 mm^4;
  // I_z = (30*50^3 - 26*46^3)/12 = 101605.33 mm^4; Bredt-Batho on the mid-line 48 x 28:
  // J = 4 (48*28)^2 2 / (2*48 + 2*28) = 95070.3 mm^4; torsion modulus 2 A_m t = 5376 mm^3.
  const SectionProperties s = RectangularTube(50 * mm, 30 * mm, 2 * mm);
  const double mm4 = std::pow(mm, 4);
  EXPECT_NEAR(s.area / (mm * mm), 304.0, 1e-9);
  EXPECT_NEAR(s.iy / mm4, 45125.333, 1e-3);
  EXPECT_NEAR(s.iz / mm4, 101605.333, 1e-3);
  EXPECT_NEAR(s.j / mm4, 4.0 * 1344.0 * 1344.0 * 2.0 / 152.0, 1e-6);
  EXPECT_NEAR(s.wt / std::pow(mm, 3), 5376.0, 1e-9);
  EXPECT_NEAR(s.wy, s.iy / (15 * mm), 1e-15);
  EXPECT_NEAR(s.shear_area_z / (mm * mm), 2.0 * 26.0 * 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.iyz, 0.0);
  EXPECT_EQ(SquareTube(40 * mm, 2 * mm).shape, "square_tube");
}

TEST(Section, SolidRectangleTorsionAgreesWithTimoshenkoGoodier) {
  // Timoshenko & Goodier, Theory of Elasticity (3rd ed.), Table 10.1 (series solution): J = beta a b^3 with
  // beta = 0.141, 0.229, 0.312 for a/b = 1, 2, 10, and tau_max = T / (alpha a b^2), alpha = 0.208, 0.246, 0.312.
  // Roark's formula is within its stated 4 % in J; here within 1 % (the table's digits).
  const struct {
    double ratio, beta, alpha;
  } rows[] = {{1.0, 0.141, 0.208}, {2.0, 0.229, 0.246}, {10.0, 0.312, 0.312}};
  for (const auto& r : rows) {
    const double b = 10 * mm, a = r.ratio * b;
    const SectionProperties s = SolidRectangle(a, b);
    EXPECT_NEAR(s.j / (r.beta * a * b * b * b), 1.0, 0.01) << r.ratio;
    EXPECT_NEAR(s.wt / (r.alpha * a * b * b), 1.0, 0.01) << r.ratio;
    EXPECT_NEAR(s.iy, a * b * b * b / 12, 1e-20);  // width a along y, height b along z
  }
}

TEST(Section, IBeamAndChannelByHand) {
  // 200 x 100 mm, web 5.6, flanges 8.5 (IPE 200 without its root fillets): A = 2*100*8.5 + 183*5.6 = 2724.8 mm^2,
  // I_y = (100*200^3 - 94.4*183^3)/12 = 18.4556e6 mm^4, J = (2*100*8.5^3 + 183*5.6^3)/3 = 51661 mm^4.
  const SectionProperties i = IBeam(200 * mm, 100 * mm, 5.6 * mm, 8.5 * mm);
  const double mm4 = std::pow(mm, 4);
  EXPECT_NEAR(i.area / (mm * mm), 2724.8, 1e-9);
  EXPECT_NEAR(i.iy / mm4, (100.0 * 8e6 - 94.4 * std::pow(183.0, 3)) / 12.0, 1e-3);
  EXPECT_NEAR(i.j / mm4, (2 * 100 * std::pow(8.5, 3) + 183 * std::pow(5.6, 3)) / 3, 1e-6);
  EXPECT_NEAR(i.shear_area_z / (mm * mm), 200 * 5.6, 1e-9);
  // The channel of the same plates has the same area and I_y; its centroid lies off the web:
  // y_c = (2*100*8.5*50 + 183*5.6*2.8) / 2724.8 = 31.72 mm, so the fibre across from the web is 68.28 mm away.
  const SectionProperties c = Channel(200 * mm, 100 * mm, 5.6 * mm, 8.5 * mm);
  EXPECT_NEAR(c.area, i.area, 1e-15);
  EXPECT_NEAR(c.iy, i.iy, 1e-15);
  const double yc = (2 * 100 * 8.5 * 50 + 183 * 5.6 * 2.8) / 2724.8;
  EXPECT_NEAR(c.wz, c.iz / ((100 - yc) * mm), 1e-12);
  EXPECT_LT(c.iz, i.iz * 4);  // sanity: same plates, the channel's flanges are off-centre but its I_z is finite
}

TEST(Section, EqualAngleHasPrincipalAxesAt45Degrees) {
  // L 50 x 50 x 5 (square heel, no fillet): by symmetry about the 45 deg line, I_y = I_z and the principal axes
  // are at +/-45 deg; I_1 = I_y + |I_yz|, I_2 = I_y - |I_yz| (Mohr's circle), I_1 + I_2 = I_y + I_z (invariant).
  const SectionProperties s = Angle(50 * mm, 50 * mm, 5 * mm);
  EXPECT_NEAR(s.iy, s.iz, 1e-18);
  EXPECT_LT(s.iyz, 0.0);  // legs along +y and +z: the material is at (+y, -z) and (-y, +z) about the centroid
  EXPECT_NEAR(s.principal_angle, kPi / 4, 1e-12);
  EXPECT_NEAR(s.i1, s.iy + std::abs(s.iyz), 1e-18);
  EXPECT_NEAR(s.i2, s.iy - std::abs(s.iyz), 1e-18);
  // Hand, the two legs as rectangles 50 x 5 and 5 x 45: A = 475 mm^2, centroid 14.342 mm from the heel on both
  // axes, I_y = 50*5^3/12 + 250*(2.5-14.342)^2 + 5*45^3/12 + 225*(27.5-14.342)^2 = 112,502.7 mm^4 (EN 10056-1
  // lists 110,000 with its root fillet and toe radii), I_yz = -66,611.8 mm^4.
  EXPECT_NEAR(s.area / (mm * mm), 475.0, 1e-9);
  EXPECT_NEAR(s.iy / std::pow(mm, 4), 112502.74, 0.01);
  EXPECT_NEAR(s.iyz / std::pow(mm, 4), -66611.84, 0.01);
  EXPECT_NEAR(s.j / std::pow(mm, 4), 95 * 125 / 3.0, 1e-6);
}

TEST(Section, ThinWalledOpenStripAndGeneral) {
  // A flat strip 100 x 2 mm: Saint-Venant J = l t^3 / 3 = 266.67 mm^4, I_z = t l^3 / 12.
  const SectionProperties s = ThinWalledOpen({{{0, 0}, {100 * mm, 0}, 2 * mm}});
  EXPECT_NEAR(s.j / std::pow(mm, 4), 800.0 / 3.0, 1e-9);
  EXPECT_NEAR(s.iz / std::pow(mm, 4), 2.0 * 1e6 / 12.0, 1e-6);
  EXPECT_NEAR(s.iy / std::pow(mm, 4), 100.0 * 8.0 / 12.0, 1e-9);
  const SectionProperties g = GeneralSection(1e-3, 2e-6, 1e-6, 3e-6, 5e-4, 4e-4, 0.1, 0.05);
  EXPECT_DOUBLE_EQ(g.wy, 2e-6 / 0.05);
  EXPECT_DOUBLE_EQ(MassPerMetre(g, 7850.0), 7.85);
}

TEST(Section, BadDimensionsNameTheValueAndTheRange) {
  try {
    RoundTube(25.4 * mm, 20 * mm);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "round_tube wall = 20 mm is outside the allowed range (0, 12.7] mm");
  }
  EXPECT_THROW(RectangularTube(50 * mm, 30 * mm, 15 * mm), InputError);
  EXPECT_THROW(SolidRectangle(-1.0, 0.1), InputError);
  EXPECT_THROW(IBeam(0.2, 0.1, 0.2, 0.01), InputError);
  EXPECT_THROW(GeneralSection(1e-3, -1.0, 1e-6, 1e-6, 1e-4, 1e-4, 0.1, 0.1), InputError);
  EXPECT_THROW(MassPerMetre(RoundTube(0.02, 0.001), 0.0), InputError);
  // An open gap in a closed section is named with the walls on either side.
  try {
    ThinWalledClosed({{{0, 0}, {0.1, 0}, 0.002}, {{0.1, 0}, {0.1, 0.1}, 0.002}, {{0.1, 0.1}, {0, 0.09}, 0.002}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wall 3 ends at (0, 90) mm but wall 1 begins at (0, 0) mm"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ThinWalledOpen({{{0, 0}, {0, 0}, 0.002}}), InputError);
  EXPECT_THROW(ThinWalledOpen({{{0, 0}, {0.01, 0}, 0.02}}), InputError);  // thicker than long
}

}  // namespace
}  // namespace chassis::structures
