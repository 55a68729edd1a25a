// The other linkage types (book Sect. 3.3): five-link, trailing and semi-trailing arms, and the beam axles
// with four links, a Panhard rod or a Watt's linkage, each against a closed form or a second method.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "chassis/suspension/corner_geometry.hpp"
#include "chassis/suspension/kinematic_sweep.hpp"
#include "suspension/linkage_fixtures.hpp"

namespace chassis::suspension {
namespace {

using testing::Base;
using testing::DoubleWishbone;

KinematicSolver Solver(const AxleSuspension& s, const std::string& axle = "rear") {
  return KinematicSolver(BuildLinkageModel(s, axle));
}

using testing::ExpectJacobianMatchesDifferences;

AxleSuspension TrailingArm(double skew) {
  AxleSuspension s = Base(skew == 0.0 ? LinkageType::kTrailingArm : LinkageType::kSemiTrailingArm);
  // Pivot axis through (x = 0.40 ahead of the wheel, y = 0.45, z = 0.32), turned by `skew` in plan view.
  const Vec3 mid{-2.2, 0.45, 0.32};
  const Vec3 half{0.15 * std::sin(skew), 0.15 * std::cos(skew), 0.0};
  s.hardpoints = {{"arm_pivot_inner", mid - half},
                  {"arm_pivot_outer", mid + half},
                  {"wheel_centre", {-2.6, 0.75, 0.30}},
                  {"spring_lower", {-2.5, 0.60, 0.25}},
                  {"spring_upper", {-2.5, 0.60, 0.60}}};
  s.spring_mount = MountBody::kUpright;
  return s;
}

// A pure trailing arm moves the wheel in the x-z plane: no lateral motion of the contact patch, so the roll
// centre is on the ground (RCVD ch. 17) and camber and toe stay constant. 1e-9: identities of the solved
// geometry.
TEST(LinkageTypes, TrailingArmRollCentreIsOnTheGround) {
  const KinematicSweep sweep = SweepKinematics(TrailingArm(0.0), "rear", {33, 13, 0.05, 21, false});
  for (const auto& h : sweep.heave) {
    EXPECT_NEAR(h.roll_centre_height, 0.0, 1e-9);
    EXPECT_NEAR(h.geometry.camber, 0.0, 1e-9);
    EXPECT_NEAR(h.geometry.toe, 0.0, 1e-9);
    EXPECT_NEAR(h.track_change, 0.0, 1e-9);
  }
  // The wheel centre runs on a circle about the pivot axis: |W - P| constant in side view.
  const double r0 = std::hypot(-2.6 + 2.2, 0.30 - 0.32);
  for (const auto& h : sweep.heave)
    EXPECT_NEAR(std::hypot(h.geometry.wheel_centre.x + 2.2, h.geometry.wheel_centre.z - 0.32), r0, 1e-9);
}

// A semi-trailing arm turns about a fixed skew axis: every point of that axis is at rest, so the front-view
// instant centre is where the axis pierces the plane x = x_C, and the roll centre lies on the line from the
// contact patch through it (closed form of rigid rotation about a fixed axis). 1e-9 m.
TEST(LinkageTypes, SemiTrailingArmInstantCentreIsWhereTheAxisPiercesTheWheelPlane) {
  const AxleSuspension s = TrailingArm(20.0 * kPi / 180.0);
  const KinematicSolver solver = Solver(s);
  const Vec3 a = s.hardpoints.at("arm_pivot_inner"), b = s.hardpoints.at("arm_pivot_outer");
  for (double travel : {-0.06, 0.0, 0.05}) {
    const KinematicInputs in{travel, 0.0, 0.0};
    const CornerGeometry g = AnalyseCorner(solver, solver.SolveFromDesign(in), in);
    const double t = (g.contact_patch.x - a.x) / (b.x - a.x);
    const Vec3 pierce = a + t * (b - a);
    ASSERT_TRUE(g.front_view_ic.has_value());
    EXPECT_NEAR(g.front_view_ic->a, pierce.y, 1e-9) << travel;
    EXPECT_NEAR(g.front_view_ic->z, pierce.z, 1e-9) << travel;
    const Vec3 c = g.contact_patch;
    EXPECT_NEAR(g.roll_centre_height, (pierce.z - c.z) * c.y / (c.y - pierce.y), 1e-9) << travel;
  }
  // On an axis skewed by psi the wheel turns by theta and gains camber of about theta sin(psi) (the point of
  // a semi-trailing arm; its toe change is second order for a level axis): over +-80 mm on a 0.4 m arm, theta
  // ~ 0.4 rad and the camber changes by more than 0.1 rad.
  const KinematicSweep sweep = SweepKinematics(solver, s);
  EXPECT_GT(std::abs(sweep.heave.back().geometry.camber - sweep.heave.front().geometry.camber), 0.1);
}

// Second method: a five-link whose links pair up at the ball joints IS a double wishbone (two links meeting
// at a joint are a wishbone with that joint), so its curves must be the double wishbone's. 1e-9.
TEST(LinkageTypes, FiveLinkWithPairedLinksIsTheDoubleWishbone) {
  const AxleSuspension dw = DoubleWishbone();
  AxleSuspension ml = dw;
  ml.type = LinkageType::kMultilink5;
  const auto& p = dw.hardpoints;
  ml.hardpoints = {{"link_1_inner", p.at("lower_wishbone_front")}, {"link_1_outer", p.at("lower_ball_joint")},
                   {"link_2_inner", p.at("lower_wishbone_rear")},  {"link_2_outer", p.at("lower_ball_joint")},
                   {"link_3_inner", p.at("upper_wishbone_front")}, {"link_3_outer", p.at("upper_ball_joint")},
                   {"link_4_inner", p.at("upper_wishbone_rear")},  {"link_4_outer", p.at("upper_ball_joint")},
                   {"link_5_inner", p.at("tie_rod_inner")},        {"link_5_outer", p.at("tie_rod_outer")},
                   {"wheel_centre", p.at("wheel_centre")}};
  ml.spring_mount = MountBody::kUpright;
  const KinematicSweep a = SweepKinematics(dw, "front"), b = SweepKinematics(ml, "front");
  ASSERT_EQ(a.heave.size(), b.heave.size());
  for (std::size_t i = 0; i < a.heave.size(); ++i) {
    EXPECT_NEAR(a.heave[i].geometry.camber, b.heave[i].geometry.camber, 1e-9);
    EXPECT_NEAR(a.heave[i].geometry.toe, b.heave[i].geometry.toe, 1e-9);
    EXPECT_NEAR(a.heave[i].roll_centre_height, b.heave[i].roll_centre_height, 1e-8);
    EXPECT_NEAR(a.heave[i].track_change, b.heave[i].track_change, 1e-9);
  }
  ASSERT_EQ(a.steer.size(), b.steer.size());
  for (std::size_t i = 0; i < a.steer.size(); ++i)
    EXPECT_NEAR(a.steer[i].steer_left, b.steer[i].steer_left, 1e-9);
  ExpectJacobianMatchesDifferences(Solver(ml), Solver(ml).SolveFromDesign({0.04, 0.0, 0.01}),
                                   {0.04, 0.0, 0.01});
}

AxleSuspension BeamAxle(LinkageType type) {
  AxleSuspension s = Base(type);
  const double x = -2.6;
  s.hardpoints = {{"lower_link_chassis", {x + 0.45, 0.55, 0.25}},
                  {"lower_link_axle", {x, 0.55, 0.20}},
                  {"wheel_centre", {x, 0.75, 0.30}},
                  {"spring_lower", {x, 0.55, 0.22}},
                  {"spring_upper", {x, 0.55, 0.55}}};
  s.spring_mount = MountBody::kUpright;
  if (type == LinkageType::kSolidAxle4Link) {
    s.hardpoints["upper_link_chassis"] = {x + 0.30, 0.20, 0.45};
    s.hardpoints["upper_link_axle"] = {x, 0.45, 0.40};
  } else {
    s.hardpoints["upper_link_chassis"] = {x + 0.30, 0.0, 0.42};
    s.hardpoints["upper_link_axle"] = {x, 0.0, 0.40};
  }
  if (type == LinkageType::kSolidAxlePanhard) {
    s.hardpoints["panhard_chassis"] = {x, 0.55, 0.38};
    s.hardpoints["panhard_axle"] = {x, -0.55, 0.36};
  }
  if (type == LinkageType::kSolidAxleWatts) {
    s.hardpoints["watts_pivot"] = {x, 0.0, 0.35};
    s.hardpoints["watts_crank_top"] = {x, 0.0, 0.42};
    s.hardpoints["watts_crank_bottom"] = {x, 0.0, 0.28};
    s.hardpoints["watts_link_top_chassis"] = {x, 0.45, 0.42};
    s.hardpoints["watts_link_bottom_chassis"] = {x, -0.45, 0.28};
  }
  return s;
}

TEST(LinkageTypes, BeamAxleJacobiansMatchFiniteDifferences) {
  for (LinkageType t :
       {LinkageType::kSolidAxle4Link, LinkageType::kSolidAxlePanhard, LinkageType::kSolidAxleWatts}) {
    const KinematicSolver solver = Solver(BeamAxle(t));
    EXPECT_EQ(solver.size(), t == LinkageType::kSolidAxleWatts ? 7 : 6);
    ExpectJacobianMatchesDifferences(solver, solver.DesignPose(), {});
    const KinematicInputs in{0.04, -0.02, 0.0};
    ExpectJacobianMatchesDifferences(solver, solver.SolveFromDesign(in), in);
  }
}

// Closed forms of the lateral locating devices (RCVD ch. 17; Reimpell Sect. 3.5): a Panhard rod in the axle's
// plane makes the axle roll about the rod's height at the centreline, here 0.37 m; a Watt's linkage with
// level links about its crank pivot, 0.35 m. Exact at design (1e-9 m).
TEST(LinkageTypes, BeamAxleRollCentresOfPanhardRodAndWattsLinkage) {
  const KinematicSweep panhard = SweepKinematics(BeamAxle(LinkageType::kSolidAxlePanhard), "rear");
  EXPECT_NEAR(panhard.design_roll_centre_height, 0.37, 1e-9);
  const KinematicSweep watts = SweepKinematics(BeamAxle(LinkageType::kSolidAxleWatts), "rear");
  EXPECT_NEAR(watts.design_roll_centre_height, 0.35, 1e-9);
  // In heave the Watt's pivot rises with the axle, so its roll centre keeps its height above the ground (to 5
  // mm over +-80 mm: the crank's straight-line error); the Panhard rod's body end stays put, so the rod's
  // height at the centreline rises by only half the travel and the roll centre sinks by s/2 relative to the
  // ground (to 5 mm: the swinging rod also shifts the axle sideways by about s^2 / 2l, 3 mm at 80 mm) - the
  // reason for a Watt's linkage.
  double watts_drift = 0.0;
  for (std::size_t i = 0; i < watts.heave.size(); ++i) {
    watts_drift = std::max(watts_drift, std::abs(watts.heave[i].roll_centre_height - 0.35));
    EXPECT_NEAR(panhard.heave[i].roll_centre_height, 0.37 - 0.5 * panhard.heave[i].travel, 0.005);
  }
  EXPECT_LT(watts_drift, 0.005);
  // A beam axle keeps both wheels parallel in heave: camber does not change (identity, 1e-9).
  for (const auto& h : watts.heave) EXPECT_NEAR(h.geometry.camber, 0.0, 1e-9);
  // Body roll: the axle stays square to the road, so relative to the ground each wheel keeps zero camber. The
  // wheels are moved by y_C tan(phi) while the axle turns by about asin(s / y_C): the third-order difference
  // phi^3 / 2 is 7e-5 rad at 3 deg, hence 2e-4.
  for (const auto& r : panhard.roll) {
    EXPECT_NEAR(r.camber_left, 0.0, 2e-4);
    EXPECT_NEAR(r.camber_right, 0.0, 2e-4);
  }
}

// The springs of a beam axle sit inboard: in roll they move by (spring track / wheel track) of the wheel
// travel, 0.55 / 0.75 here (vertical springs on the axle; identity of rigid rotation about the roll centre,
// 1e-9).
TEST(LinkageTypes, BeamAxleSpringsMoveLessInRoll) {
  const KinematicSweep s = SweepKinematics(BeamAxle(LinkageType::kSolidAxleWatts), "rear");
  ASSERT_TRUE(s.roll_spring_motion_ratio && s.design.spring_motion_ratio);
  EXPECT_NEAR(*s.design.spring_motion_ratio, 1.0, 1e-9);
  EXPECT_NEAR(*s.roll_spring_motion_ratio, 0.55 / 0.75, 1e-9);
}

}  // namespace
}  // namespace chassis::suspension
