#include "chassis/suspension/twist_beam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "chassis/core/error.hpp"
#include "chassis/suspension/kinematic_sweep.hpp"
#include "chassis/suspension/suspension_analysis.hpp"
#include "suspension/linkage_fixtures.hpp"

namespace chassis::suspension {
namespace {

using testing::Base;

// A rear twist beam of a compact car (left corner, x = 0 at the front axle): bushes 450 mm ahead of the wheel
// centre, the cross beam's shear centre 150 mm behind the bushes and 50 mm below them, the spring on the arm
// inboard of the wheel.
const Vec3 kPivot{-2.15, 0.62, 0.33};
const Vec3 kShearCentre{-2.30, 0.0, 0.28};

AxleSuspension TwistBeam() {
  AxleSuspension s = Base(LinkageType::kTwistBeam);
  s.hardpoints = {{"pivot", kPivot},
                  {"beam_shear_centre", kShearCentre},
                  {"wheel_centre", {-2.60, 0.75, 0.30}},
                  {"spring_lower", {-2.55, 0.52, 0.22}},
                  {"spring_upper", {-2.55, 0.52, 0.55}}};
  s.spring_mount = s.damper_mount = s.bar_mount = MountBody::kUpright;
  return s;
}

KinematicSolver Solver(const AxleSuspension& s) { return KinematicSolver(BuildLinkageModel(s, "rear")); }

using testing::ExpectJacobianMatchesDifferences;

TEST(TwistBeam, SevenCoordinatesTwoTravelInputs) {
  const KinematicSolver solver = Solver(TwistBeam());
  EXPECT_EQ(solver.size(), 7);
  EXPECT_EQ(TravelInputCount(solver.model()), 2);
  std::vector<double> r(7);
  solver.Residual(solver.DesignPose(), {}, r.data());
  for (double v : r) EXPECT_NEAR(v, 0.0, 1e-15);  // identities of the design geometry
}

TEST(TwistBeam, AnalyticJacobianMatchesFiniteDifferences) {
  const KinematicSolver solver = Solver(TwistBeam());
  ExpectJacobianMatchesDifferences(solver, solver.DesignPose(), {});
  // Heave, roll and single-wheel positions, where R, H(theta) and the twist are all away from the identity.
  for (const KinematicInputs in : {KinematicInputs{0.05, 0.05, 0.0}, KinematicInputs{0.04, -0.04, 0.0},
                                   KinematicInputs{0.06, -0.02, 0.0}, KinematicInputs{-0.05, 0.0, 0.0}})
    ExpectJacobianMatchesDifferences(solver, solver.SolveFromDesign(in), in);
}

// Heave (both wheels together) turns the axle about the bush line as one trailing arm: the same curves as a
// trailing_arm on the lateral axis through the bush (second model, exact: both are a rotation about that
// axis), the wheel centre on a circle about the bush in side view, no camber, toe or track change. 1e-9.
TEST(TwistBeam, HeaveIsThePureTrailingArmArc) {
  AxleSuspension arm = TwistBeam();
  arm.type = LinkageType::kTrailingArm;
  arm.hardpoints.erase("pivot");
  arm.hardpoints.erase("beam_shear_centre");
  arm.hardpoints["arm_pivot_inner"] = {kPivot.x, 0.10, kPivot.z};
  arm.hardpoints["arm_pivot_outer"] = kPivot;
  const KinematicSweep tb = SweepKinematics(TwistBeam(), "rear"), ta = SweepKinematics(arm, "rear");
  ASSERT_EQ(tb.heave.size(), ta.heave.size());
  const double r0 = std::hypot(-2.60 - kPivot.x, 0.30 - kPivot.z);
  for (std::size_t i = 0; i < tb.heave.size(); ++i) {
    const HeavePoint &a = tb.heave[i], &b = ta.heave[i];
    EXPECT_NEAR(a.geometry.wheel_centre.x, b.geometry.wheel_centre.x, 1e-9);
    EXPECT_NEAR(a.geometry.wheel_centre.z, b.geometry.wheel_centre.z, 1e-9);
    EXPECT_NEAR(a.geometry.camber, 0.0, 1e-9);
    EXPECT_NEAR(a.geometry.toe, 0.0, 1e-9);
    EXPECT_NEAR(a.track_change, 0.0, 1e-9);
    EXPECT_NEAR(*a.geometry.spring_motion_ratio, *b.geometry.spring_motion_ratio, 1e-9);
    EXPECT_NEAR(std::hypot(a.geometry.wheel_centre.x - kPivot.x, a.geometry.wheel_centre.z - kPivot.z), r0,
                1e-9);
  }
}

// The rates at design: heave turns about y (the bush line) only, with theta_dot = omega_y; roll turns the
// left half about the axis from its bush to the shear centre, which stays at rest, with theta_dot = 0. 1e-12:
// identities of the linear velocity analysis.
TEST(TwistBeam, HeaveAndRollAxesAtDesign) {
  const KinematicSolver solver = Solver(TwistBeam());
  const Pose design = solver.DesignPose();
  const Twist heave = solver.Rate(design, {}, RateInput::kHeave);
  EXPECT_NEAR(heave.angular_velocity.x, 0.0, 1e-12);
  EXPECT_NEAR(heave.angular_velocity.z, 0.0, 1e-12);
  EXPECT_NEAR(heave.crank_rate, heave.angular_velocity.y, 1e-12);
  const Twist roll = solver.Rate(design, {}, RateInput::kRoll);
  EXPECT_NEAR(roll.crank_rate, 0.0, 1e-12);
  const Vec3 a0 = Normalized(kShearCentre - kPivot);
  EXPECT_NEAR(Norm(Cross(roll.angular_velocity, a0)), 0.0, 1e-12);
  EXPECT_NEAR(Norm(roll.At(kShearCentre, design.position)), 0.0, 1e-12);
}

// Roll centre from the bush-to-shear-centre axis (the semi-trailing-arm hand construction, Reimpell): the
// axis pierces the wheel's transverse plane x = x_C at I; the roll centre is where the line from the contact
// patch C through I meets the centreline, h = (z_I - z_C) y_C / (y_C - y_I). A semi_trailing_arm on that axis
// is a second model (the same rotation). 1e-9 m.
TEST(TwistBeam, RollCentreFromTheBushToShearCentreAxis) {
  const AxleSuspension s = TwistBeam();
  const KinematicSweep sweep = SweepKinematics(s, "rear");
  const Vec3 c = sweep.design.contact_patch;
  const double t = (c.x - kPivot.x) / (kShearCentre.x - kPivot.x);
  const Vec3 pierce = kPivot + t * (kShearCentre - kPivot);
  const double hand = (pierce.z - c.z) * c.y / (c.y - pierce.y);
  EXPECT_NEAR(sweep.design_roll_centre_height, hand, 1e-9);
  EXPECT_GT(hand, 0.05);  // this geometry: about 68 mm, a typical twist-beam roll centre
  EXPECT_LT(hand, 0.25);

  AxleSuspension semi = s;
  semi.type = LinkageType::kSemiTrailingArm;
  semi.hardpoints.erase("pivot");
  semi.hardpoints.erase("beam_shear_centre");
  semi.hardpoints["arm_pivot_inner"] = kShearCentre;
  semi.hardpoints["arm_pivot_outer"] = kPivot;
  EXPECT_NEAR(SweepKinematics(semi, "rear").design_roll_centre_height, hand, 1e-9);

  // In roll the roll centre starts at the centreline (symmetry), and the cambers mirror: the left wheel at
  // +phi is the right one at -phi. 1e-9.
  const auto& roll = sweep.roll;
  const std::size_t mid = roll.size() / 2;
  ASSERT_TRUE(roll[mid].roll_centre.has_value());
  EXPECT_NEAR(roll[mid].roll_centre->y, 0.0, 1e-9);
  EXPECT_NEAR(roll[mid].roll_centre->height, hand, 1e-9);
  for (std::size_t i = 0; i < roll.size(); ++i)
    EXPECT_NEAR(roll[i].camber_left, roll[roll.size() - 1 - i].camber_right, 1e-9) << i;
}

// The right half is the mirror image twisted the other way: its wheel centre is at the right travel (the
// solver's last equation, to 1e-10 m), and its velocity is the difference quotient of solved positions
// (h = 1e-5 m: truncation ~1e-10, solver tolerance 1e-10 / h = 1e-5; tolerance 1e-4 per unit travel).
TEST(TwistBeam, RightHalfFollowsItsTravelAndItsRate) {
  const KinematicSolver solver = Solver(TwistBeam());
  const Vec3 w0 = solver.model().wheel_centre;
  const KinematicInputs in{0.05, -0.03, 0.0};
  const Pose pose = solver.SolveFromDesign(in);
  const Vec3 right = MirrorY(solver.Point(TwistBeamRightHalf(solver, pose), w0));
  EXPECT_NEAR(right.z, w0.z - 0.03, 1e-10);
  EXPECT_LT(right.y, 0.0);
  const double h = 1e-5;
  const Twist t = solver.Rate(pose, in, RateInput::kTravelRight);
  const Pose up = solver.SolveFrom(in, pose, {in.travel, in.travel_right + h, 0.0});
  const Pose down = solver.SolveFrom(in, pose, {in.travel, in.travel_right - h, 0.0});
  const Vec3 fd = (1.0 / (2.0 * h)) * (solver.Point(TwistBeamRightHalf(solver, up), w0) -
                                       solver.Point(TwistBeamRightHalf(solver, down), w0));
  const Pose half = TwistBeamRightHalf(solver, pose);
  const Vec3 analytic = TwistBeamRightHalfRate(solver, pose, t).At(solver.Point(half, w0), half.position);
  EXPECT_NEAR(analytic.x, fd.x, 1e-4);
  EXPECT_NEAR(analytic.y, fd.y, 1e-4);
  EXPECT_NEAR(analytic.z, fd.z, 1e-4);
  EXPECT_NEAR(analytic.z, 1.0, 1e-9);  // the right wheel rises with its own input, by definition
}

// The beam's torsion adds to the axle's roll stiffness as an anti-roll bar would (K = K_s + K_bar + K_beam).
// 1e-9 relative: a sum.
TEST(TwistBeam, BeamRollStiffnessAddsToTheSprings) {
  AxleSuspension s = TwistBeam();
  const KinematicSweep k = SweepKinematics(s, "rear");
  const AxleRates without = AxleRatesOf(s, &k, 1.50, 5000.0, nullptr, "rear");
  s.beam_roll_stiffness = 20000.0;
  const AxleRates with = AxleRatesOf(s, &k, 1.50, 5000.0, nullptr, "rear");
  EXPECT_NEAR(with.roll_stiffness, without.roll_stiffness + 20000.0, 1e-9 * with.roll_stiffness);
  EXPECT_DOUBLE_EQ(with.beam_roll_stiffness, 20000.0);
  // The spring sits inboard of the wheel: it moves less in roll than in heave.
  ASSERT_TRUE(k.roll_spring_motion_ratio.has_value());
  EXPECT_LT(*k.roll_spring_motion_ratio, *k.design.spring_motion_ratio);
}

SuspensionParameters WithRear(AxleSuspension rear) {
  SuspensionParameters p;
  p.front = testing::DoubleWishbone();
  p.rear = std::move(rear);
  return p;
}

std::string ErrorOf(const SuspensionParameters& p) {
  try {
    ValidateSuspension(testing::TestVehicle(), p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TwistBeam, BadHardpointsAreClearInputErrors) {
  EXPECT_EQ(ErrorOf(WithRear(TwistBeam())), "");
  AxleSuspension off = TwistBeam();
  off.hardpoints["beam_shear_centre"] = {-2.30, 0.05, 0.28};
  const std::string e1 = ErrorOf(WithRear(off));
  EXPECT_NE(e1.find("suspension.rear.beam_shear_centre"), std::string::npos) << e1;
  EXPECT_NE(e1.find("off the vehicle centreline"), std::string::npos) << e1;
  EXPECT_NE(e1.find("50 mm"), std::string::npos) << e1;

  AxleSuspension on_axis = TwistBeam();
  on_axis.hardpoints["beam_shear_centre"] = {kPivot.x, 0.0, kPivot.z + 0.005};
  const std::string e2 = ErrorOf(WithRear(on_axis));
  EXPECT_NE(e2.find("at least 20 mm"), std::string::npos) << e2;
  EXPECT_NE(e2.find("trailing_arm"), std::string::npos) << e2;

  AxleSuspension right = TwistBeam();
  right.hardpoints["pivot"] = MirrorY(kPivot);
  EXPECT_NE(ErrorOf(WithRear(right)).find("LEFT bush"), std::string::npos);

  AxleSuspension missing = TwistBeam();
  missing.hardpoints.erase("beam_shear_centre");
  EXPECT_NE(ErrorOf(WithRear(missing)).find("beam_shear_centre is missing"), std::string::npos);

  SuspensionParameters bar_on_wishbone = WithRear(TwistBeam());
  bar_on_wishbone.front.beam_roll_stiffness = 1000.0;
  EXPECT_NE(ErrorOf(bar_on_wishbone).find("belongs to a twist_beam"), std::string::npos);

  AxleSuspension stiff = TwistBeam();
  stiff.beam_roll_stiffness = -5.0;
  EXPECT_NE(ErrorOf(WithRear(stiff)).find("suspension.rear.beam_roll_stiffness"), std::string::npos);
}

// The single-body member forces refuse a twist beam with a pointer to the twist beam's own analysis.
TEST(TwistBeam, SingleBodyMemberForcesReferToTheTwistBeamAnalysis) {
  const KinematicSolver solver = Solver(TwistBeam());
  try {
    (void)AnalyseMemberForces(solver, solver.DesignPose(), {},
                              WheelLoad{"at rest", {0, 0, 3000}, false, std::nullopt, 0.0});
    FAIL() << "expected a SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("AnalyseTwistBeamMemberForces"), std::string::npos) << e.what();
  }
}

const MemberForce& Member(const MemberForceCase& c, const std::string& name) {
  for (const MemberForce& m : c.members)
    if (m.member == name) return m;
  ADD_FAILURE() << "no member '" << name << "'";
  return c.members.front();
}

// Both wheels loaded alike: the axle is a trailing arm about the bush line. Closed form from the moments
// about the bush line (the fixture's spring is vertical, directly below its upper seat): S = F_z (x_C - x_P)
// / (x_L - x_P) = F_z 0.45 / 0.40, and the bush takes F_z - S... with the signs of the forces on the axle:
// F_z - S + B_z = 0. The beam does not twist. Exact geometry: 1e-9 relative.
TEST(TwistBeam, MemberForcesInHeaveAreTheTrailingArmLever) {
  const KinematicSolver solver = Solver(TwistBeam());
  const double fz = 4000.0;
  const MemberForceCase c =
      AnalyseTwistBeamMemberForces(solver, solver.DesignPose(), {},
                                   WheelLoad{"at rest", {0, 0, fz}, false, std::nullopt, 0.0}, 30e3, 20e3);
  const double s = fz * 0.45 / 0.40;
  EXPECT_NEAR(Member(c, "spring").axial, s, 1e-9 * s);
  EXPECT_NEAR(Member(c, "right spring").axial, s, 1e-9 * s);
  EXPECT_NEAR(Member(c, "trailing arm bush").force.z, s - fz, 1e-9 * s);
  EXPECT_NEAR(Member(c, "right trailing arm bush").force.z, s - fz, 1e-9 * s);
  EXPECT_NEAR(Member(c, "cross beam twisting moment (N m)").axial, 0.0, 1e-9 * fz);
  EXPECT_LT(c.force_residual, 1e-9 * fz);
  EXPECT_LT(c.moment_residual, 1e-9 * fz);
}

// Opposite loads: the roll moment M = dF (y_L - y_R) is shared by the springs and the beam in proportion to
// their roll stiffnesses. Second method for the springs' roll stiffness: the kinematic sweep's roll motion
// ratio, K_s = k MR_roll^2 t^2 / 2 (t the track of the patches). The beam's share K_b / (K_s + K_b) to 1e-6
// (the sweep's motion ratio is a finite difference).
TEST(TwistBeam, RollIsSharedBySpringsAndBeamByStiffness) {
  const AxleSuspension axle = TwistBeam();
  const KinematicSolver solver = Solver(axle);
  const KinematicSweep sweep = SweepKinematics(axle, "rear");
  ASSERT_TRUE(sweep.roll_spring_motion_ratio.has_value());
  const double k = 30e3, track = 2.0 * 0.75, mr = *sweep.roll_spring_motion_ratio;
  const double k_springs = k * mr * mr * track * track / 2.0;
  const double df = 800.0;
  for (const double k_beam : {0.0, 0.5 * k_springs, 3.0 * k_springs}) {
    const MemberForceCase c =
        AnalyseTwistBeamMemberForces(solver, solver.DesignPose(), {},
                                     WheelLoad{"roll", {0, 0, df}, false, Vec3{0, 0, -df}, 0.0}, k, k_beam);
    const double moment = df * track;
    EXPECT_NEAR(Member(c, "cross beam twisting moment (N m)").axial / moment, k_beam / (k_springs + k_beam),
                1e-6)
        << "K_b = " << k_beam;
    // The springs' antisymmetric parts carry the rest; nothing symmetric is loaded.
    EXPECT_NEAR(Member(c, "spring").axial, -Member(c, "right spring").axial, 1e-9 * df);
    EXPECT_LT(c.force_residual, 1e-9 * df);
    EXPECT_LT(c.moment_residual, 1e-9 * df);
  }
}

// Cornering with more load outside, braking in the turn, a bump on the stops: the whole axle balances (the
// springs' heave equilibrium comes from the solver's velocities, the bushes from the statics: the residual
// checks one against the other), the two bushes share the lateral force equally.
TEST(TwistBeam, EveryLoadCaseBalancesTheWholeAxle) {
  const KinematicSolver solver = Solver(TwistBeam());
  const std::vector<WheelLoad> loads = {
      {"cornering", {0, -3000, 4500}, false, Vec3{0, -1200, 1800}, 0.0},
      {"braking in the turn", {-2000, -3000, 4500}, false, Vec3{-900, -1200, 1800}, 0.0},
      {"driving", {1500, 0, 3000}, true, std::nullopt, 0.0},
      {"bump on the stops", {0, 0, 9000}, false, std::nullopt, 2500.0}};
  for (const WheelLoad& load : loads) {
    const MemberForceCase c = AnalyseTwistBeamMemberForces(solver, solver.DesignPose(), {}, load, 30e3, 25e3);
    EXPECT_LT(c.force_residual, 1e-6) << load.name;
    EXPECT_LT(c.moment_residual, 1e-6) << load.name;
    const double fy = load.force.y + (load.right_force ? load.right_force->y : -load.force.y);
    EXPECT_NEAR(Member(c, "trailing arm bush").force.y, Member(c, "right trailing arm bush").force.y, 1e-9)
        << load.name;
    EXPECT_NEAR(2.0 * Member(c, "trailing arm bush").force.y, -fy, 1e-9) << load.name;
  }
}

TEST(TwistBeam, MemberForcesRejectOtherLinkagesAndBadRates) {
  const KinematicSolver twist = Solver(TwistBeam());
  const WheelLoad load{"at rest", {0, 0, 3000}, false, std::nullopt, 0.0};
  EXPECT_THROW((void)AnalyseTwistBeamMemberForces(twist, twist.DesignPose(), {}, load, -1.0, 0.0),
               InputError);
  EXPECT_THROW((void)AnalyseTwistBeamMemberForces(twist, twist.DesignPose(), {}, load, 30e3, -5.0),
               InputError);
  const KinematicSolver wishbone(BuildLinkageModel(testing::DoubleWishbone(), "front"));
  EXPECT_THROW((void)AnalyseTwistBeamMemberForces(wishbone, wishbone.DesignPose(), {}, load, 30e3, 0.0),
               InputError);
}

}  // namespace
}  // namespace chassis::suspension
