#include "chassis/mechanics/resistance.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::mechanics {

double GradientResistance(double mass, double grade) { return mass * kStandardGravity * std::sin(grade); }

double AerodynamicDrag(double air_density, double drag_coeff, double frontal_area, double air_speed) {
  return 0.5 * air_density * drag_coeff * frontal_area * air_speed * std::abs(air_speed);
}

double AerodynamicLift(double air_density, double lift_coeff, double frontal_area, double air_speed) {
  return 0.5 * air_density * lift_coeff * frontal_area * air_speed * air_speed;
}

double RollingResistance(double normal_load, double coefficient) { return normal_load * coefficient; }

double CorneringResistanceIncrease(double friction, double steer_angle) {
  return friction * std::abs(std::sin(steer_angle));
}

ResistanceBreakdown TractiveResistance(const Vehicle& v, double speed, const RoadConditions& road,
                                       Explanation* explain) {
  if (!(speed >= 0.0) || !std::isfinite(speed))
    throw InputError("road speed " + text::FormatNumber(speed) + " m/s must be finite and >= 0");
  if (!(std::abs(road.grade) < kPi / 2.0)) throw InputError("grade must lie within +/-90 deg");
  if (!std::isfinite(road.headwind)) throw InputError("headwind must be a finite speed");
  if (!(std::abs(road.cornering_steer_angle) < kPi / 2.0))
    throw InputError("cornering steer angle must lie within +/-90 deg");

  const double m = v.mass.total;
  const auto& a = v.aero;
  const double air_speed = speed + road.headwind;
  const double lift = AerodynamicLift(a.air_density, a.lift_coefficient_front + a.lift_coefficient_rear,
                                      a.frontal_area, air_speed);
  const double c_r = (speed == 0.0 ? v.tyres.starting_resistance : v.tyres.rolling_resistance) +
                     CorneringResistanceIncrease(v.tyres.friction, road.cornering_steer_angle);

  ResistanceBreakdown r;
  r.speed = speed;
  r.gradient = GradientResistance(m, road.grade);
  r.aerodynamic = AerodynamicDrag(a.air_density, a.drag_coefficient, a.frontal_area, air_speed);
  r.normal_load = std::max(m * kStandardGravity * std::cos(road.grade) - lift, 0.0);
  r.rolling = RollingResistance(r.normal_load, c_r);
  r.total = r.gradient + r.aerodynamic + r.rolling;

  if (explain) {
    explain->Add({"Gradient resistance",
                  "book Eq. 1.3",
                  "GR = m g sin(theta)",
                  {{"m", m, "kg"},
                   {"g", kStandardGravity, "m/s^2"},
                   Shown("theta", road.grade, units::Dimension::kAngle, "deg")},
                  {"GR", r.gradient, "N"},
                  ""});
    explain->Add({"Aerodynamic drag",
                  "book Eq. 1.4",
                  "D = 1/2 rho C_D A (v + v_w)^2",
                  {{"rho", a.air_density, "kg/m^3"},
                   {"C_D", a.drag_coefficient, ""},
                   {"A", a.frontal_area, "m^2"},
                   Shown("v", speed, units::Dimension::kSpeed, "km/h"),
                   Shown("v_w", road.headwind, units::Dimension::kSpeed, "km/h")},
                  {"D", r.aerodynamic, "N"},
                  ""});
    explain->Add({"Normal load with aerodynamic lift",
                  "book Eq. 1.6 note",
                  "N = m g cos(theta) - 1/2 rho (C_Lf + C_Lr) A (v + v_w)^2",
                  {{"m", m, "kg"},
                   Shown("theta", road.grade, units::Dimension::kAngle, "deg"),
                   {"C_Lf + C_Lr", a.lift_coefficient_front + a.lift_coefficient_rear, ""}},
                  {"N", r.normal_load, "N"},
                  ""});
    explain->Add({"Rolling resistance",
                  "book Eq. 1.6 and section 1.3.2.3",
                  "RR = N (C_R + mu sin(alpha))",
                  {{"N", r.normal_load, "N"},
                   {"C_R", speed == 0.0 ? v.tyres.starting_resistance : v.tyres.rolling_resistance, ""},
                   {"mu", v.tyres.friction, ""},
                   Shown("alpha", road.cornering_steer_angle, units::Dimension::kAngle, "deg")},
                  {"RR", r.rolling, "N"},
                  speed == 0.0 ? "at standstill the starting resistance applies" : ""});
    explain->Add({"Total tractive resistance", "book Eq. 1.7", "TR = RR + D + GR",
                  {{"RR", r.rolling, "N"}, {"D", r.aerodynamic, "N"}, {"GR", r.gradient, "N"}},
                  {"TR", r.total, "N"}, ""});
  }
  return r;
}

}  // namespace chassis::mechanics
