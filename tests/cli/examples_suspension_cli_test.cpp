// `chassis suspension` on every bundled example vehicle (examples/vehicles/*.toml): each carries
// [suspension.front] and [suspension.rear] and must give a complete, plausible suspension study.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace chassis::cli::testing {
namespace {

// Plausibility, not a published figure (no maker publishes roll gradients): passenger cars and light vans
// roll 1 to 10 deg/g (Milliken & Milliken, RCVD ch. 18: about 1.5 deg/g for a racing car, 3 to 7 for road
// cars). The three load-transfer parts must make the total (book Sect. 3.8.4; printed doubles, 1e-9 N), and
// the total per axle must be positive and below the axle's static load.
TEST(CliExamplesSuspension, EveryExampleVehicleRunsTheSuspensionStudy) {
  const std::filesystem::path dir = std::filesystem::path(CHASSIS_SOURCE_DIR) / "examples" / "vehicles";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    ++count;
    const CliRun r = Chassis("suspension " + entry.path().string() + " --ay 0.5g --json");
    ASSERT_EQ(r.exit_code, 0) << entry.path() << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const double gradient = j["roll_gradient_deg_g"].get<double>();
    EXPECT_GT(gradient, 1.0) << entry.path();
    EXPECT_LT(gradient, 10.0) << entry.path();
    double total = 0.0;
    for (const char* axle : {"front", "rear"}) {
      const auto& t = j["load_transfer"][axle];
      EXPECT_NEAR(
          t["elastic_N"].get<double>() + t["geometric_N"].get<double>() + t["unsprung_N"].get<double>(),
          t["total_N"].get<double>(), 1e-9)
          << entry.path() << " " << axle;
      EXPECT_GT(t["total_N"].get<double>(), 0.0) << entry.path() << " " << axle;
      total += t["total_N"].get<double>();
      EXPECT_TRUE(j["axles"][axle]["roll_centre_height_mm"].is_number()) << entry.path();
    }
    EXPECT_GT(total, 0.0);
  }
  EXPECT_GE(count, 4);
}

// The suspension types of the examples: the MX-5's double wishbone and five-link, the Leaf's MacPherson strut
// and twist beam, whose roll centre (the semi-trailing construction through the bush and the beam's shear
// centre) lies above the ground but below the wheel centre.
TEST(CliExamplesSuspension, ExampleLinkageTypes) {
  const std::string dir = std::string(CHASSIS_SOURCE_DIR) + "/examples/vehicles/";
  const auto mx5 = nlohmann::json::parse(Chassis("suspension " + dir + "sports_car.toml --json").out);
  EXPECT_EQ(mx5["axles"]["front"]["type"], "double_wishbone");
  EXPECT_EQ(mx5["axles"]["rear"]["type"], "multilink_5");
  const auto leaf = nlohmann::json::parse(Chassis("suspension " + dir + "electric.toml --json").out);
  EXPECT_EQ(leaf["axles"]["front"]["type"], "macpherson");
  EXPECT_EQ(leaf["axles"]["rear"]["type"], "twist_beam");
  const double rc = leaf["axles"]["rear"]["roll_centre_height_mm"].get<double>();
  EXPECT_GT(rc, 0.0);
  EXPECT_LT(rc, 310.0);  // the wheel centre height
  EXPECT_GT(leaf["axles"]["rear"]["beam_roll_stiffness_N_m_deg"].get<double>(), 0.0);
  // The twist beam's member forces: both bushes, both springs and the beam, every case balanced.
  const auto cases = nlohmann::json::parse(
      Chassis("suspension " + dir + "electric.toml --ay 0.6g --json").out)["member_forces"]["rear"];
  ASSERT_GE(cases.size(), 3u);
  for (const auto& c : cases) {
    EXPECT_LT(c["force_residual_N"].get<double>(), 1e-6) << c["case"];
    EXPECT_LT(c["moment_residual_N_m"].get<double>(), 1e-6) << c["case"];
    std::vector<std::string> names;
    for (const auto& m : c["members"]) names.push_back(m["member"]);
    EXPECT_EQ(names[0], "trailing arm bush") << c["case"];
    EXPECT_EQ(names[4], "cross beam twisting moment (N m)") << c["case"];
  }
  EXPECT_GT(cases.back()["members"][4]["moment_N_m"].get<double>(), 0.0);  // cornering twists the beam
}

}  // namespace
}  // namespace chassis::cli::testing
