// Member forces (book Sect. 3.10) of a trailing arm and of a beam axle located by a Panhard rod: statics of
// every body, checked from the member forces the analysis reports (not from its own residuals), and the
// closed forms of the lever and of the lateral locating device.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/suspension/corner_geometry.hpp"
#include "chassis/suspension/member_forces.hpp"
#include "chassis/suspension/suspension_analysis.hpp"
#include "suspension/linkage_fixtures.hpp"

namespace chassis::suspension {
namespace {

using testing::Base;

// A rear trailing arm: lateral pivot axis 0.40 m ahead of the wheel centre at z = 0.32 m, a vertical spring
// 0.30 m behind the axis.
AxleSuspension TrailingArm() {
  AxleSuspension s = Base(LinkageType::kTrailingArm);
  s.hardpoints = {{"arm_pivot_inner", {-2.2, 0.30, 0.32}},
                  {"arm_pivot_outer", {-2.2, 0.60, 0.32}},
                  {"wheel_centre", {-2.6, 0.75, 0.30}},
                  {"spring_lower", {-2.5, 0.60, 0.25}},
                  {"spring_upper", {-2.5, 0.60, 0.60}}};
  s.spring_mount = s.damper_mount = s.bar_mount = MountBody::kUpright;
  return s;
}

// A live rear axle: two trailing lower links and a central upper link, all in vertical x-z planes, vertical
// springs, and a Panhard rod (nearly level, 1.1 m long) as the only member that can take a lateral force.
AxleSuspension PanhardAxle() {
  AxleSuspension s = Base(LinkageType::kSolidAxlePanhard);
  const double x = -2.6;
  s.hardpoints = {{"lower_link_chassis", {x + 0.45, 0.55, 0.25}},
                  {"lower_link_axle", {x, 0.55, 0.20}},
                  {"upper_link_chassis", {x + 0.30, 0.0, 0.42}},
                  {"upper_link_axle", {x, 0.0, 0.40}},
                  {"panhard_chassis", {x, 0.55, 0.38}},
                  {"panhard_axle", {x, -0.55, 0.36}},
                  {"wheel_centre", {x, 0.75, 0.30}},
                  {"spring_lower", {x, 0.55, 0.22}},
                  {"spring_upper", {x, 0.55, 0.55}}};
  s.spring_mount = s.damper_mount = s.bar_mount = MountBody::kUpright;
  return s;
}

KinematicSolver Solver(const AxleSuspension& s) { return KinematicSolver(BuildLinkageModel(s, "rear")); }

// The resultant force and moment (about the origin, a point the analysis does not use) on the carrier or
// axle: every member force as reported plus the tyre forces at the contact patches.
struct Resultant {
  Vec3 force, moment;
};
Resultant Balance(const MemberForceCase& c, const std::vector<std::pair<Vec3, Vec3>>& tyres) {
  Resultant r;
  for (const MemberForce& m : c.members) {
    r.force = r.force + m.force;
    r.moment = r.moment + Cross(m.point, m.force);
  }
  for (const auto& [force, point] : tyres) {
    r.force = r.force + force;
    r.moment = r.moment + Cross(point, force);
  }
  return r;
}

// Statics of the trailing arm (one body): the members' forces and moments cancel the tyre's, for vertical,
// braking (at the patch), driving (at the wheel centre), cornering and combined loads, at design and in bump.
// 1e-9 of the load: the rounding of a 6 x 6 solve.
TEST(MemberForcesAxles, TrailingArmBalancesEveryCase) {
  const KinematicSolver solver = Solver(TrailingArm());
  for (const double travel : {0.0, 0.05, -0.04}) {
    const KinematicInputs in{travel, 0.0, 0.0};
    const Pose pose = solver.SolveFromDesign(in);
    const CornerGeometry g = AnalyseCorner(solver, pose, in);
    for (const WheelLoad& load : {WheelLoad{"vertical", {0, 0, 3500}, false, std::nullopt, 0.0},
                                  WheelLoad{"braking", {-2800, 0, 4200}, false, std::nullopt, 0.0},
                                  WheelLoad{"driving", {2000, 0, 3900}, true, std::nullopt, 0.0},
                                  WheelLoad{"cornering", {0, -3000, 4500}, false, std::nullopt, 0.0},
                                  WheelLoad{"combined", {-2000, -2500, 4800}, false, std::nullopt, 0.0}}) {
      const MemberForceCase c = AnalyseMemberForces(solver, pose, in, load);
      const Vec3 at = load.at_wheel_centre ? g.wheel_centre : g.contact_patch;
      const Resultant r = Balance(c, {{load.force, at}});
      const double scale = Norm(load.force);
      EXPECT_LT(Norm(r.force), 1e-9 * scale) << load.name << " at " << travel;
      EXPECT_LT(Norm(r.moment), 1e-9 * scale) << load.name << " at " << travel;
      EXPECT_LT(c.force_residual, 1e-9 * scale);
      EXPECT_LT(c.moment_residual, 1e-9 * scale);
    }
  }
}

// Closed form, the lever: about the lateral pivot axis a vertical load F_z at the patch (0.40 m behind it) is
// held by the vertical spring 0.30 m behind it, C = F_z 0.40 / 0.30; the spring pushes the arm down by more
// than F_z, so the bushes pull it up by C - F_z = F_z 0.10 / 0.30. 1e-9 relative (a 6 x 6 solve).
TEST(MemberForcesAxles, TrailingArmSpringByTheLever) {
  const KinematicSolver solver = Solver(TrailingArm());
  const double fz = 3500.0;
  const MemberForceCase c = AnalyseMemberForces(solver, solver.DesignPose(), {},
                                                {"vertical", {0, 0, fz}, false, std::nullopt, 0.0});
  const MemberForce& spring = c.members.back();
  ASSERT_EQ(spring.member, "spring");
  EXPECT_NEAR(spring.axial, fz * 0.40 / 0.30, 1e-9 * fz);
  double pivot_z = 0.0;
  for (const MemberForce& m : c.members)
    if (m.member.find("pivot") != std::string::npos) pivot_z += m.force.z;
  EXPECT_NEAR(pivot_z, fz * 0.10 / 0.30, 1e-9 * fz);
}

// Statics of the beam axle (one body carrying both wheels): the members' forces and moments cancel both
// tyres' for vertical, braking and cornering loads (the inner wheel's force in vehicle axes: both tyres push
// towards the centre of the turn). 1e-9 of the load.
TEST(MemberForcesAxles, PanhardAxleBalancesEveryCase) {
  const KinematicSolver solver = Solver(PanhardAxle());
  const Pose pose = solver.DesignPose();
  const CornerGeometry g = AnalyseCorner(solver, pose, {}, RateInput::kHeave);
  const Vec3 left = g.contact_patch, right = MirrorY(g.contact_patch);  // symmetric at design
  for (const WheelLoad& load :
       {WheelLoad{"vertical", {0, 0, 3000}, false, Vec3{0, 0, 3000}, 0.0},
        WheelLoad{"braking", {-1500, 0, 2600}, false, Vec3{-1500, 0, 2600}, 0.0},
        WheelLoad{"cornering", {0, -1900, 3800}, false, Vec3{0, -1100, 2200}, 0.0},
        WheelLoad{"braking in the turn", {-1200, -1900, 3500}, false, Vec3{-900, -1100, 2000}, 0.0}}) {
    const MemberForceCase c = AnalyseMemberForces(solver, pose, {}, load);
    const Resultant r = Balance(c, {{load.force, left}, {*load.right_force, right}});
    const double scale = Norm(load.force) + Norm(*load.right_force);
    EXPECT_LT(Norm(r.force), 1e-9 * scale) << load.name;
    EXPECT_LT(Norm(r.moment), 1e-9 * scale) << load.name;
  }
}

const MemberForce& Member(const MemberForceCase& c, const std::string& name) {
  for (const MemberForce& m : c.members)
    if (m.member == name) return m;
  ADD_FAILURE() << "no member " << name;
  return c.members.front();
}

// The whole suspension analysis of a car with this axle, cornering at A_y: the Panhard rod is the only member
// with a lateral component, so it carries the axle's whole lateral force m_axle A_y, m_axle = 2 W / g the
// axle's static load as a mass (book Sect. 3.10; the force split between the wheels in proportion to their
// loads must add up, not cancel). 1e-6 relative: printed to the solver's rounding.
TEST(MemberForcesAxles, PanhardRodCarriesTheAxlesWholeLateralForce) {
  SuspensionParameters p;
  p.front = testing::DoubleWishbone();
  p.rear = PanhardAxle();
  SuspensionOptions o;
  o.lateral_acceleration = 0.5 * kStandardGravity;
  o.longitudinal_acceleration = 0.0;
  const SuspensionResult r = AnalyseSuspension(testing::TestVehicle(), p, o);
  const double w = r.load_transfer.rear.static_wheel_load;
  const double lateral = 2.0 * w / kStandardGravity * o.lateral_acceleration;
  bool found = false;
  for (const MemberForceCase& c : r.rear.member_forces) {
    if (c.load.name != "cornering (outer wheel)") continue;
    found = true;
    const MemberForce& rod = Member(c, "Panhard rod");
    EXPECT_NEAR(rod.force.y, lateral,
                1e-6 * lateral);  // the rod pushes the axle towards +y, against the tyres
    // The tyres' lateral forces add: both towards the centre of the turn (-y).
    EXPECT_LT(c.load.force.y, 0.0);
    ASSERT_TRUE(c.load.right_force.has_value());
    EXPECT_LT(c.load.right_force->y, 0.0);
    EXPECT_NEAR(c.load.force.y + c.load.right_force->y, -lateral, 1e-9 * lateral);
    for (const MemberForce& m : c.members)
      if (m.member != "Panhard rod") {
        EXPECT_NEAR(m.force.y, 0.0, 1e-6 * lateral) << m.member;
      }
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace chassis::suspension
