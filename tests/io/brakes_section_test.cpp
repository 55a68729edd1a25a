// The [brakes] section of the vehicle file: the fixed brake balance and the parking-brake axle.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "chassis/core/error.hpp"
#include "chassis/io/vehicle_file.hpp"
#include "io_test_support.hpp"

namespace chassis::io {
namespace {

using test_support::Replace;

using ::testing::HasSubstr;

// A valid vehicle; [brakes] is on line 21. Line numbers matter for the error tests.
const std::string kCar = R"(name = "Brakes test car"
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
rolling_radius = "0.30 m"
rolling_resistance = 0.012
friction = 0.9
[powertrain]
drive = "FWD"
torque_curve = { points = [[1000, 130], [6500, 160]] }
idle_speed = "800 rpm"
redline = "6500 rpm"
gear_ratios = [3.6, 2.1]
final_drive = 3.9
efficiency = 0.9
[brakes]
front_share = 0.7
parking_brake_axle = "front"
)";

std::string Error(const std::string& text) { return test_support::VehicleFileError(text); }

TEST(BrakesSection, ReadsTheBalanceAndTheParkingBrakeAxle) {
  const auto v = ParseVehicleFile(kCar, "car.toml").vehicle;
  ASSERT_TRUE(v.brakes.has_value());
  EXPECT_DOUBLE_EQ(*v.brakes->front_share, 0.7);
  EXPECT_EQ(v.brakes->parking_brake, mechanics::ParkingBrakeAxle::kFront);
  // "70%" is the same balance; without the section there is none and the parking brake is at the rear.
  EXPECT_DOUBLE_EQ(*ParseVehicleFile(Replace(kCar, "front_share = 0.7", "front_share = \"70%\""), "car.toml")
                        .vehicle.brakes->front_share,
                   0.7);
  const auto none = ParseVehicleFile(
      Replace(kCar, "[brakes]\nfront_share = 0.7\nparking_brake_axle = \"front\"\n", ""), "car.toml");
  EXPECT_FALSE(none.vehicle.brakes.has_value());
  const auto only_parking = ParseVehicleFile(Replace(kCar, "front_share = 0.7\n", ""), "car.toml");
  EXPECT_FALSE(only_parking.vehicle.brakes->front_share.has_value());
}

TEST(BrakesSection, BadValuesNameTheLineAndTheRange) {
  EXPECT_THAT(Error(Replace(kCar, "front_share = 0.7", "front_share = 1.2")),
              HasSubstr("car.toml:26: brakes.front_share = 1.2 is outside the allowed range (0, 1)"));
  EXPECT_THAT(Error(Replace(kCar, "front_share = 0.7", "front_share = 0")),
              HasSubstr("brakes.front_share = 0 is outside the allowed range (0, 1)"));
  EXPECT_THAT(Error(Replace(kCar, "front_share = 0.7", "front_share = \"0.7 kg\"")),
              HasSubstr("car.toml:26: brakes.front_share = \"0.7 kg\": is a dimensionless number"));
  EXPECT_THAT(Error(Replace(kCar, "parking_brake_axle = \"front\"", "parking_brake_axle = \"middle\"")),
              HasSubstr("car.toml:27: brakes.parking_brake_axle = \"middle\": is not one of rear, front"));
  EXPECT_THAT(Error(Replace(kCar, "parking_brake_axle = \"front\"", "parking_brake_axle = \"Front\"")),
              HasSubstr("(did you mean 'front'?)"));
  EXPECT_THAT(
      Error(Replace(kCar, "front_share = 0.7", "front_bias = 0.7")),
      HasSubstr(
          "car.toml:26: unknown key 'brakes.front_bias'; [brakes] accepts front_share, parking_brake_axle"));
}

}  // namespace
}  // namespace chassis::io
