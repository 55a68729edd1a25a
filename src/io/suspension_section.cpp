#include "io/suspension_section.hpp"

#include "chassis/core/error.hpp"

namespace chassis::io {
namespace {

using suspension::LinkageType;
using suspension::MountBody;
using units::Dimension;

LinkageType TypeOf(const std::string& name) {
  for (int i = 0; i <= static_cast<int>(LinkageType::kTwistBeam); ++i) {
    const auto t = static_cast<LinkageType>(i);
    if (suspension::LinkageTypeName(t) == name) return t;
  }
  return LinkageType::kLumped;
}

MountBody Mount(TableReader& t, std::string_view key, MountBody fallback) {
  const auto choice = t.OptionalChoice(key, {"upright", "lower_wishbone", "upper_wishbone"});
  if (!choice) return fallback;
  if (*choice == "lower_wishbone") return MountBody::kLowerWishbone;
  if (*choice == "upper_wishbone") return MountBody::kUpperWishbone;
  return MountBody::kUpright;
}

suspension::AntiRollBar ReadBar(TableReader b) {
  suspension::AntiRollBar bar;
  bar.diameter = b.Quantity("diameter", Dimension::kLength, "\"22 mm\"");
  bar.inner_diameter = b.OptionalQuantity("inner_diameter", Dimension::kLength).value_or(0.0);
  bar.shear_modulus = b.OptionalQuantity("shear_modulus", Dimension::kPressure).value_or(79.3e9);
  bar.arm_length = b.Quantity("arm_length", Dimension::kLength, "\"200 mm\"");
  bar.active_length = b.Quantity("active_length", Dimension::kLength, "\"900 mm\"");
  bar.motion_ratio = b.OptionalNumber("motion_ratio");
  b.Finish();
  return bar;
}

suspension::Damper ReadDamper(TableReader d) {
  using suspension::DamperType;
  suspension::Damper x;
  const std::string type = d.Choice("type", {"linear", "bilinear", "digressive", "table"});
  x.type = type == "bilinear"     ? DamperType::kBilinear
           : type == "digressive" ? DamperType::kDigressive
           : type == "table"      ? DamperType::kTable
                                  : DamperType::kLinear;
  if (x.type == DamperType::kLinear || x.type == DamperType::kBilinear) {
    x.bump_coefficient = d.Quantity("bump", Dimension::kDamping, "\"1500 N s/m\"");
    x.rebound_coefficient = d.Quantity("rebound", Dimension::kDamping, "\"4000 N s/m\"");
  }
  if (x.type == DamperType::kBilinear) {
    x.bump_high = d.Quantity("bump_high", Dimension::kDamping, "\"600 N s/m\"");
    x.rebound_high = d.Quantity("rebound_high", Dimension::kDamping, "\"1500 N s/m\"");
  }
  if (x.type == DamperType::kBilinear || x.type == DamperType::kDigressive)
    x.knee_velocity = d.Quantity("knee_velocity", Dimension::kSpeed, "\"0.1 m/s\"");
  if (x.type == DamperType::kDigressive) {
    x.bump_knee_force = d.Quantity("bump_knee_force", Dimension::kForce, "\"300 N\"");
    x.rebound_knee_force = d.Quantity("rebound_knee_force", Dimension::kForce, "\"900 N\"");
    x.exponent = d.Number("exponent", "0.6");
  }
  if (x.type == DamperType::kTable) {
    // [velocity in m/s (compression positive), force in N] pairs, velocity increasing, through the origin.
    const auto points = d.NumberPairs("points");
    std::vector<double> v, f;
    for (const auto& [velocity, force] : points) {
      if (!v.empty() && !(velocity > v.back()))
        d.Fail("points", "the velocities (m/s) must increase strictly");
      if (velocity * force < 0.0)
        d.Fail("points", "a damper resists the motion: force and velocity need the same sign");
      v.push_back(velocity);
      f.push_back(force);
    }
    if (v.size() < 2) d.Fail("points", "give at least two [velocity in m/s, force in N] points");
    x.table = LinearTable(std::move(v), std::move(f));
  }
  d.Finish();
  // The ranges are the library's.
  try {
    (void)suspension::DamperForce(x, 0.0);
  } catch (const InputError& e) {
    d.Fail("type", e.what());
  }
  return x;
}

suspension::AxleSuspension ReadAxle(TableReader t) {
  suspension::AxleSuspension s;
  s.type = TypeOf(t.Choice("type", suspension::LinkageTypeNames()));
  for (const auto& spec : suspension::HardpointSpecs(s.type)) {
    const auto p = t.OptionalQuantityArray(spec.name, Dimension::kLength, 3);
    if (!p) {
      if (spec.required)
        t.Fail(spec.name, "is missing: a " + suspension::LinkageTypeName(s.type) + " needs the " +
                              spec.description +
                              ", as [x, y, z] of the left corner, e.g. [\"0.10 m\", \"0.70 m\", \"0.12 m\"]");
      continue;
    }
    s.hardpoints[spec.name] = {(*p)[0], (*p)[1], (*p)[2]};
  }
  const bool wishbones = s.type == LinkageType::kDoubleWishbone;
  const MountBody lower = wishbones ? MountBody::kLowerWishbone : MountBody::kUpright;
  s.spring_mount = Mount(t, "spring_mount", lower);
  s.damper_mount = Mount(t, "damper_mount", lower);
  s.bar_mount = Mount(
      t, "bar_mount",
      wishbones || s.type == LinkageType::kMacPherson ? MountBody::kLowerWishbone : MountBody::kUpright);
  s.static_camber = t.OptionalQuantity("static_camber", Dimension::kAngle).value_or(0.0);
  s.static_toe = t.OptionalQuantity("static_toe", Dimension::kAngle).value_or(0.0);
  s.unsprung_mass = t.Quantity("unsprung_mass", Dimension::kMass, "\"40 kg\" (per wheel)");
  s.unsprung_cg_height = t.OptionalQuantity("unsprung_cg_height", Dimension::kLength);
  s.tyre_rate = t.OptionalQuantity("tyre_rate", Dimension::kStiffness);
  s.spring_rate = t.OptionalQuantity("spring_rate", Dimension::kStiffness);
  s.spring_free_length = t.OptionalQuantity("spring_free_length", Dimension::kLength);
  s.bump_stop_gap = t.OptionalQuantity("bump_stop_gap", Dimension::kLength);
  s.bump_stop_rate = t.OptionalQuantity("bump_stop_rate", Dimension::kStiffness);
  s.wheel_rate = t.OptionalQuantity("wheel_rate", Dimension::kStiffness);
  s.roll_centre_height = t.OptionalQuantity("roll_centre_height", Dimension::kLength);
  s.roll_stiffness = t.OptionalQuantity("roll_stiffness", Dimension::kAngularStiffness);
  if (auto bar = t.OptionalTable("anti_roll_bar")) s.anti_roll_bar = ReadBar(*bar);
  if (auto damper = t.OptionalTable("damper")) s.damper = ReadDamper(*damper);
  s.bump_travel = t.OptionalQuantity("bump_travel", Dimension::kLength).value_or(s.bump_travel);
  s.rebound_travel = t.OptionalQuantity("rebound_travel", Dimension::kLength).value_or(s.rebound_travel);
  s.rack_travel = t.OptionalQuantity("rack_travel", Dimension::kLength).value_or(0.0);
  s.beam_roll_stiffness = t.OptionalQuantity("beam_roll_stiffness", Dimension::kAngularStiffness);
  s.inboard_brakes = t.OptionalChoice("brakes", {"outboard", "inboard"}).value_or("outboard") == "inboard";
  t.Finish();
  return s;
}

}  // namespace

suspension::SuspensionParameters ReadSuspensionSection(TableReader t) {
  suspension::SuspensionParameters s;
  s.front = ReadAxle(t.Table("front"));
  s.rear = ReadAxle(t.Table("rear"));
  t.Finish();
  return s;
}

void CheckSuspensionSection(const TomlDocument& doc, const mechanics::Vehicle& v,
                            const suspension::SuspensionParameters& s) {
  const auto issues = suspension::CheckSuspension(v, s);
  if (!issues.empty()) throw InputError(doc.Locate(issues.front()));
}

}  // namespace chassis::io
