#include "chassis/steering/power_assist.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::steering {
namespace {
void CheckSolveInputs(double manual_torque, double k) {
  if (!(manual_torque >= 0.0) || !std::isfinite(manual_torque))
    throw InputError("the unassisted steering torque must be >= 0 N m");
  if (!(k > 0.0) || !std::isfinite(k)) throw InputError("the torque per rack force must be > 0");
}
}  // namespace

double BoostPressure(const HpasParameters& p, double torque) {
  const double t = std::abs(torque);
  if (t <= p.threshold_torque) return 0.0;
  if (t >= p.full_torque) return p.relief_pressure;
  const double u = (t - p.threshold_torque) / (p.full_torque - p.threshold_torque);
  return p.relief_pressure * u * u;
}

double AssistSpeedFactor(const EpasParameters& p, double speed) {
  return p.speed_factor.x().empty() ? 1.0 : std::fmax(0.0, std::fmin(1.0, p.speed_factor(speed)));
}

double AssistTorque(const EpasParameters& p, double driver_torque, double speed) {
  const double t = std::abs(driver_torque);
  if (t <= p.deadband_torque) return 0.0;
  const double a =
      std::fmin(p.max_assist_torque, p.gain * (t - p.deadband_torque)) * AssistSpeedFactor(p, speed);
  return driver_torque < 0.0 ? -a : a;
}

AssistedTorque SolveHpas(const HpasParameters& p, double manual_torque, double k, Explanation* explain) {
  CheckSolveInputs(manual_torque, k);
  AssistedTorque r;
  r.manual_torque = manual_torque;
  // g(T_d) = T_d + K A p(T_d) - T_m rises from -T_m at 0 to >= 0 at T_m.
  double lo = 0.0, hi = manual_torque;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * (1.0 + manual_torque); ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid + k * p.piston_area * BoostPressure(p, mid) < manual_torque ? lo : hi) = mid;
  }
  r.driver_torque = 0.5 * (lo + hi);
  r.pressure = BoostPressure(p, r.driver_torque);
  r.assist_torque = manual_torque - r.driver_torque;
  r.assist_force = r.assist_torque / k;
  if (explain)
    explain->Add({"Driver torque with HPAS",
                  "book section 2.4.4",
                  "T_d + K A p(T_d) = T_m, p from the valve curve",
                  {{"T_m", manual_torque, "N m"},
                   {"K", k * 1000.0, "N m/kN"},
                   {"A", p.piston_area * 1e4, "cm^2"},
                   {"p_max", p.relief_pressure / 1e5, "bar"}},
                  {"T_d", r.driver_torque, "N m"},
                  "pressure " + text::FormatNumber(r.pressure / 1e5, 4) + " bar"});
  return r;
}

AssistedTorque SolveEpas(const EpasParameters& p, double manual_torque, double k, double speed,
                         Explanation* explain) {
  CheckSolveInputs(manual_torque, k);
  AssistedTorque r;
  r.manual_torque = manual_torque;
  const double f = AssistSpeedFactor(p, speed);
  const double g = p.gain * f, tdb = p.deadband_torque, tmax = p.max_assist_torque * f;
  if (manual_torque <= tdb || g <= 0.0) {
    r.driver_torque = manual_torque;
  } else {
    // Linear piece: T_d + g (T_d - T_db) = T_m, while g (T_d - T_db) stays below T_max f.
    const double linear = (manual_torque + g * tdb) / (1.0 + g);
    r.driver_torque = g * (linear - tdb) <= tmax ? linear : manual_torque - tmax;
  }
  r.assist_torque = manual_torque - r.driver_torque;
  r.assist_force = r.assist_torque / k;
  if (explain)
    explain->Add({"Driver torque with EPAS",
                  "book section 2.4.5",
                  "T_d + min(T_max, G (T_d - T_db)) f(v) = T_m",
                  {{"T_m", manual_torque, "N m"},
                   {"G", p.gain, ""},
                   {"T_db", p.deadband_torque, "N m"},
                   {"T_max", p.max_assist_torque, "N m"},
                   {"f(v)", f, ""}},
                  {"T_d", r.driver_torque, "N m"},
                  ""});
  return r;
}

MotorSizing SizeEpasMotor(const EpasParameters& p, double assist_torque, double turns, double rack_force,
                          double travel, Explanation* explain) {
  if (!(turns > 0.0)) throw InputError("the turns lock to lock must be > 0");
  MotorSizing m;
  m.assist_torque = std::abs(assist_torque);
  m.within_map = m.assist_torque <= p.max_assist_torque * (1.0 + 1e-12);
  m.motor_torque = m.assist_torque / (p.motor_reduction * p.gear_efficiency);
  m.column_speed = 2.0 * kPi * turns / p.lock_to_lock_time;
  m.motor_speed = m.column_speed * p.motor_reduction;
  m.mechanical_power = m.motor_torque * m.motor_speed;
  m.electrical_power = m.mechanical_power / p.motor_efficiency;
  m.current = m.electrical_power / p.supply_voltage;
  m.rack_power = std::abs(rack_force) * travel / p.lock_to_lock_time;
  if (explain) {
    explain->Add({"EPAS motor torque and speed",
                  "book section 2.4.5",
                  "T_motor = T_a / (n_m eta_g), omega_motor = n_m 2 pi N / t",
                  {{"T_a", m.assist_torque, "N m"},
                   {"n_m", p.motor_reduction, ""},
                   {"eta_g", p.gear_efficiency, ""},
                   {"N", turns, "rev"},
                   {"t", p.lock_to_lock_time, "s"}},
                  {"T_motor", m.motor_torque, "N m"},
                  "motor speed " + text::FormatNumber(m.motor_speed * 60.0 / (2.0 * kPi), 4) + " rpm"});
    explain->Add({"EPAS motor power and current",
                  "book section 2.7",
                  "P = T omega / eta_m, I = P / V",
                  {{"T_motor", m.motor_torque, "N m"},
                   {"omega", m.motor_speed, "rad/s"},
                   {"eta_m", p.motor_efficiency, ""},
                   {"V", p.supply_voltage, "V"}},
                  {"I", m.current, "A"},
                  "electrical power " + text::FormatNumber(m.electrical_power, 4) + " W"});
    explain->Add({"Power to move the rack lock to lock",
                  "book section 2.7",
                  "P = F travel / t",
                  {{"F", std::abs(rack_force), "N"},
                   {"travel", travel * 1000.0, "mm"},
                   {"t", p.lock_to_lock_time, "s"}},
                  {"P", m.rack_power, "W"},
                  ""});
  }
  return m;
}

}  // namespace chassis::steering
