#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace chassis::cli::testing {
namespace {

const std::string kCar = Data("hatchback.toml");

TEST(Cli, VersionAndHelp) {
  const CliRun v = Chassis("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find("chassis 0.1.0"), std::string::npos) << v.out;
  const CliRun h = Chassis("--help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("performance"), std::string::npos);
  const CliRun ph = Chassis("performance --help");
  EXPECT_EQ(ph.exit_code, 0);
  EXPECT_NE(ph.out.find("--grade"), std::string::npos);
  EXPECT_NE(ph.out.find("--explain"), std::string::npos);
}

TEST(Cli, NoCommandOrUnknownCommandIsBadInput) {
  EXPECT_EQ(Chassis("").exit_code, 2);
  const CliRun r = Chassis("perfromance " + kCar);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
}

TEST(Cli, PerformanceTablePrintsHeadlineFigures) {
  const CliRun r = Chassis("performance " + kCar);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const char* s : {"Top speed", "0-100 km/h", "Standing 400 m", "Free-wheel slope", "Gears"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(Cli, PerformanceJsonHasTheContractKeys) {
  const CliRun r = Chassis("performance " + kCar + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"top_speed_kmh", "top_speed_gear", "time_0_100_kmh_s", "time_0_400m_s", "free_wheel_slope_deg"})
    EXPECT_TRUE(j.contains(k)) << k;
  ASSERT_EQ(j["gears"].size(), 5u);
  for (const auto& g : j["gears"])
    for (const char* k : {"gear", "max_acceleration_m_s2", "max_gradeability_pct", "max_tractive_effort_N"})
      EXPECT_TRUE(g.contains(k)) << k;
  // The book's free-wheel example (C_R = 0.012): 0.6875 deg.
  EXPECT_NEAR(j["free_wheel_slope_deg"].get<double>(), 0.6875, 5e-5);
  EXPECT_GT(j["top_speed_kmh"].get<double>(), 150.0);
}

TEST(Cli, SetOverridesChangeTheResult) {
  const auto base = nlohmann::json::parse(Chassis("performance " + kCar + " --json").out);
  const CliRun heavy = Chassis("performance " + kCar + " --json --set mass.total=\"1900 kg\" --set aero.drag_coefficient=0.35");
  ASSERT_EQ(heavy.exit_code, 0) << heavy.err;
  const auto j = nlohmann::json::parse(heavy.out);
  EXPECT_GT(j["time_0_100_kmh_s"].get<double>(), base["time_0_100_kmh_s"].get<double>());
  EXPECT_LT(j["top_speed_kmh"].get<double>(), base["top_speed_kmh"].get<double>());
}

TEST(Cli, CsvCurvesAreSelectable) {
  const CliRun r = Chassis("performance " + kCar + " --csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "speed_kmh,resistance_N,drive_force_gear1_N,drive_force_gear2_N,drive_force_gear3_N,drive_force_gear4_N,"
            "drive_force_gear5_N");
  const CliRun t = Chassis("performance " + kCar + " --csv --curve trace");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(t.out.rfind("time_s,distance_m,speed_kmh,gear", 0), 0u);
  const CliRun bad = Chassis("performance " + kCar + " --csv --curve traec");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("did you mean 'trace'?"), std::string::npos) << bad.err;
}

TEST(Cli, ExplainShowsTheWorkedCalculation) {
  const CliRun r = Chassis("performance " + kCar + " --explain");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"Calculation", "book Eq. 1.1", "TE = T_e n_g n_d eta / r", "with T_e = 200 N m", "book Eq. 1.4",
                        "tan(theta) = C_R"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  const auto j = nlohmann::json::parse(Chassis("performance " + kCar + " --json --explain").out);
  ASSERT_TRUE(j.contains("explanation"));
  EXPECT_GE(j["explanation"].size(), 4u);
}

TEST(Cli, BadVehicleFileExitsTwoWithOneMessageAndNoOutput) {
  const CliRun r = Chassis("performance " + kCar + " --set mass.cg_height=\"5.5 m\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, "chassis: --set mass.cg_height: mass.cg_height = 5.5 m is outside the allowed range [0.05, 3] m\n");
  const CliRun missing = Chassis("performance /nonexistent.toml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("cannot open"), std::string::npos);
  const CliRun grade = Chassis("performance " + kCar + " --grade 12");
  EXPECT_EQ(grade.exit_code, 2);
  EXPECT_NE(grade.err.find("--grade 12"), std::string::npos) << grade.err;
}

TEST(Cli, OutputFileIsWrittenWholeOrNotAtAll) {
  const std::string path = Scratch("result.json");
  std::remove(path.c_str());
  const CliRun bad = Chassis("performance " + kCar + " --json --set mass.total=-1 -o " + path);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_FALSE(std::ifstream(path).good()) << "a failed run must not leave an output file";
  const CliRun good = Chassis("performance " + kCar + " --json -o " + path);
  ASSERT_EQ(good.exit_code, 0) << good.err;
  EXPECT_TRUE(good.out.empty());
  const auto j = nlohmann::json::parse(ReadFile(path));
  EXPECT_TRUE(j.contains("top_speed_kmh"));
  // A later failure leaves the earlier file as it was.
  const std::string before = ReadFile(path);
  EXPECT_EQ(Chassis("performance " + kCar + " --json --set powertrain.drive=AWD -o " + path).exit_code, 2);
  EXPECT_EQ(ReadFile(path), before);
  std::remove(path.c_str());
}

// The page's structure; that its charts draw is checked in a real browser by tests/cli/html_browser_test.py.
TEST(Cli, HtmlReportIsSelfContainedWithChartsAndItsInput) {
  const std::string path = Scratch("report.html");
  const CliRun r = Chassis("performance " + kCar + " --html " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = ReadFile(path);
  EXPECT_NE(html.find("Chart.js v3"), std::string::npos) << "Chart.js is not inlined";
  EXPECT_EQ(html.find("<script src="), std::string::npos) << "the page loads a script from elsewhere";
  EXPECT_NE(html.find("<canvas id=\"chart-0\""), std::string::npos);
  EXPECT_NE(html.find("Top speed"), std::string::npos);
  EXPECT_NE(html.find("Calculation"), std::string::npos) << "every page carries its calculation note";
  EXPECT_NE(html.find("SHA-256"), std::string::npos) << "the page names its input file";
  std::remove(path.c_str());
}

}  // namespace
}  // namespace chassis::cli::testing
