#pragma once
// Linkages shared by the suspension tests: plausible hardpoints of a mid-size car's corners (left side, ISO
// 8855, x = 0 at the front axle, ground at z = 0), and two special geometries with closed-form answers.

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/mechanics/vehicle.hpp"
#include "chassis/suspension/kinematic_solver.hpp"
#include "chassis/suspension/suspension_parameters.hpp"

namespace chassis::suspension::testing {

inline AxleSuspension Base(LinkageType type) {
  AxleSuspension s;
  s.type = type;
  s.unsprung_mass = 40.0;
  s.spring_rate = 30e3;
  s.tyre_rate = 220e3;
  s.bump_travel = 0.08;
  s.rebound_travel = 0.08;
  return s;
}

/// A front double wishbone: short upper arm, long lower arm (camber gain in bump), arm axes inclined slightly
/// in side view (anti-dive), track rod behind the axle on a rack.
inline AxleSuspension DoubleWishbone() {
  AxleSuspension s = Base(LinkageType::kDoubleWishbone);
  s.hardpoints = {{"lower_wishbone_front", {0.20, 0.35, 0.12}}, {"lower_wishbone_rear", {-0.20, 0.35, 0.13}},
                  {"lower_ball_joint", {0.00, 0.70, 0.13}},     {"upper_wishbone_front", {0.12, 0.42, 0.45}},
                  {"upper_wishbone_rear", {-0.12, 0.42, 0.44}}, {"upper_ball_joint", {-0.01, 0.66, 0.47}},
                  {"tie_rod_inner", {-0.15, 0.36, 0.18}},       {"tie_rod_outer", {-0.14, 0.70, 0.17}},
                  {"wheel_centre", {0.00, 0.76, 0.30}},         {"spring_lower", {0.00, 0.58, 0.14}},
                  {"spring_upper", {0.00, 0.53, 0.60}},         {"damper_lower", {0.02, 0.60, 0.14}},
                  {"damper_upper", {0.02, 0.55, 0.60}},         {"anti_roll_bar_link", {0.05, 0.62, 0.14}}};
  s.static_camber = -1.0 * kPi / 180.0;
  s.static_toe = 0.1 * kPi / 180.0;
  s.rack_travel = 0.06;
  return s;
}

/// A planar double wishbone: every arm axis parallel to x, both ball joints and the wheel centre in the plane
/// x = 0, no static toe, so that the front view is an exact four-bar (for the book's 2D method).
inline AxleSuspension PlanarDoubleWishbone() {
  AxleSuspension s = Base(LinkageType::kDoubleWishbone);
  s.hardpoints = {{"lower_wishbone_front", {0.20, 0.30, 0.15}}, {"lower_wishbone_rear", {-0.20, 0.30, 0.15}},
                  {"lower_ball_joint", {0.00, 0.70, 0.12}},     {"upper_wishbone_front", {0.15, 0.45, 0.48}},
                  {"upper_wishbone_rear", {-0.15, 0.45, 0.48}}, {"upper_ball_joint", {0.00, 0.67, 0.46}},
                  {"tie_rod_inner", {-0.14, 0.33, 0.17}},       {"tie_rod_outer", {-0.14, 0.71, 0.16}},
                  {"wheel_centre", {0.00, 0.76, 0.30}},         {"spring_lower", {0.00, 0.55, 0.14}},
                  {"spring_upper", {0.00, 0.52, 0.62}}};
  s.static_camber = 0.0;
  s.static_toe = 0.0;
  return s;
}

/// A MacPherson strut front corner.
inline AxleSuspension MacPherson() {
  AxleSuspension s = Base(LinkageType::kMacPherson);
  s.hardpoints = {{"lower_arm_front", {0.15, 0.36, 0.14}},    {"lower_arm_rear", {-0.25, 0.38, 0.15}},
                  {"lower_ball_joint", {0.00, 0.72, 0.12}},   {"strut_top", {-0.03, 0.58, 0.68}},
                  {"strut_lower", {-0.01, 0.63, 0.30}},       {"tie_rod_inner", {-0.16, 0.36, 0.20}},
                  {"tie_rod_outer", {-0.14, 0.70, 0.19}},     {"wheel_centre", {0.00, 0.77, 0.30}},
                  {"anti_roll_bar_link", {-0.01, 0.63, 0.32}}};
  s.spring_mount = MountBody::kUpright;
  s.damper_mount = MountBody::kUpright;
  s.bar_mount = MountBody::kUpright;
  s.static_camber = -0.5 * kPi / 180.0;
  s.rack_travel = 0.06;
  return s;
}

/// A swing axle pivoting on the axis through (x, 0.10 m, 0.25 m) parallel to x.
inline AxleSuspension SwingAxle() {
  AxleSuspension s = Base(LinkageType::kSwingAxle);
  s.hardpoints = {{"pivot_front", {0.10, 0.10, 0.25}},
                  {"pivot_rear", {-0.10, 0.10, 0.25}},
                  {"wheel_centre", {0.00, 0.75, 0.30}},
                  {"spring_lower", {0.0, 0.55, 0.28}},
                  {"spring_upper", {0.0, 0.55, 0.60}}};
  s.spring_mount = MountBody::kUpright;
  return s;
}

/// A vehicle of the test linkages' size: track 1.52 m front and 1.50 m rear, wheelbase 2.6 m.
inline mechanics::Vehicle TestVehicle() {
  mechanics::Vehicle v;
  v.name = "Test car";
  v.mass.total = 1400.0;
  v.mass.cg_height = 0.55;
  v.mass.cg_to_front_axle = 1.04;
  v.dimensions.wheelbase = 2.6;
  v.dimensions.track_front = 1.52;
  v.dimensions.track_rear = 1.50;
  return v;
}

/// Second method for the analytic Jacobian: central differences of the residual in the same increments that
/// Newton uses (dp, dw, and the crank or heave angle where the linkage has one). Step 1e-6 (m or rad):
/// truncation error ~h^2 times the third derivative ~ 1e-12, rounding ~1e-16/h ~ 1e-10; the tolerance 1e-7
/// covers both with margin.
inline void ExpectJacobianMatchesDifferences(const KinematicSolver& solver, const Pose& pose,
                                             const KinematicInputs& in) {
  const int n = solver.size();
  std::vector<double> j(n * n), plus(n), minus(n), delta(n, 0.0);
  solver.Jacobian(pose, in, j.data());
  const double h = 1e-6;
  for (int col = 0; col < n; ++col) {
    delta.assign(n, 0.0);
    delta[col] = h;
    solver.Residual(solver.Perturb(pose, delta.data()), in, plus.data());
    delta[col] = -h;
    solver.Residual(solver.Perturb(pose, delta.data()), in, minus.data());
    for (int row = 0; row < n; ++row)
      EXPECT_NEAR(j[row * n + col], (plus[row] - minus[row]) / (2.0 * h), 1e-7)
          << solver.model().label << " row " << row << " column " << col;
  }
}

}  // namespace chassis::suspension::testing
