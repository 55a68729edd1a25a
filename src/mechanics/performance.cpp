#include "chassis/mechanics/performance.hpp"

#include <algorithm>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/mechanics/axle_loads.hpp"
#include "chassis/mechanics/traction_limit.hpp"
#include "chassis/mechanics/tractive_effort.hpp"
#include "straight_line_model.hpp"

namespace chassis::mechanics {
namespace {


void CheckOptions(const PerformanceOptions& o) {
  ParameterChecker c;
  using units::Dimension;
  c.InRange("grade", o.road.grade, Range::Open(-kPi / 2.0, kPi / 2.0), Dimension::kAngle, "deg");
  c.InRange("wind", o.road.headwind, Range::Closed(-100.0, 100.0), Dimension::kSpeed, "km/h");
  c.InRange("cornering steer angle", o.road.cornering_steer_angle, Range::Closed(-kPi / 3.0, kPi / 3.0),
            Dimension::kAngle, "deg");
  c.InRange("points per gear", o.points_per_gear, Range::Closed(2.0, 10000.0), Dimension::kDimensionless, "");
  c.InRange("coast-down speed", o.coast_down_speed, Range::Positive(200.0), Dimension::kSpeed, "km/h");
  c.ThrowIfAny();
}

using detail::StraightLineModel;

// Drive force in N in a gear at a speed: full-load TE, capped by the traction limit when asked.
double DriveForce(const StraightLineModel& m, std::size_t gear, double speed, bool traction_limited) {
  const double te = m.TractiveEffort(gear, speed);
  if (!traction_limited) return te;
  return std::min(te, m.MaxDriveForce(speed));
}

// Steepest grade theta in rad (its tangent is the gradeability; -pi/2 when none) held at a steady speed with a given tractive effort, when the engine limits:
// TE - D + C_R L_aero = m g (C_R cos(theta) + sin(theta)), solved as sin(theta + phi) = X / (m g sqrt(1 + C_R^2)).
// `level` is the model of the analysis road with the grade set to 0.
// atan(C_R) of the last call: C_R + dC_R is the same at every speed but for rounding, so it is rarely recomputed.
struct SlopeCache {
  double c_r = -1.0, angle = 0.0;
  double operator()(double x) {
    if (x != c_r) {
      c_r = x;
      angle = std::atan(x);
    }
    return angle;
  }
};

double PowerLimitedGrade(const StraightLineModel& level, double te, double speed, SlopeCache& atan_of) {
  const ResistanceBreakdown r0 = level.Breakdown(speed);
  const double weight = level.weight();
  const double lift = weight - r0.normal_load;
  const double c_r = r0.rolling / std::max(r0.normal_load, 1e-9);  // C_R + dC_R as applied at this speed
  const double x = te - r0.aerodynamic + c_r * lift;
  const double s = x / (weight * std::sqrt(1.0 + c_r * c_r));
  if (s <= 0.0) return -kPi / 2.0;
  return std::min(std::asin(std::min(s, 1.0)) - atan_of(c_r), kPi / 2.0 - 1e-9);
}

// TopSpeedInGear on a model of the analysis road.
TopSpeed TopSpeedOf(const StraightLineModel& m, std::size_t gear, bool traction_limited) {
  const double max_speed = m.redline_speed(gear);
  auto surplus = [&](double s) { return DriveForce(m, gear, s, traction_limited) - m.Resistance(s); };
  TopSpeed out;
  out.gear = static_cast<int>(gear) + 1;
  if (surplus(max_speed * (1.0 - 1e-12)) >= 0.0) {
    out.speed = max_speed;
    out.redline_limited = true;
    return out;
  }
  // Scan down from the redline for the highest speed with a surplus, then bisect the crossing.
  const int n = 200;
  const double lowest = 0.0;
  double hi = max_speed;
  for (int i = n - 1; i >= 0; --i) {
    const double s = lowest + (max_speed - lowest) * i / n;
    if (surplus(s) >= 0.0) {
      double lo = s;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (surplus(mid) >= 0.0 ? lo : hi) = mid;
      }
      out.speed = lo;
      return out;
    }
    hi = s;
  }
  return out;  // cannot hold any speed in this gear
}

}  // namespace

TopSpeed TopSpeedInGear(const Vehicle& v, std::size_t gear, const PerformanceOptions& o) {
  return TopSpeedOf(StraightLineModel(v, o.road), gear, o.traction_limited);
}

