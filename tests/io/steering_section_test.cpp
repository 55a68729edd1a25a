// The [steering] section of the vehicle file (src/io/steering_section.cpp): every key into SI, and bad input
// answered with file:line, the key, the value and what is allowed.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/io/vehicle_file.hpp"
#include "io_test_support.hpp"

namespace chassis::io {
namespace {

using test_support::Replace;

constexpr double kDeg = kPi / 180.0;

// A valid vehicle; the [steering] section starts on line 26. Line numbers matter for the error tests.
const std::string kCar = R"(name = "Steering test car"
[mass]
total = "1450 kg"
cg_height = "0.55 m"
cg_to_front_axle = "1.04 m"
[dimensions]
wheelbase = "2.60 m"
track_front = "1.53 m"
track_rear = "1.51 m"
[aero]
drag_coefficient = 0.31
frontal_area = "2.2 m^2"
[tyres]
size = "205/55 R16 91V"
rolling_resistance = 0.012
friction = 0.9
cornering_stiffness = "60 kN/rad"
[powertrain]
drive = "FWD"
torque_curve = { points = [[1000, 130], [6500, 160]] }
idle_speed = "800 rpm"
redline = "6500 rpm"
gear_ratios = [3.6, 2.1]
final_drive = 3.9
efficiency = 0.9
[steering]
type = "rack_and_pinion"
steering_wheel_diameter = "380 mm"
pinion_teeth = 7
pinion_module = "2.5 mm"
rack_travel = "150 mm"
efficiency_forward = 0.90
efficiency_reverse = 0.80
steering_arm_length = "130 mm"
steering_arm_angle = "10 deg"
kingpin_inclination = "12 deg"
castor = "4 deg"
kingpin_offset = "20 mm"
max_steer_inner = "40 deg"
assist = { type = "EPAS", gain = 8.0, max_assist_torque = "60 N m", motor_reduction = 16.5, speed_factors = [[0, 1.0], [100, 0.3]] }
)";

std::string Error(const std::string& text) { return test_support::VehicleFileError(text); }

TEST(SteeringSection, ReadsEveryKeyIntoSi) {
  const auto f = ParseVehicleFile(kCar, "car.toml");
  ASSERT_TRUE(f.steering.has_value());
  const auto& s = *f.steering;
  EXPECT_EQ(s.type, steering::GearType::kRackAndPinion);
  EXPECT_DOUBLE_EQ(s.steering_wheel_diameter, 0.38);
  EXPECT_EQ(*s.pinion_teeth, 7);
  EXPECT_DOUBLE_EQ(*s.pinion_module, 2.5e-3);
  EXPECT_DOUBLE_EQ(*s.rack_travel, 0.15);
  EXPECT_NEAR(s.steering_arm_angle, 10.0 * kDeg, 1e-15);
  EXPECT_NEAR(s.max_steer_inner, 40.0 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(s.kingpin_offset, 0.020);
  EXPECT_EQ(s.assist, steering::AssistType::kEpas);
  ASSERT_TRUE(s.epas.has_value());
  EXPECT_DOUBLE_EQ(s.epas->gain, 8.0);
  EXPECT_DOUBLE_EQ(s.epas->supply_voltage, 12.0);              // default
  EXPECT_NEAR(s.epas->speed_factor(100.0 / 3.6), 0.3, 1e-12);  // km/h by default
  EXPECT_DOUBLE_EQ(*f.vehicle.tyres.cornering_stiffness, 60000.0);
  EXPECT_FALSE(f.vehicle.tyres.cornering_stiffness_rear.has_value());
  // A file without [steering] has none.
  const auto plain = ParseVehicleFile(kCar.substr(0, kCar.find("[steering]")), "car.toml");
  EXPECT_FALSE(plain.steering.has_value());
}

TEST(SteeringSection, AlternativesAndSubTables) {
  std::string t =
      Replace(kCar, "pinion_teeth = 7\npinion_module = \"2.5 mm\"\n", "rack_gain = \"45 mm/rev\"\n");
  t += R"([steering.steer_by_wire]
ratio_points = [[0, 10], [120, 18]]
[steering.compliance]
kingpin_stiffness = "800 N m/deg"
bush_front_position = ["0.05 m", "-0.35 m"]
bush_front_stiffness = "8000 N/mm"
bush_rear_position = ["-0.30 m", "-0.40 m"]
bush_rear_stiffness = "2000 N/mm"
[steering.bump_steer]
track_rod_inner = ["0.38 m", "0.30 m"]
track_rod_outer = ["0.66 m", "0.29 m"]
arm_pivot = ["0.37 m", "0.285 m"]
)";
  const auto s = *ParseVehicleFile(t, "car.toml").steering;
  EXPECT_DOUBLE_EQ(*s.rack_gain, 0.045);
  EXPECT_NEAR(s.steer_by_wire->ratio(60.0 / 3.6), 14.0, 1e-12);
  EXPECT_NEAR(*s.compliance->kingpin_stiffness, 800.0 / kDeg, 1e-9);
  EXPECT_DOUBLE_EQ(s.compliance->bush_rear->stiffness, 2e6);
  EXPECT_DOUBLE_EQ(s.compliance->bush_front->y, -0.35);
  EXPECT_DOUBLE_EQ(s.bump_steer->pivot_z, 0.285);
  // A box with HPAS from a piston diameter.
  std::string box = Replace(kCar, "type = \"rack_and_pinion\"",
                            "type = \"box\"\nbox_ratio = 17.0\npitman_arm_length = \"140 mm\"");
  box = Replace(box, "pinion_teeth = 7\npinion_module = \"2.5 mm\"\nrack_travel = \"150 mm\"\n", "");
  box = Replace(
      box,
      "assist = { type = \"EPAS\", gain = 8.0, max_assist_torque = \"60 N m\", motor_reduction = 16.5, "
      "speed_factors = [[0, 1.0], [100, 0.3]] }",
      "assist = { type = \"HPAS\", piston_diameter = \"40 mm\", relief_pressure = \"90 bar\", full_torque = "
      "\"6 N m\" }");
  const auto b = *ParseVehicleFile(box, "car.toml").steering;
  EXPECT_EQ(b.type, steering::GearType::kBox);
  EXPECT_NEAR(b.hpas->piston_area, kPi * 0.02 * 0.02, 1e-15);
  EXPECT_DOUBLE_EQ(b.hpas->relief_pressure, 90e5);
}

// Bad input: the line, the key path, the value and what would be right.
TEST(SteeringSection, BadInputNamesLineKeyAndValue) {
  EXPECT_EQ(Error(Replace(kCar, "steering_arm_length = \"130 mm\"", "steering_arm_length = \"-130 mm\"")),
            "car.toml:34: steering.steering_arm_length = -130 mm is outside the allowed range (0, 500] mm");
  EXPECT_EQ(Error(Replace(kCar, "castor = \"4 deg\"", "castor = 4")),
            "car.toml:37: steering.castor = 4: has no unit; give a angle as a string with its unit (rad, "
            "deg), e.g. "
            "castor = \"4 rad\"");
  const std::string dead =
      Error(Replace(Replace(kCar, "max_steer_inner = \"40 deg\"", "max_steer_inner = \"64 deg\""),
                    "steering_arm_angle = \"10 deg\"", "steering_arm_angle = \"25 deg\""));
  EXPECT_NE(dead.find("car.toml:39: steering.max_steer_inner = 64 deg: "), std::string::npos) << dead;
  EXPECT_NE(dead.find("dead centre"), std::string::npos) << dead;
  const std::string unknown =
      Error(Replace(kCar, "castor = \"4 deg\"", "castor = \"4 deg\"\ncastr = \"4 deg\""));
  EXPECT_NE(unknown.find("unknown key 'steering.castr' (did you mean 'castor'?)"), std::string::npos)
      << unknown;
  EXPECT_NE(Error(Replace(kCar, "type = \"rack_and_pinion\"", "type = \"rack\""))
                .find("is not one of rack_and_pinion, box"),
            std::string::npos);
  const std::string gain =
      Error(Replace(kCar, "pinion_teeth = 7\npinion_module = \"2.5 mm\"\n", "rack_gain = \"45 mm\"\n"));
  EXPECT_NE(gain.find("steering.rack_gain = \"45 mm\": give the rack travel per pinion revolution"),
            std::string::npos)
      << gain;
  const std::string box_key =
      Error(Replace(kCar, "rack_travel = \"150 mm\"", "rack_travel = \"150 mm\"\nbox_ratio = 17"));
  EXPECT_NE(box_key.find("steering.box_ratio = 17: belongs to type = \"box\""), std::string::npos) << box_key;
  const std::string assist = Error(Replace(kCar, "type = \"EPAS\"", "type = \"EPS\""));
  EXPECT_NE(
      assist.find("steering.assist.type = \"EPS\": is not one of none, HPAS, EPAS (did you mean 'EPAS'?)"),
      std::string::npos)
      << assist;
  const std::string missing = Error(Replace(kCar, "kingpin_offset = \"20 mm\"\n", ""));
  EXPECT_NE(missing.find("[steering] has no key 'kingpin_offset'"), std::string::npos) << missing;
  const std::string cs =
      Error(Replace(kCar, "cornering_stiffness = \"60 kN/rad\"", "cornering_stiffness = \"-60 kN/rad\""));
  EXPECT_NE(cs.find("tyres.cornering_stiffness = -60 kN/rad is outside the allowed range"), std::string::npos)
      << cs;
  const std::string teeth = Error(Replace(kCar, "pinion_teeth = 7", "pinion_teeth = 7.5"));
  EXPECT_NE(teeth.find("steering.pinion_teeth = 7.5: must be a whole number"), std::string::npos) << teeth;
  const std::string bump =
      Error(kCar + "[steering.bump_steer]\ntrack_rod_inner = [\"0.38 m\", \"0.30 m\"]\n");
  EXPECT_NE(bump.find("steering.bump_steer.track_rod_outer"), std::string::npos) << bump;
  // Overrides are named as such.
  try {
    ParseVehicleFile(kCar, "car.toml", {"steering.kingpin_inclination=40 deg"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "--set steering.kingpin_inclination: steering.kingpin_inclination = 40 deg"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace chassis::io
