// chassis torsional end to end: the two-inertia closed form, Holzer against eigen, a critical speed, bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace chassis::cli::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

// J1 = 0.2, J2 = 0.8 kg m^2, k = 5e4 N m/rad: f = sqrt(k (J1 + J2) / (J1 J2)) / (2 pi) (closed form); order 2
// crosses it at 60 f / 2 rpm.
TEST(TorsionalCli, TwoInertiasAndTheirCriticalSpeed) {
  const CliRun r = Chassis("torsional --inertias 0.2,0.8 --stiffnesses 5e4 --orders 2 --max-speed \"20000 rpm\" --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double f = std::sqrt(5e4 / 0.16) / (2 * kPi);
  EXPECT_NEAR(j["modes"][1]["frequency_Hz"].get<double>(), f, 1e-9);
  EXPECT_NEAR(j["modes"][1]["holzer_frequency_Hz"].get<double>(), f, 1e-8 * f);
  ASSERT_EQ(j["critical_speeds"].size(), 1u);
  EXPECT_NEAR(j["critical_speeds"][0]["speed_rpm"].get<double>(), 60 * f / 2, 1e-6);
}

TEST(TorsionalCli, BadInputExitsTwo) {
  ExpectBadInput("torsional --inertias 0.2,0.8 --stiffnesses 5e4,1e4", "shaft stiffnesses");
  ExpectBadInput("torsional --inertias 0.2,-0.8 --stiffnesses 5e4", "inertias[1]");
  ExpectBadInput("torsional --inertias , --stiffnesses 5e4", "--inertias");
}

}  // namespace
}  // namespace chassis::cli::testing
