// Anti-dive, anti-squat and pitch (book Sect. 3.11) against closed forms from the side-view geometry.
//
// The side-view instant centre (SVIC) of a corner is placed by hand; the path slope dx/dz of a point P of the
// wheel carrier turning about it is -(P_z - IC_z) / (P_x - IC_x) (the velocity is perpendicular to the radius
// from the IC), the same quantity corner_geometry.hpp takes from the 3D velocity analysis. The closed forms
// (Milliken & Milliken, RCVD Sect. 17.4; book Sect. 3.11) use the angle theta of the line from the contact
// patch (outboard brakes, beam-axle drive) or the wheel centre (inboard brakes, independent drive) to the
// SVIC: AD = beta tan(theta_f) L / h, AS = (1 - xi) tan(theta_r) L / h.

#include "chassis/suspension/anti_pitch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::suspension {
namespace {

// A car of 1500 kg, h = 0.55 m, L = 2.6 m, 70 % front braking, wheel centres 0.30 m above the ground.
// Front SVIC 2.0 m behind and 0.25 m above the front contact patch; rear SVIC 1.5 m ahead and 0.20 m above
// the rear contact patch.
constexpr double kMass = 1500.0, kCg = 0.55, kWheelbase = 2.6, kBeta = 0.7, kWheelCentre = 0.30;
constexpr double kFrontIcBehind = 2.0, kFrontIcHeight = 0.25, kRearIcAhead = 1.5, kRearIcHeight = 0.20;

// dx/dz of the point (x, z) turning about the side-view IC (x_ic, z_ic).
double PathSlope(double x, double z, double x_ic, double z_ic) { return -(z - z_ic) / (x - x_ic); }

AntiPitchInput Car() {
  AntiPitchInput in;
  in.mass = kMass;
  in.cg_height = kCg;
  in.wheelbase = kWheelbase;
  in.brake_front_share = kBeta;
  in.drive_front_share = 0.0;  // rear-wheel drive
  // Front corner: contact patch at x = 0, its SVIC behind (negative x).
  in.front.patch_path_slope = PathSlope(0.0, 0.0, -kFrontIcBehind, kFrontIcHeight);
  in.front.centre_path_slope = PathSlope(0.0, kWheelCentre, -kFrontIcBehind, kFrontIcHeight);
  in.front.wheel_rate = 25e3;
  // Rear corner: contact patch at x = 0, its SVIC ahead.
  in.rear.patch_path_slope = PathSlope(0.0, 0.0, kRearIcAhead, kRearIcHeight);
  in.rear.centre_path_slope = PathSlope(0.0, kWheelCentre, kRearIcAhead, kRearIcHeight);
  in.rear.wheel_rate = 30e3;
  return in;
}

// Outboard brakes: the angle from the contact patch to the SVIC, tan(theta_f) = 0.25 / 2.0 (closed form).
// AD = 0.7 x 0.125 x 2.6 / 0.55 = 41.36 %; rear anti-lift (1 - 0.7)(0.20 / 1.5) 2.6 / 0.55 = 18.91 %.
// Identities of the same arithmetic: 1e-12 relative.
TEST(AntiPitch, OutboardBrakesUseTheLineFromTheContactPatchToTheInstantCentre) {
  const AntiPitchResult r = AnalyseAntiPitch(Car());
  const double tan_f = std::tan(std::atan2(kFrontIcHeight, kFrontIcBehind));
  const double tan_r = std::tan(std::atan2(kRearIcHeight, kRearIcAhead));
  EXPECT_NEAR(r.tan_front_braking, tan_f, 1e-12);
  EXPECT_NEAR(r.tan_rear_braking, tan_r, 1e-12);
  EXPECT_NEAR(r.anti_dive, kBeta * tan_f * kWheelbase / kCg, 1e-12);
  EXPECT_NEAR(r.anti_lift_rear, (1.0 - kBeta) * tan_r * kWheelbase / kCg, 1e-12);
  EXPECT_NEAR(r.anti_dive * 100.0, 41.36, 0.005);  // printed digits of the hand calculation
  EXPECT_NEAR(r.anti_lift_rear * 100.0, 18.91, 0.005);
}

// Inboard brakes: the body reacts the brake torque, so only the force at the wheel centre acts on the
// linkage: the angle from the wheel centre to the SVIC, tan = (0.25 - 0.30) / 2.0 = -0.025 at the front (the
// SVIC below the wheel centre: pro-dive), (0.20 - 0.30) / 1.5 at the rear (pro-lift). Closed form, 1e-12.
TEST(AntiPitch, InboardBrakesUseTheLineFromTheWheelCentre) {
  AntiPitchInput in = Car();
  in.front.inboard_brakes = in.rear.inboard_brakes = true;
  const AntiPitchResult r = AnalyseAntiPitch(in);
  const double tan_f = (kFrontIcHeight - kWheelCentre) / kFrontIcBehind;
  const double tan_r = (kRearIcHeight - kWheelCentre) / kRearIcAhead;
  EXPECT_NEAR(r.tan_front_braking, tan_f, 1e-12);
  EXPECT_NEAR(r.anti_dive, kBeta * tan_f * kWheelbase / kCg, 1e-12);
  EXPECT_NEAR(r.anti_lift_rear, (1.0 - kBeta) * tan_r * kWheelbase / kCg, 1e-12);
  EXPECT_LT(r.anti_dive, 0.0);
  // Moving the brakes inboard lowers the anti-dive by beta (r / d) L / h (the wheel centre height over the
  // IC distance): 0.7 x 0.30 / 2.0 x 2.6 / 0.55.
  EXPECT_NEAR(AnalyseAntiPitch(Car()).anti_dive - r.anti_dive,
              kBeta * kWheelCentre / kFrontIcBehind * kWheelbase / kCg, 1e-12);
}

// Anti-squat of a driven rear axle: an independent rear with the differential on the body reacts the drive
// torque in the body (the wheel-centre line); a beam axle's housing reacts it (the contact-patch line). With
// 40 % of the drive at the front (4WD) the rear share (1 - xi) = 0.6 scales it, and the front's anti-lift is
// xi tan(theta_f) L / h from the front wheel-centre line. Closed forms, 1e-12.
TEST(AntiPitch, AntiSquatOfADrivenRearAxle) {
  const double lh = kWheelbase / kCg;
  // The SVIC 0.10 m below the wheel centre: the line rises towards the wheel, tan = -0.0667 (pro-squat).
  const double tan_centre = (kRearIcHeight - kWheelCentre) / kRearIcAhead;
  AntiPitchInput in = Car();
  AntiPitchResult r = AnalyseAntiPitch(in);
  EXPECT_NEAR(r.tan_rear_drive, -PathSlope(0.0, kWheelCentre, kRearIcAhead, kRearIcHeight), 1e-12);
  EXPECT_NEAR(r.anti_squat, tan_centre * lh, 1e-12);
  EXPECT_NEAR(r.anti_lift_front, 0.0, 1e-15);  // nothing drives the front

  in.rear.beam_axle = true;
  r = AnalyseAntiPitch(in);
  EXPECT_NEAR(r.anti_squat, kRearIcHeight / kRearIcAhead * lh, 1e-12);
  EXPECT_NEAR(r.anti_squat * 100.0, 63.03, 0.005);  // 0.1333 x 4.727, printed digits

  in.drive_front_share = 0.4;
  r = AnalyseAntiPitch(in);
  EXPECT_NEAR(r.anti_squat, 0.6 * kRearIcHeight / kRearIcAhead * lh, 1e-12);
  EXPECT_NEAR(r.anti_lift_front, 0.4 * (kFrontIcHeight - kWheelCentre) / kFrontIcBehind * lh, 1e-12);

  in.drive_front_share = 1.0;  // front-wheel drive: no rear drive force, no anti-squat
  EXPECT_NEAR(AnalyseAntiPitch(in).anti_squat, 0.0, 1e-15);
}

// Pitch under 0.8 g braking, by hand from the forces at the instant centres (a second derivation of the
// percentage form): the front brake force F_xf = beta m D through the front SVIC lifts the body by
// F_xf tan(theta_f), so each front spring takes (dW - F_xf tan theta_f) / 2 with dW = m D h / L, and each
// tyre dW / 2; the rear likewise with (1 - beta) m D. With k_wf = 25, k_wr = 30 and k_t = 200 N/mm: dW =
// 2489.38 N, front sink 35.417 mm, rear rise 39.868 mm, theta = 75.285 / 2600 = 1.6590 deg. The force form
// equals the library's percentage form to rounding (1e-12 relative); the printed hand result to its 4 digits
// (5e-5 deg).
TEST(AntiPitch, PitchUnderBrakingMatchesAHandCalculation) {
  AntiPitchInput in = Car();
  in.front.tyre_rate = in.rear.tyre_rate = 200e3;
  const AntiPitchResult r = AnalyseAntiPitch(in);
  const double decel = 0.8 * kStandardGravity;
  const double dw = kMass * decel * kCg / kWheelbase;
  const double fxf = kBeta * kMass * decel, fxr = (1.0 - kBeta) * kMass * decel;
  const double sink = (dw - fxf * kFrontIcHeight / kFrontIcBehind) / (2.0 * 25e3) + dw / (2.0 * 200e3);
  const double rise = (dw - fxr * kRearIcHeight / kRearIcAhead) / (2.0 * 30e3) + dw / (2.0 * 200e3);
  const double theta = (sink + rise) / kWheelbase;
  EXPECT_NEAR(r.pitch_per_braking * decel, theta, 1e-12 * theta);
  EXPECT_NEAR(r.pitch_per_braking * decel * 180.0 / kPi, 1.6590, 5e-5);

  // Acceleration at 0.3 g, rear-wheel drive, independent rear: the front rises by dW / (2 k_wf) (+ tyre),
  // the rear sinks by dW (1 - AS) / (2 k_wr) (+ tyre). Closed form, 1e-12 relative.
  const double accel = 0.3 * kStandardGravity;
  const double dwa = kMass * accel * kCg / kWheelbase;
  const double nose_up = (dwa / (2.0 * 25e3) + dwa / (2.0 * 200e3) +
                          dwa * (1.0 - r.anti_squat) / (2.0 * 30e3) + dwa / (2.0 * 200e3)) /
                         kWheelbase;
  EXPECT_NEAR(r.pitch_per_acceleration * accel, nose_up, 1e-12 * nose_up);

  // Rigid tyres (no tyre_rate): only the springs deflect.
  const AntiPitchResult rigid = AnalyseAntiPitch(Car());
  EXPECT_NEAR(
      rigid.pitch_per_braking * decel,
      ((dw - fxf * kFrontIcHeight / kFrontIcBehind) / 5e4 + (dw - fxr * kRearIcHeight / kRearIcAhead) / 6e4) /
          kWheelbase,
      1e-12);
}

// 100 % anti at both axles (tan theta = h / (share L)) sends the whole load transfer through the links: with
// rigid tyres the body does not pitch, and the zero-pitch anti-dive is exactly 100 % (law of the model,
// 1e-12). The same for 100 % anti-squat of a beam axle: only the front's rise remains under acceleration
// when nothing drives the front.
TEST(AntiPitch, HundredPercentAntiGivesZeroPitchOnRigidTyres) {
  AntiPitchInput in = Car();
  in.front.patch_path_slope = kCg / (kBeta * kWheelbase);
  in.rear.patch_path_slope = -kCg / ((1.0 - kBeta) * kWheelbase);
  in.rear.beam_axle = true;
  const AntiPitchResult r = AnalyseAntiPitch(in);
  EXPECT_NEAR(r.anti_dive, 1.0, 1e-12);
  EXPECT_NEAR(r.anti_lift_rear, 1.0, 1e-12);
  EXPECT_NEAR(r.pitch_per_braking, 0.0, 1e-15);
  EXPECT_NEAR(r.zero_pitch_anti_dive, 1.0, 1e-12);

  in.rear.patch_path_slope = -kCg / kWheelbase;  // AS = 100 % with all the drive at the rear
  const AntiPitchResult a = AnalyseAntiPitch(in);
  EXPECT_NEAR(a.anti_squat, 1.0, 1e-12);
  const double dw = kMass * kCg / kWheelbase;
  EXPECT_NEAR(a.pitch_per_acceleration, dw / (2.0 * 25e3) / kWheelbase, 1e-15);
}

// The zero-pitch anti-dive uses the same tyre model as the pitch angle: a front geometry built to give
// AD = AD_0 pitches by zero (1e-9 of the gradient without anti, rounding of the geometry), and with the tyres
// deflecting AD_0 exceeds the rigid-tyre value by k_wf (1/k_tf + 1/k_tr) (closed form, 1e-12).
TEST(AntiPitch, ZeroPitchAntiDiveCancelsThePitchIncludingTheTyres) {
  AntiPitchInput in = Car();
  in.front.tyre_rate = 180e3;
  in.rear.tyre_rate = 220e3;
  const AntiPitchResult r = AnalyseAntiPitch(in);
  const double rigid = 1.0 + 25e3 / 30e3 * (1.0 - r.anti_lift_rear);
  EXPECT_NEAR(r.zero_pitch_anti_dive, rigid + 25e3 * (1.0 / 180e3 + 1.0 / 220e3), 1e-12);
  EXPECT_GT(r.zero_pitch_anti_dive, 1.0);

  in.front.patch_path_slope = r.zero_pitch_anti_dive * kCg / (kBeta * kWheelbase);
  const AntiPitchResult z = AnalyseAntiPitch(in);
  EXPECT_NEAR(z.anti_dive, r.zero_pitch_anti_dive, 1e-12);
  EXPECT_NEAR(z.pitch_per_braking, 0.0, 1e-9 * r.pitch_per_braking);
}

// The calculation note carries the equations and the numbers used.
TEST(AntiPitch, ExplanationShowsTheClosedForms) {
  const AntiPitchResult r = AnalyseAntiPitch(Car());
  bool anti_dive = false, zero = false;
  for (const auto& g : r.explanation.groups())
    for (const auto& s : g.steps) {
      if (s.equation == "AD = beta tan(theta_f) L / h") {
        anti_dive = true;
        EXPECT_NEAR(s.result.value, r.anti_dive * 100.0, 1e-12);
      }
      if (s.title == "Anti-dive for zero pitch in braking") zero = true;
    }
  EXPECT_TRUE(anti_dive);
  EXPECT_TRUE(zero);
}

std::string ErrorOf(const AntiPitchInput& in) {
  try {
    AnalyseAntiPitch(in);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Bad inputs name the parameter, the axle and the allowed range; a tyre rate of zero would divide by zero.
TEST(AntiPitch, BadInputsNameTheParameter) {
  AntiPitchInput in = Car();
  in.rear.wheel_rate = -1.0;
  EXPECT_NE(ErrorOf(in).find("rear wheel rate"), std::string::npos) << ErrorOf(in);
  in = Car();
  in.front.tyre_rate = 0.0;
  EXPECT_NE(ErrorOf(in).find("front tyre rate = 0 N/mm is outside"), std::string::npos) << ErrorOf(in);
  in = Car();
  in.brake_front_share = 1.2;
  EXPECT_NE(ErrorOf(in).find("brake front share"), std::string::npos) << ErrorOf(in);
  in = Car();
  in.front.patch_path_slope = std::nan("");
  EXPECT_NE(ErrorOf(in).find("front contact-patch path slope = not a number"), std::string::npos)
      << ErrorOf(in);
}

}  // namespace
}  // namespace chassis::suspension
