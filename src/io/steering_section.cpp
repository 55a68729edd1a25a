#include "io/steering_section.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/steering/steering_layout.hpp"

namespace chassis::io {
namespace {

using steering::AssistType;
using steering::GearType;
using units::Dimension;

// A length per revolution: "45 mm/rev", "0.045 m/rev".
std::optional<double> OptionalLengthPerRevolution(TableReader& t, std::string_view key) {
  const auto text = t.OptionalString(key);
  if (!text) {
    if (t.Has(key))
      t.Fail(key, "give the rack travel per pinion revolution with its unit, e.g. \"45 mm/rev\"");
    return std::nullopt;
  }
  const auto slash = text->rfind("/rev");
  if (slash == std::string::npos || slash + 4 != text->size())
    t.Fail(key, "give the rack travel per pinion revolution as a length per revolution, e.g. \"45 mm/rev\"");
  try {
    return units::ParseQuantity(text->substr(0, slash), Dimension::kLength);
  } catch (const InputError& e) {
    t.Fail(key, e.what());
  }
}

// A table of [speed, value] pairs with a speed unit (default km/h) into a LinearTable over m/s.
LinearTable SpeedTable(TableReader& t, std::string_view key, std::string_view unit_key,
                       std::string_view what) {
  const auto unit = t.OptionalString(unit_key).value_or("km/h");
  double factor = 0.0;
  try {
    factor = units::ToSiFactor(unit, Dimension::kSpeed);
  } catch (const InputError& e) {
    t.Fail(unit_key, e.what());
  }
  const auto points = t.NumberPairs(key);
  std::vector<double> x, y;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto [speed, value] = points[i];
    const std::string which = "point " + std::to_string(i + 1) + " [" + text::FormatNumber(speed) + ", " +
                              text::FormatNumber(value) + "]";
    if (!(speed >= 0.0)) t.Fail(key, which + ": the speed must be >= 0 " + unit);
    if (i > 0 && !(speed > points[i - 1].first)) t.Fail(key, which + ": speeds must increase strictly");
    if (!std::isfinite(value)) t.Fail(key, which + ": the " + std::string(what) + " must be a finite number");
    x.push_back(speed * factor);
    y.push_back(value);
  }
  if (points.size() < 2) t.Fail(key, "give at least two [speed, " + std::string(what) + "] points");
  return LinearTable(std::move(x), std::move(y));
}

// A point given as two lengths, e.g. ["0.30 m", "-0.35 m"].
std::optional<std::pair<double, double>> OptionalPoint(TableReader& t, std::string_view key) {
  const auto p = t.OptionalQuantityArray(key, Dimension::kLength, 2);
  if (!p) return std::nullopt;
  return std::pair{(*p)[0], (*p)[1]};
}

void ReadAssist(TableReader a, steering::SteeringParameters& s) {
  const std::string type = a.Choice("type", {"none", "HPAS", "EPAS"});
  if (type == "none") {
    s.assist = AssistType::kNone;
  } else if (type == "HPAS") {
    s.assist = AssistType::kHpas;
    steering::HpasParameters h;
    const auto area = a.OptionalQuantity("piston_area", Dimension::kArea);
    const auto diameter = a.OptionalQuantity("piston_diameter", Dimension::kLength);
    if (area.has_value() == diameter.has_value())
      a.Fail(area ? "piston_diameter" : "piston_area",
             area ? "give piston_area or piston_diameter, not both"
                  : "is missing; give the rack cylinder's piston_area = \"10 cm^2\" or piston_diameter = "
                    "\"36 mm\"");
    h.piston_area = area ? *area : kPi * *diameter * *diameter / 4.0;
    h.relief_pressure = a.Quantity("relief_pressure", Dimension::kPressure, "\"100 bar\"");
    h.threshold_torque = a.OptionalQuantity("threshold_torque", Dimension::kTorque).value_or(0.5);
    h.full_torque = a.Quantity("full_torque", Dimension::kTorque, "\"5 N m\"");
    s.hpas = h;
  } else {
    s.assist = AssistType::kEpas;
    steering::EpasParameters e;
    e.gain = a.Number("gain", "8.0");
    e.deadband_torque = a.OptionalQuantity("deadband_torque", Dimension::kTorque).value_or(0.5);
    e.max_assist_torque = a.Quantity("max_assist_torque", Dimension::kTorque, "\"60 N m\"");
    if (a.Has("speed_factors"))
      e.speed_factor = SpeedTable(a, "speed_factors", "speed_unit", "assist factor");
    e.motor_reduction = a.Number("motor_reduction", "16.5");
    e.gear_efficiency = a.OptionalNumber("gear_efficiency").value_or(0.9);
    e.motor_efficiency = a.OptionalNumber("motor_efficiency").value_or(0.8);
    e.supply_voltage = a.OptionalQuantity("supply_voltage", Dimension::kVoltage).value_or(12.0);
    e.lock_to_lock_time = a.OptionalQuantity("lock_to_lock_time", Dimension::kTime).value_or(2.0);
    s.epas = e;
  }
  a.Finish();
}

}  // namespace

