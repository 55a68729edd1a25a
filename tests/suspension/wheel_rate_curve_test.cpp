// The spring curve for a target wheel-rate curve through a travel-dependent motion ratio (book Sect. 3.9):
// F_s = F_w / MR, k_s = (k_w - F_s dMR/dz) / MR^2, against closed forms, the forward direction and a real
// linkage's kinematic motion ratio.

#include "chassis/suspension/wheel_rate_curve.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/suspension/kinematic_sweep.hpp"
#include "chassis/suspension/wheel_rate.hpp"
#include "linkage_fixtures.hpp"

namespace chassis::suspension {
namespace {

std::vector<double> Travels(const std::vector<WheelTargetPoint>& t) {
  std::vector<double> z;
  for (const auto& p : t) z.push_back(p.travel);
  return z;
}

std::vector<SpringForcePoint> SpringOf(const SpringCurveResult& r) {
  std::vector<SpringForcePoint> s;
  for (const auto& p : r.points) s.push_back({p.compression, p.spring_force, p.spring_rate});
  return s;
}

// Constant motion ratio (the simple lever, book Sect. 3.9): MR' = 0, so k_s = k_w / MR^2 and F_s = F_w / MR
// at every travel, and the existing forward function WheelRate(k_s, MR) gives the target back. Identities:
// 1e-9 relative (rounding of a division).
TEST(WheelRateCurve, ConstantMotionRatioIsTheSimpleLever) {
  const auto target = ConstantWheelRateTarget(25e3, 3500.0, 0.08, 0.08, 17);
  for (const auto& table : {std::vector<MotionRatioPoint>{{0.0, 0.7}},
                            std::vector<MotionRatioPoint>{{-0.1, 0.7}, {0.0, 0.7}, {0.1, 0.7}}}) {
    const SpringCurveResult r = SpringCurveForWheelTarget(target, table);
    ASSERT_EQ(r.points.size(), 17u);
    for (const auto& p : r.points) {
      EXPECT_NEAR(p.spring_rate, 25e3 / 0.49, 1e-9 * 25e3);
      EXPECT_NEAR(p.spring_rate, SpringRateForWheelRate(25e3, 0.7), 1e-9 * 25e3);
      EXPECT_NEAR(WheelRate(p.spring_rate, 0.7), p.wheel_rate, 1e-9 * 25e3);
      EXPECT_NEAR(p.spring_force, p.wheel_force / 0.7, 1e-9 * 3500.0);
      EXPECT_NEAR(p.compression, 0.7 * p.travel, 1e-15);
      EXPECT_NEAR(p.motion_ratio_slope, 0.0, 1e-12);  // differences of equal ratios: rounding only
    }
  }
}

// A motion ratio rising linearly with bump, MR = a + b z (a = 0.65, b = 1.5 /m: 0.53 at -80 mm, 0.77 at +80
// mm), under a constant 25 N/mm wheel rate through 3500 N at design. Closed form: s = a z + b z^2 / 2 (the
// linear interpolant is exact), F_s = (F_0 + k_w z) / MR, k_s = (k_w - F_s b) / MR^2 (1e-9 relative,
// rounding). A second method: the spring rate as the slope dF_s/ds of the computed curve itself, by central
// differences on 801 points (h = 0.2 mm): the truncation error h^2 F_s''' / 6 is below 1e-6 of k_s here, so
// 1e-5 relative.
TEST(WheelRateCurve, RisingMotionRatioClosedFormAndTheSlopeOfTheSpringCurve) {
  const double a = 0.65, b = 1.5, kw = 25e3, f0 = 3500.0;
  const std::vector<MotionRatioPoint> mr{{-0.08, a - 0.08 * b}, {0.08, a + 0.08 * b}};
  const SpringCurveResult r = SpringCurveForWheelTarget(ConstantWheelRateTarget(kw, f0, 0.08, 0.08, 801), mr);
  for (const auto& p : r.points) {
    const double ratio = a + b * p.travel;
    const double fs = (f0 + kw * p.travel) / ratio;
    EXPECT_NEAR(p.compression, a * p.travel + b * p.travel * p.travel / 2.0, 1e-15);
    EXPECT_NEAR(p.motion_ratio_slope, b, 1e-9);
    EXPECT_NEAR(p.spring_force, fs, 1e-9 * f0);
    EXPECT_NEAR(p.spring_rate, (kw - fs * b) / (ratio * ratio), 1e-9 * kw);
  }
  for (std::size_t i = 1; i + 1 < r.points.size(); ++i) {
    const auto &lo = r.points[i - 1], &mid = r.points[i], &hi = r.points[i + 1];
    const double slope = (hi.spring_force - lo.spring_force) / (hi.compression - lo.compression);
    EXPECT_NEAR(slope, mid.spring_rate, 1e-5 * std::abs(mid.spring_rate)) << mid.travel;
  }
  // The lever term matters: at design F_s b / MR^2 = 5385 N x 1.5 / 0.4225 = 19.1 N/mm of the 59.2 N/mm
  // that k_w / MR^2 alone would give. Closed form, printed digits.
  const auto& design = r.points[400];
  EXPECT_NEAR(design.travel, 0.0, 1e-15);
  EXPECT_NEAR(kw / (a * a) / 1000.0 - design.spring_rate / 1000.0, 19.12, 0.005);
}

// Round trip on a curved motion ratio (MR = 0.65 + 0.8 z + 4 z^2, sampled at 33 points as a kinematic sweep
// gives it) and the constant-frequency wheel curve of 1.3 Hz on 350 kg (Eq. 3.22-3.28 at the wheel): the
// spring curve found, run forward through WheelCurveFromSpring (F_w = F_s MR, k_w = k_s MR^2 + F_s MR'),
// gives the target back at the target's travels to rounding (1e-9 relative). Between the target's points (5
// mm apart) the forward function interpolates the spring linearly: the wheel force then agrees within the
// linear interpolation error h^2 F'' / 8 ~ 1.4e-4 of the force (2e-4 allowed).
TEST(WheelRateCurve, RoundTripThroughTheForwardFunction) {
  std::vector<MotionRatioPoint> mr;
  for (int i = 0; i <= 32; ++i) {
    const double z = -0.08 + 0.005 * i;
    mr.push_back({z, 0.65 + 0.8 * z + 4.0 * z * z});
  }
  const auto target = ConstantFrequencyWheelTarget(350.0, 1.3, 0.08, 0.08, 33);
  const SpringCurveResult r = SpringCurveForWheelTarget(target, mr);
  const auto back = WheelCurveFromSpring(SpringOf(r), mr, Travels(target));
  ASSERT_EQ(back.size(), target.size());
  for (std::size_t i = 0; i < target.size(); ++i) {
    EXPECT_NEAR(back[i].force, target[i].force, 1e-9 * target[i].force);
    EXPECT_NEAR(back[i].rate, target[i].rate, 1e-9 * target[i].rate);
  }
  // The motion-ratio slope of a parabola is exact at the sampled points (three-point differences).
  for (const auto& p : r.points) EXPECT_NEAR(p.motion_ratio_slope, 0.8 + 8.0 * p.travel, 1e-9);

  std::vector<double> between;
  for (int i = 0; i < 32; ++i) between.push_back(-0.0775 + 0.005 * i);
  const auto mid = WheelCurveFromSpring(SpringOf(r), mr, between);
  const double w2g = std::pow(2.0 * kPi * 1.3, 2) / kStandardGravity;
  for (const auto& p : mid) {
    const double f = 350.0 * kStandardGravity * std::exp(w2g * p.travel);
    EXPECT_NEAR(p.force, f, 2e-4 * f) << p.travel;
  }
}

// Property: a motion ratio rising in bump (MR' > 0) stiffens the wheel by itself, so the spring needs less
// rate than k_w / MR^2; a falling one needs more (the sign of F_s MR' with F_s > 0).
TEST(WheelRateCurve, RisingLeverNeedsASofterSpring) {
  const auto target = ConstantWheelRateTarget(30e3, 4000.0, 0.05, 0.05, 11);
  const auto rising = SpringCurveForWheelTarget(target, {{-0.05, 0.6}, {0.05, 0.7}});
  const auto falling = SpringCurveForWheelTarget(target, {{-0.05, 0.7}, {0.05, 0.6}});
  for (std::size_t i = 0; i < target.size(); ++i) {
    const auto &u = rising.points[i], &d = falling.points[i];
    EXPECT_LT(u.spring_rate, u.wheel_rate / (u.motion_ratio * u.motion_ratio));
    EXPECT_GT(d.spring_rate, d.wheel_rate / (d.motion_ratio * d.motion_ratio));
  }
}

// A real linkage: the double wishbone's kinematic spring motion ratio from the 3D sweep. The round trip
// through the forward function returns the 25 N/mm target to rounding (1e-9), and at design the spring rate
// is k_w / MR^2 corrected by the lever term F_s MR' / MR^2 (closed form at that point, 1e-9 relative).
TEST(WheelRateCurve, KinematicMotionRatioOfADoubleWishbone) {
  const KinematicSweep sweep = SweepKinematics(testing::DoubleWishbone(), "front");
  std::vector<MotionRatioPoint> mr;
  for (const auto& h : sweep.heave) mr.push_back({h.travel, *h.geometry.spring_motion_ratio});
  const auto target = ConstantWheelRateTarget(25e3, 3400.0, 0.08, 0.08, 33);
  const SpringCurveResult r = SpringCurveForWheelTarget(target, mr);
  const auto back = WheelCurveFromSpring(SpringOf(r), mr, Travels(target));
  for (std::size_t i = 0; i < target.size(); ++i) EXPECT_NEAR(back[i].rate, 25e3, 1e-9 * 25e3);
  const auto& d = r.points[16];
  ASSERT_NEAR(d.travel, 0.0, 1e-12);
  EXPECT_NEAR(d.motion_ratio, *sweep.design.spring_motion_ratio, 1e-9);
  EXPECT_NEAR(d.spring_rate,
              (25e3 - 3400.0 / d.motion_ratio * d.motion_ratio_slope) / std::pow(d.motion_ratio, 2),
              1e-9 * 25e3);
  EXPECT_FALSE(r.explanation.empty());
}

std::string ErrorOf(const std::vector<WheelTargetPoint>& t, const std::vector<MotionRatioPoint>& mr) {
  try {
    SpringCurveForWheelTarget(t, mr);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Bad tables answer with a message naming what is wrong, never NaN.
TEST(WheelRateCurve, BadTablesAreRejectedWithAMessage) {
  const auto t = ConstantWheelRateTarget(25e3, 3500.0, 0.08, 0.08, 5);
  EXPECT_NE(ErrorOf(t, {}).find("motion-ratio curve has no points"), std::string::npos);
  EXPECT_NE(ErrorOf(t, {{0.0, 0.0}}).find("motion ratio = 0 is outside the allowed range [0.05, 3]"),
            std::string::npos)
      << ErrorOf(t, {{0.0, 0.0}});
  EXPECT_NE(ErrorOf(t, {{-0.05, 0.7}, {0.05, 0.7}}).find("wheel travel -80 mm is outside"), std::string::npos)
      << ErrorOf(t, {{-0.05, 0.7}, {0.05, 0.7}});
  EXPECT_NE(ErrorOf(t, {{0.05, 0.7}, {-0.05, 0.7}}).find("motion-ratio travels must increase"),
            std::string::npos);
  EXPECT_NE(ErrorOf(t, {{0.01, 0.7}, {0.1, 0.7}}).find("must include the design position"),
            std::string::npos);
  EXPECT_NE(ErrorOf({}, {{0.0, 0.7}}).find("no points"), std::string::npos);
  EXPECT_NE(ErrorOf({{0.0, 3000.0, -5.0}}, {{0.0, 0.7}}).find("target wheel rate"), std::string::npos);
  EXPECT_NE(
      ErrorOf({{0.0, 3000.0, 2e4}, {0.0, 3000.0, 2e4}}, {{0.0, 0.7}}).find("target travels must increase"),
      std::string::npos);
  EXPECT_THROW(ConstantWheelRateTarget(25e3, 3500.0, 0.0, 0.0, 5), InputError);
  EXPECT_THROW(ConstantFrequencyWheelTarget(-350.0, 1.3, 0.08, 0.08, 5), InputError);
  EXPECT_THROW(WheelCurveFromSpring({{0.0, 1.0, 1.0}, {0.01, 2.0, 1.0}}, {{0.0, 0.7}}, {0.05}), InputError);
}

}  // namespace
}  // namespace chassis::suspension
