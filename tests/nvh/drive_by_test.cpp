#include "chassis/nvh/drive_by.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

// A 100 kW car of 1400 kg: PMR = 71.43 kW/t; a_wot,ref = 1.59 log10(71.43) - 1.41 = 1.538 m/s^2 and
// a_urban = 0.63 log10(71.43) - 0.09 = 1.078 m/s^2 (ISO 362-1:2015, 3.1.5-3.1.6, closed forms).
TEST(DriveBy, PowerToMassRatioAndAccelerations) {
  const double pmr = PowerToMassRatio(100e3, 1400.0);
  EXPECT_NEAR(pmr, 71.4286, 1e-4);
  EXPECT_NEAR(ReferenceAcceleration(pmr), 1.59 * std::log10(pmr) - 1.41, 1e-12);
  EXPECT_NEAR(ReferenceAcceleration(pmr), 1.538, 0.001);
  EXPECT_NEAR(UrbanAcceleration(pmr), 1.078, 0.001);
  // Below PMR 25 the reference is the urban acceleration.
  EXPECT_NEAR(ReferenceAcceleration(20.0), UrbanAcceleration(20.0), 1e-15);
}

// Two gears: 2nd at 2.0 m/s^2 (72.0 / 66.0 dB), 3rd at 1.2 m/s^2 (69.0 / 65.0 dB) around a_wot,ref = 1.538: k =
// (1.538 - 1.2) / 0.8 = 0.422; L_wot,rep = 69 + 3 k = 70.27; L_crs,rep = 65 + k = 65.42; k_P = 1 - 1.078 / 1.538 =
// 0.299; L_urban = 70.27 - 0.299 (70.27 - 65.42) = 68.82 dB(A): under the M1 phase 2 limit of 70 (PMR <= 120).
TEST(DriveBy, TwoGearUrbanLevel) {
  const double pmr = PowerToMassRatio(100e3, 1400.0);
  const DriveByResult r = UrbanLevel(pmr, {{2.0, 72.0, 66.0}, {1.2, 69.0, 65.0}});
  const double aref = ReferenceAcceleration(pmr), aurb = UrbanAcceleration(pmr);
  const double k = (aref - 1.2) / 0.8;
  EXPECT_EQ(r.gears_used, 2);
  EXPECT_NEAR(r.gear_weighting, k, 1e-12);
  EXPECT_NEAR(r.level_wot, 69.0 + 3.0 * k, 1e-12);
  EXPECT_NEAR(r.level_crs, 65.0 + k, 1e-12);
  EXPECT_NEAR(r.partial_power_factor, 1.0 - aurb / aref, 1e-12);
  EXPECT_NEAR(r.level_urban, r.level_wot - r.partial_power_factor * (r.level_wot - r.level_crs), 1e-12);
  EXPECT_NEAR(r.level_urban, 68.82, 0.01);
  EXPECT_EQ(DriveByLimit(DriveByCategory::kM1, DriveByPhase::kPhase2, pmr, 0.0), 70);
}

// One gear within 5 % of a_wot,ref: k_P = 1 - a_urban / a_wot,test.
TEST(DriveBy, SingleGear) {
  const double pmr = 71.43, aref = ReferenceAcceleration(pmr);
  const DriveByResult r = UrbanLevel(pmr, {{1.02 * aref, 70.0, 66.0}});
  EXPECT_NEAR(r.partial_power_factor, 1.0 - UrbanAcceleration(pmr) / (1.02 * aref), 1e-12);
  EXPECT_THROW(UrbanLevel(pmr, {{1.2 * aref, 70.0, 66.0}}), InputError);
  EXPECT_THROW(UrbanLevel(pmr, {{1.2, 70.0, 66.0}, {2.0, 72.0, 66.0}}), InputError);  // wrong order
  EXPECT_THROW(UrbanLevel(pmr, {}), InputError);
}

// UN R51.03 limits by category and phase (paragraph 6.2.2).
TEST(DriveBy, LimitsByCategoryAndPhase) {
  EXPECT_EQ(DriveByLimit(DriveByCategory::kM1, DriveByPhase::kPhase1, 100.0, 0.0), 72);
  EXPECT_EQ(DriveByLimit(DriveByCategory::kM1, DriveByPhase::kPhase3, 150.0, 0.0), 69);
  EXPECT_EQ(DriveByLimit(DriveByCategory::kM1, DriveByPhase::kPhase2, 180.0, 0.0), 73);
  EXPECT_EQ(DriveByLimit(DriveByCategory::kM1, DriveByPhase::kPhase3, 250.0, 0.0, true), 72);
  EXPECT_EQ(DriveByLimit(DriveByCategory::kN1, DriveByPhase::kPhase3, 0.0, 2000.0), 69);
  EXPECT_EQ(DriveByLimit(DriveByCategory::kN1, DriveByPhase::kPhase1, 0.0, 3000.0), 74);
}

}  // namespace
}  // namespace chassis::nvh