namespace detail {

void CheckPerformanceOptions(const PerformanceOptions& o) { CheckOptions(o); }

PerformanceResult AnalysePerformance(const StraightLineModel& m, const PerformanceOptions& o) {
  const Vehicle& v = m.vehicle();
  RoadConditions level_road = o.road;
  level_road.grade = 0.0;
  const StraightLineModel level(v, level_road);
  PerformanceResult result;
  Explanation* ex = o.explain ? &result.explanation : nullptr;
  const std::size_t n_gears = v.powertrain.gear_ratios.size();
  const double r = v.tyres.rolling_radius;

  if (ex) {
    ex->Section("Tractive effort and road speed (book section 1.3.1)");
    const double w_peak = v.powertrain.torque_curve.is_motor ? 0.0 : v.powertrain.torque_curve.PeakTorqueSpeed();
    const double t_peak = v.powertrain.torque_curve(w_peak);
    ex->Add({"Tractive effort at peak torque in gear 1", "book Eq. 1.1", "TE = T_e n_g n_d eta / r",
             {{"T_e", t_peak, "N m"}, {"n_g", v.powertrain.gear_ratios[0], ""}, {"n_d", v.powertrain.final_drive, ""},
              {"eta", v.powertrain.efficiency, ""}, {"r", r, "m"}},
             {"TE", TractiveEffort(t_peak, OverallRatio(v, 0), v.powertrain.efficiency, r), "N"}, ""});
    ex->Add({"Road speed at the redline in the top gear",
             "book Eq. 1.2",
             "v = 2 pi N_e r / (n_g n_d)",
             {{"N_e", v.powertrain.redline * 60.0 / (2.0 * kPi), "rpm"},
              {"r", r, "m"},
              {"n_g", v.powertrain.gear_ratios.back(), ""},
              {"n_d", v.powertrain.final_drive, ""}},
             Shown("v", RoadSpeed(v.powertrain.redline, OverallRatio(v, n_gears - 1), r),
                   units::Dimension::kSpeed, "km/h"),
             ""});
    ex->Add({"Effective mass in gear 1", "book Eq. 1.8",
             v.mass.rotating_mass_factor ? "m_eff = factor m"
             : v.inertia                 ? "m_eff = m + 4 I_w / r^2 + I_e (n_g n_d)^2 eta / r^2"
                                         : "m_eff = (1.04 + 0.0025 (n_g n_d)^2) m (Wong)",
             {{"m", v.mass.total, "kg"}, {"n_g n_d", OverallRatio(v, 0), ""}},
             {"m_eff", EffectiveMass(v, 0), "kg"}, ""});
  }

  // Per gear: the TE curve, its best acceleration and its steepest grade.
  for (std::size_t g = 0; g < n_gears; ++g) {
    GearPerformance gp;
    gp.gear = static_cast<int>(g) + 1;
    gp.overall_ratio = OverallRatio(v, g);
    gp.effective_mass = EffectiveMass(v, g);
    const GearSpeedRange range = SpeedRangeInGear(v, g);
    gp.min_speed = range.min_speed;
    gp.max_speed = range.max_speed;
    double best_grade = -1.0, best_grade_speed = 0.0, best_grade_te = 0.0, best_theta = -kPi / 2.0;
    if (o.keep_curves) gp.curve.reserve(static_cast<std::size_t>(o.points_per_gear));
    SlopeCache slope_cache;
    for (int i = 0; i < o.points_per_gear; ++i) {
      const double s = range.min_speed + (range.max_speed - range.min_speed) * i / (o.points_per_gear - 1);
      GearPoint p;
      p.speed = s;
      p.engine_speed = m.EngineSpeed(g, s);
      p.tractive_effort = m.TractiveEffort(g, s);
      const double tr = m.Resistance(s);
      const TractionLimit grip = m.Traction(s, tr);
      p.drive_force = o.traction_limited ? std::min(p.tractive_effort, grip.max_drive_force) : p.tractive_effort;
      p.resistance = tr;
      p.acceleration =
          m.Drive(p.tractive_effort, m.effective_mass(g, m.ClutchSlipping(g, s)), tr, grip, o.traction_limited)
              .acceleration;
      gp.max_tractive_effort = std::max(gp.max_tractive_effort, p.tractive_effort);
      if (i == 0 || p.acceleration > gp.max_acceleration) {
        gp.max_acceleration = p.acceleration;
        gp.max_acceleration_speed = s;
      }
      // The angle decides (tan is increasing): one tangent per gear instead of one per point.
      const double theta = PowerLimitedGrade(level, p.tractive_effort, s, slope_cache);
      if (theta > best_theta && theta > -kPi / 4.0) {  // a grade above -100 %, as tan(theta) > -1 before
        best_theta = theta;
        best_grade_speed = s;
        best_grade_te = p.tractive_effort;
      }
      if (o.keep_curves) gp.curve.push_back(p);
    }
    if (best_theta > -kPi / 2.0) {
      const double grade = std::tan(best_theta);
      if (grade > best_grade) best_grade = grade;
    }
    // The tyres may not transmit the TE the engine gives on that grade: then the steepest grade is where the
    // traction limit meets the resistance, found by bisection on the grade at the same speed.
    gp.gradeability_limited_by = "power";
    if (best_grade > 0.0 && o.traction_limited) {
      auto surplus = [&](double tan_theta) {
        RoadConditions road = o.road;
        road.grade = std::atan(tan_theta);
        const double limit =
            DriveTractionLimit(v, ContactPatchMass(v), best_grade_speed, road, v.tyres.friction).max_drive_force;
        return std::min(best_grade_te, limit) - TractiveResistance(v, best_grade_speed, road).total;
      };
      if (surplus(best_grade) < -1e-9 * v.mass.total) {
        double lo = 0.0, hi = best_grade;
        if (surplus(lo) < 0.0) {
          best_grade = 0.0;
        } else {
          for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (lo + hi);
            (surplus(mid) >= 0.0 ? lo : hi) = mid;
          }
          best_grade = lo;
        }
        gp.gradeability_limited_by = "traction";
      }
    }
    gp.max_gradeability = std::max(best_grade, 0.0);
    gp.max_gradeability_speed = best_grade_speed;
    result.gears.push_back(std::move(gp));
  }

