#include "chassis/ride/quarter_car.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::ride {
namespace {

// The book's example (section 3.13.1): M_s 317.5 kg, M_u 45.4 kg, K_s 22 kN/m, K_t 192 kN/m.
const QuarterCarParameters kBook{317.5, 45.4, 22e3, 192e3, 0.0, 0.0};

TEST(QuarterCar, BookExampleNaturalFrequencies) {
  // Closed form of the 2x2 eigenproblem (book Eqs. 3.82-3.84): w^2 = [b -+ sqrt(b^2 - 4ac)] / 2a with
  // a = M_s M_u, b = M_s (K_s + K_t) + M_u K_s, c = K_s K_t, written out here independently of the library.
  const double a = 317.5 * 45.4, b = 317.5 * (22e3 + 192e3) + 45.4 * 22e3, c = 22e3 * 192e3;
  const double w1 = std::sqrt((b - std::sqrt(b * b - 4 * a * c)) / (2 * a));
  const double w2 = std::sqrt((b + std::sqrt(b * b - 4 * a * c)) / (2 * a));
  const QuarterCarModes m = UndampedModes(kBook);
  // The library uses the cancellation-free root 2c / (b + sqrt D); both forms agree to ~1e-12 relative here.
  EXPECT_NEAR(m.body.angular_frequency, w1, 1e-10 * w1);
  EXPECT_NEAR(m.wheel_hop.angular_frequency, w2, 1e-12 * w2);
  // The numbers: 1.2539 Hz body bounce and 10.9353 Hz wheel hop (the closed form evaluated to 4 decimals).
  EXPECT_NEAR(m.body.frequency, 1.2539, 5e-5);
  EXPECT_NEAR(m.wheel_hop.frequency, 10.9353, 5e-5);
  // The uncoupled estimates (ride rate on the body; the body held still) lie within 1 % for this mass ratio.
  EXPECT_NEAR(m.uncoupled_body, m.body.frequency, 0.01 * m.body.frequency);
  EXPECT_NEAR(m.uncoupled_wheel_hop, m.wheel_hop.frequency, 0.01 * m.wheel_hop.frequency);
}

TEST(QuarterCar, RootsMakeTheDeterminantVanishAndModesAreOrthogonal) {
  const QuarterCarModes m = UndampedModes(kBook);
  for (const UndampedMode& mode : {m.body, m.wheel_hop}) {
    const double w2 = mode.angular_frequency * mode.angular_frequency;
    const double det = (22e3 - 317.5 * w2) * (214e3 - 45.4 * w2) - 22e3 * 22e3;
    EXPECT_NEAR(det / (22e3 * 192e3), 0.0, 1e-10);
    // Second row of the eigenproblem with the shape: -K_s Z_s + (K_s + K_t - M_u w^2) Z_u = 0.
    EXPECT_NEAR(-22e3 * mode.shape[0] + (214e3 - 45.4 * w2) * mode.shape[1], 0.0, 1e-7 * 214e3);
  }
  // Mass orthogonality of the two modes: M_s Z_s1 Z_s2 + M_u Z_u1 Z_u2 = 0.
  const double dot = 317.5 * m.body.shape[0] * m.wheel_hop.shape[0] + 45.4 * m.body.shape[1] * m.wheel_hop.shape[1];
  EXPECT_NEAR(dot, 0.0, 1e-10 * 317.5);
  // Body mode: wheel moves with the body, less; wheel hop: against it, the body nearly still.
  EXPECT_GT(m.body.amplitude_ratio, 0.0);
  EXPECT_LT(m.body.amplitude_ratio, 1.0);
  EXPECT_LT(m.wheel_hop.amplitude_ratio, -10.0);
}

TEST(QuarterCar, DampedModesByEigenMatchTheUndampedOnes) {
  // Second method: the state-matrix eigenvalues with C = 0 are +- i w of the closed form (1e-9 relative).
  const auto modes = DampedModes(kBook);
  ASSERT_EQ(modes.size(), 2u);
  const QuarterCarModes u = UndampedModes(kBook);
  EXPECT_NEAR(modes[0].natural_frequency, u.body.frequency, 1e-9 * u.body.frequency);
  EXPECT_NEAR(modes[1].natural_frequency, u.wheel_hop.frequency, 1e-9 * u.wheel_hop.frequency);
  EXPECT_NEAR(modes[0].damping_ratio, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(modes[0].shape[1]), std::abs(u.body.shape[1]), 1e-9);
}

TEST(QuarterCar, DampedModesHaveConsistentFrequencies) {
  QuarterCarParameters p = kBook;
  p.damping = 1500.0;
  const auto modes = DampedModes(p);
  ASSERT_EQ(modes.size(), 2u);
  for (const auto& m : modes) {
    EXPECT_TRUE(m.oscillatory);
    // Identity of the complex root: f_d = f_n sqrt(1 - zeta^2).
    EXPECT_NEAR(m.damped_frequency, m.natural_frequency * std::sqrt(1 - m.damping_ratio * m.damping_ratio), 1e-12);
  }
  // Second method for light damping: first-order perturbation of the undamped modes, zeta_i = phi_i^T C phi_i /
  // (2 w_i phi_i^T M phi_i) with C acting across the suspension, (Z_s - Z_u)^2 C_s. Its error is second order in
  // the damping; at C_s = 300 N s/m (zeta about 0.05) it is below 2 % of zeta.
  QuarterCarParameters light = kBook;
  light.damping = 300.0;
  const auto lm = DampedModes(light);
  const QuarterCarModes u = UndampedModes(light);
  for (int i = 0; i < 2; ++i) {
    const UndampedMode& m = i == 0 ? u.body : u.wheel_hop;
    const double d = m.shape[0] - m.shape[1];
    const double mass = 317.5 * m.shape[0] * m.shape[0] + 45.4 * m.shape[1] * m.shape[1];
    const double zeta = 300.0 * d * d / (2.0 * m.angular_frequency * mass);
    EXPECT_NEAR(lm[static_cast<std::size_t>(i)].damping_ratio, zeta, 0.02 * zeta) << i;
  }
  // Very heavy damping locks the suspension: the body rides on the tyre and real roots appear.
  p.damping = 60000.0;
  bool real_root = false;
  for (const auto& m : DampedModes(p)) real_root |= !m.oscillatory;
  EXPECT_TRUE(real_root);
}

TEST(QuarterCar, BadParametersNameTheKey) {
  QuarterCarParameters p = kBook;
  p.spring_stiffness = -22e3;
  try {
    UndampedModes(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "spring_stiffness = -22000 N/m is outside the allowed range (0, 1e+07] N/m");
  }
  p = kBook;
  p.unsprung_mass = 0.0;
  EXPECT_THROW(DampedModes(p), InputError);
  p = kBook;
  p.damping = std::nan("");
  EXPECT_THROW(UndampedModes(p), InputError);
}

}  // namespace
}  // namespace chassis::ride
