// chassis silencer end to end: the example silencer, a simple expansion chamber against its closed form through the
// file reader and the CLI, and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace chassis::cli::testing {
namespace {

const std::string kExample = std::string(CHASSIS_SOURCE_DIR) + "/examples/nvh/silencer.toml";

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = Scratch(name);
  std::ofstream(path) << text;
  return path;
}

const char kChamber[] = R"(sound_speed = "343 m/s"
lowest = "100 Hz"
highest = "1 kHz"
points = 10
[[elements]]
type = "pipe"
length = "500 mm"
diameter = "50 mm"
[[elements]]
type = "pipe"
length = "300 mm"
diameter = "150 mm"
[[elements]]
type = "pipe"
length = "500 mm"
diameter = "50 mm"
)";

// The expansion chamber through the file: TL = 10 log10(1 + 1/4 (m - 1/m)^2 sin^2 kL), m = 9, at each of the ten
// log-spaced frequencies (the CLI prints 17 digits: 1e-9 dB).
TEST(SilencerCli, ExpansionChamberFileMatchesTheClosedForm) {
  const std::string path = Write("chamber.toml", kChamber);
  const CliRun r = Chassis("silencer " + path + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["loss"].size(), 10u);
  for (const auto& p : j["loss"]) {
    const double k = 2 * M_PI * p["frequency_Hz"].get<double>() / 343.0;
    const double s = std::sin(k * 0.3);
    EXPECT_NEAR(p["transmission_loss_dB"].get<double>(), 10 * std::log10(1 + 0.25 * std::pow(9 - 1 / 9.0, 2) * s * s),
                1e-9);
  }
  std::remove(path.c_str());
}

// The example: the resonator's 142 Hz and the extended outlet's 1.73 kHz show as TL peaks above 30 dB; the mean flow
// of 30 m/s at 520 m/s is Mach 0.058 in the pipes.
TEST(SilencerCli, ExampleSilencer) {
  const CliRun r = Chassis("silencer " + kExample + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["inlet_mach"].get<double>(), 30.0 / 520.0, 1e-12);
  double near142 = 0, near1733 = 0;
  for (const auto& p : j["loss"]) {
    const double f = p["frequency_Hz"].get<double>(), tl = p["transmission_loss_dB"].get<double>();
    if (std::abs(f - 142) < 10) near142 = std::max(near142, tl);
    if (std::abs(f - 1733) < 60) near1733 = std::max(near1733, tl);
  }
  EXPECT_GT(near142, 30.0);
  EXPECT_GT(near1733, 30.0);
  EXPECT_EQ(Chassis("silencer " + kExample + " --csv --curve loss").exit_code, 0);
}

TEST(SilencerCli, BadInputExitsTwo) {
  const std::string no_unit = Write("no_unit.toml", "[[elements]]\ntype = \"pipe\"\nlength = 0.5\ndiameter = \"50 mm\"\n");
  ExpectBadInput("silencer " + no_unit, "elements[0].length");
  const std::string bad_type = Write("bad_type.toml", "[[elements]]\ntype = \"muffler\"\nlength = \"1 m\"\n");
  ExpectBadInput("silencer " + bad_type, "elements[0].type");
  const std::string starts = Write("starts.toml", "[[elements]]\ntype = \"helmholtz\"\nneck_length = \"40 mm\"\n"
                                                  "neck_diameter = \"30 mm\"\nvolume = \"2 l\"\n");
  ExpectBadInput("silencer " + starts, "must begin with the inlet pipe");
  ExpectBadInput("silencer " + Scratch("missing.toml"), "missing.toml");
  const std::string fast = Write("fast.toml", std::string(kChamber) + "flow_speed = \"200 m/s\"\n");
  ExpectBadInput("silencer " + Write("fast2.toml", "flow_speed = \"200 m/s\"\n" + std::string(kChamber)),
                 "silencer.inlet_flow_speed");
  for (const std::string& p : {no_unit, bad_type, starts, fast}) std::remove(p.c_str());
}

}  // namespace
}  // namespace chassis::cli::testing
