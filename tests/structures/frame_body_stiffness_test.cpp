#include "chassis/structures/frame_body_stiffness.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "chassis/core/error.hpp"
#include "structures/frame_fixtures.hpp"

namespace chassis::structures {
namespace {

// A backbone chassis: one tube along x from the front axle (x = 0) to the rear (x = L) in 10 members, and at each
// axle a cross arm to the two mounts at y = +/-0.7 m, 1e4 times stiffer than the tube.
FrameModel Backbone(double length, const SectionProperties& tube) {
  FrameModel m = testing::StraightBeam(length, 10, tube);
  m.sections.push_back({"arm", GeneralSection(0.01, 1e-2, 1e-2, 1e-2, 5e-3, 5e-3, 0.2, 0.2)});
  m.nodes.push_back({"FL", 0, 0.7, 0});
  m.nodes.push_back({"FR", 0, -0.7, 0});
  m.nodes.push_back({"RL", length, 0.7, 0});
  m.nodes.push_back({"RR", length, -0.7, 0});
  m.members.push_back({"afl", 0, 11, 1, 0, 0.0});
  m.members.push_back({"afr", 0, 12, 1, 0, 0.0});
  m.members.push_back({"arl", 10, 13, 1, 0, 0.0});
  m.members.push_back({"arr", 10, 14, 1, 0, 0.0});
  m.mounts = SuspensionMounts{11, 12, 13, 14, {}};
  return m;
}

TEST(BodyStiffness, BackboneTwistsAsGJOverL) {
  // Closed form: the torque between the axle lines twists the tube by T L / (G J), so K_T = G J / L; the arms add
  // 1e-4 of the compliance (tolerance 1e-3). Bending: the tube simply supported at the axles under a central load
  // (the default load node: the tube's middle node, nearest the mid-wheelbase point), P L^3 / (48 E I).
  const SectionProperties tube = RoundTube(0.2, 0.004);
  const double l = 2.5;
  const FrameModel m = Backbone(l, tube);
  const BodyStiffness b = BodyStiffnessCases(m);
  EXPECT_NEAR(b.torsional_stiffness / (80e9 * tube.j / l), 1.0, 1e-3);
  EXPECT_NEAR(b.twist, 2e-3 / 1.4, 1e-15);
  ASSERT_EQ(b.bending_load_nodes.size(), 1u);
  EXPECT_EQ(b.bending_load_nodes[0], 5u);
  EXPECT_NEAR(b.bending_stiffness / (48 * 210e9 * tube.iy / (l * l * l)), 1.0, 1e-3);
  // The twist grows linearly from the rear (held) to the front.
  ASSERT_GE(b.twist_along_body.size(), 11u);
  EXPECT_NEAR(b.twist_along_body.front().twist, b.twist, 1e-3 * b.twist);
  EXPECT_NEAR(b.twist_along_body.back().twist, 0.0, 1e-3 * b.twist);
  EXPECT_NEAR(b.torsional_stiffness_per_mass, b.torsional_stiffness / b.mass, 1e-9);
}

TEST(BodyStiffness, NeedsFourDistinctMounts) {
  FrameModel m = Backbone(2.0, RoundTube(0.1, 0.003));
  m.mounts->rear_right = m.mounts->rear_left;
  EXPECT_THROW(BodyStiffnessCases(m), InputError);
  m.mounts.reset();
  try {
    BodyStiffnessCases(m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("need the suspension mounts"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chassis::structures
