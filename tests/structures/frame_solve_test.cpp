#include "chassis/structures/frame_solve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "structures/frame_fixtures.hpp"

namespace chassis::structures {
namespace {

using testing::Clamp;
using testing::StraightBeam;

constexpr double E = 210e9, G = 80e9;

FrameLoadCase TipLoad(std::size_t node, std::array<double, 3> force, std::array<double, 3> moment = {}) {
  FrameLoadCase c;
  c.name = "tip";
  c.nodal.push_back({node, force, moment});
  return c;
}

TEST(FrameStatics, CantileverTipDeflectionIsPL3Over3EI) {
  // Closed form (Euler-Bernoulli): delta = P L^3 / (3 E I); the cubic element is exact at the nodes, so four
  // elements give it to rounding (1e-9 relative). A 60 x 40 mm bar, 2 m: a load along z bends about y (I_y =
  // b h^3 / 12 with h along z), one along y about z; both checked, which also checks the member axes.
  const SectionProperties s = SolidRectangle(0.06, 0.04);
  FrameModel m = StraightBeam(2.0, 4, s);
  m.supports.push_back(Clamp(0));
  const double p = 1000.0, l = 2.0;
  m.load_cases.push_back(TipLoad(4, {0, 0, -p}));
  m.load_cases.push_back(TipLoad(4, {0, p, 0}));
  const FrameResult r = SolveFrame(m);
  EXPECT_NEAR(r.cases[0].nodes[4].displacement[2], -p * l * l * l / (3 * E * s.iy), 1e-9 * p * l * l * l / (E * s.iy));
  EXPECT_NEAR(r.cases[1].nodes[4].displacement[1], p * l * l * l / (3 * E * s.iz), 1e-9 * p * l * l * l / (E * s.iz));
  // The tip rotation P L^2 / (2 E I) about y: a load down (-z) turns the tip nose down, which is +r_y (right hand).
  EXPECT_NEAR(r.cases[0].nodes[4].rotation[1], p * l * l / (2 * E * s.iy), 1e-9);
  // One factorisation for both cases (same constrained DoFs).
  EXPECT_EQ(r.factorisations, 1u);
  EXPECT_EQ(r.free_dofs, 24u);
  // Reaction at the clamp: the force P up and the moment P L (equilibrium of the whole beam).
  ASSERT_EQ(r.cases[0].reactions.size(), 1u);
  EXPECT_NEAR(r.cases[0].reactions[0].force[2], p, 1e-6);
  EXPECT_NEAR(r.cases[0].reactions[0].moment[1], -p * l, 1e-6);
}

TEST(FrameStatics, TimoshenkoAddsTheShearDeflection) {
  // Closed form: delta = P L^3 / (3 E I) + P L / (G A_s) (Timoshenko beam); exact for the element with
  // Phi = 12 E I / (G A_s L^2) at any number of elements. A short deep beam (L/h = 2.5) where shear adds 9 %.
  const SectionProperties s = SolidRectangle(0.05, 0.2);
  FrameModel m = StraightBeam(0.5, 3, s, BeamTheory::kTimoshenko);
  m.supports.push_back(Clamp(0));
  const double p = 10000.0, l = 0.5;
  m.load_cases.push_back(TipLoad(3, {0, 0, -p}));
  const double bending = p * l * l * l / (3 * E * s.iy), shear = p * l / (G * s.shear_area_z);
  const FrameResult r = SolveFrame(m);
  EXPECT_NEAR(-r.cases[0].nodes[3].displacement[2], bending + shear, 1e-9 * (bending + shear));
  EXPECT_GT(shear / bending, 0.05);
  // The same model solved as Euler-Bernoulli loses exactly the shear part.
  FrameOptions eb;
  eb.euler_bernoulli = true;
  EXPECT_NEAR(-SolveFrame(m, eb).cases[0].nodes[3].displacement[2], bending, 1e-9 * bending);
}

TEST(FrameStatics, TorsionTLOverGJAndAxialPLOverEA) {
  // Closed forms: theta = T L / (G J), u = P L / (E A) at the free end of a clamped round tube.
  const SectionProperties s = RoundTube(0.05, 0.003);
  FrameModel m = StraightBeam(1.5, 5, s);
  m.supports.push_back(Clamp(0));
  m.load_cases.push_back(TipLoad(5, {20000.0, 0, 0}, {300.0, 0, 0}));
  const FrameResult r = SolveFrame(m);
  EXPECT_NEAR(r.cases[0].nodes[5].rotation[0], 300.0 * 1.5 / (G * s.j), 1e-12);
  EXPECT_NEAR(r.cases[0].nodes[5].displacement[0], 20000.0 * 1.5 / (E * s.area), 1e-12);
  // Stress: sigma = N/A, tau = T / W_t (no bending, no shear force): von Mises sqrt(sigma^2 + 3 tau^2).
  const double sigma = 20000.0 / s.area, tau = 300.0 / s.wt;
  EXPECT_NEAR(r.cases[0].members[0].max_stress, std::sqrt(sigma * sigma + 3 * tau * tau), 1e-6 * sigma);
  EXPECT_NEAR(r.cases[0].members[0].axial_force, 20000.0, 1e-6);
  EXPECT_NEAR(r.cases[0].max_utilisation, r.cases[0].members[0].max_stress / 355e6, 1e-12);
}

TEST(FrameStatics, PortalFrameSwayBySlopeDeflection) {
  // Fixed-base portal, columns h, beam L, a lateral load H at the beam: slope-deflection with i_c = EI_c/h,
  // i_b = EI_b/L (axially rigid members) gives the sway
  //   Delta = H h^2 (4 i_c + 6 i_b) / (4 i_c (6 i_c + 36 i_b)),
  // which tends to H h^3 / (24 E I_c) for a rigid beam and H h^3 / (6 E I_c) for a pinned one. The members here are
  // axially very stiff (A = 1 m^2): the beam still stretches by (H/2) L / (E A), 3e-5 of the sway, so the
  // tolerance is 1e-4.
  const double h = 3.0, l = 4.0, ic = 2e-5, ib = 5e-5;
  FrameModel m;
  m.name = "portal";
  m.theory = BeamTheory::kEulerBernoulli;
  m.materials.push_back(testing::TestSteel());
  m.sections.push_back({"column", GeneralSection(1.0, ic, ic, 1e-5, 0.5, 0.5, 0.2, 0.2)});
  m.sections.push_back({"beam", GeneralSection(1.0, ib, ib, 1e-5, 0.5, 0.5, 0.3, 0.2)});
  m.nodes = {{"A", 0, 0, 0}, {"B", 0, 0, h}, {"C", l, 0, h}, {"D", l, 0, 0}};
  m.members = {{"c1", 0, 1, 0, 0, 0.0}, {"b", 1, 2, 1, 0, 0.0}, {"c2", 3, 2, 0, 0, 0.0}};
  m.supports = {Clamp(0), Clamp(3)};
  const double force = 10000.0;
  m.load_cases.push_back(TipLoad(1, {force, 0, 0}));
  const double i_c = E * ic / h, i_b = E * ib / l;
  const double sway = force * h * h * (4 * i_c + 6 * i_b) / (4 * i_c * (6 * i_c + 36 * i_b));
  const FrameResult r = SolveFrame(m);
  EXPECT_NEAR(r.cases[0].nodes[1].displacement[0], sway, 1e-4 * sway);
  EXPECT_NEAR(r.cases[0].nodes[2].displacement[0], sway, 1e-4 * sway);
  // The base shears share H; the overturning moment H h is carried by the couple of vertical reactions and the
  // base moments (equilibrium about the base of A).
  const auto& rx = r.cases[0].reactions;
  EXPECT_NEAR(rx[0].force[0] + rx[1].force[0], -force, 1e-6);
  // Moment about y at A, M_y = z F_x - x F_z: the base moments, the vertical reaction at D and the load.
  EXPECT_NEAR(rx[0].moment[1] + rx[1].moment[1] - l * rx[1].force[2] + h * force, 0.0, 1e-6);
}

TEST(FrameStatics, SimplySupportedBeamUnderUniformLoad) {
  // Closed form: mid-span deflection 5 w L^4 / (384 E I), end reactions w L / 2, mid-span moment w L^2 / 8. With
  // consistent (fixed-end) load vectors the nodal deflections of cubic elements are exact.
  const SectionProperties s = RectangularTube(0.1, 0.05, 0.003);
  FrameModel m = StraightBeam(4.0, 8, s);
  FrameSupport pin = Clamp(0);
  pin.fixed = {true, true, true, true, false, false};
  FrameSupport roller = Clamp(8);
  roller.fixed = {false, true, true, false, false, false};
  m.supports = {pin, roller};
  FrameLoadCase c;
  c.name = "udl";
  const double w = 2000.0, l = 4.0;
  for (std::size_t e = 0; e < 8; ++e) c.distributed.push_back({e, {0, 0, -w}});
  m.load_cases.push_back(c);
  const FrameResult r = SolveFrame(m);
  EXPECT_NEAR(-r.cases[0].nodes[4].displacement[2], 5 * w * std::pow(l, 4) / (384 * E * s.iy), 1e-9);
  EXPECT_NEAR(r.cases[0].reactions[0].force[2], w * l / 2, 1e-6);
  EXPECT_NEAR(r.cases[0].reactions[1].force[2], w * l / 2, 1e-6);
  // The largest bending stress is at mid-span, M / W_y = w L^2 / (8 W_y) (the shear is zero there).
  const double sigma = w * l * l / 8 / s.wy;
  EXPECT_NEAR(r.cases[0].max_stress, sigma, 1e-6 * sigma);
}

TEST(FrameStatics, ReactionsBalanceGravityAndLoadsInThreeDimensions) {
  // Property: the reactions balance every applied force and its moment about the origin (static equilibrium),
  // on a skew 3D frame with rolled members, gravity at 1.5 g, a lumped mass, member and nodal loads.
  FrameModel m;
  m.name = "skew";
  m.materials.push_back(testing::TestSteel());
  m.sections.push_back({"rhs", RectangularTube(0.08, 0.04, 0.003)});
  m.sections.push_back({"angle", Angle(0.05, 0.04, 0.005)});
  m.nodes = {{"A", 0, 0, 0}, {"B", 1.2, 0.1, 0.9}, {"C", 2.0, 1.1, 1.0}, {"D", 0.3, 1.4, 0.0}, {"E", 1.1, 0.7, 1.6}};
  m.members = {{"1", 0, 1, 0, 0, 0.3}, {"2", 1, 2, 1, 0, 1.0}, {"3", 2, 3, 0, 0, -0.4}, {"4", 1, 4, 1, 0, 0.0},
               {"5", 4, 2, 0, 0, 2.0}, {"6", 4, 3, 1, 0, 0.0}};
  m.supports = {Clamp(0), Clamp(3)};
  m.masses.push_back({"engine", 4, 120.0, {5, 6, 7}});
  FrameLoadCase c;
  c.name = "mixed";
  c.gravity = {0, 0, -1.5 * kStandardGravity};
  c.nodal.push_back({2, {300, -200, 800}, {50, 20, -30}});
  c.distributed.push_back({1, {0, 100, -400}});
  m.load_cases.push_back(c);
  const FrameResult r = SolveFrame(m);
  const FrameMass mass = MassProperties(m);
  // Sum of the applied forces: the weight at 1.5 g, the nodal load, the member load times its length.
  const double l2 = MemberLength(m, m.members[1]);
  std::array<double, 3> applied = {300, -200 + 100 * l2, 800 - 400 * l2 - 1.5 * kStandardGravity * mass.total};
  std::array<double, 3> reaction{};
  for (const auto& rr : r.cases[0].reactions)
    for (int k = 0; k < 3; ++k) reaction[k] += rr.force[k];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(reaction[k] + applied[k], 0.0, 1e-6) << k;
  // Moments about z of the vertical loads vanish only in total: check M_z = sum x F_y - y F_x over everything.
  double mz = 50 * 0 - 30;  // the nodal moment's z part
  const auto& n = m.nodes;
  mz += n[2].x * -200 - n[2].y * 300;
  mz += 100 * l2 * (n[1].x + n[2].x) / 2;
  for (const auto& rr : r.cases[0].reactions)
    mz += rr.moment[2] + n[rr.node].x * rr.force[1] - n[rr.node].y * rr.force[0];
  EXPECT_NEAR(mz, 0.0, 1e-6);
  EXPECT_GT(r.cases[0].max_utilisation, 0.0);
}

TEST(FrameStatics, SpringSupportAndPrescribedDisplacement) {
  // A cantilever whose tip rests on a spring k: delta = P / (k + 3 E I / L^3) (springs in parallel). The same
  // cantilever with the tip held 5 mm down needs the force 3 E I d / L^3 there (the reaction at the tip).
  const SectionProperties s = SquareTube(0.05, 0.003);
  FrameModel m = StraightBeam(1.0, 2, s);
  m.supports.push_back(Clamp(0));
  FrameSupport spring;
  spring.node = 2;
  spring.spring[2] = 2e6;
  m.supports.push_back(spring);
  m.load_cases.push_back(TipLoad(2, {0, 0, -5000.0}));
  FrameLoadCase held;
  held.name = "held";
  held.prescribed.push_back({2, 2, -0.005});
  m.load_cases.push_back(held);
  const double k_beam = 3 * E * s.iy;
  const FrameResult r = SolveFrame(m);
  EXPECT_NEAR(r.cases[0].nodes[2].displacement[2], -5000.0 / (2e6 + k_beam), 1e-12);
  EXPECT_NEAR(r.cases[0].reactions[1].force[2], 2e6 * 5000.0 / (2e6 + k_beam), 1e-6);
  // Prescribed: the reaction is all that the ground gives the tip, the spring's -k d and the constraint's
  // (3EI/L^3 + k) d together: the force that bends the beam, 3 E I d / L^3.
  EXPECT_NEAR(r.cases[1].reactions[1].force[2], -k_beam * 0.005, 1e-6);
  EXPECT_EQ(r.factorisations, 2u);
}

TEST(FrameStatics, RollAngleTurnsTheSection) {
  // A 60 x 20 mm bar rolled 90 deg about its axis bends about its strong axis under a vertical load.
  const SectionProperties s = SolidRectangle(0.06, 0.02);
  FrameModel m = StraightBeam(1.0, 1, s);
  m.members[0].roll = kPi / 2;
  m.supports.push_back(Clamp(0));
  m.load_cases.push_back(TipLoad(1, {0, 0, -100.0}));
  EXPECT_NEAR(-SolveFrame(m).cases[0].nodes[1].displacement[2], 100.0 / (3 * E * s.iz), 1e-12);
}

TEST(FrameStatics, MechanismIsAnErrorNamingTheFreeNodeNeverNaN) {
  const SectionProperties s = RoundTube(0.03, 0.002);
  FrameModel m = StraightBeam(1.0, 3, s);
  m.load_cases.push_back(TipLoad(3, {0, 0, -1.0}));
  // No support at all: six rigid-body modes.
  try {
    SolveFrame(m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beam: the frame is a mechanism: node N"), std::string::npos) << e.what();
  }
  // Pinned at both ends on a line: free to spin about its own axis (rx).
  FrameSupport pin;
  pin.node = 0;
  pin.fixed = {true, true, true, false, false, false};
  FrameSupport pin2 = pin;
  pin2.node = 3;
  m.supports = {pin, pin2};
  try {
    SolveFrame(m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("can move in rx (rotation about x)"), std::string::npos) << e.what();
  }
  // A node on no member.
  m.supports = {Clamp(0)};
  m.nodes.push_back({"loose", 5, 5, 5});
  try {
    SolveFrame(m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("node loose is on no member and free in ux"), std::string::npos)
        << e.what();
  }
}

TEST(FrameStatics, LongSlenderCantileverIsNotMistakenForAMechanism) {
  // 400 elements: the condensed tip stiffness is ~1e-8 of an element's own, far above the 1e-12 threshold. The
  // solution is still PL^3/3EI; rounding grows with the condition number (~n^4), hence 1e-5 relative.
  FrameModel m = StraightBeam(10.0, 400, RoundTube(0.05, 0.002));
  m.supports.push_back(Clamp(0));
  m.load_cases.push_back(TipLoad(400, {0, 0, -10.0}));
  const SectionProperties s = RoundTube(0.05, 0.002);
  const double tip = -10.0 * 1000 / (3 * E * s.iy);
  EXPECT_NEAR(SolveFrame(m).cases[0].nodes[400].displacement[2], tip, 1e-5 * -tip);
}

TEST(FrameStatics, BadModelsAreRefusedWithTheirNames) {
  FrameModel m = StraightBeam(1.0, 1, RoundTube(0.03, 0.002));
  m.supports.push_back(Clamp(0));
  EXPECT_THROW(SolveFrame(m), InputError);  // no load case
  m.load_cases.push_back(TipLoad(1, {0, 0, NAN}));
  EXPECT_THROW(SolveFrame(m), InputError);
  m.load_cases[0] = TipLoad(1, {0, 0, 1});
  m.nodes[1].x = 0.0;
  try {
    SolveFrame(m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("member M1 has zero length: its nodes N0 and N1 coincide"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace chassis::structures
