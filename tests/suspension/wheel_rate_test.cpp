#include "chassis/suspension/wheel_rate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::suspension {
namespace {

// Simple lever (book Sect. 3.9.2): a spring at c = 0.25 m on an arm of b = 0.40 m gives k_w = k_s (c/b)^2.
TEST(WheelRate, SimpleLeverGivesTheSquareOfTheRatio) {
  EXPECT_NEAR(WheelRate(40e3, 0.25 / 0.40), 40e3 * 0.390625, 1e-9);
  EXPECT_NEAR(SpringRateForWheelRate(WheelRate(40e3, 0.7), 0.7), 40e3, 1e-9);  // round trip
}

// Springs in series: 1/k_r = 1/k_w + 1/k_t; equal rates halve (identity).
TEST(WheelRate, RideRateIsTheSeriesCombination) {
  EXPECT_NEAR(RideRate(200e3, 200e3), 100e3, 1e-9);
  EXPECT_NEAR(1.0 / RideRate(25e3, 220e3), 1.0 / 25e3 + 1.0 / 220e3, 1e-15);
  EXPECT_LT(RideRate(25e3, 220e3), 25e3);
}

// f = sqrt(k/m)/(2 pi); 1 Hz with 350 kg needs (2 pi)^2 350 = 13817 N/m, and with a 200 N/mm tyre in series
// the wheel rate must be higher: k_w = k_r k_t / (k_t - k_r). Closed forms, 1e-9.
TEST(WheelRate, WheelRateForATargetFrequencyInvertsTheFrequency) {
  const double ride = std::pow(2.0 * kPi, 2) * 350.0;
  EXPECT_NEAR(WheelRateForFrequency(1.0, 350.0), ride, 1e-9);
  const double kw = WheelRateForFrequency(1.0, 350.0, 200e3);
  EXPECT_NEAR(kw, ride * 200e3 / (200e3 - ride), 1e-9);
  EXPECT_NEAR(NaturalFrequency(RideRate(kw, 200e3), 350.0), 1.0, 1e-12);  // round trip
  EXPECT_THROW(WheelRateForFrequency(5.0, 500.0, 200e3), InputError);     // beyond what the tyre allows
}

// Roll stiffness of the springs: K = k_w t^2 / 2 (each wheel moves t phi / 2 on a lever t / 2).
TEST(WheelRate, SpringRollStiffnessOfAnAxle) {
  EXPECT_NEAR(SpringRollStiffness(25e3, 1.5), 25e3 * 2.25 / 2.0, 1e-9);
}

}  // namespace
}  // namespace chassis::suspension
