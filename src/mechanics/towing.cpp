#include "chassis/mechanics/towing.hpp"

#include <cmath>
#include <limits>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/core/text.hpp"

namespace chassis::mechanics {
namespace {

using units::Dimension;

void CheckCase(const TowingCase& c) {
  ParameterChecker k;
  k.InRange("acceleration", c.acceleration, Range::Closed(-30.0, 30.0), Dimension::kAcceleration, "m/s^2");
  k.InRange("speed", c.speed, Range::Closed(0.0, 150.0), Dimension::kSpeed, "km/h");
  k.InRange("grade", c.road.grade, Range::Open(-kPi / 2.0, kPi / 2.0), Dimension::kAngle, "deg");
  k.InRange("wind", c.road.headwind, Range::Closed(-100.0, 100.0), Dimension::kSpeed, "km/h");
  k.InRange("friction", c.friction, Range::Closed(0.0, 2.0), Dimension::kDimensionless, "");
  k.ThrowIfAny();
}

std::string Percent(double x) { return text::FormatNumber(100.0 * x, 3) + " %"; }

}  // namespace

double StaticNoseWeight(const Trailer& t) {
  return t.mass * (t.axle_behind_hitch - t.cg_behind_hitch) / t.axle_behind_hitch;
}

TowingLoads SolveTowingLoads(const Vehicle& car, const Trailer& t, const TowingCase& c,
                             Explanation* explain) {
  CheckCase(c);
  const double g = kStandardGravity, theta = c.road.grade;
  const double cos_t = std::cos(theta), sin_t = std::sin(theta);
  const double mu = c.friction > 0.0 ? c.friction : car.tyres.friction;
  const double air = c.speed + c.road.headwind;
  const double rho = car.aero.air_density;

  TowingLoads out;
  // --- The trailer: T = alpha - beta N_h from its force balance, then its moments about the axle contact.
  out.trailer_drag = AerodynamicDrag(rho, t.drag_coefficient, t.frontal_area, air);
  const double c_t = c.rolling ? (c.speed == 0.0 ? t.starting_resistance : t.rolling_resistance) : 0.0;
  const double weight_t = t.mass * g * cos_t;                      // m_t g cos(theta)
  const double along_t = t.mass * (c.acceleration + g * sin_t);    // m_t (a + g sin(theta))
  const double t_a = along_t + out.trailer_drag + c_t * weight_t;  // T for N_h = 0 without a brake
  const double q = (t.axle_behind_hitch - t.cg_behind_hitch) * weight_t - t.cg_height * along_t -
                   t.centre_of_pressure_height * out.trailer_drag;
  const double l_t = t.axle_behind_hitch, h_h = t.hitch_height;
  auto solve = [&](double alpha, double beta) {
    out.hitch_load = (q + h_h * alpha) / (l_t + h_h * beta);
    out.drawbar_pull = alpha - beta * out.hitch_load;
  };
  solve(t_a, c_t);
  out.trailer_brake = "off";
  if (c.rolling && out.drawbar_pull < 0.0) {
    if (t.overrun_brake) {
      // The push P = -T applies B_t = k P: T (1 + k) = t_a - c_t N_h.
      const double k = t.overrun_brake->force_ratio;
      solve(t_a / (1.0 + k), c_t / (1.0 + k));
      out.trailer_brake_force = -k * out.drawbar_pull;
      out.trailer_brake = "overrun";
      if (out.trailer_brake_force > mu * (weight_t - out.hitch_load)) {  // the trailer's wheels lock
        solve(t_a + mu * weight_t, c_t + mu);
        out.trailer_brake_force = mu * (weight_t - out.hitch_load);
        out.trailer_brake = "overrun, wheels locked";
      }
    } else {
      out.trailer_brake = "unbraked";
    }
  }
  out.trailer_axle = weight_t - out.hitch_load;
  out.trailer_rolling = c_t * out.trailer_axle;

  // --- The car, with -N_h and -T at the coupling: moments about its rear contact line (d'Alembert).
  const double m = car.mass.total, L = car.dimensions.wheelbase, h = car.mass.cg_height;
  const double b = CgToRearAxle(car);
  const auto& aero = car.aero;
  out.car_drag = AerodynamicDrag(rho, aero.drag_coefficient, aero.frontal_area, air);
  const double lift_f = AerodynamicLift(rho, aero.lift_coefficient_front, aero.frontal_area, air);
  const double lift_r = AerodynamicLift(rho, aero.lift_coefficient_rear, aero.frontal_area, air);
  const double e = t.hitch_behind_rear_axle;
  out.front = (m * g * cos_t * b - (m * g * sin_t + m * c.acceleration) * h -
               out.car_drag * aero.centre_of_pressure_height - out.hitch_load * e - out.drawbar_pull * h_h) /
                  L -
              lift_f;
  out.rear = m * g * cos_t - lift_f - lift_r + out.hitch_load - out.front;
  const double c_r = c.rolling
                         ? (c.speed == 0.0 ? car.tyres.starting_resistance : car.tyres.rolling_resistance) +
                               CorneringResistanceIncrease(car.tyres.friction, c.road.cornering_steer_angle)
                         : 0.0;
  out.car_rolling = c_r * (out.front + out.rear);
  out.ground_force = ContactPatchMass(car) * c.acceleration + m * g * sin_t + out.car_drag + out.car_rolling +
                     out.drawbar_pull;
  out.car_static_front = m * g * b / L;
  out.transfer = out.car_static_front - out.front;

  if (explain) {
    explain->Add({"Static nose weight on the level",
                  "book section 1.5.4, Fig. 1.22",
                  "N_h0 = m_t g (l_t - x_g) / l_t",
                  {{"m_t", t.mass, "kg"}, {"l_t", l_t, "m"}, {"x_g", t.cg_behind_hitch, "m"}},
                  {"N_h0", StaticNoseWeight(t), "kg"},
                  ""});
    explain->Add({"Trailer: hitch load from moments about its axle contact",
                  "book section 1.5.4",
                  "N_h l_t - T h_h = m_t g cos(theta) (l_t - x_g) - m_t (g sin(theta) + a) h_t - D_t c_t",
                  {Shown("theta", theta, units::Dimension::kAngle, "deg"),
                   {"a", c.acceleration, "m/s^2"},
                   {"h_t", t.cg_height, "m"},
                   {"h_h", h_h, "m"},
                   {"D_t", out.trailer_drag, "N"},
                   {"c_t", t.centre_of_pressure_height, "m"},
                   {"T", out.drawbar_pull, "N"}},
                  {"N_h", out.hitch_load, "N"},
                  ""});
    explain->Add({"Trailer: drawbar pull from its force balance",
                  "book section 1.5.4",
                  "T = m_t (a + g sin(theta)) + D_t + C_Rt N_3 + B_t",
                  {{"m_t", t.mass, "kg"},
                   {"C_Rt", c_t, ""},
                   {"N_3", out.trailer_axle, "N"},
                   {"B_t", out.trailer_brake_force, "N"}},
                  {"T", out.drawbar_pull, "N"},
                  "trailer brake: " + out.trailer_brake});
    explain->Add({"Car: front axle load with the coupling loads",
                  "book Eq. 1.31 with the coupling (Fig. 1.22)",
                  "N_1 = [m g cos(theta) b - (m g sin(theta) + m a) h - D h_a - N_h e - T h_h] / L - L_f",
                  {{"m", m, "kg"},
                   {"b", b, "m"},
                   {"h", h, "m"},
                   {"e", e, "m"},
                   {"N_h", out.hitch_load, "N"},
                   {"T", out.drawbar_pull, "N"},
                   {"L", L, "m"}},
                  {"N_1", out.front, "N"},
                  ""});
    explain->Add(
        {"Car: rear axle load",
         "book Eq. 1.19 with the coupling",
         "N_2 = m g cos(theta) - L_f - L_r + N_h - N_1",
         {{"m g cos(theta)", m * g * cos_t, "N"}, {"N_h", out.hitch_load, "N"}, {"N_1", out.front, "N"}},
         {"N_2", out.rear, "N"},
         ""});
    explain->Add({"Car: tyre force needed",
                  "book Eq. 1.18 with the drawbar pull",
                  "F = m_c a + m g sin(theta) + D + C_R (N_1 + N_2) + T",
                  {{"m_c", ContactPatchMass(car), "kg"},
                   {"D", out.car_drag, "N"},
                   {"C_R", c_r, ""},
                   {"T", out.drawbar_pull, "N"}},
                  {"F", out.ground_force, "N"},
                  ""});
  }
  return out;
}

ParkingBrakeResult TowingParkingBrakeHold(const Vehicle& car, const Trailer& t, double grade, double mu,
                                          std::optional<ParkingBrakeAxle> axle) {
  ParameterChecker k;
  k.InRange("friction", mu, Range::Positive(2.0), Dimension::kDimensionless, "");
  k.ThrowIfAny();
  ParkingBrakeResult r;
  r.axle = axle ? *axle : (car.brakes ? car.brakes->parking_brake : ParkingBrakeAxle::kRear);
  const bool rear = r.axle == ParkingBrakeAxle::kRear;
  auto parked = [&](double theta) {
    TowingCase c;
    c.rolling = false;
    c.road.grade = theta;
    return SolveTowingLoads(car, t, c);
  };
  // Slack of the brake at a slope: mu N_braked - |F|, negative once it slips or an axle lifts.
  auto slack = [&](double theta) {
    const TowingLoads l = parked(theta);
    if (l.front < 0.0 || l.rear < 0.0) return -1.0;
    return mu * (rear ? l.rear : l.front) - std::abs(l.ground_force);
  };
  auto steepest = [&](double direction) {
    const double top = 89.0 * kDegree;
    if (slack(direction * top) >= 0.0) return top;
    double lo = 0.0, hi = top;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (slack(direction * mid) >= 0.0 ? lo : hi) = mid;
    }
    return lo;
  };
  const TowingLoads l = parked(grade);
  r.grade = grade;
  r.front_load = l.front;
  r.rear_load = l.rear;
  r.brake_force = std::abs(l.ground_force);
  const double braked = rear ? l.rear : l.front;
  r.friction_demand = braked > 0.0 ? r.brake_force / braked : std::numeric_limits<double>::infinity();
  r.holds = r.friction_demand <= mu && l.front >= 0.0 && l.rear >= 0.0;
  r.steepest.facing_uphill = steepest(1.0);
  r.steepest.facing_downhill = steepest(-1.0);
  return r;
}

