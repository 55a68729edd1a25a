#include "chassis/nvh/torsional_chain.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

TEST(TorsionalChain, TwoInertiasClosedForm) {
  // Closed form: w^2 = k (J1 + J2) / (J1 J2), node where theta_2 / theta_1 = -J1 / J2.
  const TorsionalChain c{{0.2, 0.8}, {5e4}};
  const auto m = TorsionalModes(c);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].frequency, 0.0);
  EXPECT_NEAR(m[1].frequency, std::sqrt(5e4 * 1.0 / 0.16) / (2 * kPi), 1e-9);
  EXPECT_NEAR(m[1].shape[1] / m[1].shape[0], -0.2 / 0.8, 1e-12);
  EXPECT_EQ(m[1].nodes, 1);
}

TEST(TorsionalChain, HolzerAgreesWithTheEigenproblem) {
  // Second method: a six-throw crank with damper, flywheel and gearbox input (inertias kg m^2, shafts N m/rad):
  // Holzer's roots equal the eigenvalues to the bisection's 1e-12 and the eigensolver's ~1e-10 relative.
  const TorsionalChain c{{0.05, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.25, 0.01},
                         {8e5, 1.2e6, 1.2e6, 1.2e6, 1.2e6, 1.2e6, 1.5e6, 2e4}};
  const auto modes = TorsionalModes(c);
  const auto holzer = HolzerFrequencies(c, 1.1 * modes.back().frequency);
  ASSERT_EQ(holzer.size(), modes.size());
  for (std::size_t j = 1; j < modes.size(); ++j) {
    EXPECT_NEAR(holzer[j], modes[j].frequency, 1e-8 * modes[j].frequency) << j;
    EXPECT_EQ(modes[j].nodes, static_cast<int>(j)) << j;  // mode j has j nodes
    // The residual torque of Holzer's table vanishes at the eigen frequency (relative to the inertia torques).
    const auto table = HolzerTable(c, modes[j].frequency);
    double scale = 0.0;
    for (const auto& r : table) scale = std::max(scale, std::abs(r.inertia_torque));
    EXPECT_NEAR(table.back().shaft_torque, 0.0, 1e-7 * scale) << j;
  }
}

TEST(TorsionalChain, CriticalSpeedOfAnOrder) {
  // n = f / q: a 300 Hz mode under the third order of a six-cylinder four-stroke is excited at 100 rev/s (6000 rpm).
  EXPECT_NEAR(CriticalSpeed(300.0, 3.0), 2 * kPi * 100.0, 1e-12);
  EXPECT_THROW(CriticalSpeed(300.0, 0.0), InputError);
}

TEST(TorsionalChain, BadInput) {
  try {
    TorsionalModes({{1.0, -2.0}, {1e4}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "inertias[1] = -2 kg m^2 is outside the allowed range (0, 10000] kg m^2");
  }
  EXPECT_THROW(TorsionalModes({{1.0, 2.0}, {}}), InputError);
  EXPECT_THROW(HolzerFrequencies({{1.0, 2.0}, {1e4}}, 100.0, 5), InputError);
}

}  // namespace
}  // namespace chassis::nvh
