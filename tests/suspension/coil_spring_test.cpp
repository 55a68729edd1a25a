#include "chassis/suspension/coil_spring.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::suspension {
namespace {

// Closed form k = G d^4 / (8 n D^3) by hand: G = 79.3 GPa, d = 12.7 mm, D = 120 mm, n = 7.73:
// 79.3e9 * 2.60145e-8 / (8 * 7.73 * 1.728e-3) = 2062.95 / 0.106860 = 19305 N/m... per mm: 19.31 N/mm.
// The printed digits are 4 significant: tolerance 0.05 %.
TEST(CoilSpring, RateOfTheClosedForm) {
  EXPECT_NEAR(CoilSpringRate(79.3e9, 0.0127, 0.120, 7.73), 19305.0, 0.0005 * 19305.0);
  // Scaling laws of the formula: k ~ d^4, ~ 1/D^3, ~ 1/n (identities, 1e-12 relative).
  const double k = CoilSpringRate(79.3e9, 0.012, 0.1, 8.0);
  EXPECT_NEAR(CoilSpringRate(79.3e9, 0.024, 0.1, 8.0) / k, 16.0, 1e-12);
  EXPECT_NEAR(CoilSpringRate(79.3e9, 0.012, 0.2, 8.0) / k, 0.125, 1e-12);
  EXPECT_NEAR(CoilSpringRate(79.3e9, 0.012, 0.1, 4.0) / k, 2.0, 1e-12);
}

TEST(CoilSpring, ActiveCoilsInvertTheRate) {
  const double n = ActiveCoilsForRate(19300.0, 79.3e9, 0.0127, 0.120);
  EXPECT_NEAR(CoilSpringRate(79.3e9, 0.0127, 0.120, n), 19300.0, 1e-9);  // round trip, identity
  EXPECT_NEAR(n, 7.73, 0.005);  // the hand calculation above, 3 significant digits
}

// Wahl factor, Shigley Eq. 10-5, at C = 8: (31/28) + 0.615/8 = 1.10714 + 0.076875 = 1.18402.
TEST(CoilSpring, WahlFactorOfTheTextbook) {
  EXPECT_NEAR(WahlFactor(8.0), 31.0 / 28.0 + 0.615 / 8.0, 1e-12);
  EXPECT_THROW(WahlFactor(1.0), InputError);
}

TEST(CoilSpring, DesignGivesCoilsStressAndSolidLength) {
  CoilSpringDesignInput in;
  in.rate = 19300.0;
  in.wire_diameter = 0.0127;
  in.mean_diameter = 0.120;
  in.free_length = 0.330;
  in.force = 4000.0;
  const CoilSpringDesign d = DesignCoilSpring(in);
  EXPECT_NEAR(d.active_coils, 7.73, 0.005);
  EXPECT_NEAR(d.total_coils, d.active_coils + 2.0, 1e-12);              // squared and ground: n + 2
  EXPECT_NEAR(d.solid_length, 0.0127 * (d.active_coils + 2.0), 1e-12);  // L_s = d N_t
  EXPECT_NEAR(d.spring_index, 120.0 / 12.7, 1e-12);
  // tau = K_W 8 F D / (pi d^3): with C = 9.449, K_W = 1.1537; 8 * 4000 * 0.12 / (pi * 2.0484e-6) = 596.7 MPa
  // -> 688.4 MPa. Printed to 4 digits: 0.1 %.
  EXPECT_NEAR(*d.working_stress / 1e6, 1.1537 * 596.7, 0.001 * 688.4);
  EXPECT_NEAR(*d.working_deflection, 4000.0 / 19300.0, 1e-12);
  EXPECT_NEAR(*d.force_at_solid, 19300.0 * (0.330 - d.solid_length), 1e-9);
  // Surge: f = 1/2 sqrt(k / m_a) with m_a = 7850 (pi 0.0127^2 / 4)(pi 0.12 n) = 3.714 kg for n = 7.73 -> 36.0
  // Hz.
  EXPECT_NEAR(d.active_mass, 7850.0 * (kPi * 0.0127 * 0.0127 / 4.0) * (kPi * 0.12 * d.active_coils), 1e-12);
  EXPECT_NEAR(d.surge_frequency, 0.5 * std::sqrt(19300.0 / d.active_mass), 1e-12);
  EXPECT_GT(d.surge_frequency, 30.0);
  ASSERT_FALSE(d.explanation.empty());
  EXPECT_EQ(d.explanation.groups()[0].steps[0].equation, "n = G d^4 / (8 k D^3)");
  EXPECT_NEAR(d.explanation.groups()[0].steps[0].result.value, d.active_coils, 1e-12);
}

TEST(CoilSpring, EndTypesFollowShigleysTable) {
  CoilSpringDesignInput in;
  in.rate = 20000.0;
  in.wire_diameter = 0.012;
  in.mean_diameter = 0.1;
  const double n = ActiveCoilsForRate(20000.0, 79.3e9, 0.012, 0.1);
  const std::pair<CoilEnds, std::pair<double, double>> cases[] = {
      {CoilEnds::kPlain, {n, 0.012 * (n + 1)}},
      {CoilEnds::kPlainGround, {n + 1, 0.012 * (n + 1)}},
      {CoilEnds::kSquared, {n + 2, 0.012 * (n + 3)}},
      {CoilEnds::kSquaredGround, {n + 2, 0.012 * (n + 2)}}};
  for (const auto& [ends, expected] : cases) {
    in.ends = ends;
    const CoilSpringDesign d = DesignCoilSpring(in);
    EXPECT_NEAR(d.total_coils, expected.first, 1e-12);
    EXPECT_NEAR(d.solid_length, expected.second, 1e-12);
  }
}

TEST(CoilSpring, BadInputsAreInputErrorsWithTheRange) {
  EXPECT_THROW(CoilSpringRate(79.3e9, 0.0, 0.1, 8), InputError);
  EXPECT_THROW(CoilSpringRate(79.3e9, 0.012, 0.010, 8), InputError);  // D below d
  EXPECT_THROW(CoilSpringRate(79.3e9, 0.012, 0.1, 0), InputError);
  EXPECT_THROW(CoilSpringRate(std::nan(""), 0.012, 0.1, 8), InputError);
  try {
    ActiveCoilsForRate(-5.0, 79.3e9, 0.012, 0.1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "spring rate k = -0.005 N/mm is outside the allowed range (0, 100000] N/mm"),
              std::string::npos)
        << e.what();
  }
  CoilSpringDesignInput in;
  in.rate = 20000.0;
  in.wire_diameter = 0.012;
  in.mean_diameter = 0.1;
  in.free_length = 0.05;  // below the solid length
  try {
    DesignCoilSpring(in);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must be above the solid length"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chassis::suspension
