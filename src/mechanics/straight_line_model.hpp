#pragma once
// Private to the mechanics domain: the straight-line drive of one vehicle on one road, with everything that does not
// change along a run computed once (sin and cos of the grade, the cornering increase of C_R, the aerodynamic
// constants, the masses and ratios of each gear). Its functions give the numbers of TractiveResistance,
// DynamicAxleLoads (at a = 0), DriveTractionLimit, ApplyTractionLimit and FullLoadTractiveEffort, so that the analyses built on it (performance.cpp, acceleration_run.cpp,
// coasting.cpp, performance_variants.cpp) give the results of those public functions at a fraction of the cost.
// Products with precomputed quotients stand in for some divisions, so numbers agree to rounding (1e-15), not to
// the bit.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/mechanics/acceleration_run.hpp"
#include "chassis/mechanics/coasting.hpp"
#include "chassis/mechanics/drive_traction.hpp"
#include "chassis/mechanics/performance.hpp"
#include "chassis/mechanics/resistance.hpp"
#include "chassis/mechanics/traction_limit.hpp"
#include "chassis/mechanics/vehicle.hpp"

namespace chassis::mechanics::detail {

class StraightLineModel {
 public:
  /// @param v     a validated vehicle; it must outlive the model (the torque curve is read from it)
  /// @param road  grade, wind and cornering, checked as TractiveResistance checks them
  StraightLineModel(const Vehicle& v, const RoadConditions& road) : v_(v) {
    if (!(std::abs(road.grade) < kPi / 2.0)) throw InputError("grade must lie within +/-90 deg");
    if (!std::isfinite(road.headwind)) throw InputError("headwind must be a finite speed");
    if (!(std::abs(road.cornering_steer_angle) < kPi / 2.0))
      throw InputError("cornering steer angle must lie within +/-90 deg");
    const double m = v.mass.total;
    const auto& a = v.aero;
    headwind_ = road.headwind;
    gradient_ = GradientResistance(m, road.grade);
    normal_static_ = m * kStandardGravity * std::cos(road.grade);
    const double increase = CorneringResistanceIncrease(v.tyres.friction, road.cornering_steer_angle);
    c_r_rolling_ = v.tyres.rolling_resistance + increase;
    c_r_start_ = v.tyres.starting_resistance + increase;
    drag_ = 0.5 * a.air_density * a.drag_coefficient * a.frontal_area;
    lift_ = 0.5 * a.air_density * (a.lift_coefficient_front + a.lift_coefficient_rear) * a.frontal_area;
    lift_front_ = 0.5 * a.air_density * a.lift_coefficient_front * a.frontal_area;
    lift_rear_ = 0.5 * a.air_density * a.lift_coefficient_rear * a.frontal_area;
    h_a_ = a.centre_of_pressure_height;
    wheelbase_ = v.dimensions.wheelbase;
    cg_a_ = v.mass.cg_to_front_axle;
    cg_b_ = CgToRearAxle(v);
    cg_h_ = v.mass.cg_height;
    k_ = v.mass.total * v.mass.cg_height / v.dimensions.wheelbase;
    friction_ = v.tyres.friction;
    m_c_ = ContactPatchMass(v);
    m_neutral_ = EffectiveMassNeutral(v);
    share_front_ = DriveDistributionOf(v).front_share;
    front_static_ = (normal_static_ * cg_b_ - gradient_ * cg_h_) / wheelbase_;
    rear_static_ = (normal_static_ * cg_a_ + gradient_ * cg_h_) / wheelbase_;
    h_a_per_l_ = h_a_ / wheelbase_;
    inv_m_c_ = 1.0 / m_c_;
    inv_k_ = k_ > 0.0 ? 1.0 / k_ : 0.0;
    front_limit_ = AxleLine(-1.0, share_front_, m_c_);
    rear_limit_ = AxleLine(+1.0, 1.0 - share_front_, m_c_);
    const auto& p = v.powertrain;
    is_motor_ = p.torque_curve.is_motor;
    max_torque_ = p.torque_curve.max_torque;
    max_power_ = p.torque_curve.max_power;
    if (!is_motor_) {
      table_x_ = p.torque_curve.table.x();
      table_y_ = p.torque_curve.table.y();
      table_slope_.assign(table_x_.size(), 0.0);
      for (std::size_t i = 1; i < table_x_.size(); ++i)
        table_slope_[i] = (table_y_[i] - table_y_[i - 1]) / (table_x_[i] - table_x_[i - 1]);
    }
    radius_ = v.tyres.rolling_radius;
    efficiency_ = p.efficiency;
    redline_ = p.redline;
    gears_.resize(p.gear_ratios.size());
    for (std::size_t g = 0; g < gears_.size(); ++g) {
      Gear& x = gears_[g];
      x.ratio = OverallRatio(v, g);
      x.omega_per_speed = x.ratio / v.tyres.rolling_radius;
      x.force_per_torque = x.ratio * p.efficiency / v.tyres.rolling_radius;
      x.effective_mass = EffectiveMass(v, g, false);
      x.effective_mass_slipping = EffectiveMass(v, g, true);
      x.launch_speed = p.torque_curve.is_motor ? 0.0
                       : g > 0                 ? p.idle_speed
                       : p.launch_speed        ? *p.launch_speed
                                               : std::clamp(p.torque_curve.PeakTorqueSpeed(), p.idle_speed, p.redline);
      x.clutch_speed = p.torque_curve.is_motor || g > 0 ? 0.0 : RoadSpeed(x.launch_speed, x.ratio);
      x.redline_speed = RoadSpeed(p.redline, x.ratio);
    }
  }

