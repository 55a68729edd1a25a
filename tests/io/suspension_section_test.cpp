// The [suspension.front] / [suspension.rear] sections of a vehicle file: good input into SI, bad input
// answered with file:line, key, value and what is allowed.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/io/vehicle_file.hpp"
#include "io_test_support.hpp"

namespace chassis::io {
namespace {

using test_support::Replace;

// A vehicle with a double wishbone front and a lumped rear. Line numbers matter: the cases below expect them.
const std::string kBase = R"(name = "Test car"
[mass]
total = "1400 kg"
cg_height = "0.55 m"
cg_to_front_axle = "1.04 m"
[dimensions]
wheelbase = "2.60 m"
track_front = "1.52 m"
track_rear = "1.50 m"
[aero]
drag_coefficient = 0.31
frontal_area = "2.2 m^2"
centre_of_pressure_height = "0.55 m"
[tyres]
size = "205/55 R16 91V"
rolling_resistance = 0.012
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
[suspension.front]
type = "double_wishbone"
lower_wishbone_front = ["0.20 m", "0.35 m", "0.12 m"]
lower_wishbone_rear = ["-0.20 m", "0.35 m", "0.13 m"]
lower_ball_joint = ["0.00 m", "0.70 m", "0.13 m"]
upper_wishbone_front = ["0.12 m", "0.42 m", "0.45 m"]
upper_wishbone_rear = ["-0.12 m", "0.42 m", "0.44 m"]
upper_ball_joint = ["-0.01 m", "0.66 m", "0.47 m"]
tie_rod_inner = ["-0.15 m", "0.36 m", "0.18 m"]
tie_rod_outer = ["-0.14 m", "0.70 m", "0.17 m"]
wheel_centre = ["0.00 m", "0.76 m", "0.30 m"]
spring_lower = ["0 mm", "580 mm", "140 mm"]
spring_upper = ["0 mm", "530 mm", "600 mm"]
static_camber = "-1 deg"
static_toe = "0.1 deg"
spring_rate = "30 N/mm"
bump_stop_gap = "50 mm"
bump_stop_rate = "300 N/mm"
unsprung_mass = "40 kg"
tyre_rate = "220 N/mm"
anti_roll_bar = { diameter = "22 mm", shear_modulus = "79.3 GPa", arm_length = "200 mm", active_length = "900 mm", motion_ratio = 0.6 }
[suspension.rear]
type = "lumped"
roll_centre_height = "100 mm"
roll_stiffness = "400 N m/deg"
wheel_rate = "22 N/mm"
unsprung_mass = "35 kg"
unsprung_cg_height = "0.30 m"
)";

TEST(SuspensionSection, ReadsBothAxlesIntoSi) {
  const VehicleFile f = ParseVehicleFile(kBase, "car.toml");
  ASSERT_TRUE(f.suspension.has_value());
  const auto& front = f.suspension->front;
  EXPECT_EQ(front.type, suspension::LinkageType::kDoubleWishbone);
  EXPECT_DOUBLE_EQ(front.hardpoints.at("lower_ball_joint").y, 0.70);
  EXPECT_DOUBLE_EQ(front.hardpoints.at("spring_lower").y, 0.58);         // mm converted
  EXPECT_EQ(front.spring_mount, suspension::MountBody::kLowerWishbone);  // the double wishbone's default
  EXPECT_NEAR(front.static_camber, -kPi / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(*front.spring_rate, 30e3);
  EXPECT_DOUBLE_EQ(*front.bump_stop_rate, 300e3);
  EXPECT_DOUBLE_EQ(front.anti_roll_bar->diameter, 0.022);
  EXPECT_DOUBLE_EQ(*front.anti_roll_bar->motion_ratio, 0.6);
  EXPECT_DOUBLE_EQ(front.bump_travel, 0.08);  // default
  EXPECT_FALSE(front.inboard_brakes);
  const auto& rear = f.suspension->rear;
  EXPECT_EQ(rear.type, suspension::LinkageType::kLumped);
  EXPECT_NEAR(*rear.roll_stiffness, 400.0 * 180.0 / kPi, 1e-9);
  EXPECT_DOUBLE_EQ(*rear.unsprung_cg_height, 0.30);
  EXPECT_TRUE(rear.hardpoints.empty());
}

TEST(SuspensionSection, ReadsADamper) {
  const std::string bilinear =
      Replace(kBase, "tyre_rate = \"220 N/mm\"\n",
              "tyre_rate = \"220 N/mm\"\ndamper = { type = \"bilinear\", bump = \"1.2 kN s/m\", "
              "rebound = \"3500 N s/m\", bump_high = \"500 N s/m\", rebound_high = "
              "\"1400 N s/m\", knee_velocity = \"0.13 m/s\" }\n");
  const VehicleFile f = ParseVehicleFile(bilinear, "car.toml");
  ASSERT_TRUE(f.suspension->front.damper.has_value());
  EXPECT_EQ(f.suspension->front.damper->type, suspension::DamperType::kBilinear);
  EXPECT_DOUBLE_EQ(f.suspension->front.damper->bump_coefficient, 1200.0);
  EXPECT_DOUBLE_EQ(f.suspension->front.damper->knee_velocity, 0.13);
  const std::string table =
      Replace(kBase, "tyre_rate = \"220 N/mm\"\n",
              "tyre_rate = \"220 N/mm\"\ndamper = { type = \"table\", points = [[-1.0, -3000], "
              "[0, 0], [1.0, 1200]] }\n");
  EXPECT_NEAR(suspension::DamperForce(*ParseVehicleFile(table, "car.toml").suspension->front.damper, 0.5),
              600.0, 1e-9);
  try {
    ParseVehicleFile(Replace(table, "[1.0, 1200]", "[1.0, -1200]"), "car.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a damper resists the motion"), std::string::npos) << e.what();
  }
  try {
    ParseVehicleFile(Replace(bilinear, "\"1.2 kN s/m\"", "\"-1.2 kN s/m\""), "car.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("damper bump coefficient = -1200 N s/m is outside"),
              std::string::npos)
        << e.what();
  }
}

TEST(SuspensionSection, AbsentSectionIsNoSuspension) {
  const std::string without = kBase.substr(0, kBase.find("[suspension.front]"));
  EXPECT_FALSE(ParseVehicleFile(without, "car.toml").suspension.has_value());
}

struct BadCase {
  const char* label;
  std::string text;
  std::vector<std::string> expected;  // substrings of the message
};

std::vector<BadCase> BadCases() {
  const std::string g = kBase;
  return {
      {"unknown type",
       Replace(g, "\"double_wishbone\"", "\"double_wishbon\""),
       {"car.toml:29:", "suspension.front.type", "double_wishbone"}},
      {"missing hardpoint",
       Replace(g, "upper_ball_joint = [\"-0.01 m\", \"0.66 m\", \"0.47 m\"]\n", ""),
       {"car.toml:", "suspension.front.upper_ball_joint", "is missing",
        "outer ball joint of the upper wishbone"}},
      {"point with two coordinates",
       Replace(g, "[\"-0.01 m\", \"0.66 m\", \"0.47 m\"]", "[\"-0.01 m\", \"0.66 m\"]"),
       {"car.toml:35:", "upper_ball_joint", "has 2 elements; give 3"}},
      {"point without units",
       Replace(g, "[\"-0.01 m\", \"0.66 m\", \"0.47 m\"]", "[-0.01, 0.66, 0.47]"),
       {"car.toml:35:", "upper_ball_joint", "needs a unit"}},
      {"point in the wrong unit",
       Replace(g, "[\"-0.01 m\", \"0.66 m\", \"0.47 m\"]", "[\"-0.01 m\", \"0.66 kg\", \"0.47 m\"]"),
       {"car.toml:35:", "upper_ball_joint", "element 2"}},
      {"millimetres given as metres",
       Replace(g, "[\"-0.01 m\", \"0.66 m\", \"0.47 m\"]", "[\"-10 m\", \"660 m\", \"470 m\"]"),
       {"car.toml:35:", "suspension.front.upper_ball_joint", "is outside the vehicle",
        "did you give mm as m?"}},
      {"coincident joints",
       Replace(g, "tie_rod_outer = [\"-0.14 m\", \"0.70 m\", \"0.17 m\"]",
               "tie_rod_outer = [\"-0.15 m\", \"0.36 m\", \"0.18 m\"]"),
       {"car.toml:37:", "tie_rod_inner and suspension.front.tie_rod_outer are 0 mm apart", "at least 5 mm"}},
      {"track disagrees",
       Replace(g, "[\"0.00 m\", \"0.76 m\", \"0.30 m\"]", "[\"0.00 m\", \"0.60 m\", \"0.30 m\"]"),
       {"car.toml:38:", "wheel_centre is 600 mm from the centreline", "track_front is 1520 mm"}},
      {"right-hand corner given",
       Replace(g, "[\"0.00 m\", \"0.76 m\", \"0.30 m\"]", "[\"0.00 m\", \"-0.76 m\", \"0.30 m\"]"),
       {"car.toml:38:", "the hardpoints are the LEFT corner, y > 0"}},
      {"unknown key",
       Replace(g, "static_toe =", "static_tow ="),
       {"car.toml:", "unknown key 'suspension.front.static_tow'", "did you mean 'static_toe'?"}},
      {"spring rate without unit", Replace(g, "\"30 N/mm\"", "30"), {"car.toml:43:", "spring_rate"}},
      {"negative spring rate",
       Replace(g, "\"30 N/mm\"", "\"-30 N/mm\""),
       {"car.toml:43:", "suspension.front.spring_rate = -30 N/mm is outside the allowed range"}},
      {"bump stop gap without rate",
       Replace(g, "bump_stop_rate = \"300 N/mm\"\n", ""),
       {"bump_stop_gap and bump_stop_rate go together"}},
      {"half a spring",
       Replace(g, "spring_upper = [\"0 mm\", \"530 mm\", \"600 mm\"]\n", ""),
       {"spring_lower and spring_upper go together"}},
      {"bar without motion ratio or link",
       Replace(g, ", motion_ratio = 0.6", ""),
       {"suspension.front.anti_roll_bar.motion_ratio is missing", "anti_roll_bar_link"}},
      {"bar bore too big",
       Replace(g, "diameter = \"22 mm\",", "diameter = \"22 mm\", inner_diameter = \"25 mm\","),
       {"car.toml:48:", "anti_roll_bar.inner_diameter = 25 mm is outside the allowed range [0, 22) mm"}},
      {"unknown bar key", Replace(g, "arm_length", "arm_lenght"), {"car.toml:48:", "arm_length"}},
      {"mount that the linkage lacks",
       Replace(g, "static_camber",
               "spring_mount = \"upper_wishbone\"\ndamper_mount = \"strut\"\nstatic_camber"),
       {"car.toml:", "suspension.front.damper_mount", "strut"}},
      {"lumped without roll stiffness",
       Replace(g, "roll_stiffness = \"400 N m/deg\"\n", ""),
       {"suspension.rear.roll_stiffness is missing: a lumped axle needs it"}},
      {"lumped with a hardpoint",
       Replace(g, "type = \"lumped\"\n",
               "type = \"lumped\"\nwheel_centre = [\"0 m\", \"0.75 m\", \"0.3 m\"]\n"),
       {"unknown key 'suspension.rear.wheel_centre'"}},
      {"missing rear", g.substr(0, g.find("[suspension.rear]")), {"[suspension.rear] is missing"}},
      {"unsprung heavier than the car",
       Replace(g, "unsprung_mass = \"35 kg\"", "unsprung_mass = \"400 kg\""),
       {"suspension: the four unsprung masses (880 kg) must be less than half of mass.total (1400 kg)"}},
      {"unknown suspension table",
       g + "[suspension.middle]\ntype = \"lumped\"\n",
       {"unknown key 'suspension.middle'"}},
      {"hostile type value",
       Replace(g, "\"double_wishbone\"", "42"),
       {"car.toml:29:", "suspension.front.type"}},
      {"NaN hardpoint",
       Replace(g, "[\"-0.01 m\", \"0.66 m\", \"0.47 m\"]", "[\"nan m\", \"0.66 m\", \"0.47 m\"]"),
       {"car.toml:35:", "upper_ball_joint"}},
  };
}

TEST(SuspensionSection, BadInputNamesLineKeyAndRange) {
  for (const auto& c : BadCases()) {
    try {
      ParseVehicleFile(c.text, "car.toml");
      ADD_FAILURE() << c.label << ": no error";
    } catch (const InputError& e) {
      const std::string m = e.what();
      for (const auto& s : c.expected)
        EXPECT_NE(m.find(s), std::string::npos) << c.label << ": '" << s << "' not in: " << m;
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.label << ": not an InputError: " << e.what();
    }
  }
}

TEST(SuspensionSection, OverridesReachTheSuspension) {
  const VehicleFile f = ParseVehicleFile(kBase, "car.toml", {"suspension.front.spring_rate=\"35 N/mm\""});
  EXPECT_DOUBLE_EQ(*f.suspension->front.spring_rate, 35e3);
  try {
    ParseVehicleFile(kBase, "car.toml", {"suspension.front.spring_rate=\"-1 N/mm\""});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set suspension.front.spring_rate"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace chassis::io
