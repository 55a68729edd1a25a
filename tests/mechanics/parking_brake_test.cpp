#include "chassis/mechanics/parking_brake.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "test_vehicles.hpp"

namespace chassis::mechanics {
namespace {

constexpr double g = kStandardGravity;

// Book section 1.5.1: parked, the braked axle holds m g sin(phi). Hatchback on 15 %: 1450 g sin(atan 0.15).
TEST(ParkingBrake, HoldsTheDownhillWeightComponent) {
  const Vehicle v = testing::Hatchback();
  const double phi = std::atan(0.15);
  const ParkingBrakeResult r = ParkingBrakeHold(v, phi, 0.9);
  EXPECT_EQ(r.axle, ParkingBrakeAxle::kRear);  // no [brakes]: the rear axle
  EXPECT_NEAR(r.brake_force, 1450.0 * g * std::sin(phi), 1e-9);
  EXPECT_NEAR(r.friction_demand, r.brake_force / r.rear_load, 1e-15);
  EXPECT_TRUE(r.holds);
  // N_2 = m g (a cos + h sin) / L (book Eq. 1.14), 1e-9 N.
  EXPECT_NEAR(r.rear_load, 1450.0 * g * (1.04 * std::cos(phi) + 0.55 * std::sin(phi)) / 2.60, 1e-9);
}

// Closed form against a second method: bisection on the slope at which ParkingBrakeHold stops holding, for
// both axles and both directions. 1e-9 rad: the bisection's resolution.
TEST(ParkingBrake, SteepestSlopesMatchTheHoldingLimitFoundByBisection) {
  const Vehicle v = testing::Hatchback();
  for (double mu : {0.3, 0.7, 1.0})
    for (ParkingBrakeAxle axle : {ParkingBrakeAxle::kFront, ParkingBrakeAxle::kRear}) {
      const ParkingBrakeSlopes s = SteepestParkingSlopes(v, axle, mu);
      for (double direction : {1.0, -1.0}) {
        double lo = 0.0, hi = 1.5;
        for (int i = 0; i < 100; ++i) {
          const double mid = 0.5 * (lo + hi);
          (ParkingBrakeHold(v, direction * mid, mu, axle).holds ? lo : hi) = mid;
        }
        const double expected = direction > 0.0 ? s.facing_uphill : s.facing_downhill;
        EXPECT_NEAR(lo, expected, 1e-9)
            << "mu " << mu << " axle " << ParkingBrakeAxleName(axle) << " dir " << direction;
      }
    }
  // Rear brake facing uphill: tan = mu a / (L - mu h) = 0.7 x 1.04 / (2.6 - 0.385) (hand value 0.328668).
  EXPECT_NEAR(std::tan(SteepestParkingSlopes(v, ParkingBrakeAxle::kRear, 0.7).facing_uphill), 0.328668, 1e-6);
}

// Load transfer favours the rear brake facing uphill and the front brake facing downhill (book section 1.5.1:
// the uphill axle unloads).
TEST(ParkingBrake, LoadTransferDecidesWhichAxleHoldsBetter) {
  const Vehicle v = testing::Hatchback();
  const auto rear = SteepestParkingSlopes(v, ParkingBrakeAxle::kRear, 0.8);
  const auto front = SteepestParkingSlopes(v, ParkingBrakeAxle::kFront, 0.8);
  EXPECT_GT(rear.facing_uphill, rear.facing_downhill);
  EXPECT_GT(front.facing_downhill, front.facing_uphill);
}

// With mu above L / h the friction never limits the rear brake facing uphill; the car tips first at tan = b /
// h.
TEST(ParkingBrake, TippingLimitsWhenFrictionCannot) {
  Vehicle v = testing::Hatchback();
  v.mass.cg_height = 1.5;
  const auto s = SteepestParkingSlopes(v, ParkingBrakeAxle::kRear, 1.9);
  EXPECT_TRUE(s.uphill_tip_limited);
  EXPECT_NEAR(std::tan(s.facing_uphill), 1.56 / 1.5, 1e-12);
}

TEST(ParkingBrake, VehicleFileChoosesTheAxleAndBadFrictionIsAnInputError) {
  Vehicle v = testing::Hatchback();
  v.brakes = BrakeParameters{0.7, ParkingBrakeAxle::kFront};
  EXPECT_EQ(ParkingBrakeHold(v, 0.1, 0.9).axle, ParkingBrakeAxle::kFront);
  EXPECT_THROW(ParkingBrakeHold(v, 0.1, 0.0), InputError);
  EXPECT_THROW(SteepestParkingSlopes(v, ParkingBrakeAxle::kRear, 2.5), InputError);
  EXPECT_THROW(ParkingBrakeHold(v, 2.0, 0.9), InputError);  // beyond the vertical
}

}  // namespace
}  // namespace chassis::mechanics