TowingCheck CheckTowing(const Vehicle& car, const Trailer& t, const TowingLoads& loads,
                        const TowingGuidelines& g) {
  TowingCheck r;
  r.nose_weight_kg = StaticNoseWeight(t);
  const std::string nose = FormatQuantity(r.nose_weight_kg, Dimension::kMass, "kg", 4);
  if (r.nose_weight_kg < 0.0)
    r.warnings.push_back(
        "the static nose weight is negative (" + nose +
        "): the trailer's CG is behind its axle and it lifts the coupling; it will be unstable");
  if (t.nose_weight_min && r.nose_weight_kg < *t.nose_weight_min)
    r.warnings.push_back("static nose weight " + nose + " is below hitch.nose_weight_min = " +
                         FormatQuantity(*t.nose_weight_min, Dimension::kMass, "kg") +
                         ": a light nose makes the trailer prone to snaking; load it further forward");
  if (t.nose_weight_max && r.nose_weight_kg > *t.nose_weight_max)
    r.warnings.push_back("static nose weight " + nose + " is above hitch.nose_weight_max = " +
                         FormatQuantity(*t.nose_weight_max, Dimension::kMass, "kg") +
                         ": the coupling or towbar is overloaded; load the trailer further back");
  r.kerb_mass = t.car_kerb_mass ? *t.car_kerb_mass : car.mass.total;
  r.mass_ratio = t.mass / r.kerb_mass;
  if (r.mass_ratio > g.max_mass_ratio)
    r.warnings.push_back("the trailer's mass " + FormatQuantity(t.mass, Dimension::kMass, "kg") + " is " +
                         Percent(r.mass_ratio) + " of the car's kerb mass " +
                         FormatQuantity(r.kerb_mass, Dimension::kMass, "kg") + ", above the " +
                         Percent(g.max_mass_ratio) + " guideline for a stable outfit");
  r.front_axle_share = loads.front / (car.mass.total * kStandardGravity);
  if (r.front_axle_share < g.min_front_axle_share)
    r.warnings.push_back("the car's front axle carries only " + Percent(r.front_axle_share) +
                         " of the car's weight (N_1 = " + text::FormatNumber(loads.front, 5) +
                         " N), below the " + Percent(g.min_front_axle_share) +
                         " a steered axle should keep: steering and braking suffer");
  return r;
}

}  // namespace chassis::mechanics
