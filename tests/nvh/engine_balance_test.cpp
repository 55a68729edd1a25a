#include "chassis/nvh/engine_balance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

constexpr double kDegree = kPi / 180.0;
constexpr double kR = 0.043, kL = 0.143, kM = 0.6, kW = 600.0, kPitch = 0.09;

// An inline engine of equal cylinder pitch with the given crank angles (deg), all upright.
Engine Inline(std::vector<double> cranks) {
  Engine e;
  e.crank = {kR, kL};
  e.reciprocating_mass = kM;
  for (std::size_t i = 0; i < cranks.size(); ++i) e.cylinders.push_back({kPitch * i, cranks[i] * kDegree, 0.0});
  return e;
}

TEST(EngineBalance, SingleCylinderPrimaryAndSecondary) {
  // Book section 5.10.1: a single cylinder's primary force m r w^2 cos(theta) and secondary m r w^2 C_2 cos(2 theta)
  // along its axis, each a plane force: half forward, half backward.
  const EngineBalance b = AnalyseBalance(Inline({0.0}), kW, 4);
  const double mrw2 = kM * kR * kW * kW;
  EXPECT_NEAR(b.orders[0].force_max, mrw2, 1e-9 * mrw2);
  EXPECT_NEAR(b.orders[0].force_forward, mrw2 / 2, 1e-9 * mrw2);
  EXPECT_NEAR(b.orders[1].force_max, mrw2 * b.orders[1].harmonic_coefficient, 1e-9 * mrw2);
  EXPECT_EQ(b.orders[2].force_max, 0.0);  // no odd orders beyond the first
}

TEST(EngineBalance, InlineFourFreeSecondaryForce) {
  // Book section 5.10.2: a flat-plane inline four (0, 180, 180, 0) has no primary force or couple; its secondary
  // forces add: 4 m r w^2 / n with n = l / r in the two-term approximation, 4 m r w^2 C_2 exactly, C_2 = lambda +
  // lambda^3 / 4 + ... (the book's figure is low by lambda^2 / 4 = 2.3 %); no secondary couple (mirror symmetry).
  const EngineBalance b = AnalyseBalance(Inline({0, 180, 180, 0}), kW, 4);
  const double mrw2 = kM * kR * kW * kW, n = kL / kR;
  EXPECT_EQ(b.orders[0].force_max, 0.0);
  EXPECT_EQ(b.orders[0].moment_max, 0.0);
  EXPECT_NEAR(b.orders[1].force_max, 4 * mrw2 * b.orders[1].harmonic_coefficient, 1e-9 * mrw2);
  EXPECT_NEAR(b.orders[1].force_max, 4 * mrw2 / n, 0.025 * 4 * mrw2 / n);
  EXPECT_EQ(b.orders[1].moment_max, 0.0);
  // A plane force: equal forward and backward parts, so a Lanchester pair of shafts at 2 w cancels it.
  EXPECT_NEAR(b.orders[1].force_forward, b.orders[1].force_backward, 1e-9 * mrw2);
  EXPECT_NEAR(b.orders[1].backward_unbalance, b.orders[1].force_backward / (4 * kW * kW), 1e-15);
  EXPECT_GT(b.orders[3].force_max, 0.0);  // the fourth order adds too
}

TEST(EngineBalance, InlineSixIsFullyBalanced) {
  // Book section 5.10.2: the inline six (0, 120, 240, 240, 120, 0) balances primary and secondary forces and
  // couples, and the fourth order; the sixth order adds (6 m r w^2 C_6), its couple cancels by symmetry.
  const EngineBalance b = AnalyseBalance(Inline({0, 120, 240, 240, 120, 0}), kW, 6);
  for (int k : {1, 2, 4}) {
    EXPECT_EQ(b.orders[k - 1].force_max, 0.0) << k;
    EXPECT_EQ(b.orders[k - 1].moment_max, 0.0) << k;
  }
  const double mrw2 = kM * kR * kW * kW;
  EXPECT_NEAR(b.orders[5].force_max, 6 * mrw2 * std::abs(b.orders[5].harmonic_coefficient), 1e-9 * mrw2);
  EXPECT_EQ(b.orders[5].moment_max, 0.0);
}

