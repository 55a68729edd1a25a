#include "chassis/suspension/corner_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/suspension/front_view_2d.hpp"
#include "chassis/suspension/kinematic_sweep.hpp"
#include "suspension/linkage_fixtures.hpp"

namespace chassis::suspension {
namespace {

using testing::DoubleWishbone;
using testing::MacPherson;
using testing::PlanarDoubleWishbone;
using testing::SwingAxle;

constexpr double kDeg = kPi / 180.0;

KinematicSolver Solver(const AxleSuspension& s) { return KinematicSolver(BuildLinkageModel(s, "front")); }

// At design the wheel's angles are the static ones given (identities of WheelAxis and its inverse, 1e-12).
TEST(CornerGeometry, DesignAnglesAreTheStaticCamberAndToe) {
  const AxleSuspension s = DoubleWishbone();
  const KinematicSolver solver = Solver(s);
  const CornerGeometry g = AnalyseCorner(solver, solver.DesignPose(), {});
  EXPECT_NEAR(g.camber, s.static_camber, 1e-12);
  EXPECT_NEAR(g.toe, s.static_toe, 1e-12);
  EXPECT_NEAR(g.contact_patch.z, 0.0, 1e-12);  // the loaded radius puts the patch on the ground
}

// Kingpin angles and offsets at design from the ball joints, by hand (closed form of the definitions in
// corner_geometry.hpp; 1e-12 for identities): axis L = (0, 0.70, 0.13) -> U = (-0.01, 0.66, 0.47).
TEST(CornerGeometry, KingpinGeometryOfTheBallJoints) {
  const AxleSuspension s = DoubleWishbone();
  const KinematicSolver solver = Solver(s);
  const CornerGeometry g = AnalyseCorner(solver, solver.DesignPose(), {});
  const double kx = -0.01, ky = -0.04, kz = 0.34;
  EXPECT_NEAR(*g.kingpin_inclination, std::atan2(0.04, 0.34), 1e-12);  // 6.71 deg
  EXPECT_NEAR(*g.castor, std::atan2(0.01, 0.34), 1e-12);               // 1.68 deg
  // Where the axis meets the ground (z = 0): 0.13 / 0.34 of the axis below L.
  const double t = -0.13 / kz;
  const double ground_x = 0.0 + t * kx, ground_y = 0.70 + t * ky;
  EXPECT_NEAR(*g.kingpin_offset, g.contact_patch.y - ground_y, 1e-12);
  EXPECT_NEAR(*g.castor_trail, ground_x - g.contact_patch.x, 1e-12);
  EXPECT_GT(*g.kingpin_offset, 0.0);  // the contact patch is outboard of the axis: positive scrub
}

// Swing axle, closed form: the half-axle turns about the fixed axis through P = (0.10, 0.25) in front view,
// so the wheel centre stays on the circle of radius rho = |W - P| and the camber changes by the turn angle;
// the instant centre is P itself, and the roll centre is where the line from the contact patch C through P
// crosses the centreline: h = z_P y_C / (y_C - y_P) above the patch. Tolerances: 1e-9 for the solver's 1e-10
// m closure.
TEST(CornerGeometry, SwingAxleMatchesItsClosedForm) {
  const AxleSuspension s = SwingAxle();
  const KinematicSolver solver = Solver(s);
  const double py = 0.10, pz = 0.25, wy = 0.75, wz = 0.30;
  const double rho = std::hypot(wy - py, wz - pz), angle0 = std::atan2(wz - pz, wy - py);
  for (double travel : {-0.08, -0.04, 0.0, 0.03, 0.08}) {
    const KinematicInputs in{travel, 0.0, 0.0};
    const Pose pose = solver.SolveFromDesign(in);
    const CornerGeometry g = AnalyseCorner(solver, pose, in);
    // Closed form: sin(angle) = (z_W - z_P) / rho with z_W = wz + travel.
    const double angle = std::asin((wz + travel - pz) / rho);
    const double turn =
        angle - angle0;  // anticlockwise seen from the front: the top of the wheel moves inboard
    EXPECT_NEAR(g.camber, -turn, 1e-9) << travel;
    EXPECT_NEAR(g.wheel_centre.y, py + rho * std::cos(angle), 1e-9) << travel;
    ASSERT_TRUE(g.front_view_ic.has_value());
    EXPECT_NEAR(g.front_view_ic->a, py, 1e-9);
    EXPECT_NEAR(g.front_view_ic->z, pz, 1e-9);
    const Vec3 c = g.contact_patch;
    EXPECT_NEAR(g.roll_centre_height, (pz - c.z) * c.y / (c.y - py), 1e-9) << travel;
    EXPECT_NEAR(g.camber_gain, -1.0 / (rho * std::cos(angle)), 1e-9) << travel;  // d(turn)/ds = 1/(rho cos)
  }
}

// The book's 2D method (front-view four-bar) as an independent check of the 3D solver, on a linkage whose
// front view is an exact four-bar (arm axes parallel to x, ball joints in one plane x = 0): the 3D ball
// joints must sit where the 2D four-bar puts them at the same lower-arm angle, the kingpin inclination must
// change by the coupler's rotation, and the front-view instant centre of the 3D velocity analysis must be the
// intersection of the arm lines. 1e-9 (m, rad): both are exact to their solvers' tolerances.
TEST(CornerGeometry, ThreeDimensionalSolverAgreesWithTheBooksFrontViewMethod) {
  const AxleSuspension s = PlanarDoubleWishbone();
  const KinematicSolver solver = Solver(s);
  const auto& hp = s.hardpoints;
  auto fv = [](Vec3 p) { return Point2{p.y, p.z}; };
  FrontViewLinkage design{fv(hp.at("lower_wishbone_front")),
                          fv(hp.at("lower_ball_joint")),
                          fv(hp.at("upper_wishbone_front")),
                          fv(hp.at("upper_ball_joint")),
                          {0.76, 0.0}};
  const CornerGeometry g0 = AnalyseCorner(solver, solver.DesignPose(), {});
  design.contact_patch = fv(g0.contact_patch);
  for (double travel : {-0.07, -0.02, 0.0, 0.04, 0.07}) {
    const KinematicInputs in{travel, 0.0, 0.0};
    const Pose pose = solver.SolveFromDesign(in);
    const CornerGeometry g = AnalyseCorner(solver, pose, in);
    const Vec3 lbj = solver.Point(pose, hp.at("lower_ball_joint")),
               ubj = solver.Point(pose, hp.at("upper_ball_joint"));
    const Point2 li = design.lower_inner, lo = design.lower_outer;
    const double angle = std::atan2(lbj.z - li.z, lbj.y - li.a) - std::atan2(lo.z - li.z, lo.a - li.a);
    const FrontViewLinkage moved = MoveFrontView(design, angle);
    EXPECT_NEAR(ubj.y, moved.upper_outer.a, 1e-9) << travel;
    EXPECT_NEAR(ubj.z, moved.upper_outer.z, 1e-9) << travel;
    EXPECT_NEAR(*g.kingpin_inclination - *g0.kingpin_inclination, CouplerRotation(design, moved), 1e-9)
        << travel;
    // Instant centre in the plane of the ball joints (x = 0) from the 3D twist: v + omega x (Q - p) = 0.
    const Twist t = solver.Rate(pose, in, RateInput::kTravel);
    const Vec3 p = pose.position, v = t.velocity, w = t.angular_velocity;
    const double rx = 0.0 - p.x;
    const double ic_y = p.y + (w.y * rx - v.z) / w.x, ic_z = p.z + (v.y + w.z * rx) / w.x;
    const FrontViewLinkage now{design.lower_inner, fv(lbj), design.upper_inner, fv(ubj), fv(g.contact_patch)};
    const FrontViewCentres c = FrontViewRollCentre(now);
    ASSERT_TRUE(c.instant_centre.has_value());
    // Joints known to 1e-10 m fix an intersection d metres away (lines from joints ~0.3 m apart) to about
    // 1e-10 d^2 / (0.3 * 0.4) ~ 1e-9 d^2: the tolerance grows with the distance of the centre.
    const double d = std::hypot(c.instant_centre->a, c.instant_centre->z);
    EXPECT_NEAR(ic_y, c.instant_centre->a, 1e-9 * (1.0 + d * d)) << travel;
    EXPECT_NEAR(ic_z, c.instant_centre->z, 1e-9 * (1.0 + d * d)) << travel;
  }
  // At design the contact patch lies in the ball joints' plane, so the roll centres agree exactly too.
  const FrontViewCentres c0 = FrontViewRollCentre(design);
  EXPECT_NEAR(g0.roll_centre_height, c0.roll_centre_height, 1e-9);
  const KinematicSweep sweep = SweepKinematics(solver, s);
  EXPECT_NEAR(sweep.design_roll_centre_height, c0.roll_centre_height, 1e-9);
}

// Rates against central differences of the solved curves (h = 1 mm; truncation ~h^2 f''' ~ 1e-6 relative):
// the camber gain, the bump steer and the spring and damper motion ratios.
TEST(CornerGeometry, RatesMatchDifferencesOfTheSolvedCurves) {
  for (const AxleSuspension& s : {DoubleWishbone(), MacPherson()}) {
    const KinematicSolver solver = Solver(s);
    const double h = 1e-3;
    for (double travel : {-0.05, 0.0, 0.05}) {
      auto at = [&](double x) {
        const KinematicInputs in{x, 0.0, 0.0};
        return AnalyseCorner(solver, solver.SolveFromDesign(in), in);
      };
      const CornerGeometry g = at(travel), up = at(travel + h), down = at(travel - h);
      EXPECT_NEAR(g.camber_gain, (up.camber - down.camber) / (2 * h), 1e-5) << solver.model().label;
      EXPECT_NEAR(g.bump_steer, (up.toe - down.toe) / (2 * h), 1e-5) << solver.model().label;
      EXPECT_NEAR(*g.spring_motion_ratio, -(*up.spring_length - *down.spring_length) / (2 * h), 1e-5);
      EXPECT_NEAR(*g.damper_motion_ratio, -(*up.damper_length - *down.damper_length) / (2 * h), 1e-5);
      EXPECT_NEAR(g.contact_patch_rate.y, (up.contact_patch.y - down.contact_patch.y) / (2 * h), 1e-5);
      EXPECT_NEAR(g.contact_patch_rate.x, (up.contact_patch.x - down.contact_patch.x) / (2 * h), 1e-5);
    }
  }
}

// Simple lever, closed form (book Sect. 3.9.2, k_w = k_s (c/b)^2): a spring seat on the line from the
// wishbone's pivot axis to its ball joint, at c/b of the joint's distance, moves at c/b of the joint's
// velocity; with a vertical spring its motion ratio is (c/b) times the joint's vertical velocity per wheel
// travel. Pivot axis at y = 0.30 m, joint at 0.70 m, seat at 0.55 m: c/b = 0.625. 1e-12: an identity of rigid
// rotation.
TEST(CornerGeometry, SpringOnTheLowerWishboneFollowsTheLeverRatio) {
  AxleSuspension s = PlanarDoubleWishbone();
  s.hardpoints["spring_lower"] = {0.0, 0.55, 0.15 - 0.03 * 0.625};
  s.hardpoints["spring_upper"] = {0.0, 0.55, 0.60};
  const KinematicSolver solver = Solver(s);
  const CornerGeometry g = AnalyseCorner(solver, solver.DesignPose(), {});
  const Twist t = solver.Rate(solver.DesignPose(), {}, RateInput::kTravel);
  const double joint_rate = t.At(s.hardpoints.at("lower_ball_joint"), solver.DesignPose().position).z;
  EXPECT_NEAR(*g.spring_motion_ratio, 0.625 * joint_rate, 1e-12);
  EXPECT_NEAR(joint_rate, 1.0, 0.05);  // the joint moves nearly with the wheel centre
}

// Symmetry: under body roll the roll centre moves sideways antisymmetrically and its height is even in the
// roll angle; at zero roll it is the heave value on the centreline. The cambers swap sides. (1e-9 for
// mirrored solves.)
TEST(KinematicSweep, RollCentreMigrationIsAntisymmetric) {
  for (const AxleSuspension& s : {DoubleWishbone(), MacPherson(), SwingAxle()}) {
    const KinematicSweep sweep = SweepKinematics(s, "front");
    const std::size_t n = sweep.roll.size();
    for (std::size_t i = 0; i < n; ++i) {
      const RollPoint &a = sweep.roll[i], &b = sweep.roll[n - 1 - i];
      ASSERT_TRUE(a.roll_centre && b.roll_centre);
      EXPECT_NEAR(a.roll_centre->y, -b.roll_centre->y, 1e-9) << sweep.label;
      EXPECT_NEAR(a.roll_centre->height, b.roll_centre->height, 1e-9) << sweep.label;
      EXPECT_NEAR(a.camber_left, b.camber_right, 1e-9) << sweep.label;
    }
    const RollPoint& mid = sweep.roll[n / 2];
    EXPECT_NEAR(mid.roll_centre->y, 0.0, 1e-9);
    EXPECT_NEAR(mid.roll_centre->height, sweep.design_roll_centre_height, 1e-9) << sweep.label;
  }
}

TEST(KinematicSweep, HeaveCurveIsOrderedAndStartsAtDesign) {
  const KinematicSweep sweep = SweepKinematics(DoubleWishbone(), "front");
  ASSERT_EQ(sweep.heave.size(), 33u);
  EXPECT_DOUBLE_EQ(sweep.heave.front().travel, -0.08);
  EXPECT_DOUBLE_EQ(sweep.heave.back().travel, 0.08);
  for (std::size_t i = 1; i < sweep.heave.size(); ++i)
    EXPECT_GT(sweep.heave[i].travel, sweep.heave[i - 1].travel);
  int zeros = 0;
  for (const auto& h : sweep.heave)
    if (h.travel == 0.0) {
      ++zeros;
      EXPECT_EQ(h.track_change, 0.0);
    }
  EXPECT_EQ(zeros, 1);
  // A short upper arm gains negative camber in bump (book Sect. 3.3.2): the design intent of the fixture.
  EXPECT_LT(sweep.heave.back().geometry.camber, sweep.heave.front().geometry.camber);
}

// Steering: with the rack centred the wheels sit at their static toe, and the two wheels' angles are mirror
// images under rack reversal (the right corner is the mirrored left one).
TEST(KinematicSweep, SteeringCurveIsMirrorSymmetric) {
  const KinematicSweep sweep = SweepKinematics(DoubleWishbone(), "front");
  ASSERT_EQ(sweep.steer.size(), 21u);
  const std::size_t n = sweep.steer.size();
  EXPECT_NEAR(sweep.steer[n / 2].steer_left, -0.1 * kDeg, 1e-12);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_NEAR(sweep.steer[i].steer_left, -sweep.steer[n - 1 - i].steer_right, 1e-9);
  // Rack to the right (negative) steers left (positive) with the track rod behind the axle.
  EXPECT_GT(sweep.steer.front().steer_left, 0.2);
}

}  // namespace
}  // namespace chassis::suspension
