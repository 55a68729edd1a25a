#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"

namespace chassis::cli::testing {
namespace {

// Bad vehicle values given through --set and bad options: every one must exit 2 with a single "chassis: ..."
// line on stderr that names the key or option, and print nothing on stdout.
struct Case {
  std::string args;
  std::string must_name;
};

TEST(CliBadInput, EveryBadValueOrOptionExitsTwoWithOneLine) {
  const std::string car = Data("hatchback.toml");
  const std::vector<Case> cases = {
      {"--set mass.total=1450", "mass.total"},
      {"--set mass.total=\"1450 m\"", "mass.total"},
      {"--set mass.total=\"-10 kg\"", "mass.total"},
      {"--set mass.cg_height=\"0 m\"", "mass.cg_height"},
      {"--set mass.cg_height=\"3 m\"", "mass.cg_height"},
      {"--set mass.cg_to_front_axle=\"2.6 m\"", "mass.cg_to_front_axle"},
      {"--set mass.rotating_mass_factor=5", "mass.rotating_mass_factor"},
      {"--set mass.cg_heigth=\"0.5 m\"", "cg_heigth"},
      {"--set dimensions.wheelbase=\"0.1 m\"", "dimensions.wheelbase"},
      {"--set dimensions.track_rear=\"9 m\"", "dimensions.track_rear"},
      {"--set aero.drag_coefficient=3", "aero.drag_coefficient"},
      {"--set aero.frontal_area=\"-2 m^2\"", "aero.frontal_area"},
      {"--set aero.frontal_area=\"2 m\"", "aero.frontal_area"},
      {"--set aero.air_density=\"5 kg/m^3\"", "aero.air_density"},
      {"--set tyres.friction=-0.5", "tyres.friction"},
      {"--set tyres.rolling_resistance=0.5", "tyres.rolling_resistance"},
      {"--set tyres.size=\"205/55 X16\"", "tyres.size"},
      {"--set tyres.rolling_radius=\"3 m\"", "tyres.rolling_radius"},
      {"--set powertrain.drive=AWD", "powertrain.drive"},
      {"--set powertrain.efficiency=0", "powertrain.efficiency"},
      {"--set powertrain.final_drive=-3.9", "powertrain.final_drive"},
      {"--set powertrain.gear_ratios=[1.0,2.0]", "gear_ratios"},
      {"--set powertrain.gear_ratios=[]", "gear_ratios"},
      {"--set powertrain.redline=\"7000 rpm\"", "torque_curve"},
      {"--set powertrain.idle_speed=\"9000 rpm\"", "powertrain.idle_speed"},
      {"--set powertrain.shift_time=\"10 s\"", "powertrain.shift_time"},
      {"--set powertrain.front_torque_share=0.5", "front_torque_share"},
      {"--set powertrain.torque_curve.points=[[1000,100]]", "points"},
      {"--set powertrain.torque_curve.speed_unit=kg", "speed_unit"},
      {"--set nonsense", "--set nonsense"},
      {"--grade 10", "--grade"},
      {"--grade \"1 in 0\"", "--grade"},
      {"--grade 100deg", "--grade"},
      {"--wind 10", "--wind"},
      {"--wind \"500 km/h\"", "wind"},
      {"--corner-steer \"80 deg\"", "cornering steer angle"},
      {"--coast-from \"0 km/h\"", "coast-down speed"},
      {"--csv --curve nothing", "--curve nothing"},
      {"--curve trace", "--curve"},
      {"--json --csv", "--json"},
  };
  ASSERT_GE(cases.size(), 30u);
  for (const auto& c : cases) {
    const CliRun r = Chassis("performance " + car + " " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
    EXPECT_EQ(r.err.rfind("chassis: ", 0), 0u) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.must_name), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(r.err.find("nan"), std::string::npos) << c.args << ": " << r.err;
  }
}

// A misspelt command is named, with the nearest command, instead of the parser's "A subcommand is required".
TEST(CliBadInput, MisspeltCommandSuggestsTheNearestOne) {
  ExpectBadInput("perfomance " + Data("hatchback.toml"), "unknown command 'perfomance' (did you mean 'performance'?)");
  ExpectBadInput("steerign " + Data("hatchback.toml"), "did you mean 'steering'?");
  ExpectBadInput("xyzzy", "the commands are ");
}

// -o onto a folder says so (it said "cannot replace the output file: Success"), and writes nothing there.
TEST(CliBadInput, OutputOntoAFolderIsRefused) {
  const std::string dir = Scratch("output_folder");
  std::filesystem::create_directories(dir);
  ExpectBadInput("performance " + Data("hatchback.toml") + " -o " + dir, "is a folder");
  ExpectBadInput("performance " + Data("hatchback.toml") + " --html " + dir, "give the name of the output file");
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  // A folder given as the vehicle file is named as one (every TOML input reads through the same loader).
  ExpectBadInput("performance " + dir, "is a folder; give the vehicle file");
  std::filesystem::remove(dir);
}

}  // namespace
}  // namespace chassis::cli::testing
