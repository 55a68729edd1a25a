#include "chassis/suspension/kinematic_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "chassis/core/error.hpp"
#include "suspension/linkage_fixtures.hpp"

namespace chassis::suspension {
namespace {

using testing::DoubleWishbone;
using testing::MacPherson;
using testing::SwingAxle;

KinematicSolver Solver(const AxleSuspension& s) { return KinematicSolver(BuildLinkageModel(s, "front")); }

using testing::ExpectJacobianMatchesDifferences;

TEST(KinematicSolver, AnalyticJacobianMatchesFiniteDifferences) {
  for (const AxleSuspension& s : {DoubleWishbone(), MacPherson(), SwingAxle()}) {
    const KinematicSolver solver = Solver(s);
    ExpectJacobianMatchesDifferences(solver, solver.DesignPose(), {});
    // Away from design and with the rack moved, where the rotation is no longer the identity.
    const KinematicInputs in{0.05, 0.0, 0.02};
    const KinematicInputs steer = s.type == LinkageType::kSwingAxle ? KinematicInputs{0.05, 0.0, 0.0} : in;
    ExpectJacobianMatchesDifferences(solver, solver.SolveFromDesign(steer), steer);
  }
}

TEST(KinematicSolver, DesignPositionClosesExactly) {
  for (const AxleSuspension& s : {DoubleWishbone(), MacPherson(), SwingAxle()}) {
    const KinematicSolver solver = Solver(s);
    std::vector<double> r(solver.size());
    solver.Residual(solver.DesignPose(), {}, r.data());
    for (double v : r)
      EXPECT_NEAR(v, 0.0, 1e-15) << solver.model().label;  // identities of the design lengths
  }
}

// Newton converges quadratically from a warm start: from the solution 1 mm away it needs no more than 3
// iterations to reach 1e-10 m (quadratic: 1e-3 -> ~1e-6 -> ~1e-12).
TEST(KinematicSolver, WarmStartedNewtonConvergesInFewIterations) {
  const KinematicSolver solver = Solver(DoubleWishbone());
  Pose pose = solver.SolveFromDesign({0.030, 0.0, 0.0});
  SolveStats stats;
  ASSERT_TRUE(solver.Solve({0.031, 0.0, 0.0}, pose, &stats));
  EXPECT_LE(stats.iterations, 3);
  EXPECT_LT(stats.residual, 1e-10);
  // The wheel centre is where the input put it.
  EXPECT_NEAR(solver.Point(pose, solver.model().wheel_centre).z, 0.30 + 0.031, 1e-10);
}

// The velocity analysis J qdot = -dPhi/du against central differences of solved positions (h = 1e-5 m:
// truncation ~h^2 |q'''| ~ 1e-10, solver tolerance 1e-10 / h = 1e-5 -> tolerance 1e-4 per unit travel).
TEST(KinematicSolver, RateMatchesDifferencesOfSolvedPositions) {
  const KinematicSolver solver = Solver(DoubleWishbone());
  const double s = 0.04, h = 1e-5;
  const Pose pose = solver.SolveFromDesign({s, 0.0, 0.0});
  const Twist t = solver.Rate(pose, {s, 0.0, 0.0}, RateInput::kTravel);
  const Pose up = solver.SolveFrom({s, 0, 0}, pose, {s + h, 0, 0}),
             down = solver.SolveFrom({s, 0, 0}, pose, {s - h, 0, 0});
  for (const Vec3 point :
       {solver.model().kingpin_lower.value(), solver.model().wheel_centre, Vec3{-0.14, 0.70, 0.17}}) {
    const Vec3 fd = (1.0 / (2.0 * h)) * (solver.Point(up, point) - solver.Point(down, point));
    const Vec3 analytic = t.At(solver.Point(pose, point), pose.position);
    EXPECT_NEAR(analytic.x, fd.x, 1e-4);
    EXPECT_NEAR(analytic.y, fd.y, 1e-4);
    EXPECT_NEAR(analytic.z, fd.z, 1e-4);
  }
  // Rack rate likewise.
  const Twist r = solver.Rate(pose, {s, 0.0, 0.0}, RateInput::kRack);
  const Pose left = solver.SolveFrom({s, 0, 0}, pose, {s, 0, h}),
             right = solver.SolveFrom({s, 0, 0}, pose, {s, 0, -h});
  const Vec3 w = solver.model().wheel_centre + Vec3{0.1, 0.0, 0.0};
  const Vec3 fd = (1.0 / (2.0 * h)) * (solver.Point(left, w) - solver.Point(right, w));
  const Vec3 analytic = r.At(solver.Point(pose, w), pose.position);
  EXPECT_NEAR(analytic.x, fd.x, 1e-4);
  EXPECT_NEAR(analytic.y, fd.y, 1e-4);
}

// Property: every member keeps its length over the whole travel (the closure equations are the member
// lengths).
TEST(KinematicSolver, MembersKeepTheirLengthsOverTheTravel) {
  const KinematicSolver solver = Solver(DoubleWishbone());
  for (double s : {-0.08, -0.03, 0.02, 0.08}) {
    const Pose pose = solver.SolveFromDesign({s, 0.0, 0.01});
    for (const auto& c : solver.model().constraints)
      EXPECT_NEAR(Norm(solver.Point(pose, c.body_point) - solver.ChassisPoint(c, 0.01)), c.length, 1e-9)
          << c.members;
  }
}

TEST(KinematicSolver, LockedDesignNamesTheMembers) {
  AxleSuspension s = DoubleWishbone();
  // Both pivots of the upper wishbone on one line with its ball joint: the two legs lie in line, the arm
  // cannot hold the upright and the two equations are dependent.
  s.hardpoints["upper_wishbone_front"] = {0.10, 0.56, 0.47};
  s.hardpoints["upper_wishbone_rear"] = {-0.12, 0.46, 0.47};
  s.hardpoints["upper_ball_joint"] = {-0.01, 0.51, 0.47};
  try {
    Solver(s);
    FAIL() << "no error";
  } catch (const SolverError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("front double_wishbone"), std::string::npos) << m;
    EXPECT_NE(m.find("locked or free to move"), std::string::npos) << m;
    EXPECT_NE(m.find("upper wishbone"), std::string::npos) << m;
  }
}

TEST(KinematicSolver, HostileHardpointsAreInputErrors) {
  AxleSuspension s = DoubleWishbone();
  s.hardpoints["wheel_centre"] = {0.0, std::nan(""), 0.3};
  EXPECT_THROW(Solver(s), InputError);
  s = DoubleWishbone();
  s.hardpoints["tie_rod_inner"] = {std::numeric_limits<double>::infinity(), 0.36, 0.18};
  EXPECT_THROW(Solver(s), InputError);
  s = DoubleWishbone();
  s.hardpoints["tie_rod_inner"] = s.hardpoints["tie_rod_outer"];  // a zero-length track rod
  EXPECT_THROW(Solver(s), SolverError);
  s = DoubleWishbone();
  s.hardpoints.erase("upper_ball_joint");
  EXPECT_THROW(Solver(s), InputError);
}

TEST(KinematicSolver, UnreachableTravelNamesTravelAndMembers) {
  const KinematicSolver solver = Solver(DoubleWishbone());
  // The upper arm is 0.25 m long: 0.6 m of bump is out of its reach.
  try {
    solver.SolveFromDesign({0.6, 0.0, 0.0});
    FAIL() << "no error";
  } catch (const SolverError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot reach wheel travel +600 mm"), std::string::npos) << m;
    EXPECT_NE(m.find("the linkage stops at wheel travel +"), std::string::npos) << m;
    EXPECT_NE(m.find("wishbone"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace chassis::suspension