steering::SteeringParameters ReadSteeringSection(TableReader t) {
  steering::SteeringParameters s;
  s.type = t.Choice("type", {"rack_and_pinion", "box"}) == "box" ? GearType::kBox : GearType::kRackAndPinion;
  s.steering_wheel_diameter = t.Quantity("steering_wheel_diameter", Dimension::kLength, "\"380 mm\"");
  if (const auto teeth = t.OptionalInteger("pinion_teeth")) {
    if (*teeth < 5 || *teeth > 40) t.Fail("pinion_teeth", "is outside [5, 40]");
    s.pinion_teeth = static_cast<int>(*teeth);
  }
  s.pinion_module = t.OptionalQuantity("pinion_module", Dimension::kLength);
  s.rack_gain = OptionalLengthPerRevolution(t, "rack_gain");
  s.overall_ratio = t.OptionalNumber("overall_ratio");
  s.rack_travel = t.OptionalQuantity("rack_travel", Dimension::kLength);
  s.rack_length = t.OptionalQuantity("rack_length", Dimension::kLength);
  s.rack_offset = t.OptionalQuantity("rack_offset", Dimension::kLength);
  if (s.type == GearType::kBox) {
    s.box_ratio = t.Number("box_ratio", "18.0");
    s.pitman_arm_length = t.Quantity("pitman_arm_length", Dimension::kLength, "\"140 mm\"");
  } else {
    for (const char* key : {"box_ratio", "pitman_arm_length"})
      if (t.Has(key)) t.Fail(key, "belongs to type = \"box\"; this steering is type = \"rack_and_pinion\"");
  }
  s.efficiency_forward = t.OptionalNumber("efficiency_forward").value_or(0.9);
  s.efficiency_reverse = t.OptionalNumber("efficiency_reverse").value_or(0.8);
  s.steering_arm_length = t.Quantity("steering_arm_length", Dimension::kLength, "\"130 mm\"");
  s.steering_arm_angle = t.Quantity("steering_arm_angle", Dimension::kAngle, "\"10 deg\"");
  if (const auto arms = t.OptionalChoice("steering_arms", {"rearward", "forward"}))
    s.arm_position = *arms == "forward" ? steering::ArmPosition::kForward : steering::ArmPosition::kRearward;
  s.kingpin_track = t.OptionalQuantity("kingpin_track", Dimension::kLength);
  s.kingpin_inclination = t.Quantity("kingpin_inclination", Dimension::kAngle, "\"12 deg\"");
  s.castor = t.Quantity("castor", Dimension::kAngle, "\"4 deg\"");
  s.kingpin_offset = t.Quantity("kingpin_offset", Dimension::kLength, "\"20 mm\"");
  s.castor_trail = t.OptionalQuantity("castor_trail", Dimension::kLength);
  s.max_steer_inner = t.Quantity("max_steer_inner", Dimension::kAngle, "\"40 deg\"");
  s.contact_patch_diameter = t.OptionalQuantity("contact_patch_diameter", Dimension::kLength);
  s.scrub_friction = t.OptionalNumber("scrub_friction");
  s.pneumatic_trail = t.OptionalQuantity("pneumatic_trail", Dimension::kLength);
  s.front_overhang = t.OptionalQuantity("front_overhang", Dimension::kLength);
  s.overall_width = t.OptionalQuantity("overall_width", Dimension::kLength);
  s.vehicle_category =
      t.OptionalChoice("vehicle_category", {"M1", "M2", "M3", "N1", "N2", "N3"}).value_or("M1");
  s.yaw_inertia = t.OptionalQuantity("yaw_inertia", Dimension::kMomentOfInertia);
  s.driveshaft_angle_left = t.OptionalQuantity("driveshaft_angle_left", Dimension::kAngle);
  s.driveshaft_angle_right = t.OptionalQuantity("driveshaft_angle_right", Dimension::kAngle);
  if (auto a = t.OptionalTable("assist")) ReadAssist(*a, s);

  if (auto w = t.OptionalTable("steer_by_wire")) {
    steering::SteerByWireParameters sbw;
    sbw.ratio = SpeedTable(*w, "ratio_points", "speed_unit", "ratio");
    w->Finish();
    s.steer_by_wire = sbw;
  }
  if (auto c = t.OptionalTable("compliance")) {
    steering::ComplianceParameters k;
    k.kingpin_stiffness = c->OptionalQuantity("kingpin_stiffness", Dimension::kAngularStiffness);
    for (const char* which : {"bush_front", "bush_rear"}) {
      const std::string position = std::string(which) + "_position",
                        stiffness = std::string(which) + "_stiffness";
      const auto p = OptionalPoint(*c, position);
      const auto kk = c->OptionalQuantity(stiffness, Dimension::kStiffness);
      if (p.has_value() != kk.has_value())
        c->Fail(p ? stiffness : position, "give a bush's _position and _stiffness together");
      if (p)
        (std::string(which) == "bush_front" ? k.bush_front : k.bush_rear) =
            steering::Bush{p->first, p->second, *kk};
    }
    c->Finish();
    s.compliance = k;
  }
  if (auto b = t.OptionalTable("bump_steer")) {
    steering::BumpSteerGeometry g;
    const std::pair<const char*, std::pair<double*, double*>> points[] = {
        {"track_rod_inner", {&g.inner_y, &g.inner_z}},
        {"track_rod_outer", {&g.outer_y, &g.outer_z}},
        {"arm_pivot", {&g.pivot_y, &g.pivot_z}}};
    for (const auto& [key, target] : points) {
      const auto p = OptionalPoint(*b, key);
      if (!p)
        b->Fail(
            key,
            "is missing; give it as [lateral from the centreline, height], e.g. [\"0.65 m\", \"0.30 m\"]");
      *target.first = p->first;
      *target.second = p->second;
    }
    b->Finish();
    s.bump_steer = g;
  }
  t.Finish();
  return s;
}

void CheckSteeringSection(const TomlDocument& doc, const mechanics::Vehicle& v,
                          const steering::SteeringParameters& s) {
  const auto issues = steering::CheckSteeringOnVehicle(v, s);
  if (!issues.empty()) throw InputError(doc.Locate(issues.front()));
}

}  // namespace chassis::io
