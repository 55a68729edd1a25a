// chassis spring from-wheel-rate: the spring curve (force and rate against compression) that gives a target
// wheel-rate curve through a constant or kinematic motion ratio (book section 3.9).

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/suspension/kinematic_sweep.hpp"
#include "chassis/suspension/wheel_rate_curve.hpp"
#include "common.hpp"
#include "spring_cli.hpp"

namespace chassis::cli::spring_cli {
namespace {

using units::Dimension;

struct Args {
  CommonArgs common;
  std::string wheel_rate, frequency, corner_mass, axle;
  double motion_ratio = 0.0;
  bool motion_ratio_given = false;
  std::string bump, rebound;
  int points = 33;
};

// The motion-ratio curve of a vehicle's axle from its kinematic sweep, and the axle's travel and sprung
// corner mass (the axle's static share of the vehicle mass, m (L - a) / L at the front and m a / L at the
// rear, per wheel, less the unsprung mass of the wheel).
struct AxleCurve {
  std::vector<suspension::MotionRatioPoint> motion_ratio;
  double bump = 0.0, rebound = 0.0, sprung_corner_mass = 0.0;
  std::string label;
};

AxleCurve FromVehicle(const Args& a) {
  const auto file = LoadVehicle(a.common);
  if (!file.suspension)
    throw InputError(file.source +
                     " has no [suspension.front] and [suspension.rear] sections: use --motion-ratio");
  const bool front = a.axle == "front";
  const suspension::AxleSuspension& s = front ? file.suspension->front : file.suspension->rear;
  if (s.type == suspension::LinkageType::kLumped)
    throw InputError(file.source + ": the " + a.axle +
                     " axle is lumped (no hardpoints, no kinematic motion ratio): use --motion-ratio");
  suspension::SweepOptions o;
  o.heave_points = 65;
  o.front_axle = front;
  std::optional<suspension::KinematicSweep> sweep;
  try {
    sweep = suspension::SweepKinematics(s, a.axle, o);
  } catch (const SolverError& e) {
    throw InputError(file.source + ": " + e.what());
  }
  AxleCurve c;
  for (const auto& h : sweep->heave) {
    if (!h.geometry.spring_motion_ratio)
      throw InputError(file.source + ": the " + a.axle +
                       " axle has no spring_lower/spring_upper: no kinematic "
                       "motion ratio (use --motion-ratio)");
    c.motion_ratio.push_back({h.travel, *h.geometry.spring_motion_ratio});
  }
  c.bump = s.bump_travel;
  c.rebound = s.rebound_travel;
  const auto& v = file.vehicle;
  const double share = front ? mechanics::CgToRearAxle(v) : v.mass.cg_to_front_axle;
  c.sprung_corner_mass = v.mass.total * share / v.dimensions.wheelbase / 2.0 - s.unsprung_mass;
  c.label = file.source + " " + a.axle + " (" + sweep->label + ")";
  return c;
}

Report BuildReport(const suspension::SpringCurveResult& r, const std::string& title,
                   const std::string& target) {
  Report rep;
  rep.title = title;
  const suspension::SpringCurvePoint* design = &r.points.front();
  for (const auto& p : r.points)
    if (std::abs(p.travel) < std::abs(design->travel)) design = &p;
  rep.summary.push_back({"Target", target});
  AddSummary(rep, "Motion ratio at design", design->motion_ratio);
  AddSummary(rep, "Spring rate at design", design->spring_rate / 1000.0, "N/mm");
  AddSummary(rep, "Spring force at design", design->spring_force, "N");
  AddSummary(rep, "Spring rate at full rebound", r.points.front().spring_rate / 1000.0, "N/mm");
  AddSummary(rep, "Spring rate at full bump", r.points.back().spring_rate / 1000.0, "N/mm");
  AddSummary(rep, "Spring travel over the curve",
             (r.points.back().compression - r.points.front().compression) * 1000.0, "mm");
  TextTable table{"Spring curve",
                  {"Wheel travel mm", "MR", "Compression mm", "Wheel force N", "Wheel rate N/mm",
                   "Spring force N", "Spring rate N/mm"},
                  {}};
  Curve cv{"spring",
           "Spring force and rate against compression for the target at the wheel",
           {"travel_mm", "motion_ratio", "motion_ratio_slope_1_m", "compression_mm", "wheel_force_N",
            "wheel_rate_N_mm", "spring_force_N", "spring_rate_N_mm"},
           {},
           3,
           {6, 7},
           "N, N/mm"};
  nlohmann::json points = nlohmann::json::array();
  bool negative = false;
  for (const auto& p : r.points) {
    const std::vector<double> row{p.travel * 1000.0,      p.motion_ratio,     p.motion_ratio_slope,
                                  p.compression * 1000.0, p.wheel_force,      p.wheel_rate / 1e3,
                                  p.spring_force,         p.spring_rate / 1e3};
    cv.rows.push_back(row);
    table.rows.push_back(
        {Cell(row[0]), Cell(row[1]), Cell(row[3]), Cell(row[4]), Cell(row[5]), Cell(row[6]), Cell(row[7])});
    nlohmann::json j;
    for (std::size_t i = 0; i < row.size(); ++i) j[cv.columns[i]] = row[i];
    points.push_back(j);
    negative = negative || p.spring_rate <= 0.0;
  }
  if (negative)
    rep.warnings.push_back(
        "the spring rate needed is zero or negative somewhere: the motion ratio rises too fast for "
        "this wheel-rate target (the lever alone is stiffer than the target)");
  auto& j = rep.json;
  j["target"] = target;
  j["motion_ratio_at_design"] = design->motion_ratio;
  j["spring_rate_at_design_N_mm"] = design->spring_rate / 1000.0;
  j["spring_force_at_design_N"] = design->spring_force;
  j["curve"] = points;
  rep.tables.push_back(std::move(table));
  rep.curves.push_back(std::move(cv));
  rep.explanation = r.explanation;
  return rep;
}

}  // namespace

void AddFromWheelRate(CLI::App* spring) {
  auto* t = spring->add_subcommand(
      "from-wheel-rate",
      "Spring curve for a target wheel-rate curve through the motion ratio: F_s = F_w / MR, "
      "k_s = (k_w - F_s dMR/dz) / MR^2 (book Sect. 3.9)");
  auto a = std::make_shared<Args>();
  t->add_option(
      "vehicle", a->common.vehicle_path,
      "Vehicle file whose --axle kinematics give the motion-ratio curve (instead of --motion-ratio)");
  t->add_option("--axle", a->axle, "Axle of the vehicle file: front or rear")
      ->check(CLI::IsMember({"front", "rear"}));
  auto* mr_option = t->add_option("--motion-ratio", a->motion_ratio,
                                  "Constant motion ratio MR (spring travel per wheel travel)");
  t->add_option("--wheel-rate", a->wheel_rate, "Constant target wheel rate, e.g. \"25 N/mm\"");
  t->add_option("--natural-frequency", a->frequency,
                "Target ride frequency on the wheel rate, constant with load (rising rate), e.g. \"1.3 Hz\"");
  t->add_option("--corner-mass", a->corner_mass,
                "Sprung mass on the wheel, e.g. \"350 kg\" (default with a vehicle file: its static share)");
  t->add_option("--bump", a->bump, "Bump travel of the curve (default: the axle's, else 80 mm)");
  t->add_option("--rebound", a->rebound, "Rebound travel of the curve (default: the axle's, else 80 mm)");
  t->add_option("--points", a->points, "Points of the curve, 2..10001")->capture_default_str();
  AddCommonOptions(t, a->common, false);
  t->callback([a, mr_option] {
    a->motion_ratio_given = mr_option->count() > 0;
    // Which target and which lever: each exactly once.
    if (a->wheel_rate.empty() == a->frequency.empty())
      throw InputError("give exactly one target: --wheel-rate or --natural-frequency");
    const bool vehicle = !a->common.vehicle_path.empty();
    if (vehicle == a->motion_ratio_given)
      throw InputError("give exactly one motion ratio: --motion-ratio or a vehicle file with --axle");
    if (vehicle && a->axle.empty()) throw InputError("a vehicle file needs --axle front or --axle rear");
    if (!vehicle && !a->axle.empty()) throw InputError("--axle " + a->axle + " needs a vehicle file");

    std::optional<AxleCurve> axle;
    std::vector<suspension::MotionRatioPoint> mr{{0.0, a->motion_ratio}};
    if (vehicle) {
      axle = FromVehicle(*a);
      mr = axle->motion_ratio;
    } else if (!(a->motion_ratio >= 0.05 && a->motion_ratio <= 3.0)) {
      throw InputError("--motion-ratio " + Cell(a->motion_ratio) + " is outside the allowed range [0.05, 3]");
    }
    const double bump = !a->bump.empty() ? ParseOption("--bump", a->bump, Dimension::kLength)
                        : axle           ? axle->bump
                                         : 0.08;
    const double rebound = !a->rebound.empty() ? ParseOption("--rebound", a->rebound, Dimension::kLength)
                           : axle              ? axle->rebound
                                               : 0.08;
    std::optional<double> mass;
    if (!a->corner_mass.empty())
      mass = ParseOption("--corner-mass", a->corner_mass, Dimension::kMass);
    else if (axle)
      mass = axle->sprung_corner_mass;
    if (mass && !(*mass > 0.0 && *mass <= 1e5))
      throw InputError((a->corner_mass.empty() ? std::string("the vehicle's sprung corner mass ")
                                               : "--corner-mass " + a->corner_mass + ": ") +
                       Cell(*mass) + " kg is outside the allowed range (0, 100000] kg");
    if (!(a->points >= 2 && a->points <= 10001))
      throw InputError("--points " + std::to_string(a->points) + " is outside [2, 10001]");
    auto travel_check = [&](const std::string& option, double v) {
      if (!(v >= 0.0 && v <= 0.5))
        throw InputError(option + ": " + Cell(v * 1000.0) + " mm is outside [0, 500] mm");
    };
    travel_check("--bump", bump);
    travel_check("--rebound", rebound);
    if (axle && (bump > axle->bump + 1e-9 || rebound > axle->rebound + 1e-9))
      throw InputError(
          std::string(bump > axle->bump + 1e-9 ? "--bump " + a->bump : "--rebound " + a->rebound) +
          " goes beyond the kinematic curve of " + axle->label + " (" + Cell(axle->rebound * 1000.0) +
          " mm rebound to " + Cell(axle->bump * 1000.0) + " mm bump: its rebound_travel and bump_travel)");

    std::vector<suspension::WheelTargetPoint> target;
    std::string target_text;
    if (!a->wheel_rate.empty()) {
      const double kw = ParseOption("--wheel-rate", a->wheel_rate, Dimension::kStiffness);
      const double load = mass ? *mass * kStandardGravity : 0.0;
      target = NamingOptions(
          {{"wheel rate", "--wheel-rate", a->wheel_rate},
           {"static wheel load", "--corner-mass", a->corner_mass}},
          [&] { return suspension::ConstantWheelRateTarget(kw, load, rebound, bump, a->points); });
      target_text = "wheel rate " + Cell(kw / 1000.0) + " N/mm";
    } else {
      if (!mass) throw InputError("--natural-frequency needs --corner-mass (or a vehicle file)");
      const double f = ParseOption("--natural-frequency", a->frequency, Dimension::kFrequency);
      target = NamingOptions(
          {{"natural frequency", "--natural-frequency", a->frequency},
           {"corner mass", "--corner-mass", a->corner_mass},
           {"static load", "--corner-mass", a->corner_mass}},
          [&] { return suspension::ConstantFrequencyWheelTarget(*mass, f, rebound, bump, a->points); });
      target_text = "natural frequency " + Cell(f, 3) + " Hz on " + Cell(*mass) + " kg";
    }
    const auto result = suspension::SpringCurveForWheelTarget(target, mr);
    Report rep = BuildReport(result,
                             "Spring curve for a " + target_text + " through " +
                                 (axle ? "the kinematic motion ratio of " + axle->label
                                       : "a motion ratio of " + Cell(a->motion_ratio)),
                             target_text);
    if (mass) {
      AddSummary(rep, "Sprung corner mass", *mass, "kg");
      rep.json["sprung_corner_mass_kg"] = *mass;
    } else {
      rep.json["sprung_corner_mass_kg"] = nullptr;
      rep.warnings.push_back(
          "no --corner-mass: the wheel and spring forces are counted from design (0 N there)");
    }
    Emit(rep, a->common);
  });
}

}  // namespace chassis::cli::spring_cli