  // --- resistances (book Eq. 1.7) ---
  double Resistance(double speed) const { return Breakdown(speed).total; }
  ResistanceBreakdown Breakdown(double speed) const {
    const double air_speed = speed + headwind_;
    const double lift = lift_ * air_speed * air_speed;
    ResistanceBreakdown r;
    r.speed = speed;
    r.gradient = gradient_;
    r.aerodynamic = drag_ * air_speed * std::abs(air_speed);
    r.normal_load = std::max(normal_static_ - lift, 0.0);
    r.rolling = r.normal_load * (speed == 0.0 ? c_r_start_ : c_r_rolling_);
    r.total = r.gradient + r.aerodynamic + r.rolling;
    return r;
  }

  // --- the traction limit of the driven axle(s) at a speed, for the contact-patch mass (DriveTractionLimit) ---
  TractionLimit Traction(double speed, double resistance) const {
    // DriveTractionLimit for the contact-patch mass, with the constant parts of the axle loads and of the two axle
    // limits F = A N_0 - B TR computed once.
    const double air_speed = speed + headwind_;
    const double v2 = air_speed * air_speed;
    const double drag = drag_ * air_speed * std::abs(air_speed);
    const double n_f = std::max(front_static_ - drag * h_a_per_l_ - lift_front_ * v2, 0.0);
    const double n_r = std::max(rear_static_ + drag * h_a_per_l_ - lift_rear_ * v2, 0.0);
    const double front = front_limit_.Of(n_f, resistance), rear = rear_limit_.Of(n_r, resistance);
    TractionLimit out;
    out.max_drive_force = std::max(std::min(front, rear), 0.0);
    out.acceleration = (out.max_drive_force - resistance) * inv_m_c_;
    if (k_ > 0.0 && out.acceleration > n_f * inv_k_) {
      out.front_lifts = true;
      out.acceleration = n_f * inv_k_;
      out.max_drive_force = resistance + m_c_ * out.acceleration;
    }
    return out;
  }
  TractionLimit Traction(double speed, double resistance, double mass) const {
    const double air_speed = speed + headwind_;
    const double drag = drag_ * air_speed * std::abs(air_speed);
    const double front_load =
        (normal_static_ * cg_b_ - gradient_ * cg_h_ - drag * h_a_) / wheelbase_ - lift_front_ * air_speed * air_speed;
    const double rear_load =
        (normal_static_ * cg_a_ + gradient_ * cg_h_ + drag * h_a_) / wheelbase_ - lift_rear_ * air_speed * air_speed;
    const double n_f = std::max(front_load, 0.0), n_r = std::max(rear_load, 0.0);
    const double front = AxleLimit(n_f, -1.0, share_front_, resistance, mass);
    const double rear = AxleLimit(n_r, +1.0, 1.0 - share_front_, resistance, mass);
    TractionLimit out;
    out.max_drive_force = std::max(std::min(front, rear), 0.0);
    out.acceleration = (out.max_drive_force - resistance) / mass;
    if (k_ > 0.0 && out.acceleration > n_f / k_) {
      out.front_lifts = true;
      out.acceleration = n_f / k_;
      out.max_drive_force = resistance + mass * out.acceleration;
    }
    return out;
  }
  double MaxDriveForce(double speed) const { return Traction(speed, Resistance(speed)).max_drive_force; }