  // Top speed: the highest steady speed over all gears.
  for (std::size_t g = 0; g < n_gears; ++g) {
    const TopSpeed ts = TopSpeedOf(m, g, o.traction_limited);
    if (ts.speed > result.top_speed.speed) result.top_speed = ts;
  }
  if (ex) {
    ex->Section("Top speed: TE = TR (book Eq. 1.7, Fig. 1.9)");
    const double vt = result.top_speed.speed;
    TractiveResistance(v, vt, o.road, ex);
    ex->Add({"Top speed",
             "book Fig. 1.9",
             result.top_speed.redline_limited ? "v_max = v(redline), TE > TR there" : "TE(v_max) = TR(v_max)",
             {{"gear", static_cast<double>(result.top_speed.gear), ""},
              {"TE",
               result.top_speed.gear > 0 ? DriveForce(m, static_cast<std::size_t>(result.top_speed.gear - 1),
                                                      vt, o.traction_limited)
                                         : 0.0,
               "N"}},
             Shown("v_max", vt, units::Dimension::kSpeed, "km/h"),
             ""});
    const GearPerformance& first = result.gears.front();
    ex->Section("Gradeability in gear 1");
    ex->Add({"Steepest steady grade", "book Eq. 1.7 with a = 0",
             "TE - D = m g (C_R cos(theta) + sin(theta))",
             {{"TE", first.max_tractive_effort, "N"}, {"m", v.mass.total, "kg"}, {"C_R", v.tyres.rolling_resistance, ""}},
             {"tan(theta)", first.max_gradeability * 100.0, "%"},
             "limited by " + first.gradeability_limited_by +
                 (first.gradeability_limited_by == "traction" ? " (mu N of the driven axle on the grade)" : "")});
  }

  // Resistance curve from rest to 10 % beyond the fastest speed the gearing allows.
  const double v_end = 1.1 * std::max(result.top_speed.speed, result.gears.back().max_speed);
  if (o.keep_curves) {
    result.resistance_curve.reserve(61);
    for (int i = 0; i <= 60; ++i) result.resistance_curve.push_back(m.Breakdown(v_end * i / 60.0));
  }

  if (o.simulate_run) {
    AccelerationRunOptions run = o.run;
    run.road = o.road;
    run.traction_limited = o.traction_limited;
    run.keep_trace = o.keep_curves;
    result.run = SimulateAcceleration(m, run, ex);
  }
  CoastDownOptions coast;
  coast.road = level_road;  // a coast-down is run on the level
  coast.keep_curve = o.keep_curves;
  result.coast_down = SimulateCoastDown(level, o.coast_down_speed, coast, ex);
  return result;
}

}  // namespace detail

PerformanceResult AnalysePerformance(const Vehicle& v, const PerformanceOptions& o) {
  ValidateVehicle(v);
  CheckOptions(o);
  return detail::AnalysePerformance(StraightLineModel(v, o.road), o);
}

}  // namespace chassis::mechanics
