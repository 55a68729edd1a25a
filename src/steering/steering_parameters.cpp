#include "chassis/steering/steering_parameters.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/text.hpp"

namespace chassis::steering {

using units::Dimension;

std::string GearTypeName(GearType t) { return t == GearType::kRackAndPinion ? "rack_and_pinion" : "box"; }

std::string AssistTypeName(AssistType t) {
  switch (t) {
    case AssistType::kNone:
      return "none";
    case AssistType::kHpas:
      return "HPAS";
    case AssistType::kEpas:
      return "EPAS";
  }
  return "none";
}

namespace {

void Length(ParameterChecker& c, const std::string& key, double v, const Range& r) {
  c.InRange(key, v, r, Dimension::kLength, "mm");
}
void Angle(ParameterChecker& c, const std::string& key, double v, const Range& r) {
  c.InRange(key, v, r, Dimension::kAngle, "deg");
}
void Number(ParameterChecker& c, const std::string& key, double v, const Range& r) {
  c.InRange(key, v, r, Dimension::kDimensionless, "");
}

void CheckTable(ParameterChecker& c, const std::string& key, const LinearTable& t, double lo, double hi,
                const std::string& what) {
  for (std::size_t i = 0; i < t.y().size(); ++i) {
    const double y = t.y()[i];
    c.Require(std::isfinite(y) && y >= lo && y <= hi, key,
              key + " point " + std::to_string(i + 1) + ": the " + what + " " + text::FormatNumber(y) +
                  " is outside [" + text::FormatNumber(lo) + ", " + text::FormatNumber(hi) + "]");
    c.Require(t.x()[i] >= 0.0, key, key + " point " + std::to_string(i + 1) + ": the speed must be >= 0");
  }
}

void CheckBush(ParameterChecker& c, const std::string& key, const Bush& b) {
  Length(c, key + "_position", b.x, Range::Closed(-1.0, 1.0));
  Length(c, key + "_position", b.y, Range::Closed(-1.0, 1.0));
  c.InRange(key + "_stiffness", b.stiffness, Range::Positive(1e9), Dimension::kStiffness, "N/mm");
}

}  // namespace

std::vector<ParameterIssue> CheckSteering(const SteeringParameters& s) {
  ParameterChecker c;
  Length(c, "steering.steering_wheel_diameter", s.steering_wheel_diameter, Range{0.2, 0.7, false, true});
  if (s.type == GearType::kRackAndPinion) {
    const int given =
        (s.pinion_teeth || s.pinion_module ? 1 : 0) + (s.rack_gain ? 1 : 0) + (s.overall_ratio ? 1 : 0);
    c.Require(
        given == 1, "steering.pinion_teeth",
        std::string("steering: ") +
            (given == 0 ? "the rack gain is missing; give pinion_teeth and pinion_module, or rack_gain, or "
                          "overall_ratio"
                        : "give only one of pinion_teeth with pinion_module, rack_gain, or overall_ratio"));
    if (s.pinion_teeth || s.pinion_module) {
      c.Require(s.pinion_teeth && s.pinion_module,
                s.pinion_teeth ? "steering.pinion_module" : "steering.pinion_teeth",
                "steering: pinion_teeth and pinion_module go together (PCD = teeth x module); give both");
      if (s.pinion_teeth)
        c.Require(*s.pinion_teeth >= 5 && *s.pinion_teeth <= 40, "steering.pinion_teeth",
                  "steering.pinion_teeth = " + std::to_string(*s.pinion_teeth) + " is outside [5, 40]");
      if (s.pinion_module) Length(c, "steering.pinion_module", *s.pinion_module, Range::Positive(0.01));
    }
    if (s.rack_gain) Length(c, "steering.rack_gain", *s.rack_gain, Range::Positive(0.2));
    if (s.rack_travel) Length(c, "steering.rack_travel", *s.rack_travel, Range::Positive(0.4));
  } else {
    Number(c, "steering.box_ratio", s.box_ratio, Range::Closed(5.0, 40.0));
    Length(c, "steering.pitman_arm_length", s.pitman_arm_length, Range::Positive(0.5));
    c.Require(!s.pinion_teeth && !s.pinion_module && !s.rack_gain && !s.rack_travel,
              s.rack_gain     ? "steering.rack_gain"
              : s.rack_travel ? "steering.rack_travel"
                              : "steering.pinion_teeth",
              "steering: a pinion, rack_gain or rack_travel belongs to type = \"rack_and_pinion\"; a box is "
              "given by "
              "box_ratio and pitman_arm_length");
  }
  if (s.overall_ratio) Number(c, "steering.overall_ratio", *s.overall_ratio, Range::Closed(3.0, 40.0));
  if (s.rack_length) Length(c, "steering.rack_length", *s.rack_length, Range::Positive(3.5));
  if (s.rack_offset) Length(c, "steering.rack_offset", *s.rack_offset, Range::Closed(-0.5, 0.5));
  Number(c, "steering.efficiency_forward", s.efficiency_forward, Range::Positive(1.0));
  Number(c, "steering.efficiency_reverse", s.efficiency_reverse, Range::Positive(1.0));
  Length(c, "steering.steering_arm_length", s.steering_arm_length, Range::Positive(0.5));
  Angle(c, "steering.steering_arm_angle", s.steering_arm_angle, Range::Open(-45.0 * kDegree, 45.0 * kDegree));
  if (s.kingpin_track) Length(c, "steering.kingpin_track", *s.kingpin_track, Range{0.3, 3.5, false, true});
  Angle(c, "steering.kingpin_inclination", s.kingpin_inclination, Range::Closed(0.0, 25.0 * kDegree));
  Angle(c, "steering.castor", s.castor, Range::Closed(-5.0 * kDegree, 15.0 * kDegree));
  Length(c, "steering.kingpin_offset", s.kingpin_offset, Range::Closed(-0.1, 0.15));
  if (s.castor_trail) Length(c, "steering.castor_trail", *s.castor_trail, Range::Closed(-0.05, 0.15));
  Angle(c, "steering.max_steer_inner", s.max_steer_inner, Range{5.0 * kDegree, 65.0 * kDegree, false, true});
  if (s.contact_patch_diameter)
    Length(c, "steering.contact_patch_diameter", *s.contact_patch_diameter, Range{0.05, 0.6, false, true});
  if (s.scrub_friction) Number(c, "steering.scrub_friction", *s.scrub_friction, Range::Positive(1.5));
  if (s.pneumatic_trail) Length(c, "steering.pneumatic_trail", *s.pneumatic_trail, Range::Closed(0.0, 0.15));
  if (s.front_overhang) Length(c, "steering.front_overhang", *s.front_overhang, Range::Closed(0.0, 3.0));
  if (s.overall_width) Length(c, "steering.overall_width", *s.overall_width, Range{0.5, 3.0, false, true});
  const std::vector<std::string> categories = {"M1", "M2", "M3", "N1", "N2", "N3"};
  bool known = false;
  for (const auto& k : categories) known = known || k == s.vehicle_category;
  c.Require(known, "steering.vehicle_category",
            "steering.vehicle_category = \"" + s.vehicle_category + "\" is not one of " +
                text::Join(categories) + text::DidYouMean(s.vehicle_category, categories));
  if (s.yaw_inertia)
    c.InRange("steering.yaw_inertia", *s.yaw_inertia, Range::Positive(1e6), Dimension::kMomentOfInertia,
              "kg m^2");
  if (s.driveshaft_angle_left)
    Angle(c, "steering.driveshaft_angle_left", *s.driveshaft_angle_left,
          Range::Closed(-20 * kDegree, 20 * kDegree));
  if (s.driveshaft_angle_right)
    Angle(c, "steering.driveshaft_angle_right", *s.driveshaft_angle_right,
          Range::Closed(-20 * kDegree, 20 * kDegree));

  if (s.assist == AssistType::kHpas) {
    c.Require(s.hpas.has_value(), "steering.assist",
              "steering.assist: HPAS needs its valve and cylinder parameters");
    if (s.hpas) {
      const auto& h = *s.hpas;
      c.InRange("steering.assist.piston_area", h.piston_area, Range::Positive(0.01), Dimension::kArea,
                "cm^2");
      c.InRange("steering.assist.relief_pressure", h.relief_pressure, Range::Positive(250e5),
                Dimension::kPressure, "bar");
      c.InRange("steering.assist.threshold_torque", h.threshold_torque, Range::Closed(0.0, 10.0),
                Dimension::kTorque, "N m");
      c.InRange("steering.assist.full_torque", h.full_torque, Range{h.threshold_torque, 30.0, false, true},
                Dimension::kTorque, "N m");
    }
  }
  if (s.assist == AssistType::kEpas) {
    c.Require(s.epas.has_value(), "steering.assist", "steering.assist: EPAS needs its assist map parameters");
    if (s.epas) {
      const auto& e = *s.epas;
      Number(c, "steering.assist.gain", e.gain, Range::Closed(0.0, 50.0));
      c.InRange("steering.assist.deadband_torque", e.deadband_torque, Range::Closed(0.0, 10.0),
                Dimension::kTorque, "N m");
      c.InRange("steering.assist.max_assist_torque", e.max_assist_torque, Range::Positive(300.0),
                Dimension::kTorque, "N m");
      CheckTable(c, "steering.assist.speed_factors", e.speed_factor, 0.0, 1.0, "assist factor");
      Number(c, "steering.assist.motor_reduction", e.motor_reduction, Range::Positive(200.0));
      Number(c, "steering.assist.gear_efficiency", e.gear_efficiency, Range::Positive(1.0));
      Number(c, "steering.assist.motor_efficiency", e.motor_efficiency, Range::Positive(1.0));
      c.InRange("steering.assist.supply_voltage", e.supply_voltage, Range::Positive(1000.0),
                Dimension::kVoltage, "V");
      c.InRange("steering.assist.lock_to_lock_time", e.lock_to_lock_time, Range::Positive(30.0),
                Dimension::kTime, "s");
    }
  }
  if (s.steer_by_wire)
    CheckTable(c, "steering.steer_by_wire.ratio_points", s.steer_by_wire->ratio, 3.0, 40.0, "ratio");
  if (s.compliance) {
    const auto& k = *s.compliance;
    if (k.kingpin_stiffness)
      c.InRange("steering.compliance.kingpin_stiffness", *k.kingpin_stiffness, Range::Positive(1e7),
                Dimension::kAngularStiffness, "N m/deg");
    c.Require(k.bush_front.has_value() == k.bush_rear.has_value(), "steering.compliance.bush_front_position",
              "steering.compliance: give both bushes (bush_front_* and bush_rear_*) or neither");
    if (k.bush_front) CheckBush(c, "steering.compliance.bush_front", *k.bush_front);
    if (k.bush_rear) CheckBush(c, "steering.compliance.bush_rear", *k.bush_rear);
    if (k.bush_front && k.bush_rear)
      c.Require(
          std::hypot(k.bush_front->x - k.bush_rear->x, k.bush_front->y - k.bush_rear->y) > 0.01,
          "steering.compliance.bush_rear_position",
          "steering.compliance: the two bushes are less than 10 mm apart; a link needs two distinct bushes");
    c.Require(k.kingpin_stiffness || k.bush_front, "steering.compliance",
              "steering.compliance: give kingpin_stiffness and/or the two bushes");
  }
  if (s.bump_steer) {
    const auto& b = *s.bump_steer;
    const std::string key = "steering.bump_steer";
    for (double y : {b.inner_y, b.outer_y, b.pivot_y}) Length(c, key, y, Range::Closed(0.0, 2.0));
    for (double z : {b.inner_z, b.outer_z, b.pivot_z}) Length(c, key, z, Range::Closed(0.0, 1.5));
    c.Require(std::hypot(b.outer_y - b.inner_y, b.outer_z - b.inner_z) > 0.02, key + ".track_rod_outer",
              "steering.bump_steer: the track rod's joints are less than 20 mm apart");
    c.Require(std::hypot(b.outer_y - b.pivot_y, b.outer_z - b.pivot_z) > 0.02, key + ".arm_pivot",
              "steering.bump_steer: the arc's pivot is less than 20 mm from the outer joint");
  }
  return c.issues();
}

}  // namespace chassis::steering
