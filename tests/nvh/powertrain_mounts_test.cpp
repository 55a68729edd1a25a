#include "chassis/nvh/powertrain_mounts.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

// Four equal isotropic mounts at (+-a, +-b, z) from a CG at the origin, diagonal inertia.
PowertrainOnMounts Box(double z) {
  PowertrainOnMounts p;
  p.mass = 150.0;
  p.inertia = {8.0, 0, 0, 0, 10.0, 0, 0, 0, 12.0};
  for (double x : {-0.3, 0.3})
    for (double y : {-0.2, 0.2}) p.mounts.push_back({{x, y, z}, {0, 0, 0}, {2e5, 2e5, 2e5}});
  return p;
}

TEST(PowertrainMounts, MountsInTheCgPlaneDecoupleAllSixModes) {
  // Closed forms with the mounts at CG height: x, y, z at w^2 = 4k/m; roll 4k b^2 / Ixx (the vertical springs);
  // pitch 4k a^2 / Iyy; yaw 4k (a^2 + b^2) / Izz. Each mode 100 % in its coordinate (kinetic energy).
  const MountAnalysis a = AnalyseMounts(Box(0.0));
  const double k = 2e5;
  std::vector<double> expected{4 * k / 150, 4 * k / 150, 4 * k / 150, 4 * k * 0.04 / 8, 4 * k * 0.09 / 10,
                               4 * k * 0.13 / 12};
  std::sort(expected.begin(), expected.end());
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(a.modes[j].frequency, std::sqrt(expected[j]) / (2 * kPi), 1e-9) << j;
    const double top = *std::max_element(a.modes[j].energy_fraction.begin(), a.modes[j].energy_fraction.end());
    // Ascending: roll (4000 s^-2), the three translations (5333, one frequency: any mix of them), pitch, yaw.
    if (j == 0 || j >= 4) {
      EXPECT_NEAR(top, 1.0, 1e-9) << j;
    }
  }
  EXPECT_NEAR(a.torque_roll_axis[0], 1.0, 1e-15);  // diagonal inertia: the TRA is the crank axis
}

TEST(PowertrainMounts, MountsBelowTheCgCoupleLateralAndRoll) {
  // Second method: with the mounts h below the CG the lateral and roll motions couple through K_y,roll = 4 k h;
  // the 2 x 2 problem [4k, 4kh; 4kh, 4k (h^2 + b^2)] against diag(m, Ixx) has the closed-form roots
  // w^2 = (tr -+ sqrt(tr^2 - 4 det)) / 2 of M^-1 K.
  const double k = 2e5, h = 0.15, b = 0.2, m = 150.0, ixx = 8.0;
  const MountAnalysis a = AnalyseMounts(Box(-h));
  const double a11 = 4 * k / m, a22 = 4 * k * (h * h + b * b) / ixx, a12 = 4 * k * h;
  const double tr = a11 + a22, det = a11 * a22 - a12 * a12 / (m * ixx);
  const double lo = (tr - std::sqrt(tr * tr - 4 * det)) / 2, hi = (tr + std::sqrt(tr * tr - 4 * det)) / 2;
  int found = 0;
  for (const auto& mode : a.modes) {
    const double w2 = std::pow(2 * kPi * mode.frequency, 2);
    if (std::abs(w2 - lo) < 1e-9 * lo || std::abs(w2 - hi) < 1e-9 * hi) {
      ++found;
      EXPECT_GT(mode.energy_fraction[1], 0.01);  // both coupled modes share lateral and roll energy
      EXPECT_GT(mode.energy_fraction[3], 0.01);
      double sum = 0;
      for (double e : mode.energy_fraction) sum += e;
      EXPECT_NEAR(sum, 1.0, 1e-12);
    }
  }
  EXPECT_EQ(found, 2);
}

TEST(PowertrainMounts, StaticTorqueIsInEquilibrium) {
  // Property: the mount forces on the body balance the drive torque: sum F = 0, sum r x F + T e = 0.
  PowertrainOnMounts p = Box(-0.1);
  p.inertia = {8.0, 0, -1.5, 0, 10.0, 0, -1.5, 0, 12.0};
  p.mounts[0].orientation = {0.3, 0.0, 0.2};
  p.mounts[1].stiffness = {3e5, 1e5, 4e5};
  const double t = 300.0;
  const MountLoad l = StaticTorqueResponse(p, t);
  double fx = 0, fy = 0, fz = 0, mx = t, my = 0, mz = 0;
  for (std::size_t i = 0; i < p.mounts.size(); ++i) {
    const auto& r = p.mounts[i].position;
    const auto& f = l.forces[i];
    fx += f[0], fy += f[1], fz += f[2];
    mx += r[1] * f[2] - r[2] * f[1], my += r[2] * f[0] - r[0] * f[2], mz += r[0] * f[1] - r[1] * f[0];
  }
  for (double v : {fx, fy, fz, mx, my, mz}) EXPECT_NEAR(v, 0.0, 1e-9 * t);
  // The product of inertia tilts the torque roll axis away from the crank axis.
  EXPECT_GT(AnalyseMounts(p).torque_roll_axis_angle, 0.01);
  // Far above every mode the body barely moves: the force into the body falls.
  const MountLoad slow = HarmonicTorqueResponse(p, t, 0.0), fast = HarmonicTorqueResponse(p, t, 200.0);
  EXPECT_LT(std::abs(fast.forces[0][2]), 0.1 * std::abs(slow.forces[0][2]));
}

TEST(PowertrainMounts, BadInput) {
  PowertrainOnMounts p = Box(0.0);
  p.mounts[2].stiffness[1] = -1.0;
  try {
    AnalyseMounts(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "mounts[2].stiffness = -0.001 N/mm is outside the allowed range (0, 1e+06] N/mm");
  }
  p = Box(0.0);
  p.inertia[1] = 5.0;  // not symmetric
  EXPECT_THROW(AnalyseMounts(p), InputError);
  p = Box(0.0);
  p.mounts.resize(2);
  EXPECT_THROW(AnalyseMounts(p), InputError);
}

}  // namespace
}  // namespace chassis::nvh
