#include "chassis/suspension/cornering_transfer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/mechanics/wheel_loads.hpp"
#include "linkage_fixtures.hpp"

namespace chassis::suspension {
namespace {

constexpr double g = kStandardGravity;

// A car with a soft rear and high rear roll centre, tracks as the vehicle's, no lift or drag (zero speed).
struct Case {
  mechanics::Vehicle v = testing::TestVehicle();
  AxleRoll front, rear;
  Case() {
    v.aero.lift_coefficient_front = v.aero.lift_coefficient_rear = 0.0;
    front = {v.dimensions.track_front, 0.06, 45000.0, 80.0, 0.30};
    rear = {v.dimensions.track_rear, 0.25, 20000.0, 90.0, 0.30};
  }
  LateralLoadTransfer At(double ay, bool roll_shift = true) const {
    return AnalyseLateralLoadTransfer(SprungMassOf(v, front, rear), front, rear, ay,
                                      LateralLoadTransferOptions{roll_shift, g});
  }
};

// Second method: the chapter-1 wheel loads given the suspension's model must reproduce the suspension's own
// per-axle transfers (book Sect. 3.8) at any lateral acceleration, the model being linear in A_y. Both are
// closed forms of the same moments: 1e-9 relative.
TEST(CorneringTransfer, ChapterOneLoadsReproduceTheSuspensionTransfer) {
  const Case c;
  const auto model = CorneringTransferModel(c.v, c.At(0.5 * g));
  EXPECT_GT(model.moment_factor, 1.0);  // the roll moves the sprung CG outwards
  for (double ay_g : {0.2, 0.5, 0.8}) {
    const LateralLoadTransfer lt = c.At(ay_g * g);
    mechanics::CorneringCase cc;
    cc.lateral_acceleration = ay_g * g;
    cc.friction = 1.2;
    const auto loads = mechanics::SolveCorneringLoads(c.v, cc, model);
    EXPECT_NEAR(loads.front_transfer, lt.front.total, 1e-9 * lt.front.total) << ay_g;
    EXPECT_NEAR(loads.rear_transfer, lt.rear.total, 1e-9 * lt.rear.total) << ay_g;
  }
}

// Closed form: without the roll CG shift the parts sum to m A_y h over the tracks (the rigid vehicle's moment),
// so k_M = 1; a stiffer front takes a larger share than the rigid b / L.
TEST(CorneringTransfer, MomentFactorIsOneWithoutTheRollShift) {
  const Case c;
  const auto model = CorneringTransferModel(c.v, c.At(0.5 * g, false));
  EXPECT_NEAR(model.moment_factor, 1.0, 1e-12);
  const auto rigid = mechanics::RigidBodyLateralTransfer(c.v);
  EXPECT_GT(model.front_share, 0.0);
  EXPECT_LT(model.front_share, 1.0);
  Case stiff_front = c;
  stiff_front.front.roll_stiffness = 120000.0;
  EXPECT_GT(CorneringTransferModel(c.v, stiff_front.At(0.5 * g, false)).front_share, model.front_share);
  EXPECT_NE(rigid.front_share, model.front_share);
  EXPECT_NE(model.source.find("Sect. 3.8"), std::string::npos);
}

TEST(CorneringTransfer, NeedsALateralAcceleration) {
  const Case c;
  try {
    CorneringTransferModel(c.v, c.At(0.0));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lateral acceleration above 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chassis::suspension
