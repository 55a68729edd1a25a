#include "chassis/structures/frame_modes.hpp"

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

constexpr double E = 210e9, rho = 7850.0;

TEST(FrameModes, SimplySupportedBeamFrequencies) {
  // Closed form (Euler-Bernoulli): f_n = (n pi)^2 / (2 pi L^2) sqrt(E I / (rho A)). A round tube bends alike in y
  // and z, so the modes come in equal pairs. 20 cubic elements with consistent mass converge as h^4: the second
  // mode is within 1e-5; tolerance 1e-4.
  const SectionProperties s = RoundTube(0.05, 0.003);
  FrameModel m = StraightBeam(3.0, 20, s);
  FrameSupport pin = Clamp(0);
  pin.fixed = {true, true, true, true, false, false};
  FrameSupport roller = Clamp(20);
  roller.fixed = {false, true, true, false, false, false};
  m.supports = {pin, roller};
  ModeOptions o;
  o.count = 4;
  const FrameModes r = ComputeModes(m, o);
  ASSERT_EQ(r.modes.size(), 4u);
  const double f1 = kPi * kPi / (2 * kPi * 9.0) * std::sqrt(E * s.iy / (rho * s.area));
  EXPECT_NEAR(r.modes[0].frequency / f1, 1.0, 1e-4);
  EXPECT_NEAR(r.modes[1].frequency / f1, 1.0, 1e-4);
  EXPECT_NEAR(r.modes[2].frequency / (4 * f1), 1.0, 1e-4);
  EXPECT_NEAR(r.modes[3].frequency / (4 * f1), 1.0, 1e-4);
  // Lumped (HRZ) mass converges as h^2, from the other side: within 1 % at 20 elements.
  o.lumped = true;
  EXPECT_NEAR(ComputeModes(m, o).modes[0].frequency / f1, 1.0, 0.01);
}

TEST(FrameModes, CantileverFrequencyAndEffectiveMass) {
  // Closed form: f_1 = (1.8751)^2 / (2 pi L^2) sqrt(E I / (rho A)) (beta_1 L = 1.87510, Blevins, Formulas for
  // Natural Frequency and Mode Shape, Table 8-1); its effective mass is 0.6131 of the beam's (Chopra, Dynamics of
  // Structures, Example 17.3: 61.3 %). 40 elements: the effective mass within 1e-3 (the clamp node's share).
  const SectionProperties s = SolidRectangle(0.04, 0.02);
  FrameModel m = StraightBeam(1.0, 40, s);
  m.supports.push_back(Clamp(0));
  ModeOptions o;
  o.count = 3;
  const FrameModes r = ComputeModes(m, o);
  const double f1 = 1.8751 * 1.8751 / (2 * kPi) * std::sqrt(E * s.iy / (rho * s.area));
  EXPECT_NEAR(r.modes[0].frequency / f1, 1.0, 1e-4);  // weak axis: I_y (h = 20 mm along z)
  const double beam_mass = rho * s.area * 1.0;
  EXPECT_NEAR(r.modes[0].effective_mass[2] / beam_mass, 0.6131, 1e-3);
  EXPECT_NEAR(r.modes[0].effective_mass[1], 0.0, 1e-9 * beam_mass);
  // The shape is scaled to a unit largest translation, at the tip.
  EXPECT_NEAR(std::abs(r.modes[0].shape[40].displacement[2]), 1.0, 1e-12);
  EXPECT_LE(r.modes[0].effective_mass[2], r.moving_mass[2]);
}

TEST(FrameModes, TipMassOnALightCantilever) {
  // A 10 kg tip mass on a beam of negligible mass (rho = 1 kg/m^3): f = sqrt(3 E I / (m L^3)) / (2 pi), a single
  // degree of freedom; the beam's own mass is 1e-6 of the tip's, tolerance 1e-5.
  const SectionProperties s = SquareTube(0.04, 0.002);
  FrameModel m = StraightBeam(0.8, 4, s);
  m.materials[0].density = 1.0;
  m.supports.push_back(Clamp(0));
  m.masses.push_back({"tip", 4, 10.0, {}});
  ModeOptions o;
  o.count = 1;
  const double f = std::sqrt(3 * E * s.iy / (10.0 * 0.512)) / (2 * kPi);
  const FrameModes r = ComputeModes(m, o);
  EXPECT_NEAR(r.modes[0].frequency / f, 1.0, 1e-5);
  EXPECT_NEAR(r.modes[0].effective_mass[1] + r.modes[0].effective_mass[2], 10.0, 1e-3);
}

TEST(FrameModes, BadCountAndMechanism) {
  FrameModel m = StraightBeam(1.0, 2, RoundTube(0.03, 0.002));
  m.supports.push_back(Clamp(0));
  ModeOptions o;
  o.count = 12;
  try {
    ComputeModes(m, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("12 modes asked; give between 1 and 11 (the structure has 12 free"),
              std::string::npos)
        << e.what();
  }
  m.supports.clear();
  o.count = 2;
  EXPECT_THROW(ComputeModes(m, o), InputError);
}

}  // namespace
}  // namespace chassis::structures