  // --- tractive effort (book Eq. 1.1) ---
  /// Full-load TE in a gear, no drive above the redline (FullLoadTractiveEffort).
  double TractiveEffort(std::size_t gear, double speed) const {
    const Gear& g = gears_[gear];
    const double omega = speed * g.omega_per_speed;
    if (omega > redline_ * (1.0 + 1e-12)) return 0.0;
    return EffortAt(g, omega);
  }
  /// The same with a hint for the torque table's search, for a scan (the same number; `cursor` starts at 1).
  double TractiveEffort(std::size_t gear, double speed, std::size_t& cursor) const {
    const Gear& g = gears_[gear];
    const double omega = speed * g.omega_per_speed;
    if (omega > redline_ * (1.0 + 1e-12)) return 0.0;
    const double torque = Torque(std::max(omega, g.launch_speed), cursor);
    return torque * g.force_per_torque;
  }
  /// The same without the cut at the redline: the branch of the drive below it, continued (for event location).
  double TractiveEffortBelowRedline(std::size_t gear, double speed) const {
    const Gear& g = gears_[gear];
    return EffortAt(g, speed * g.omega_per_speed);
  }
  /// Engine speed in rad/s with the clutch slip (OperatingEngineSpeed).
  double EngineSpeed(std::size_t gear, double speed) const {
    const Gear& g = gears_[gear];
    return std::max(speed * g.omega_per_speed, g.launch_speed);
  }
  bool ClutchSlipping(std::size_t gear, double speed) const {
    const Gear& g = gears_[gear];
    return g.clutch_speed > 0.0 && speed * g.omega_per_speed < g.launch_speed;
  }

  /// ApplyTractionLimit with the resistance at the speed already known.
  LimitedDrive Drive(double tractive_effort, double effective_mass, double speed, double resistance,
                     bool limit) const {
    return Drive(tractive_effort, effective_mass, resistance, limit ? Traction(speed, resistance) : TractionLimit{},
                 limit);
  }
  /// The same with the traction limit at the speed already known.
  LimitedDrive Drive(double tractive_effort, double effective_mass, double resistance, const TractionLimit& grip,
                     bool limit) const {
    LimitedDrive d;
    d.acceleration = (tractive_effort - resistance) / effective_mass;
    d.contact_force = resistance + m_c_ * d.acceleration;
    d.tractive_effort = tractive_effort;
    if (limit) {
      if (d.contact_force > grip.max_drive_force) {
        d.traction_limited = true;
        d.contact_force = grip.max_drive_force;
        d.acceleration = grip.acceleration;
        d.tractive_effort = resistance + effective_mass * d.acceleration;
      }
    }
    return d;
  }

  std::size_t gear_count() const { return gears_.size(); }
  double ratio(std::size_t gear) const { return gears_[gear].ratio; }
  double effective_mass(std::size_t gear, bool slipping) const {
    return slipping ? gears_[gear].effective_mass_slipping : gears_[gear].effective_mass;
  }
  /// Road speed in m/s below which the clutch slips in this gear (0: it never slips).
  double clutch_speed(std::size_t gear) const { return gears_[gear].clutch_speed; }
  double redline_speed(std::size_t gear) const { return gears_[gear].redline_speed; }
  double redline() const { return redline_; }
  double contact_patch_mass() const { return m_c_; }
  double neutral_mass() const { return m_neutral_; }
  double weight() const { return v_.mass.total * kStandardGravity; }
  const Vehicle& vehicle() const { return v_; }

 private:
  struct Gear {
    double ratio = 0.0;                    // n_g n_d
    double omega_per_speed = 0.0;          // n_g n_d / r, rad/s per m/s
    double force_per_torque = 0.0;         // n_g n_d eta / r, N per N m
    double effective_mass = 0.0;           // kg
    double effective_mass_slipping = 0.0;  // kg, the engine term left out
    double launch_speed = 0.0;             // rad/s, the lowest engine speed in this gear
    double clutch_speed = 0.0;             // m/s at which the clutch stops slipping, 0 if it never slips
    double redline_speed = 0.0;            // m/s
  };

  double RoadSpeed(double omega, double ratio) const { return omega * v_.tyres.rolling_radius / ratio; }

  double EffortAt(const Gear& g, double omega) const {
    const double torque = Torque(std::max(omega, g.launch_speed));
    return torque * g.force_per_torque;
  }

