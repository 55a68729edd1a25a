// chassis drive-by end to end: the two-gear example of tests/nvh/drive_by_test.cpp through the command line, and bad
// input.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace chassis::cli::testing {
namespace {

// 100 kW, 1400 kg: PMR 71.43 kW/t; gears 2.0 m/s^2 (72 / 66 dB) and 1.2 m/s^2 (69 / 65 dB) give L_urban = 68.82
// dB(A) (closed forms of ISO 362-1:2015; tests/nvh/drive_by_test.cpp), 69 rounded: passes M1 phase 2 (70), fails
// phase 3 (68).
TEST(DriveByCli, TwoGearsAgainstTheLimits) {
  const std::string args = "drive-by --power \"100 kW\" --mass \"1400 kg\" --gear \"2.0 m/s^2:72dB:66dB\" --gear "
                           "\"1.2 m/s^2:69dB:65dB\" --json";
  const CliRun r2 = Chassis(args + " --phase 2");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const auto j = nlohmann::json::parse(r2.out);
  EXPECT_NEAR(j["L_urban_dB"].get<double>(), 68.818, 0.001);
  EXPECT_EQ(j["limit_dB"].get<int>(), 70);
  EXPECT_TRUE(j["passes"].get<bool>());
  const auto j3 = nlohmann::json::parse(Chassis(args + " --phase 3").out);
  EXPECT_EQ(j3["limit_dB"].get<int>(), 68);
  EXPECT_FALSE(j3["passes"].get<bool>());
}

TEST(DriveByCli, BadInputExitsTwo) {
  ExpectBadInput("drive-by --power 100 --mass \"1400 kg\" --gear \"1.5 m/s^2:70:65\"", "--power 100");
  ExpectBadInput("drive-by --power \"100 kW\" --mass \"1400 kg\" --gear \"1.5 m/s^2:70\"", "give acceleration:L_wot:L_crs");
  ExpectBadInput("drive-by --power \"100 kW\" --mass \"1400 kg\" --gear \"1.0 m/s^2:70:65\"", "is not within 5 %");
  ExpectBadInput("drive-by --power \"100 kW\" --mass \"1400 kg\" --gear \"1.54 m/s^2:70:65\" --category M3",
                 "give M1 or N1");
  ExpectBadInput("drive-by --power \"100 kW\" --mass \"1400 kg\" --gear \"1.54 m/s^2:70:65\" --category N1",
                 "--max-mass");
}

}  // namespace
}  // namespace chassis::cli::testing
