#include "chassis/nvh/room_acoustics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

// A 10 m x 8 m x 3 m room: floor 80 m^2 (alpha 0.1), ceiling 80 m^2 (0.6), walls 108 m^2 (0.05). A = 61.4 m^2,
// S = 268 m^2. Closed forms of the header; the Sabine constant 24 ln 10 / 343 = 0.1611 s/m is the book's 0.161.
Room TestRoom() { return Room{240.0, {{80.0, 0.1}, {80.0, 0.6}, {108.0, 0.05}}}; }

TEST(RoomAcoustics, SabineAndEyringReverberationTimes) {
  const RoomAcoustics r = AnalyseRoom(TestRoom(), 343.0);
  EXPECT_NEAR(r.absorption_area, 61.4, 1e-12);
  EXPECT_NEAR(r.surface_area, 268.0, 1e-12);
  EXPECT_NEAR(r.sabine_time, 0.161 * 240.0 / 61.4, 0.001 * r.sabine_time);  // 0.161 has three digits
  EXPECT_NEAR(r.sabine_time, 24.0 * std::log(10.0) * 240.0 / (343.0 * 61.4), 1e-14);
  const double alpha = 61.4 / 268.0;
  EXPECT_NEAR(r.eyring_time, 24.0 * std::log(10.0) * 240.0 / (343.0 * -268.0 * std::log(1.0 - alpha)), 1e-14);
  EXPECT_LT(r.eyring_time, r.sabine_time);
  EXPECT_NEAR(r.room_constant, 61.4 / (1.0 - alpha), 1e-12);
  EXPECT_NEAR(r.schroeder_frequency, 2000.0 * std::sqrt(r.sabine_time / 240.0), 1e-12);
}

// Eyring tends to Sabine as the absorption tends to 0: -ln(1 - alpha) = alpha + alpha^2/2 + ..., so the ratio is
// 1 - alpha/2 to first order.
TEST(RoomAcoustics, EyringTendsToSabineForALiveRoom) {
  const RoomAcoustics r = AnalyseRoom(Room{100.0, {{130.0, 0.01}}}, 343.0);
  EXPECT_NEAR(r.eyring_time / r.sabine_time, 1.0 - 0.01 / 2.0, 1e-4);
}

// At the critical distance the direct term Q/(4 pi r^2) equals the reverberant 4/R, so Lp = LW + 10 log10(8/R);
// far beyond it the level tends to LW + 10 log10(4/R) (the reverberant field), near the source to the free field.
TEST(RoomAcoustics, DirectPlusReverberantFieldAndCriticalDistance) {
  const RoomAcoustics r = AnalyseRoom(TestRoom(), 343.0);
  const double rc = CriticalDistance(2.0, r.room_constant);
  EXPECT_NEAR(2.0 / (4.0 * kPi * rc * rc), 4.0 / r.room_constant, 1e-15);
  EXPECT_NEAR(RoomPressureLevel(100.0, 2.0, rc, r.room_constant), 100.0 + 10.0 * std::log10(8.0 / r.room_constant),
              1e-12);
  EXPECT_NEAR(RoomPressureLevel(100.0, 1.0, 1e4, r.room_constant), 100.0 + 10.0 * std::log10(4.0 / r.room_constant),
              1e-6);
  EXPECT_NEAR(RoomPressureLevel(100.0, 1.0, 0.01, r.room_constant),
              100.0 - 10.0 * std::log10(4.0 * kPi * 1e-4), 0.01);
}

// Doubling the absorption lowers the reverberant level by 3.01 dB.
TEST(RoomAcoustics, AddedAbsorption) {
  EXPECT_NEAR(AbsorptionLevelReduction(20.0, 40.0), 10.0 * std::log10(2.0), 1e-12);
}

TEST(RoomAcoustics, BadInput) {
  EXPECT_THROW(AnalyseRoom(Room{100.0, {}}, 343.0), InputError);
  EXPECT_THROW(AnalyseRoom(Room{100.0, {{10.0, 0.0}}}, 343.0), InputError);
  try {
    AnalyseRoom(Room{100.0, {{10.0, 1.5}}}, 343.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "room.surfaces[0].absorption = 1.5 is outside the allowed range [0, 1]");
  }
  EXPECT_THROW(CriticalDistance(1.0, 0.0), InputError);
}

}  // namespace
}  // namespace chassis::nvh