  // TorqueCurve::operator() inlined: the motor law, or the table with the neighbours found by a linear search (the
  // same interval as LinearTable's upper_bound, so the same number).
  double Torque(double omega) const {
    std::size_t cursor = 1;
    return Torque(omega, cursor);
  }
  // `cursor` in [1, n-1]: where the search for the interval x[i-1] <= omega < x[i] starts, and where it ended.
  double Torque(double omega, std::size_t& cursor) const {
    if (is_motor_) {
      const double w = std::max(omega, 0.0);
      return w * max_torque_ <= max_power_ ? max_torque_ : max_power_ / w;
    }
    const double* x = table_x_.data();
    const double* y = table_y_.data();
    const std::size_t n = table_x_.size();
    double value;
    if (omega <= x[0]) {
      value = y[0];
    } else if (omega >= x[n - 1]) {
      value = y[n - 1];
    } else {
      std::size_t i = std::clamp<std::size_t>(cursor, 1, n - 1);
      while (x[i] <= omega) ++i;
      while (x[i - 1] > omega) --i;
      cursor = i;
      value = y[i - 1] + (omega - x[i - 1]) * table_slope_[i];
    }
    return std::max(value, 0.0);
  }

  // One axle's limit as a line in its static load and the resistance, F = A N_0 - B TR (AxleLimit below, solved
  // once for a mass); infinite when the axle carries no drive or its grip grows faster than the demand.
  struct AxleLineLimit {
    bool unlimited = true;
    double a = 0.0, b = 0.0;
    double Of(double n0, double resistance) const {
      return unlimited ? std::numeric_limits<double>::infinity() : a * n0 - b * resistance;
    }
  };
  AxleLineLimit AxleLine(double sign, double share, double mass) const {
    AxleLineLimit l;
    if (share <= 0.0) return l;
    const double mu_s = friction_ / share;
    const double denominator = 1.0 - sign * mu_s * k_ / mass;
    if (denominator <= 0.0) return l;
    l.unlimited = false;
    l.a = mu_s / denominator;
    l.b = mu_s * sign * k_ / mass / denominator;
    return l;
  }

  // s F = mu (N0 + sign k a), a = (F - TR) / m: the limit of one axle carrying share s of F (traction_limit.cpp).
  double AxleLimit(double n0, double sign, double share, double resistance, double mass) const {
    if (share <= 0.0) return std::numeric_limits<double>::infinity();
    const double mu_s = friction_ / share;
    const double denominator = 1.0 - sign * mu_s * k_ / mass;
    if (denominator <= 0.0) return std::numeric_limits<double>::infinity();
    return mu_s * (n0 - sign * k_ * resistance / mass) / denominator;
  }

  const Vehicle& v_;
  double headwind_ = 0.0, gradient_ = 0.0, normal_static_ = 0.0, c_r_rolling_ = 0.0, c_r_start_ = 0.0;
  double drag_ = 0.0, lift_ = 0.0, lift_front_ = 0.0, lift_rear_ = 0.0, h_a_ = 0.0;
  double wheelbase_ = 0.0, cg_a_ = 0.0, cg_b_ = 0.0, cg_h_ = 0.0, k_ = 0.0, friction_ = 0.0;
  double m_c_ = 0.0, m_neutral_ = 0.0, share_front_ = 1.0;
  double front_static_ = 0.0, rear_static_ = 0.0, h_a_per_l_ = 0.0, inv_m_c_ = 0.0, inv_k_ = 0.0;
  AxleLineLimit front_limit_, rear_limit_;
  double radius_ = 0.0, efficiency_ = 1.0, redline_ = 0.0;
  bool is_motor_ = false;
  double max_torque_ = 0.0, max_power_ = 0.0;
  std::vector<double> table_x_, table_y_;  // the torque table, omega in rad/s -> N m
  std::vector<double> table_slope_;        // N m per rad/s of the segment ending at each point
  std::vector<Gear> gears_;
};

/// OptimumShiftSpeeds on a model (acceleration_run.cpp).
std::vector<double> OptimumShiftSpeeds(const StraightLineModel& m);

/// SimulateAcceleration on a model built for the run's road (acceleration_run.cpp); options.road is not read.
AccelerationRunResult SimulateAcceleration(const StraightLineModel& m, const AccelerationRunOptions& options,
                                           Explanation* explain);

/// SimulateCoastDown on a model built for the coast-down's road (coasting.cpp); options.road is not read.
CoastDownResult SimulateCoastDown(const StraightLineModel& m, double initial_speed, const CoastDownOptions& options,
                                  Explanation* explain);

/// AnalysePerformance on a model of a validated vehicle on options.road (performance.cpp); the caller has checked
/// the options (CheckPerformanceOptions).
PerformanceResult AnalysePerformance(const StraightLineModel& m, const PerformanceOptions& options);

/// The range checks of PerformanceOptions (performance.cpp).
void CheckPerformanceOptions(const PerformanceOptions& options);

}  // namespace chassis::mechanics::detail
