#include "chassis/suspension/member_forces.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/suspension/corner_geometry.hpp"
#include "suspension/linkage_fixtures.hpp"

namespace chassis::suspension {
namespace {

using testing::DoubleWishbone;
using testing::MacPherson;
using testing::SwingAxle;

KinematicSolver Solver(const AxleSuspension& s) { return KinematicSolver(BuildLinkageModel(s, "front")); }

std::vector<WheelLoad> Cases() {
  return {{"vertical", {0, 0, 4000}, false, std::nullopt, 0.0},
          {"braking, outboard", {-3000, 0, 5200}, false, std::nullopt, 0.0},
          {"braking, inboard", {-3000, 0, 5200}, true, std::nullopt, 0.0},
          {"cornering", {0, -4500, 5500}, false, std::nullopt, 0.0},
          {"combined", {-2500, -3500, 6000}, false, std::nullopt, 0.0},
          {"bump stop", {0, 0, 12000}, false, std::nullopt, 6000.0}};
}

// Property of statics: the members, springs and loads leave no resultant force or moment on the carrier. The
// member forces are taken from the links' geometry, not from the Jacobian, so this checks the method. 1e-9 of
// the load (rounding of a 6 x 6 solve).
TEST(MemberForces, EveryCaseBalancesForcesAndMoments) {
  for (const AxleSuspension& s :
       {DoubleWishbone(), MacPherson(), SwingAxle(), testing::PlanarDoubleWishbone()}) {
    const KinematicSolver solver = Solver(s);
    for (const auto& travel : {0.0, 0.04}) {
      const KinematicInputs in{travel, 0.0, 0.0};
      const Pose pose = solver.SolveFromDesign(in);
      for (const WheelLoad& load : Cases()) {
        const MemberForceCase c = AnalyseMemberForces(solver, pose, in, load);
        const double scale = Norm(load.force);
        EXPECT_LT(c.force_residual, 1e-9 * scale) << solver.model().label << " " << load.name;
        EXPECT_LT(c.moment_residual, 1e-9 * scale) << solver.model().label << " " << load.name;
        EXPECT_EQ(c.members.size(),
                  solver.model().constraints.size() + 1 + (load.bump_stop_force != 0.0 ? 1 : 0));
      }
    }
  }
}

// Second method, virtual power: the links do no work in an admissible motion, so a vertical load F at the
// patch and the spring's compression force C satisfy C MR = F . v(patch) per unit wheel travel (MR the
// spring's motion ratio). 1e-9 relative.
TEST(MemberForces, SpringForceMatchesVirtualPower) {
  for (const AxleSuspension& s : {DoubleWishbone(), MacPherson(), SwingAxle()}) {
    const KinematicSolver solver = Solver(s);
    const Pose pose = solver.DesignPose();
    const WheelLoad load{"vertical", {0, 0, 4000}, false, std::nullopt, 0.0};
    const MemberForceCase c = AnalyseMemberForces(solver, pose, {}, load);
    const CornerGeometry g = AnalyseCorner(solver, pose, {});
    const Twist t = solver.Rate(pose, {}, RateInput::kTravel);
    const double power = Dot(load.force, t.At(g.contact_patch, pose.position));
    double spring = 0.0;
    for (const auto& m : c.members)
      if (m.member.rfind("spring", 0) == 0) spring = m.axial;
    ASSERT_TRUE(g.spring_motion_ratio.has_value());
    EXPECT_NEAR(spring * *g.spring_motion_ratio, power, 1e-9 * power) << solver.model().label;
  }
}

// Closed form, the lever of a swing axle: moments about its pivot axis (y = 0.10 m) of the vertical load at
// the patch (y = 0.75 m) and of the vertical spring (y = 0.55 m): C = F (0.75 - 0.10) / (0.55 - 0.10). 1e-9
// relative.
TEST(MemberForces, SwingAxleSpringByTheLever) {
  const KinematicSolver solver = Solver(SwingAxle());
  const MemberForceCase c = AnalyseMemberForces(solver, solver.DesignPose(), {},
                                                {"vertical", {0, 0, 3000}, false, std::nullopt, 0.0});
  const MemberForce& spring = c.members.back();
  EXPECT_EQ(spring.member, "spring");
  EXPECT_NEAR(spring.axial, 3000.0 * 0.65 / 0.45, 1e-9 * 3000.0);
  // The pivot carries the rest: F + C up... the pivot reaction is the difference, downwards.
  double pivot_z = 0.0;
  for (const auto& m : c.members)
    if (m.member.find("swing axis") != std::string::npos) pivot_z += m.force.z;
  EXPECT_NEAR(pivot_z, -3000.0 + 3000.0 * 0.65 / 0.45, 1e-9 * 3000.0);
}

// Sense of the forces in a double wishbone under a vertical load with the spring on the lower wishbone (book
// Sect. 3.10.2): the spring, inboard of the wheel, carries more than the wheel load; the load at the patch,
// 60 mm outboard of the lower ball joint, turns the upright about that joint with the moment 0.06 F_z about
// +x, which swings its top inboard: the upper wishbone pushes it back out (+y), i.e. it is in compression.
TEST(MemberForces, DoubleWishboneVerticalLoadSenses) {
  const KinematicSolver solver = Solver(DoubleWishbone());
  const MemberForceCase c = AnalyseMemberForces(solver, solver.DesignPose(), {},
                                                {"vertical", {0, 0, 4000}, false, std::nullopt, 0.0});
  double upper_y = 0.0, spring = 0.0;
  for (const auto& m : c.members) {
    if (m.member.rfind("upper wishbone", 0) == 0) {
      upper_y += m.force.y;
      EXPECT_LT(m.axial, 0.0) << m.member;  // compression
    }
    if (m.member.rfind("spring", 0) == 0) spring = m.axial;
  }
  EXPECT_GT(spring, 4000.0);
  EXPECT_GT(upper_y, 0.0);
}

// Superposition (book Sect. 3.10.4): a bump-stop force adds to the members what the same force at the wheel
// centre would cause; the case with the bump stop equals the case without minus the bump stop's share carried
// by the spring. Linear statics: 1e-9 relative.
TEST(MemberForces, BumpStopBySuperposition) {
  const KinematicSolver solver = Solver(MacPherson());
  const Pose pose = solver.DesignPose();
  const MemberForceCase with =
      AnalyseMemberForces(solver, pose, {}, {"bump", {0, 0, 12000}, false, std::nullopt, 5000.0});
  const MemberForceCase without =
      AnalyseMemberForces(solver, pose, {}, {"no stop", {0, 0, 12000}, false, std::nullopt, 0.0});
  const MemberForceCase stop_only =
      AnalyseMemberForces(solver, pose, {}, {"stop", {0, 0, 0}, false, std::nullopt, 5000.0});
  // Compare the force vectors (the top mount's entry is a magnitude, which does not superpose).
  for (std::size_t i = 0; i < without.members.size(); ++i) {
    const Vec3 sum = without.members[i].force + stop_only.members[i].force;
    EXPECT_NEAR(with.members[i].force.x, sum.x, 1e-9 * 12000.0) << with.members[i].member;
    EXPECT_NEAR(with.members[i].force.y, sum.y, 1e-9 * 12000.0) << with.members[i].member;
    EXPECT_NEAR(with.members[i].force.z, sum.z, 1e-9 * 12000.0) << with.members[i].member;
  }
  EXPECT_EQ(with.members.back().member, "bump stop");
}

}  // namespace
}  // namespace chassis::suspension
