#include "chassis/nvh/noise_sources.hpp"

#include <gtest/gtest.h>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"

namespace chassis::nvh {
namespace {

constexpr double kRpm = 2.0 * kPi / 60.0;

// A four-cylinder four-stroke at 3000 rpm fires at 100 Hz (second order: 4 x 50 rev/s / 2); a six at 6000 rpm at
// 300 Hz; a two-stroke twin at 3000 rpm at 100 Hz (closed forms f = z n / 2, z n).
TEST(NoiseSources, FiringFrequencies) {
  EXPECT_NEAR(FiringFrequency(4, 3000 * kRpm), 100.0, 1e-12);
  EXPECT_NEAR(FiringFrequency(6, 6000 * kRpm), 300.0, 1e-12);
  EXPECT_NEAR(FiringFrequency(2, 3000 * kRpm, 2), 100.0, 1e-12);
  EXPECT_NEAR(EngineOrderFrequency(2.0, 3000 * kRpm), FiringFrequency(4, 3000 * kRpm), 1e-12);
  EXPECT_THROW(FiringFrequency(4, 3000 * kRpm, 3), InputError);
  EXPECT_THROW(FiringFrequency(0, 3000 * kRpm), InputError);
}

// A 31-tooth gear at 1500 rpm (25 rev/s) meshes at 775 Hz; with one sideband: 750, 775, 800, then 1525, 1550, 1575.
TEST(NoiseSources, GearMeshHarmonicsAndSidebands) {
  const std::vector<double> f = GearMeshFrequencies(31, 1500 * kRpm, 2, 1);
  ASSERT_EQ(f.size(), 6u);
  const double expected[] = {750, 775, 800, 1525, 1550, 1575};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(f[i], expected[i], 1e-9);
  EXPECT_THROW(GearMeshFrequencies(31, 1500 * kRpm, 0, 1), InputError);
}

// SIL4: (60 + 58 + 55 + 51) / 4 = 56 dB (ANSI S3.14 arithmetic mean).
TEST(NoiseSources, SpeechInterferenceLevel) {
  EXPECT_NEAR(SpeechInterferenceLevel(60, 58, 55, 51), 56.0, 1e-12);
  EXPECT_THROW(SpeechInterferenceLevel(60, 58, 55, 300), InputError);
}

}  // namespace
}  // namespace chassis::nvh