TEST(EngineBalance, InlineThreeFreePrimaryAndSecondaryCouples) {
  // Book section 5.10.2: the inline three (0, 120, 240) balances its forces but has free primary and secondary
  // couples in the plane of the cylinders: |sum x_i e^{i k phi_i}| = sqrt 3 a for pitch a (closed form), so
  // sqrt 3 m r w^2 a and sqrt 3 m r w^2 C_2 a; each a plane couple (half forward, half backward).
  const EngineBalance b = AnalyseBalance(Inline({0, 120, 240}), kW, 2);
  const double mrw2 = kM * kR * kW * kW;
  EXPECT_EQ(b.orders[0].force_max, 0.0);
  EXPECT_EQ(b.orders[1].force_max, 0.0);
  EXPECT_NEAR(b.orders[0].moment_max, std::sqrt(3.0) * mrw2 * kPitch, 1e-9 * mrw2 * kPitch);
  EXPECT_NEAR(b.orders[1].moment_max, std::sqrt(3.0) * mrw2 * b.orders[1].harmonic_coefficient * kPitch,
              1e-9 * mrw2 * kPitch);
  EXPECT_NEAR(b.orders[0].moment_forward, b.orders[0].moment_backward, 1e-9 * mrw2 * kPitch);
}

Engine CrossplaneV8() {
  // Throws 0, 90, 270, 180 deg at pitch a; two cylinders per throw, banks at -45 and +45 deg.
  Engine e;
  e.crank = {kR, kL};
  e.reciprocating_mass = kM;
  const double throws[4] = {0, 90, 270, 180};
  for (int i = 0; i < 4; ++i)
    for (double bank : {-45.0, 45.0})
      e.cylinders.push_back({kPitch * i, throws[i] * kDegree, bank * kDegree});
  // Numbered throw by throw (odd: bank -45); TDC at beta - phi: 315, 45, 225, 315, 45, 135, 135, 225 deg.
  e.firing_order = {2, 7, 8, 4, 5, 6, 3, 1};
  return e;
}

TEST(EngineBalance, CrossplaneV8PrimaryCoupleRotatesWithTheCrank) {
  // Book section 5.10.2: a 90-degree V8 on a crossplane crank has no primary or secondary force and no secondary
  // couple; its primary couple is sqrt 10 m r w^2 a (|0 + i a - 2 i a - 3 a| = sqrt 10 a for two cylinders of a
  // 90-degree V on each pin, whose primary is m r w^2 turning with the crank), purely forward, so counterweights
  // on the crank balance it.
  const EngineBalance b = AnalyseBalance(CrossplaneV8(), kW, 4);
  const double mrw2 = kM * kR * kW * kW;
  EXPECT_EQ(b.orders[0].force_max, 0.0);
  EXPECT_EQ(b.orders[1].force_max, 0.0);
  EXPECT_EQ(b.orders[1].moment_max, 0.0);
  EXPECT_NEAR(b.orders[0].moment_forward, std::sqrt(10.0) * mrw2 * kPitch, 1e-9 * mrw2 * kPitch);
  EXPECT_EQ(b.orders[0].moment_backward, 0.0);
  // That order fires evenly, every 90 deg of crank.
  std::vector<double> a = b.firing_angles;
  std::sort(a.begin(), a.end());
  for (std::size_t i = 1; i < a.size(); ++i) EXPECT_NEAR(a[i] - a[i - 1], kPi / 2, 1e-12) << i;
}

TEST(EngineBalance, RotatingMassesAddAForwardPrimary) {
  // A single cylinder's unbalanced rotating mass m_rot r w^2 turns with the crank; counterweights (b = 1) remove it.
  Engine e = Inline({0.0});
  e.rotating_mass = 1.0;
  const double mrw2 = kM * kR * kW * kW, rot = 1.0 * kR * kW * kW;
  const EngineBalance b = AnalyseBalance(e, kW, 1);
  EXPECT_NEAR(b.orders[0].force_forward, mrw2 / 2 + rot, 1e-9 * rot);
  EXPECT_NEAR(b.orders[0].force_backward, mrw2 / 2, 1e-9 * rot);
  e.rotating_balance = 1.0;
  EXPECT_NEAR(AnalyseBalance(e, kW, 1).orders[0].force_forward, mrw2 / 2, 1e-9 * rot);
}

TEST(EngineBalance, BadInput) {
  Engine e = Inline({0, 180, 180, 0});
  e.firing_order = {1, 3, 3, 2};
  try {
    CheckEngine(e);
    FAIL();
  } catch (const InputError& m) {
    EXPECT_STREQ(m.what(), "firing_order: give each cylinder number from 1 to 4 once");
  }
  e.firing_order.clear();
  EXPECT_THROW(FiringAngles(e), InputError);
  e.cylinders[1].bank_angle = 4.0;
  try {
    CheckEngine(e);
    FAIL();
  } catch (const InputError& m) {
    EXPECT_NE(std::string(m.what()).find("cylinders[1].bank_angle"), std::string::npos) << m.what();
  }
  EXPECT_THROW(AnalyseBalance(Inline({0}), 0.0, 2), InputError);
  EXPECT_THROW(AnalyseBalance(Engine{}, kW, 2), InputError);
}

}  // namespace
}  // namespace chassis::nvh
