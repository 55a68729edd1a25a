#include "suspension_report.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "chassis/core/constants.hpp"
#include "chassis/core/text.hpp"
#include "chassis/suspension/corner_geometry.hpp"
#include "chassis/suspension/damper.hpp"

namespace chassis::cli::suspension_report {
namespace {

using D = units::Dimension;
using report::Array;
using report::Object;
using suspension::AxleAnalysis;
using suspension::CornerGeometry;
using suspension::HeavePoint;

// A point of the linkage's plane views, (a, z) in m, written as a pair in mm, or null at infinity.
void AddPoint2(Object& o, const std::string& stem, const std::optional<suspension::Point2>& p) {
  if (p)
    o.List(stem, {p->a, p->z}, D::kLength, "mm");
  else
    o.Null(stem + "_mm");
}

// The wheel geometry of one position (book Sects. 3.1-3.3).
Object& AddGeometry(Object& o, const CornerGeometry& g) {
  o.Add("camber", g.camber, D::kAngle, "deg", 3)
      .Add("toe", g.toe, D::kAngle, "deg", 3)
      .Add("castor", g.castor, D::kAngle, "deg", 3)
      .Add("kpi", g.kingpin_inclination, D::kAngle, "deg", 3)
      .Add("scrub_radius", g.kingpin_offset, D::kLength, "mm")
      .Add("kingpin_offset_hub", g.kingpin_offset_hub, D::kLength, "mm")
      .Add("castor_trail", g.castor_trail, D::kLength, "mm")
      .Add("camber_gain", g.camber_gain, D::kAnglePerLength, "deg/m", 3)
      .Add("bump_steer", g.bump_steer, D::kAnglePerLength, "deg/m", 3)
      .Add("motion_ratio_spring", g.spring_motion_ratio, D::kDimensionless, "", 3)
      .Add("motion_ratio_damper", g.damper_motion_ratio, D::kDimensionless, "", 3)
      .Add("motion_ratio_bar", g.bar_motion_ratio, D::kDimensionless, "", 3)
      .List("contact_patch", {g.contact_patch.x, g.contact_patch.y, g.contact_patch.z}, D::kLength, "mm")
      .List("wheel_centre", {g.wheel_centre.x, g.wheel_centre.y, g.wheel_centre.z}, D::kLength, "mm");
  AddPoint2(o, "instant_centre_front_view", g.front_view_ic);
  AddPoint2(o, "instant_centre_side_view", g.side_view_ic);
  return o;
}

// The rates of one axle (book Sects. 3.5-3.9) and the rows of its "quantity | value" table.
void AddRates(report::Report& rep, Object& j, const std::string& path, const AxleAnalysis& a,
              const suspension::AxleSuspension& p) {
  const auto& r = a.rates;
  j.Text("type", suspension::LinkageTypeName(a.type))
      .Add("roll_centre_height", r.roll_centre_height, D::kLength, "mm")
      .Add("roll_stiffness", r.roll_stiffness, D::kAngularStiffness, "N m/deg")
      .LegacyKey("roll_stiffness_N_m_deg")
      .Add("spring_roll_stiffness", r.spring_roll_stiffness, D::kAngularStiffness, "N m/deg")
      .LegacyKey("spring_roll_stiffness_N_m_deg")
      .Add("bar_roll_stiffness", r.bar_roll_stiffness, D::kAngularStiffness, "N m/deg")
      .LegacyKey("bar_roll_stiffness_N_m_deg")
      .Add("beam_roll_stiffness", r.beam_roll_stiffness, D::kAngularStiffness, "N m/deg")
      .LegacyKey("beam_roll_stiffness_N_m_deg")
      .Add("bar_torsional_stiffness", r.bar_torsional_stiffness, D::kAngularStiffness, "N m/rad")
      .LegacyKey("bar_torsional_stiffness_N_m_rad")
      .Add("spring_rate", r.spring_rate, D::kStiffness, "N/mm")
      .LegacyKey("spring_rate_N_mm")
      .Add("motion_ratio_spring", r.spring_motion_ratio, D::kDimensionless, "")
      .Add("motion_ratio_bar", r.bar_motion_ratio, D::kDimensionless, "")
      .Add("wheel_rate", r.wheel_rate, D::kStiffness, "N/mm")
      .LegacyKey("wheel_rate_N_mm")
      .Add("ride_rate", r.ride_rate, D::kStiffness, "N/mm")
      .LegacyKey("ride_rate_N_mm")
      .Add("sprung_corner_mass", r.sprung_corner_mass, D::kMass, "kg")
      .Add("natural_frequency", r.natural_frequency, D::kFrequency, "Hz", 3)
      .Add("unsprung_mass", p.unsprung_mass, D::kMass, "kg")
      .Add("unsprung_cg_height", r.unsprung_cg_height, D::kLength, "mm")
      .Add("damper_coefficient", r.damper_coefficient, D::kDamping, "N s/m")
      .LegacyKey("damper_coefficient_N_s_m")
      .Add("motion_ratio_damper", r.damper_motion_ratio, D::kDimensionless, "")
      .Add("damping_ratio", r.damping_ratio, D::kDimensionless, "", 3)
      .Add("wheel_rate_for_target", r.wheel_rate_for_target, D::kStiffness, "N/mm")
      .LegacyKey("wheel_rate_for_target_N_mm")
      .Add("spring_rate_for_target", r.spring_rate_for_target, D::kStiffness, "N/mm")
      .LegacyKey("spring_rate_for_target_N_mm");
  report::Table t{"Axle: " + a.name + " (" + suspension::LinkageTypeName(a.type) + ")", "", {}};
  auto row = [&](const std::string& label, const std::string& field, const std::string& unit = "") {
    t.entries.push_back({label, {report::Ref(path + "." + field, unit)}, ""});
  };
  row("roll centre height", "roll_centre_height");
  row("spring motion ratio", "motion_ratio_spring");
  row("wheel rate", "wheel_rate");
  row("ride rate", "ride_rate");
  row("natural frequency", "natural_frequency");
  row("damping ratio", "damping_ratio");
  row("wheel rate for the target frequency", "wheel_rate_for_target");
  row("spring rate for the target frequency", "spring_rate_for_target");
  row("roll stiffness, springs", "spring_roll_stiffness");
  row("roll stiffness, anti-roll bar", "bar_roll_stiffness");
  if (r.beam_roll_stiffness > 0.0) row("roll stiffness, twist beam", "beam_roll_stiffness");
  row("roll stiffness, total", "roll_stiffness");
  if (a.kinematics) {
    row("camber", "design.camber");
    row("toe (toe-in +)", "design.toe");
    row("castor", "design.castor");
    row("kingpin inclination", "design.kpi");
    row("scrub radius (kingpin offset at ground)", "design.scrub_radius");
    row("castor trail", "design.castor_trail");
    row("camber gain", "design.camber_gain", "deg/mm");
    row("bump steer", "design.bump_steer", "deg/mm");
  }
  rep.tables.push_back(std::move(t));
}

// The damper's characteristic, force against velocity at the damper (compression positive).
void AddDamperCurve(report::Report& rep, Object& j, const std::string& path, const std::string& axle,
                    const suspension::Damper& d) {
  auto& rows = j.Rows("damper_curve");
  for (int i = -20; i <= 20; ++i) {
    const double velocity = 0.05 * i;
    rows.Row()
        .Add("velocity", velocity, D::kSpeed, "m/s")
        .Add("force", suspension::DamperForce(d, velocity), D::kForce, "N");
  }
  rep.curves.push_back({axle + "-damper", "Damper force against velocity (compression +), " + axle,
                        path + ".damper_curve", "velocity", {"force"}, "force (N)", {}, {}});
}

// The kinematic sweeps of one axle: heave, roll and (when it steers) rack travel (book Sects. 3.2-3.4).
void AddSweeps(report::Report& rep, Object& data, const AxleAnalysis& a) {
  const auto& k = *a.kinematics;
  auto& curve = data.Child("curves").Rows(a.name);
  for (std::size_t i = 0; i < k.heave.size(); ++i) {
    const HeavePoint& h = k.heave[i];
    auto& p = curve.Row();
    AddGeometry(p, h.geometry)
        .Add("travel", h.travel, D::kLength, "mm", 3)
        .Add("roll_centre_height", h.roll_centre_height, D::kLength, "mm", 3)
        .Add("track_change", h.track_change, D::kLength, "mm", 3)
        .Add("wheelbase_change", h.wheelbase_change, D::kLength, "mm", 3)
        .Add("wheel_rate",
             i < a.wheel_rate_curve.size() ? std::optional(a.wheel_rate_curve[i]) : std::nullopt, D::kStiffness,
             "N/mm")
        .LegacyKey("wheel_rate_N_mm");
  }
  rep.curves.push_back({a.name + "-heave",
                        "Bump (+) and rebound (-) of both wheels: the " + a.name + " left wheel's geometry",
                        "curves." + a.name, "travel", {"camber", "toe"}, "deg",
                        {"travel", "camber", "toe", "roll_centre_height", "track_change", "motion_ratio_spring",
                         "castor", "kpi", "scrub_radius", "castor_trail", "wheelbase_change", "wheel_rate"},
                        {}});
  const std::size_t n = k.heave.size();
  report::Table few{"Bump and rebound, " + a.name + " (left wheel)",
                    "curves." + a.name,
                    {{"travel", "travel mm"},
                     {"camber", "camber deg"},
                     {"toe", "toe deg"},
                     {"roll_centre_height", "roll centre mm"},
                     {"track_change", "track change mm"},
                     {"motion_ratio_spring", "MR spring"}},
                    std::max<std::size_t>(1, (n - 1) / 8)};
  rep.tables.push_back(std::move(few));

  auto& roll = data.Child("roll_curves").Rows(a.name);
  for (const auto& r : k.roll)
    roll.Row()
        .Add("roll", r.roll_angle, D::kAngle, "deg", 3)
        .Add("travel_left", r.travel_left, D::kLength, "mm")
        .Add("travel_right", r.travel_right, D::kLength, "mm")
        .Add("roll_centre_height", r.roll_centre ? std::optional(r.roll_centre->height) : std::nullopt, D::kLength,
             "mm")
        .Add("roll_centre_lateral", r.roll_centre ? std::optional(r.roll_centre->y) : std::nullopt, D::kLength,
             "mm")
        .Add("camber_left", r.camber_left, D::kAngle, "deg", 3)
        .Add("camber_right", r.camber_right, D::kAngle, "deg", 3);
  rep.curves.push_back({a.name + "-roll", "Body roll (left side up +): the " + a.name + " roll centre",
                        "roll_curves." + a.name, "roll", {"roll_centre_height", "roll_centre_lateral"}, "mm",
                        {"roll", "roll_centre_height", "roll_centre_lateral", "camber_left", "camber_right"}, {}});

  if (k.steer.empty()) return;
  auto& steer = data.Child("steer_curves").Rows(a.name);
  for (const auto& s : k.steer)
    AddGeometry(steer.Row(), s.left)
        .Add("rack", s.rack, D::kLength, "mm", 3)
        .Add("steer_left", s.steer_left, D::kAngle, "deg", 3)
        .Add("steer_right", s.steer_right, D::kAngle, "deg", 3);
  rep.curves.push_back({a.name + "-steer",
                        "Rack travel (to the left +): road-wheel angles and the left wheel's steering geometry",
                        "steer_curves." + a.name, "rack", {"steer_left", "steer_right"}, "deg",
                        {"rack", "steer_left", "steer_right", "camber", "castor", "kpi", "scrub_radius",
                         "castor_trail"},
                        {"rack_mm", "steer_left_deg", "steer_right_deg", "camber_left_deg", "castor_deg", "kpi_deg",
                         "scrub_radius_mm", "castor_trail_mm"}});
}

// Member forces of the book's load cases (Sect. 3.10): a table of members against cases, and each case's data.
void AddMemberForces(report::Report& rep, Object& data, const AxleAnalysis& a) {
  auto& cases = data.Child("member_forces").Rows(a.name);
  for (const auto& c : a.member_forces) {
    auto& row = cases.Row();
    row.Text("case", c.load.name)
        .List("load", {c.load.force.x, c.load.force.y, c.load.force.z}, D::kForce, "N")
        .Text("load_at", c.load.at_wheel_centre ? "wheel_centre" : "contact_patch")
        .Add("bump_stop", c.load.bump_stop_force, D::kForce, "N");
    auto& members = row.Rows("members");
    for (const auto& m : c.members) {
      auto& mr = members.Row().Text("member", m.member);
      if (m.moment)
        mr.Add("moment", m.axial, D::kTorque, "N m").LegacyKey("moment_N_m");
      else
        mr.Add("axial", m.axial, D::kForce, "N");
      mr.List("force", {m.force.x, m.force.y, m.force.z}, D::kForce, "N")
          .List("point", {m.point.x, m.point.y, m.point.z}, D::kLength, "mm");
    }
    row.Add("force_residual", c.force_residual, D::kForce, "N")
        .Add("moment_residual", c.moment_residual, D::kTorque, "N m")
        .LegacyKey("moment_residual_N_m");
  }
  // For people: a row per member, a column per case (every case lists the same members, the bump-stop case one
  // more).
  report::Table t{"Member forces, " + a.name + " (N; links: tension +, springs: compression +)",
                  "member_forces." + a.name, {}};
  t.pivot = report::Pivot{"case", "members", "member", {"axial", "moment"}, "member"};
  rep.tables.push_back(std::move(t));
}

// The lateral load transfer of one axle (book Sect. 3.11, Eqs. 3.27-3.33).
void AddTransfer(Object& o, const suspension::AxleLoadTransfer& t) {
  o.Add("elastic", t.elastic, D::kForce, "N")
      .Add("geometric", t.geometric, D::kForce, "N")
      .Add("unsprung", t.unsprung, D::kForce, "N")
      .Add("total", t.total, D::kForce, "N")
      .Add("static_wheel_load", t.static_wheel_load, D::kForce, "N")
      .Add("outer_wheel_load", t.outer_wheel_load, D::kForce, "N")
      .Add("inner_wheel_load", t.inner_wheel_load, D::kForce, "N")
      .Add("roll_stiffness_share", t.roll_stiffness_share, D::kDimensionless, "");
}

void AddAxle(report::Report& rep, const AxleAnalysis& a, const suspension::AxleSuspension& p) {
  Object& data = rep.data;
  const std::string path = "axles." + a.name;
  Object& j = data.Child("axles").Child(a.name);
  AddRates(rep, j, path, a, p);
  if (a.kinematics) AddGeometry(j.Child("design"), a.kinematics->design);
  if (p.damper) AddDamperCurve(rep, j, path, a.name, *p.damper);
  if (a.kinematics) AddSweeps(rep, data, a);
  if (!a.member_forces.empty()) AddMemberForces(rep, data, a);
}

}  // namespace

report::Report BuildReport(const mechanics::Vehicle& v, const suspension::SuspensionParameters& p,
                           const suspension::SuspensionResult& r, const suspension::SuspensionOptions& o) {
  report::Report rep;
  rep.title = "Suspension of " + v.name;
  const auto& lt = r.load_transfer;
  const auto& ap = r.anti_pitch;
  auto& j = rep.data;
  j.Text("vehicle", v.name)
      .Add("lateral_acceleration", o.lateral_acceleration, D::kAcceleration, "g", 3)
      .Add("longitudinal_acceleration", o.longitudinal_acceleration, D::kAcceleration, "g", 3)
      .Add("roll_gradient", lt.roll_gradient, D::kAnglePerAcceleration, "deg/g", 3)
      .LegacyKey("roll_gradient_deg_g")
      .Add("roll_angle", lt.roll_angle, D::kAngle, "deg", 3)
      .Add("sprung_mass", lt.sprung.mass, D::kMass, "kg")
      .Add("sprung_cg_height", lt.sprung.cg_height, D::kLength, "mm")
      .Add("roll_axis_height", lt.roll_axis_height, D::kLength, "mm")
      .Add("roll_moment_arm", lt.roll_moment_arm, D::kLength, "mm")
      .Add("roll_stiffness_front_share", lt.front.roll_stiffness_share, D::kDimensionless, "", 3);
  AddTransfer(j.Child("load_transfer").Child("front"), lt.front);
  AddTransfer(j.Child("load_transfer").Child("rear"), lt.rear);
  j.Add("anti_dive", ap.anti_dive, D::kDimensionless, "%", 3)
      .Add("anti_lift_rear", ap.anti_lift_rear, D::kDimensionless, "%", 3)
      .Add("anti_squat", ap.anti_squat, D::kDimensionless, "%", 3)
      .Add("anti_lift_front", ap.anti_lift_front, D::kDimensionless, "%", 3)
      .Add("anti_dive_for_zero_pitch", ap.zero_pitch_anti_dive, D::kDimensionless, "%", 3)
      .Number("brake_front_share", r.brake_front_share)
      .Add("pitch_gradient_braking", ap.pitch_per_braking, D::kAnglePerAcceleration, "deg/g", 3)
      .LegacyKey("pitch_gradient_braking_deg_g")
      .Add("pitch_gradient_acceleration", ap.pitch_per_acceleration, D::kAnglePerAcceleration, "deg/g", 3)
      .LegacyKey("pitch_gradient_acceleration_deg_g")
      .Add("pitch_angle", r.pitch_angle, D::kAngle, "deg", 3)
      .Texts("notes", r.notes);
  // Static tyre loads (book Sect. 3.1.6): the corner weights at rest, as the mass each wheel carries.
  j.Child("corner_weights_kg")
      .Add("front", lt.front.static_wheel_load / kStandardGravity, D::kMass, "kg")
      .LegacyKey("front")
      .Add("rear", lt.rear.static_wheel_load / kStandardGravity, D::kMass, "kg")
      .LegacyKey("rear");

  const std::string ay = text::FormatNumber(o.lateral_acceleration / kStandardGravity, 3);
  const std::string ax = text::FormatNumber(o.longitudinal_acceleration / kStandardGravity, 3);
  rep.AddHeadline("Roll gradient", {"roll_gradient"})
      .AddHeadline("Roll angle at " + ay + " g", {"roll_angle"})
      .AddHeadline("Roll stiffness front share", {{"roll_stiffness_front_share", "%", 3}})
      .AddHeadline("Corner weights at rest", {"corner_weights_kg.front", "corner_weights_kg.rear"},
                   "(front, rear; each wheel)")
      .AddHeadline("Load transfer front", {"load_transfer.front.total"})
      .AddHeadline("Load transfer rear", {"load_transfer.rear.total"})
      .AddHeadline("Anti-dive (front)", {"anti_dive"})
      .AddHeadline("Anti-squat (rear)", {"anti_squat"})
      .AddHeadline(std::string(o.longitudinal_acceleration < 0 ? "Pitch (nose down) at " : "Pitch (nose up) at ") +
                       ax + " g",
                   {"pitch_angle"});

  for (const auto& [name, a] : {std::pair{"front", lt.front}, std::pair{"rear", lt.rear}})
    if (a.inner_wheel_load < 0.0)
      rep.warnings.push_back(std::string("the inner ") + name + " wheel lifts at " + ay +
                             " g: the load transfer exceeds its static load");
  rep.tables.push_back({"Lateral load transfer at " + ay + " g (onto the outer wheels)",
                        "load_transfer",
                        {{"@key", "axle"},
                         {"elastic", "elastic N"},
                         {"geometric", "geometric N"},
                         {"unsprung", "unsprung N"},
                         {"total", "total N"},
                         {"inner_wheel_load", "inner wheel N"},
                         {"outer_wheel_load", "outer wheel N"}}});
  AddAxle(rep, r.front, p.front);
  AddAxle(rep, r.rear, p.rear);
  for (const auto& note : r.notes) rep.warnings.push_back(note);
  rep.explanation = r.explanation;
  return rep;
}

}  // namespace chassis::cli::suspension_report
