#include "chassis/io/vehicle_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/mechanics/tractive_effort.hpp"
#include "io_test_support.hpp"

namespace chassis::io {
namespace {

using test_support::Replace;

// A complete, valid vehicle file. Line numbers matter: the bad-input cases below expect them.
const std::string kGood = R"(name = "Test hatchback"
[mass]
total = "1450 kg"
cg_height = "0.55 m"
cg_to_front_axle = "1.04 m"
rotating_mass_factor = 1.05
[dimensions]
wheelbase = "2.60 m"
track_front = "1.53 m"
track_rear = "1.51 m"
[aero]
drag_coefficient = 0.31
frontal_area = "2.2 m^2"
centre_of_pressure_height = "0.55 m"
[tyres]
size = "205/55 R16 91V"
rolling_resistance = 0.012
starting_resistance = 0.020
friction = 0.9
rolling_radius = "0.30 m"
[powertrain]
drive = "FWD"
torque_curve = { speed_unit = "rpm", torque_unit = "N m", points = [[1000, 130], [4000, 200], [6500, 160]] }
idle_speed = "800 rpm"
redline = "6500 rpm"
gear_ratios = [3.6, 2.1, 1.4, 1.05, 0.85]
final_drive = 3.9
efficiency = 0.90
shift_time = "0.3 s"
)";

TEST(VehicleFile, ReadsEveryKeyIntoSi) {
  const auto f = ParseVehicleFile(kGood, "car.toml");
  const auto& v = f.vehicle;
  EXPECT_EQ(v.name, "Test hatchback");
  EXPECT_DOUBLE_EQ(v.mass.total, 1450.0);
  EXPECT_DOUBLE_EQ(v.mass.cg_height, 0.55);
  EXPECT_DOUBLE_EQ(*v.mass.rotating_mass_factor, 1.05);
  EXPECT_DOUBLE_EQ(v.dimensions.wheelbase, 2.60);
  EXPECT_DOUBLE_EQ(v.aero.frontal_area, 2.2);
  EXPECT_DOUBLE_EQ(v.aero.air_density, 1.225);  // default
  EXPECT_DOUBLE_EQ(v.tyres.rolling_radius, 0.30);
  EXPECT_EQ(v.powertrain.drive, mechanics::DriveLayout::kFrontWheelDrive);
  EXPECT_NEAR(v.powertrain.redline, 6500.0 * 2.0 * kPi / 60.0, 1e-9);
  EXPECT_NEAR(v.powertrain.torque_curve(4000.0 * 2.0 * kPi / 60.0), 200.0, 1e-9);
  EXPECT_EQ(v.powertrain.gear_ratios.size(), 5u);
  EXPECT_DOUBLE_EQ(v.powertrain.shift_time, 0.3);
}

TEST(VehicleFile, RollingRadiusFromTyreSizeWhenNotGiven) {
  const auto f = ParseVehicleFile(Replace(kGood, "rolling_radius = \"0.30 m\"\n", ""), "car.toml");
  // 205/55 R16: unladen radius 0.3159 m; the documented estimate lies a few per cent below it.
  EXPECT_GT(f.vehicle.tyres.rolling_radius, 0.29);
  EXPECT_LT(f.vehicle.tyres.rolling_radius, 0.3159);
}

TEST(VehicleFile, OverridesReplaceAddAndAreNamedInErrors) {
  const auto f = ParseVehicleFile(kGood, "car.toml",
                                  {"mass.total=1500 kg", "aero.drag_coefficient=0.29", "powertrain.drive=RWD",
                                   "aero.air_density=\"1.2 kg/m^3\"", "powertrain.gear_ratios=[3.0, 1.5]"});
  EXPECT_DOUBLE_EQ(f.vehicle.mass.total, 1500.0);
  EXPECT_DOUBLE_EQ(f.vehicle.aero.drag_coefficient, 0.29);
  EXPECT_DOUBLE_EQ(f.vehicle.aero.air_density, 1.2);
  EXPECT_EQ(f.vehicle.powertrain.drive, mechanics::DriveLayout::kRearWheelDrive);
  EXPECT_EQ(f.vehicle.powertrain.gear_ratios.size(), 2u);
  try {
    ParseVehicleFile(kGood, "car.toml", {"mass.total=-5 kg"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--set mass.total: mass.total = -5 kg is outside the allowed range (0, 60000] kg");
  }
  EXPECT_THROW(ParseVehicleFile(kGood, "car.toml", {"mass.totl=1500 kg"}), InputError);
  EXPECT_THROW(ParseVehicleFile(kGood, "car.toml", {"no equals sign"}), InputError);
  EXPECT_THROW(ParseVehicleFile(kGood, "car.toml", {"name.sub=1"}), InputError);
}

struct BadCase {
  const char* label;
  std::string text;
  std::vector<std::string> expected;  // substrings of the message
};

std::vector<BadCase> BadCases() {
  const std::string g = kGood;
  return {
      {"bare number for mass", Replace(g, "\"1450 kg\"", "1450"),
       {"car.toml:3: mass.total = 1450: has no unit", "kg"}},
      {"wrong unit for mass", Replace(g, "\"1450 kg\"", "\"1450 m\""),
       {"car.toml:3: mass.total = \"1450 m\"", "unit of length", "kg, g, t"}},
      {"negative mass", Replace(g, "\"1450 kg\"", "\"-1450 kg\""),
       {"car.toml:3: mass.total = -1450 kg is outside the allowed range (0, 60000] kg"}},
      {"zero mass", Replace(g, "\"1450 kg\"", "\"0 kg\""), {"car.toml:3:", "mass.total"}},
      {"unknown unit", Replace(g, "\"1450 kg\"", "\"1450 kgs\""), {"car.toml:3:", "not known", "did you mean"}},
      {"not a number", Replace(g, "\"1450 kg\"", "\"heavy\""), {"car.toml:3:", "does not start with a number"}},
      {"cg height above limit", Replace(g, "\"0.55 m\"\ncg_to", "\"5.5 m\"\ncg_to"),
       {"car.toml:4: mass.cg_height = 5.5 m is outside the allowed range [0.05, 3] m"}},
      {"cg height zero", Replace(g, "\"0.55 m\"\ncg_to", "\"0 m\"\ncg_to"), {"car.toml:4:", "mass.cg_height"}},
      {"cg behind rear axle", Replace(g, "\"1.04 m\"", "\"2.7 m\""),
       {"car.toml:5: mass.cg_to_front_axle = 2.7 m is outside the allowed range [0.13, 2.47] m"}},
      {"cg ahead of front axle", Replace(g, "\"1.04 m\"", "\"-0.1 m\""), {"car.toml:5:", "cg_to_front_axle"}},
      {"missing key", Replace(g, "total = \"1450 kg\"\n", ""), {"car.toml:2: [mass] has no key 'total'", "kg"}},
      {"missing section", Replace(g, "[dimensions]\nwheelbase = \"2.60 m\"\ntrack_front = \"1.53 m\"\ntrack_rear = \"1.51 m\"\n", ""),
       {"car.toml", "[dimensions] is missing"}},
      {"unknown key with suggestion", Replace(g, "cg_height", "cg_heigth"),
       {"[mass] has no key 'cg_height'"}},
      {"unknown extra key", Replace(g, "[aero]\n", "[aero]\ndrag_coeficient = 0.3\n"),
       {"car.toml:12: unknown key 'aero.drag_coeficient'", "did you mean 'drag_coefficient'?"}},
      {"unknown section", g + "[wings]\nangle = \"5 deg\"\n", {"unknown key 'wings'"}},
      {"unknown top-level key", Replace(g, "name =", "nmae ="), {"car.toml:1: unknown key 'nmae'", "did you mean 'name'?"}},
      {"rotating mass factor below 1", Replace(g, "rotating_mass_factor = 1.05", "rotating_mass_factor = 0.9"),
       {"car.toml:6: mass.rotating_mass_factor = 0.9 is outside the allowed range [1, 3]"}},
      {"efficiency above 1", Replace(g, "efficiency = 0.90", "efficiency = 1.2"),
       {"car.toml:28: powertrain.efficiency = 1.2 is outside the allowed range (0, 1]"}},
      {"efficiency zero", Replace(g, "efficiency = 0.90", "efficiency = 0"), {"car.toml:28:", "efficiency"}},
      {"gear ratios not decreasing", Replace(g, "[3.6, 2.1, 1.4, 1.05, 0.85]", "[3.6, 2.1, 2.4, 1.05, 0.85]"),
       {"car.toml:26:", "gear_ratios[3] = 2.4 is not below the gear before it"}},
      {"negative gear ratio", Replace(g, "[3.6, 2.1, 1.4, 1.05, 0.85]", "[3.6, -2.1]"),
       {"car.toml:26:", "gear_ratios[2] = -2.1"}},
      {"no gears", Replace(g, "[3.6, 2.1, 1.4, 1.05, 0.85]", "[]"), {"car.toml:26:", "has 0 gears"}},
      {"gear ratio as string", Replace(g, "[3.6, 2.1, 1.4, 1.05, 0.85]", "[3.6, \"2.1\"]"),
       {"car.toml:26:", "element 2", "not a number"}},
      {"torque curve speeds not increasing", Replace(g, "[4000, 200]", "[900, 200]"),
       {"car.toml:23:", "point 2 [900, 200]", "increase strictly"}},
      {"negative torque", Replace(g, "[4000, 200]", "[4000, -200]"), {"car.toml:23:", "torque must be >= 0"}},
      {"torque curve point not a pair", Replace(g, "[4000, 200]", "[4000]"), {"car.toml:23:", "point 2 is not a pair"}},
      {"torque curve short of redline", Replace(g, "[6500, 160]", "[6000, 160]"),
       {"car.toml:23:", "ends at 6000 rpm, below the redline of 6500 rpm"}},
      {"torque unit wrong", Replace(g, "torque_unit = \"N m\"", "torque_unit = \"kg\""),
       {"torque_unit", "unit of mass"}},
      {"drive layout unknown", Replace(g, "\"FWD\"", "\"AWD\""),
       {"car.toml:22: powertrain.drive = \"AWD\": is not one of FWD, RWD, 4WD"}},
      {"front torque share on FWD", Replace(g, "drive = \"FWD\"", "drive = \"FWD\"\nfront_torque_share = 0.4"),
       {"powertrain.front_torque_share", "applies only to drive = \"4WD\""}},
      {"torque share above one", Replace(g, "drive = \"FWD\"", "drive = \"4WD\"\nfront_torque_share = 1.4"),
       {"powertrain.front_torque_share = 1.4 is outside the allowed range [0, 1]"}},
      {"idle above redline", Replace(g, "\"800 rpm\"", "\"7000 rpm\""), {"car.toml:24:", "powertrain.idle_speed"}},
      {"friction zero", Replace(g, "friction = 0.9", "friction = 0"), {"car.toml:19: tyres.friction = 0"}},
      {"starting below rolling", Replace(g, "starting_resistance = 0.020", "starting_resistance = 0.005"),
       {"car.toml:18:", "starting_resistance", "below tyres.rolling_resistance"}},
      {"malformed tyre size", Replace(g, "\"205/55 R16 91V\"", "\"205/55 Q16 91V\""), {"car.toml:16: tyres.size"}},
      {"no tyre size and no radius", Replace(Replace(g, "size = \"205/55 R16 91V\"\n", ""), "rolling_radius = \"0.30 m\"\n", ""),
       {"tyres.rolling_radius", "is needed when no tyre size is given"}},
      {"drag coefficient with a unit", Replace(g, "drag_coefficient = 0.31", "drag_coefficient = \"0.31 m\""),
       {"car.toml:12: aero.drag_coefficient", "dimensionless"}},
      {"frontal area in wrong unit", Replace(g, "\"2.2 m^2\"", "\"2.2 m\""), {"car.toml:13:", "unit of length", "m^2"}},
      {"wheelbase implausible", Replace(g, "\"2.60 m\"", "\"26 m\""), {"car.toml:8: dimensions.wheelbase = 26 m"}},
      {"track negative", Replace(g, "\"1.53 m\"", "\"-1.53 m\""), {"car.toml:9: dimensions.track_front"}},
      {"shift time negative", Replace(g, "\"0.3 s\"", "\"-0.3 s\""), {"car.toml:29: powertrain.shift_time"}},
      {"section is a value", Replace(Replace(g, "[aero]\n", "[aero2]\n"), "name = \"Test hatchback\"\n", "name = \"Test hatchback\"\naero = 5\n"),
       {"car.toml:2: aero = 5: must be a table"}},
      {"invalid TOML", Replace(g, "total = \"1450 kg\"", "total = \"1450 kg"), {"car.toml:3:", "not valid TOML"}},
      {"duplicate key", Replace(g, "total = \"1450 kg\"", "total = \"1450 kg\"\ntotal = \"1500 kg\""),
       {"car.toml:4:", "not valid TOML"}},
      {"both torque curve and motor", Replace(g, "idle_speed = \"800 rpm\"", "motor = { max_torque = \"300 N m\", max_power = \"100 kW\" }\nidle_speed = \"800 rpm\""),
       {"powertrain.motor", "not both"}},
      {"no torque curve", Replace(g, "torque_curve = { speed_unit = \"rpm\", torque_unit = \"N m\", points = [[1000, 130], [4000, 200], [6500, 160]] }\n", ""),
       {"powertrain.torque_curve", "is missing"}},
      {"redline without unit", Replace(g, "redline = \"6500 rpm\"", "redline = 6500"),
       {"car.toml:25: powertrain.redline = 6500: has no unit", "rpm"}},
      {"air density negative", Replace(g, "[tyres]", "air_density = \"-1.2 kg/m^3\"\n[tyres]"),
       {"aero.air_density = -1.2 kg/m^3 is outside"}},
  };
}

TEST(VehicleFile, EveryBadInputGetsOneClearMessage) {
  const auto cases = BadCases();
  ASSERT_GE(cases.size(), 30u);
  for (const auto& c : cases) {
    try {
      ParseVehicleFile(c.text, "car.toml");
      ADD_FAILURE() << c.label << ": no error";
    } catch (const InputError& e) {
      const std::string m = e.what();
      for (const auto& want : c.expected) EXPECT_NE(m.find(want), std::string::npos) << c.label << ": " << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << c.label << ": one line expected: " << m;
    }
  }
}

TEST(VehicleFile, MissingFileIsAnInputError) {
  try {
    LoadVehicleFile("/nonexistent/car.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/car.toml: cannot open"), std::string::npos);
  }
}

TEST(VehicleFile, ElectricMotorInsteadOfTorqueCurve) {
  std::string t = Replace(kGood, "torque_curve = { speed_unit = \"rpm\", torque_unit = \"N m\", points = [[1000, 130], [4000, 200], [6500, 160]] }\n",
                          "motor = { max_torque = \"310 N m\", max_power = \"150 kW\" }\n");
  t = Replace(t, "idle_speed = \"800 rpm\"\n", "");
  const auto v = ParseVehicleFile(t, "ev.toml").vehicle;
  EXPECT_TRUE(v.powertrain.torque_curve.is_motor);
  EXPECT_DOUBLE_EQ(v.powertrain.idle_speed, 0.0);
  EXPECT_NEAR(v.powertrain.torque_curve(1000.0), 150.0, 1e-9);  // constant power above 150e3/310 rad/s
}

// A measured dyno or motor table often starts at 0 rpm (issue 12). For an engine the points below idle never act;
// a motor given as a table, with idle and launch speed 0, drives from standstill with its stall torque.
TEST(VehicleFile, TorqueCurveMayStartAtZeroRpm) {
  const std::string curve =
      "torque_curve = { speed_unit = \"rpm\", torque_unit = \"N m\", points = [[1000, 130], [4000, 200], [6500, 160]] }\n";
  const auto engine = ParseVehicleFile(
      Replace(kGood, curve, "torque_curve = { points = [[0, 40], [1000, 130], [4000, 200], [6500, 160]] }\n"),
      "car.toml").vehicle;
  // Linear between the given points: at 500 rpm halfway between 40 and 130 N m.
  EXPECT_NEAR(engine.powertrain.torque_curve(500.0 * 2.0 * kPi / 60.0), 85.0, 1e-9);

  std::string motor = Replace(kGood, curve, "torque_curve = { points = [[0, 280], [4000, 280], [12000, 90]] }\n");
  motor = Replace(motor, "idle_speed = \"800 rpm\"\n", "idle_speed = \"0 rpm\"\nlaunch_speed = \"0 rpm\"\n");
  motor = Replace(motor, "redline = \"6500 rpm\"\n", "redline = \"12000 rpm\"\n");
  const auto v = ParseVehicleFile(motor, "ev.toml").vehicle;
  // Book Eq. 1.1 at standstill in first gear: F = T_stall n_g n_d eta / r = 280 * 3.6 * 3.9 * 0.9 / 0.30.
  EXPECT_NEAR(mechanics::FullLoadTractiveEffort(v, 0, 0.0), 280.0 * 3.6 * 3.9 * 0.9 / 0.30, 1e-9);
  EXPECT_FALSE(mechanics::ClutchSlipping(v, 0, 0.0));

  try {
    ParseVehicleFile(Replace(kGood, curve, "torque_curve = { points = [[-100, 40], [6500, 160]] }\n"), "car.toml");
    FAIL() << "a negative speed was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("car.toml:23: powertrain.torque_curve.points"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the speed must be >= 0 rpm"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chassis::io
