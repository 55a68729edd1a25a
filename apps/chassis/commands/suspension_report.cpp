#include "suspension_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "chassis/core/constants.hpp"
#include "chassis/suspension/corner_geometry.hpp"
#include "chassis/suspension/damper.hpp"

namespace chassis::cli::suspension_report {
namespace {

using suspension::AxleAnalysis;
using suspension::CornerGeometry;
using suspension::HeavePoint;

constexpr double kDeg = 180.0 / kPi;
constexpr double kMm = 1000.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json Opt(const std::optional<double>& v, double scale = 1.0) {
  return v ? nlohmann::json(*v * scale) : nlohmann::json(nullptr);
}
double Or(const std::optional<double>& v, double scale = 1.0) { return v ? *v * scale : kNaN; }

// The wheel geometry of one position, keys with units.
nlohmann::json GeometryJson(const CornerGeometry& g) {
  nlohmann::json j;
  j["camber_deg"] = g.camber * kDeg;
  j["toe_deg"] = g.toe * kDeg;
  j["castor_deg"] = Opt(g.castor, kDeg);
  j["kpi_deg"] = Opt(g.kingpin_inclination, kDeg);
  j["scrub_radius_mm"] = Opt(g.kingpin_offset, kMm);
  j["kingpin_offset_hub_mm"] = Opt(g.kingpin_offset_hub, kMm);
  j["castor_trail_mm"] = Opt(g.castor_trail, kMm);
  j["camber_gain_deg_per_m"] = g.camber_gain * kDeg;
  j["bump_steer_deg_per_m"] = g.bump_steer * kDeg;
  j["motion_ratio_spring"] = Opt(g.spring_motion_ratio);
  j["motion_ratio_damper"] = Opt(g.damper_motion_ratio);
  j["motion_ratio_bar"] = Opt(g.bar_motion_ratio);
  j["contact_patch_mm"] = {g.contact_patch.x * kMm, g.contact_patch.y * kMm, g.contact_patch.z * kMm};
  j["wheel_centre_mm"] = {g.wheel_centre.x * kMm, g.wheel_centre.y * kMm, g.wheel_centre.z * kMm};
  j["instant_centre_front_view_mm"] = g.front_view_ic
                                          ? nlohmann::json{g.front_view_ic->a * kMm, g.front_view_ic->z * kMm}
                                          : nlohmann::json(nullptr);
  j["instant_centre_side_view_mm"] = g.side_view_ic
                                         ? nlohmann::json{g.side_view_ic->a * kMm, g.side_view_ic->z * kMm}
                                         : nlohmann::json(nullptr);
  return j;
}

void AddAxle(Report& rep, const AxleAnalysis& a, const suspension::AxleSuspension& p) {
  const auto& rates = a.rates;
  nlohmann::json j;
  j["type"] = suspension::LinkageTypeName(a.type);
  j["roll_centre_height_mm"] = rates.roll_centre_height * kMm;
  j["roll_stiffness_N_m_deg"] = rates.roll_stiffness / kDeg;
  j["spring_roll_stiffness_N_m_deg"] = rates.spring_roll_stiffness / kDeg;
  j["bar_roll_stiffness_N_m_deg"] = rates.bar_roll_stiffness / kDeg;
  j["beam_roll_stiffness_N_m_deg"] = rates.beam_roll_stiffness / kDeg;
  j["bar_torsional_stiffness_N_m_rad"] = Opt(rates.bar_torsional_stiffness);
  j["spring_rate_N_mm"] = Opt(rates.spring_rate, 1.0 / kMm);
  j["motion_ratio_spring"] = Opt(rates.spring_motion_ratio);
  j["motion_ratio_bar"] = Opt(rates.bar_motion_ratio);
  j["wheel_rate_N_mm"] = rates.wheel_rate / kMm;
  j["ride_rate_N_mm"] = Opt(rates.ride_rate, 1.0 / kMm);
  j["sprung_corner_mass_kg"] = rates.sprung_corner_mass;
  j["natural_frequency_Hz"] = Opt(rates.natural_frequency);
  j["unsprung_mass_kg"] = p.unsprung_mass;
  j["unsprung_cg_height_mm"] = rates.unsprung_cg_height * kMm;
  j["damper_coefficient_N_s_m"] = Opt(rates.damper_coefficient);
  j["motion_ratio_damper"] = Opt(rates.damper_motion_ratio);
  j["damping_ratio"] = Opt(rates.damping_ratio);
  j["wheel_rate_for_target_N_mm"] = Opt(rates.wheel_rate_for_target, 1.0 / kMm);
  j["spring_rate_for_target_N_mm"] = Opt(rates.spring_rate_for_target, 1.0 / kMm);
  if (p.damper) {
    // The damper's characteristic, force against velocity at the damper (compression positive).
    Curve dc{a.name + "-damper",
             "Damper force against velocity (compression +), " + a.name,
             {"velocity_m_s", "force_N"},
             {},
             0,
             {1},
             "N"};
    nlohmann::json jd = nlohmann::json::array();
    for (int i = -20; i <= 20; ++i) {
      const double vel = 0.05 * i;
      const double f = suspension::DamperForce(*p.damper, vel);
      dc.rows.push_back({vel, f});
      jd.push_back({{"velocity_m_s", vel}, {"force_N", f}});
    }
    j["damper_curve"] = jd;
    rep.curves.push_back(std::move(dc));
  }

  TextTable t{
      "Axle: " + a.name + " (" + suspension::LinkageTypeName(a.type) + ")", {"quantity", "value"}, {}};
  auto row = [&](const std::string& what, double v, const std::string& unit, int digits = 4) {
    if (std::isfinite(v)) t.rows.push_back({what, Cell(v, digits) + (unit.empty() ? "" : " " + unit)});
  };
  row("roll centre height", rates.roll_centre_height * kMm, "mm");
  row("spring motion ratio", Or(rates.spring_motion_ratio), "");
  row("wheel rate", rates.wheel_rate / kMm, "N/mm");
  row("ride rate", Or(rates.ride_rate, 1.0 / kMm), "N/mm");
  row("natural frequency", Or(rates.natural_frequency), "Hz", 3);
  row("damping ratio", Or(rates.damping_ratio), "", 3);
  row("wheel rate for the target frequency", Or(rates.wheel_rate_for_target, 1.0 / kMm), "N/mm");
  row("spring rate for the target frequency", Or(rates.spring_rate_for_target, 1.0 / kMm), "N/mm");
  row("roll stiffness, springs", rates.spring_roll_stiffness / kDeg, "N m/deg");
  row("roll stiffness, anti-roll bar", rates.bar_roll_stiffness / kDeg, "N m/deg");
  if (rates.beam_roll_stiffness > 0.0)
    row("roll stiffness, twist beam", rates.beam_roll_stiffness / kDeg, "N m/deg");
  row("roll stiffness, total", rates.roll_stiffness / kDeg, "N m/deg");

  if (a.kinematics) {
    const auto& k = *a.kinematics;
    const CornerGeometry& g = k.design;
    j["design"] = GeometryJson(g);
    row("camber", g.camber * kDeg, "deg", 3);
    row("toe (toe-in +)", g.toe * kDeg, "deg", 3);
    row("castor", Or(g.castor, kDeg), "deg", 3);
    row("kingpin inclination", Or(g.kingpin_inclination, kDeg), "deg", 3);
    row("scrub radius (kingpin offset at ground)", Or(g.kingpin_offset, kMm), "mm");
    row("castor trail", Or(g.castor_trail, kMm), "mm");
    row("camber gain", g.camber_gain * kDeg / kMm, "deg/mm", 3);
    row("bump steer", g.bump_steer * kDeg / kMm, "deg/mm", 3);

    nlohmann::json curve = nlohmann::json::array();
    Curve heave{a.name + "-heave",
                "Bump (+) and rebound (-) of both wheels: the " + a.name + " left wheel's geometry",
                {"travel_mm", "camber_deg", "toe_deg", "roll_centre_height_mm", "track_change_mm",
                 "motion_ratio_spring", "castor_deg", "kpi_deg", "scrub_radius_mm", "castor_trail_mm",
                 "wheelbase_change_mm", "wheel_rate_N_mm"},
                {},
                0,
                {1, 2},
                "deg"};
    for (std::size_t i = 0; i < k.heave.size(); ++i) {
      const HeavePoint& h = k.heave[i];
      const double rate = i < a.wheel_rate_curve.size() ? a.wheel_rate_curve[i] / kMm : kNaN;
      nlohmann::json p = GeometryJson(h.geometry);
      p["travel_mm"] = h.travel * kMm;
      p["roll_centre_height_mm"] = h.roll_centre_height * kMm;
      p["track_change_mm"] = h.track_change * kMm;
      p["wheelbase_change_mm"] = h.wheelbase_change * kMm;
      p["wheel_rate_N_mm"] = std::isfinite(rate) ? nlohmann::json(rate) : nlohmann::json(nullptr);
      curve.push_back(p);
      const auto& q = h.geometry;
      heave.rows.push_back({h.travel * kMm, q.camber * kDeg, q.toe * kDeg, h.roll_centre_height * kMm,
                            h.track_change * kMm, Or(q.spring_motion_ratio), Or(q.castor, kDeg),
                            Or(q.kingpin_inclination, kDeg), Or(q.kingpin_offset, kMm),
                            Or(q.castor_trail, kMm), h.wheelbase_change * kMm, rate});
    }
    rep.json["curves"][a.name] = curve;
    rep.curves.push_back(std::move(heave));

    nlohmann::json roll = nlohmann::json::array();
    Curve rc{a.name + "-roll",
             "Body roll (left side up +): the " + a.name + " roll centre",
             {"roll_deg", "roll_centre_height_mm", "roll_centre_lateral_mm", "camber_left_deg",
              "camber_right_deg"},
             {},
             0,
             {1, 2},
             "mm"};
    for (const auto& r : k.roll) {
      const double h = r.roll_centre ? r.roll_centre->height * kMm : kNaN,
                   y = r.roll_centre ? r.roll_centre->y * kMm : kNaN;
      roll.push_back(
          {{"roll_deg", r.roll_angle * kDeg},
           {"travel_left_mm", r.travel_left * kMm},
           {"travel_right_mm", r.travel_right * kMm},
           {"roll_centre_height_mm", std::isfinite(h) ? nlohmann::json(h) : nlohmann::json(nullptr)},
           {"roll_centre_lateral_mm", std::isfinite(y) ? nlohmann::json(y) : nlohmann::json(nullptr)},
           {"camber_left_deg", r.camber_left * kDeg},
           {"camber_right_deg", r.camber_right * kDeg}});
      rc.rows.push_back({r.roll_angle * kDeg, h, y, r.camber_left * kDeg, r.camber_right * kDeg});
    }
    rep.json["roll_curves"][a.name] = roll;
    rep.curves.push_back(std::move(rc));

    if (!k.steer.empty()) {
      nlohmann::json steer = nlohmann::json::array();
      Curve sc{a.name + "-steer",
               "Rack travel (to the left +): road-wheel angles and the left "
               "wheel's steering geometry",
               {"rack_mm", "steer_left_deg", "steer_right_deg", "camber_left_deg", "castor_deg", "kpi_deg",
                "scrub_radius_mm", "castor_trail_mm"},
               {},
               0,
               {1, 2},
               "deg"};
      for (const auto& s : k.steer) {
        const auto& q = s.left;
        nlohmann::json p = GeometryJson(q);
        p["rack_mm"] = s.rack * kMm;
        p["steer_left_deg"] = s.steer_left * kDeg;
        p["steer_right_deg"] = s.steer_right * kDeg;
        steer.push_back(p);
        sc.rows.push_back({s.rack * kMm, s.steer_left * kDeg, s.steer_right * kDeg, q.camber * kDeg,
                           Or(q.castor, kDeg), Or(q.kingpin_inclination, kDeg), Or(q.kingpin_offset, kMm),
                           Or(q.castor_trail, kMm)});
      }
      rep.json["steer_curves"][a.name] = steer;
      rep.curves.push_back(std::move(sc));
    }

    // A few rows of the heave curve for people.
    TextTable c{"Bump and rebound, " + a.name + " (left wheel)",
                {"travel mm", "camber deg", "toe deg", "roll centre mm", "track change mm", "MR spring"},
                {}};
    const std::size_t n = k.heave.size(), step = std::max<std::size_t>(1, (n - 1) / 8);
    for (std::size_t i = 0; i < n; i += step) {
      const auto& h = k.heave[i];
      c.rows.push_back({Cell(h.travel * kMm, 3), Cell(h.geometry.camber * kDeg, 3),
                        Cell(h.geometry.toe * kDeg, 3), Cell(h.roll_centre_height * kMm, 3),
                        Cell(h.track_change * kMm, 3),
                        h.geometry.spring_motion_ratio ? Cell(*h.geometry.spring_motion_ratio, 3) : "-"});
    }
    rep.tables.push_back(std::move(t));
    rep.tables.push_back(std::move(c));
  } else {
    rep.tables.push_back(std::move(t));
  }
  rep.json["axles"][a.name] = j;

  if (!a.member_forces.empty()) {
    nlohmann::json cases = nlohmann::json::array();
    TextTable mf{
        "Member forces, " + a.name + " (N; links: tension +, springs: compression +)", {"member"}, {}};
    for (const auto& c : a.member_forces) mf.header.push_back(c.load.name);
    // Rows by member name: every case lists the same members, the bump-stop case one more.
    std::vector<std::string> names;
    for (const auto& c : a.member_forces)
      for (const auto& m : c.members)
        if (std::find(names.begin(), names.end(), m.member) == names.end()) names.push_back(m.member);
    for (const auto& name : names) {
      std::vector<std::string> cells{name};
      for (const auto& c : a.member_forces) {
        std::string cell = "-";
        for (const auto& m : c.members)
          if (m.member == name) cell = Cell(m.axial);
        cells.push_back(cell);
      }
      mf.rows.push_back(std::move(cells));
    }
    for (const auto& c : a.member_forces) {
      nlohmann::json members = nlohmann::json::array();
      for (const auto& m : c.members)
        members.push_back({{"member", m.member},
                           {m.moment ? "moment_N_m" : "axial_N", m.axial},
                           {"force_N", {m.force.x, m.force.y, m.force.z}},
                           {"point_mm", {m.point.x * kMm, m.point.y * kMm, m.point.z * kMm}}});
      cases.push_back({{"case", c.load.name},
                       {"load_N", {c.load.force.x, c.load.force.y, c.load.force.z}},
                       {"load_at", c.load.at_wheel_centre ? "wheel_centre" : "contact_patch"},
                       {"bump_stop_N", c.load.bump_stop_force},
                       {"members", members},
                       {"force_residual_N", c.force_residual},
                       {"moment_residual_N_m", c.moment_residual}});
    }
    rep.json["member_forces"][a.name] = cases;
    rep.tables.push_back(std::move(mf));
  }
}

nlohmann::json TransferJson(const suspension::AxleLoadTransfer& t) {
  return {{"elastic_N", t.elastic},
          {"geometric_N", t.geometric},
          {"unsprung_N", t.unsprung},
          {"total_N", t.total},
          {"static_wheel_load_N", t.static_wheel_load},
          {"outer_wheel_load_N", t.outer_wheel_load},
          {"inner_wheel_load_N", t.inner_wheel_load},
          {"roll_stiffness_share", t.roll_stiffness_share}};
}

}  // namespace

Report BuildReport(const mechanics::Vehicle& v, const suspension::SuspensionParameters& p,
                   const suspension::SuspensionResult& r, const suspension::SuspensionOptions& o) {
  Report rep;
  rep.title = "Suspension of " + v.name;
  const auto& lt = r.load_transfer;
  const double g = kStandardGravity;
  auto& j = rep.json;
  j["vehicle"] = v.name;
  j["lateral_acceleration_g"] = o.lateral_acceleration / g;
  j["longitudinal_acceleration_g"] = o.longitudinal_acceleration / g;
  j["roll_gradient_deg_g"] = lt.roll_gradient * g * kDeg;
  j["roll_angle_deg"] = lt.roll_angle * kDeg;
  j["sprung_mass_kg"] = lt.sprung.mass;
  j["sprung_cg_height_mm"] = lt.sprung.cg_height * kMm;
  j["roll_axis_height_mm"] = lt.roll_axis_height * kMm;
  j["roll_moment_arm_mm"] = lt.roll_moment_arm * kMm;
  j["roll_stiffness_front_share"] = lt.front.roll_stiffness_share;
  j["load_transfer"] = {{"front", TransferJson(lt.front)}, {"rear", TransferJson(lt.rear)}};
  const auto& ap = r.anti_pitch;
  j["anti_dive_pct"] = ap.anti_dive * 100.0;
  j["anti_lift_rear_pct"] = ap.anti_lift_rear * 100.0;
  j["anti_squat_pct"] = ap.anti_squat * 100.0;
  j["anti_lift_front_pct"] = ap.anti_lift_front * 100.0;
  j["anti_dive_for_zero_pitch_pct"] = ap.zero_pitch_anti_dive * 100.0;
  j["brake_front_share"] = r.brake_front_share;
  j["pitch_gradient_braking_deg_g"] = ap.pitch_per_braking * g * kDeg;
  j["pitch_gradient_acceleration_deg_g"] = ap.pitch_per_acceleration * g * kDeg;
  j["pitch_angle_deg"] = r.pitch_angle * kDeg;
  j["notes"] = r.notes;

  AddSummary(rep, "Roll gradient", lt.roll_gradient * g * kDeg, "deg/g", 3);
  AddSummary(rep, "Roll angle at " + Cell(o.lateral_acceleration / g, 3) + " g", lt.roll_angle * kDeg, "deg",
             3);
  AddSummary(rep, "Roll stiffness front share", lt.front.roll_stiffness_share * 100.0, "%", 3);
  // Static tyre loads (book Sect. 3.1.6): the corner weights at rest.
  rep.summary.emplace_back("Corner weights at rest", Cell(lt.front.static_wheel_load / g) + " kg front, " +
                                                         Cell(lt.rear.static_wheel_load / g) +
                                                         " kg rear (each wheel)");
  j["corner_weights_kg"] = {{"front", lt.front.static_wheel_load / g},
                            {"rear", lt.rear.static_wheel_load / g}};
  AddSummary(rep, "Load transfer front", lt.front.total, "N");
  AddSummary(rep, "Load transfer rear", lt.rear.total, "N");
  AddSummary(rep, "Anti-dive (front)", ap.anti_dive * 100.0, "%", 3);
  AddSummary(rep, "Anti-squat (rear)", ap.anti_squat * 100.0, "%", 3);
  AddSummary(rep,
             std::string(o.longitudinal_acceleration < 0 ? "Pitch (nose down) at " : "Pitch (nose up) at ") +
                 Cell(o.longitudinal_acceleration / g, 3) + " g",
             r.pitch_angle * kDeg, "deg", 3);

  TextTable t{
      "Lateral load transfer at " + Cell(o.lateral_acceleration / g, 3) + " g (onto the outer wheels)",
      {"axle", "elastic N", "geometric N", "unsprung N", "total N", "inner wheel N", "outer wheel N"},
      {}};
  for (const auto& [name, a] : {std::pair{"front", lt.front}, std::pair{"rear", lt.rear}})
    t.rows.push_back({name, Cell(a.elastic), Cell(a.geometric), Cell(a.unsprung), Cell(a.total),
                      Cell(a.inner_wheel_load), Cell(a.outer_wheel_load)});
  rep.tables.push_back(std::move(t));
  for (const auto& [name, a] : {std::pair{"front", lt.front}, std::pair{"rear", lt.rear}})
    if (a.inner_wheel_load < 0.0)
      rep.warnings.push_back(std::string("the inner ") + name + " wheel lifts at " +
                             Cell(o.lateral_acceleration / g, 3) +
                             " g: the load transfer exceeds its static load");
  AddAxle(rep, r.front, p.front);
  AddAxle(rep, r.rear, p.rear);
  for (const auto& note : r.notes) rep.warnings.push_back(note);
  rep.explanation = r.explanation;
  return rep;
}

}  // namespace chassis::cli::suspension_report
