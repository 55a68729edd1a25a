#include "chassis/steering/linkage.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::steering {
namespace {

constexpr double kDeg = kPi / 180.0;

TrapezoidGeometry Trapezoid(double beta_deg = 10.0, ArmPosition p = ArmPosition::kRearward) {
  return {1.49, 0.13, beta_deg * kDeg, p};
}

// Plan-view points of the geometry, rebuilt here independently of the solver: kingpins at (0, +-t/2), arms
// rearwards and inwards by beta, turned by the steer angle.
struct P {
  double x, y;
};
P ArmEnd(const TrapezoidGeometry& g, int side, double steer) {
  const double sigma = g.position == ArmPosition::kRearward ? 1.0 : -1.0;
  const double base = std::atan2(-sigma * side * std::sin(g.arm_angle), -sigma * std::cos(g.arm_angle));
  return {g.arm_length * std::cos(base + steer),
          side * g.kingpin_track / 2.0 + g.arm_length * std::sin(base + steer)};
}

// Loop closure: the one-piece track rod keeps its straight-ahead length at every position (an identity of the
// solution, so 1e-12 m).
TEST(FourBar, TrackRodLengthIsPreservedOverTheLockRange) {
  const auto g = Trapezoid();
  const auto k = SteeringLinkage::FourBar(g);
  const P l0 = ArmEnd(g, 1, 0.0), r0 = ArmEnd(g, -1, 0.0);
  const double rod = std::hypot(l0.x - r0.x, l0.y - r0.y);
  EXPECT_NEAR(k.track_rod_length(), rod, 1e-15);
  EXPECT_NEAR(rod, g.kingpin_track - 2.0 * g.arm_length * std::sin(g.arm_angle), 1e-15);
  for (double inner = 1.0; inner <= 45.0; inner += 4.0)
    for (bool left : {true, false}) {
      const auto s = k.AtInnerAngle(inner * kDeg, left);
      const P a = ArmEnd(g, 1, s.steer_left), b = ArmEnd(g, -1, s.steer_right);
      EXPECT_NEAR(std::hypot(a.x - b.x, a.y - b.y), rod, 1e-12) << inner;
      // The inner wheel turns more than the outer (positive Ackermann for beta > 0).
      const double in = left ? s.steer_left : -s.steer_right, out = left ? s.steer_right : -s.steer_left;
      EXPECT_NEAR(in, inner * kDeg, 1e-12);
      EXPECT_GT(in, out);
      EXPECT_GT(out, 0.0);
    }
}

// Six-bar: each track rod keeps its length between its rack joint (moved by x) and its arm end.
TEST(SixBar, TrackRodLengthsArePreservedAndTheRackMovesRightForALeftTurn) {
  const auto g = Trapezoid();
  const RackGeometry rack{0.76, 0.128};
  const auto k = SteeringLinkage::SixBar(g, rack);
  for (double x = -0.07; x <= 0.07; x += 0.01) {
    const auto s = k.AtInput(x);
    for (int side : {1, -1}) {
      const P a = ArmEnd(g, side, side > 0 ? s.steer_left : s.steer_right);
      const P r{-rack.offset, side * rack.length / 2.0 - x};
      EXPECT_NEAR(std::hypot(a.x - r.x, a.y - r.y), k.track_rod_length(), 1e-12);
    }
    if (x > 1e-9) {
      EXPECT_GT(s.steer_left, 0.0);  // x > 0 (rack to the right) turns left
    }
  }
}

// Symmetry: a right turn is the mirror image of a left turn.
TEST(SteeringLinkage, RightTurnMirrorsLeftTurn) {
  for (const auto& k :
       {SteeringLinkage::FourBar(Trapezoid()), SteeringLinkage::SixBar(Trapezoid(), {0.7, 0.12})}) {
    const auto l = k.AtInnerAngle(30.0 * kDeg, true);
    const auto r = k.AtInnerAngle(30.0 * kDeg, false);
    EXPECT_NEAR(l.steer_left, -r.steer_right, 1e-10);
    EXPECT_NEAR(l.steer_right, -r.steer_left, 1e-10);
  }
}

// The analytic rates d delta / dx against central differences of the position solution (a second, independent
// method). h = 1e-6 m: truncation O(h^2 delta''') ~ 1e-9 rad/m, rounding ~ 1e-16 / 1e-6 = 1e-10; 1e-6
// relative.
TEST(SteeringLinkage, RatesMatchFiniteDifferences) {
  const double h = 1e-6;
  for (const auto& k :
       {SteeringLinkage::FourBar(Trapezoid()), SteeringLinkage::SixBar(Trapezoid(), {0.76, 0.128})}) {
    for (double x : {0.0, 0.02, 0.05, -0.04}) {
      const auto s = k.AtInput(x), p = k.AtInput(x + h), m = k.AtInput(x - h);
      EXPECT_NEAR(s.rate_left, (p.steer_left - m.steer_left) / (2 * h), 1e-6 * std::abs(s.rate_left));
      EXPECT_NEAR(s.rate_right, (p.steer_right - m.steer_right) / (2 * h), 1e-6 * std::abs(s.rate_right));
    }
  }
}

// Virtual work: the input force times a small input travel equals the work of the kingpin moments (second
// method for the static force transfer); and the rod force times its lever equals each wheel's moment.
TEST(SteeringLinkage, ForcesSatisfyVirtualWork) {
  const auto k = SteeringLinkage::SixBar(Trapezoid(), {0.76, 0.128});
  const auto s = k.AtInnerAngle(35.0 * kDeg, true);
  const double ml = -600.0, mr = -450.0;  // resisting a left turn
  const auto f = SteeringLinkage::Forces(s, ml, mr);
  const double h = 1e-7;
  const auto p = k.AtInput(s.x + h);
  const double work_moments = -(ml * (p.steer_left - s.steer_left) + mr * (p.steer_right - s.steer_right));
  EXPECT_NEAR(f.input_force * h, work_moments, 1e-6 * std::abs(work_moments));
  EXPECT_NEAR(f.rod_force_left * s.lever_left, 600.0, 1e-9);
  EXPECT_NEAR(f.rod_force_right * s.lever_right, 450.0, 1e-9);
  EXPECT_GT(f.input_force, 0.0);
}

TEST(SteeringLinkage, ForwardArmsGiveAckermannToo) {
  const auto k = SteeringLinkage::FourBar(Trapezoid(10.0, ArmPosition::kForward));
  const auto s = k.AtInnerAngle(30.0 * kDeg, true);
  EXPECT_GT(s.steer_left, s.steer_right);
  EXPECT_EQ(ArmPositionName(ArmPosition::kForward), "forward");
}

// Dead centre: beyond MaxInnerAngle the linkage cannot go, and the error says so with the reachable limit.
TEST(SteeringLinkage, LockBeyondTheDeadCentreIsAnErrorNamingTheLimit) {
  const auto k = SteeringLinkage::SixBar(Trapezoid(20.0), {0.76, 0.128});
  const double max = k.MaxInnerAngle();
  EXPECT_GT(max, 40.0 * kDeg);
  EXPECT_LT(max, 89.0 * kDeg);
  EXPECT_NO_THROW(k.AtInnerAngle(max - 1e-6, true));
  try {
    k.AtInnerAngle(max + 0.01, true);
    FAIL() << "no error beyond the dead centre";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("beyond the dead centre"), std::string::npos) << m;
    EXPECT_NE(m.find("reaches at most"), std::string::npos) << m;
  }
  // The transmission angle closes towards 0 or 180 deg as the dead centre nears.
  const auto near = k.AtInnerAngle(max - 1e-4, true);
  const double tr = std::fmin(std::fmin(near.transmission_left, kPi - near.transmission_left),
                              std::fmin(near.transmission_right, kPi - near.transmission_right));
  EXPECT_LT(tr, 3.0 * kDeg);
}

TEST(SteeringLinkage, UnreachableInputAndBadGeometryAreErrors) {
  const auto k = SteeringLinkage::SixBar(Trapezoid(), {0.76, 0.128});
  EXPECT_THROW(k.AtInput(0.5), InputError);
  EXPECT_THROW(k.AtInnerAngle(-1.0 * kDeg, true), InputError);
  EXPECT_THROW(SteeringLinkage::FourBar({1.49, -0.13, 0.1, ArmPosition::kRearward}), InputError);
  EXPECT_THROW(SteeringLinkage::FourBar({1.49, 0.13, 50.0 * kDeg, ArmPosition::kRearward}), InputError);
  EXPECT_THROW(SteeringLinkage::SixBar(Trapezoid(), {1.6, 0.1}), InputError);  // rack wider than the kingpins
  try {
    SteeringLinkage::FourBar({0.30, 0.30, 40.0 * kDeg, ArmPosition::kRearward});  // 2 l sin(beta) > t
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no room for a track rod"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chassis::steering
