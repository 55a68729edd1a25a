#include "chassis/steering/steering_box.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/steering/rack_and_pinion.hpp"

namespace chassis::steering {
namespace {

constexpr double kDeg = kPi / 180.0;

// The book's box-to-rack worked example (section 2.7.3): a box giving 50 N m at the steering wheel with
// efficiency 0.8 and 3.5 turns, a 140 mm Pitman arm swinging 37 deg each way, replaced by a rack of
// efficiency 0.97 with a 7-tooth pinion of module 3 mm. The book prints: travel 168.5 mm, PCD 21 mm, 2.55
// rev, 56.59 N m (13 % more); for equal torque 2.89 turns, PCD 18.55 mm, module 2.65 mm, say 2.5 mm
// (standard), PCD 17.5 mm, 3.06 rev, 47.16 N m ("4 % less"). The book rounds the revolutions before dividing
// (2.55 for 2.554, 2.89 for 2.887, 3.06 for 3.065), which moves its torques and PCD by up to 0.1 N m and 0.03
// mm: those are the tolerances of the affected figures; the others are half the printed last digit. Its "4 %"
// does not follow from its own 47.16 N m, which is 5.7 % below 50 N m; Chassis gives 47.09 N m, 5.8 % less.
TEST(BoxToRack, BookWorkedExample) {
  BoxToRackInput in;
  in.box_torque = 50.0;
  in.box_efficiency = 0.8;
  in.box_turns = 3.5;
  in.pitman_arm_length = 0.140;
  in.pitman_half_sweep = 37.0 * kDeg;
  in.rack_efficiency = 0.97;
  in.pinion_teeth = 7;
  in.pinion_module = 3e-3;
  const auto r = ConvertBoxToRack(in);
  EXPECT_NEAR(r.travel * 1000.0, 168.5, 0.05);
  EXPECT_NEAR(r.pcd * 1000.0, 21.0, 1e-12);
  EXPECT_NEAR(r.revolutions, 2.55, 0.005);
  EXPECT_NEAR(r.torque, 56.59, 0.1);  // 56.51 from 2.554 rev; the book's 56.59 from 2.55 rev
  EXPECT_NEAR(r.torque_change_pct, 13.0, 0.5);
  EXPECT_NEAR(r.turns_for_equal_torque, 2.89, 0.005);
  EXPECT_NEAR(r.pcd_for_equal_torque * 1000.0, 18.55, 0.04);  // 18.58 from 2.887 turns; the book's from 2.89
  EXPECT_NEAR(r.module_exact * 1000.0, 2.65, 0.005);
  EXPECT_NEAR(r.module_standard * 1000.0, 2.5, 1e-12);
  EXPECT_NEAR(r.pcd_standard * 1000.0, 17.5, 1e-12);
  EXPECT_NEAR(r.revolutions_standard, 3.06, 0.01);
  EXPECT_NEAR(r.torque_standard, 47.16, 0.1);
  EXPECT_NEAR(r.torque_change_standard_pct, -5.8, 0.05);  // the book's "4 %": see above
  // Equal work at the wheels: T N eta is the same for the box and the rack.
  EXPECT_NEAR(r.torque * r.revolutions * 0.97, 50.0 * 3.5 * 0.8, 1e-9);
}

TEST(SteeringBox, ClosedForms) {
  EXPECT_NEAR(PitmanTravel(0.14, 30.0 * kDeg), 0.14, 1e-15);  // 2 r sin(30 deg) = r
  EXPECT_NEAR(BoxSteeringWheelTorque(1700.0, 17.0, 0.8), 125.0, 1e-12);
  EXPECT_NEAR(BoxFeedbackTorque(1700.0, 17.0, 0.6), 60.0, 1e-12);
  EXPECT_NEAR(NearestStandardModule(2.65e-3), 2.5e-3, 1e-15);
  EXPECT_NEAR(NearestStandardModule(2.8e-3), 3e-3, 1e-15);
  EXPECT_THROW(PitmanTravel(0.14, 95.0 * kDeg), InputError);
  EXPECT_THROW(BoxSteeringWheelTorque(100.0, 17.0, 1.2), InputError);
}

// Rack and pinion (book section 2.4.2): PCD = z m, c = pi PCD, N = travel / c, T = F PCD / (2 eta).
TEST(RackAndPinion, ClosedForms) {
  const double pcd = PinionPitchDiameter(7, 2.5e-3);
  EXPECT_NEAR(pcd, 17.5e-3, 1e-15);
  EXPECT_NEAR(RackGain(pcd), kPi * 17.5e-3, 1e-15);
  EXPECT_NEAR(PinionRevolutions(0.150, pcd), 0.150 / (kPi * 0.0175), 1e-12);
  EXPECT_NEAR(PinionTorqueForRackForce(4000.0, pcd, 0.9), 4000.0 * 0.00875 / 0.9, 1e-12);
  EXPECT_THROW(PinionPitchDiameter(3, 2.5e-3), InputError);
  EXPECT_THROW(PinionPitchDiameter(7, -1e-3), InputError);
  EXPECT_THROW(PinionRevolutions(-0.1, pcd), InputError);
}

}  // namespace
}  // namespace chassis::steering
