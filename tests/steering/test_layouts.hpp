#pragma once
// Vehicles and steering systems built in code for the steering tests, so each test states the numbers it
// uses.

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/mechanics/vehicle.hpp"
#include "chassis/steering/steering_layout.hpp"

namespace chassis::steering::testing {

inline constexpr double kDeg = kPi / 180.0;

/// The foundation issue's mid-size hatchback (1450 kg, L = 2.60 m, a = 1.04 m, track 1.53 m).
inline mechanics::Vehicle Hatchback() {
  mechanics::Vehicle v;
  v.name = "test hatchback";
  v.mass.total = 1450.0;
  v.mass.cg_height = 0.55;
  v.mass.cg_to_front_axle = 1.04;
  v.dimensions.wheelbase = 2.60;
  v.dimensions.track_front = 1.53;
  v.dimensions.track_rear = 1.51;
  v.aero.drag_coefficient = 0.31;
  v.aero.frontal_area = 2.2;
  v.tyres.size = "205/55 R16 91V";
  v.tyres.rolling_resistance = 0.012;
  v.tyres.starting_resistance = 0.012;
  v.tyres.friction = 0.9;
  v.tyres.rolling_radius = 0.30;
  v.tyres.cornering_stiffness = 60000.0;
  v.tyres.cornering_stiffness_rear = 65000.0;
  const double rpm = 2.0 * kPi / 60.0;
  v.powertrain.torque_curve.table = LinearTable({1000 * rpm, 6500 * rpm}, {150.0, 150.0});
  v.powertrain.idle_speed = 800 * rpm;
  v.powertrain.redline = 6500 * rpm;
  v.powertrain.gear_ratios = {3.6, 2.1, 1.4, 1.05, 0.85};
  v.powertrain.final_drive = 3.9;
  v.powertrain.efficiency = 0.9;
  v.powertrain.front_torque_share = 1.0;
  return v;
}

/// A rack-and-pinion steering for the hatchback.
inline SteeringParameters RackSteering() {
  SteeringParameters s;
  s.type = GearType::kRackAndPinion;
  s.steering_wheel_diameter = 0.38;
  s.pinion_teeth = 7;
  s.pinion_module = 2.5e-3;
  s.rack_length = 0.76;
  s.steering_arm_length = 0.13;
  s.steering_arm_angle = 10.0 * kDeg;
  s.kingpin_inclination = 12.0 * kDeg;
  s.castor = 4.0 * kDeg;
  s.kingpin_offset = 0.020;
  s.max_steer_inner = 40.0 * kDeg;
  return s;
}

/// The van of the book's example E2.1 (section 2.7): 2400 kg on the front axle (m b / L = 3600 x 2 / 3),
/// kingpin inclination 12 deg, kingpin offset 25 mm, contact patch 250 mm, steering wheel 400 mm; a box with
/// a Pitman arm and a one-piece track rod.
inline mechanics::Vehicle BookVan() {
  mechanics::Vehicle v = Hatchback();
  v.name = "book van";
  v.mass.total = 3600.0;
  v.mass.cg_height = 0.85;
  v.mass.cg_to_front_axle = 1.0;
  v.dimensions.wheelbase = 3.0;
  v.dimensions.track_front = 1.75;
  v.dimensions.track_rear = 1.70;
  v.tyres.size = "235/65 R16C 115/113R";
  v.tyres.rolling_radius = 0.35;
  v.tyres.cornering_stiffness = 80000.0;
  v.tyres.cornering_stiffness_rear = 95000.0;
  v.powertrain.front_torque_share = 0.0;
  v.powertrain.drive = mechanics::DriveLayout::kRearWheelDrive;
  return v;
}

inline SteeringParameters BookVanSteering() {
  SteeringParameters s;
  s.type = GearType::kBox;
  s.steering_wheel_diameter = 0.40;
  s.box_ratio = 17.0;
  s.pitman_arm_length = 0.14;
  s.efficiency_forward = 0.8;
  s.efficiency_reverse = 0.6;
  s.steering_arm_length = 0.15;
  s.steering_arm_angle = 12.0 * kDeg;
  s.kingpin_inclination = 12.0 * kDeg;
  s.castor = 3.0 * kDeg;
  s.kingpin_offset = 0.025;
  s.max_steer_inner = 45.0 * kDeg;
  s.contact_patch_diameter = 0.250;
  return s;
}

}  // namespace chassis::steering::testing
