#include "chassis/mechanics/towing_equivalent.hpp"

#include <algorithm>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/mechanics/drive_traction.hpp"
#include "chassis/mechanics/towing.hpp"
#include "chassis/mechanics/towing_traction.hpp"

namespace chassis::mechanics {
namespace {

constexpr double kReferenceSpeed = 20.0;  // m/s: the linear coefficients are read at v and 2v (rolling tyres)

// The car axle's load in the combination at acceleration a and speed v on the level.
double AxleLoad(const Vehicle& car, const Trailer& t, bool front, double a, double v) {
  TowingCase c;
  c.acceleration = a;
  c.speed = v;
  const TowingLoads l = SolveTowingLoads(car, t, c);
  return front ? l.front : l.rear;
}

}  // namespace

TowingEquivalent TowingEquivalentVehicle(const Vehicle& car, const Trailer& t) {
  const double g = kStandardGravity;
  const double m = car.mass.total, M = m + t.mass, L = car.dimensions.wheelbase;
  TowingEquivalent out;
  Vehicle& v = out.vehicle;
  v = car;
  v.name = car.name + " towing " + t.name;
  v.mass.total = M;

  // Rotating inertia: keep m_eff and m_c of the car, plus the trailer's mass.
  if (car.mass.rotating_mass_factor) {
    v.mass.rotating_mass_factor = (*car.mass.rotating_mass_factor * m + t.mass) / M;
  } else if (!car.inertia) {
    const double r = car.tyres.rolling_radius;
    v.inertia = RotatingInertia{0.01 * m * r * r, 0.0025 * m * r * r / car.powertrain.efficiency};
  }

  // Aerodynamics: drag areas add; the car's lift forces are kept.
  const double area = car.aero.frontal_area + t.frontal_area;
  v.aero.frontal_area = area;
  v.aero.drag_coefficient =
      (car.aero.drag_coefficient * car.aero.frontal_area + t.drag_coefficient * t.frontal_area) / area;
  const double lift_total =
      (car.aero.lift_coefficient_front + car.aero.lift_coefficient_rear) * car.aero.frontal_area / area;
  v.aero.lift_coefficient_front = car.aero.lift_coefficient_front * car.aero.frontal_area / area;
  v.aero.lift_coefficient_rear = lift_total - v.aero.lift_coefficient_front;

  // Rolling resistance weighted by the static tyre loads of car and trailer.
  const double nose = StaticNoseWeight(t) * g;
  auto weighted = [&](double car_c, double trailer_c) {
    return (car_c * (m * g + nose) + trailer_c * (t.mass * g - nose)) / (M * g);
  };
  v.tyres.rolling_resistance = weighted(car.tyres.rolling_resistance, t.rolling_resistance);
  v.tyres.starting_resistance = weighted(car.tyres.starting_resistance, t.starting_resistance);

  // Which car axle to match: the driven one; for 4WD the one that limits traction on the level.
  const DriveDistribution drive = DriveDistributionOf(car);
  bool front = drive.front_share >= 1.0;
  if (drive.front_share > 0.0 && drive.front_share < 1.0)
    front = TowingMaxAcceleration(car, t, drive, car.tyres.friction).limited_by == "front";
  out.matched_axle = front ? "front" : "rear";

  // The matched load is P g cos(theta) + S (g sin(theta) + a) + V v^2; read P, S and V off the combination.
  const double v0 = kReferenceSpeed;
  const double n_v = AxleLoad(car, t, front, 0.0, v0), n_2v = AxleLoad(car, t, front, 0.0, 2.0 * v0);
  const double V = (n_2v - n_v) / (3.0 * v0 * v0);
  const double P = (n_v - V * v0 * v0) / g;
  const double S = AxleLoad(car, t, front, 1.0, v0) - n_v;
  const double sign = front ? -1.0 : 1.0;  // the front loses load with a, the rear gains it
  const double cg_height = sign * S * L / M;
  const double to_axle = P * L / M;  // b' when matching the front, a' when matching the rear
  if (!(to_axle > 0.0 && to_axle < L && cg_height > 0.0 && cg_height < std::min(L, 3.0)))
    throw InputError("the combination of " + car.name + " and " + t.name +
                     " has no equivalent single vehicle for the performance analysis: the car's " +
                     out.matched_axle + " axle would need a centre of gravity " +
                     text::FormatNumber(to_axle, 4) + " m from it at " + text::FormatNumber(cg_height, 4) +
                     " m height (check the coupling and trailer geometry)");
  v.mass.cg_height = cg_height;
  v.mass.cg_to_front_axle = front ? L - to_axle : to_axle;

  // The v^2 term: drag at h_a' and the matched axle's lift, -(1/2 rho A') (C_D' h_a' +- C_L' L) / L = +-V.
  const double q = 0.5 * car.aero.air_density * area;
  const double cd = v.aero.drag_coefficient;
  double& lift = front ? v.aero.lift_coefficient_front : v.aero.lift_coefficient_rear;
  const double target = sign * V * L / q;  // = C_D' h_a' + (front ? +1 : -1) C_L' L
  const double lift_sign = front ? 1.0 : -1.0;
  double h_a = cd > 0.0 ? (target - lift_sign * lift * L) / cd : 0.0;
  if (!(h_a >= 0.0 &&
        h_a <= 5.0)) {  // out of range: put the rest into the matched axle's lift, keeping the total
    h_a = std::clamp(std::isfinite(h_a) ? h_a : 0.0, 0.0, 5.0);
    lift = lift_sign * (target - cd * h_a) / L;
    (front ? v.aero.lift_coefficient_rear : v.aero.lift_coefficient_front) = lift_total - lift;
  }
  v.aero.centre_of_pressure_height = h_a;

  Explanation& e = out.explanation;
  e.Section("The combination as one vehicle (book section 1.5.4)");
  e.Add({"Mass", "", "M = m + m_t", {{"m", m, "kg"}, {"m_t", t.mass, "kg"}}, {"M", M, "kg"}, ""});
  e.Add({"Drag area",
         "book Eq. 1.4",
         "C_D' A' = C_D A + C_Dt A_t",
         {{"C_D A", car.aero.drag_coefficient * car.aero.frontal_area, "m^2"},
          {"C_Dt A_t", t.drag_coefficient * t.frontal_area, "m^2"}},
         {"C_D' A'", cd * area, "m^2"},
         ""});
  e.Add({"Rolling resistance",
         "book Eq. 1.6",
         "C_R' = [C_R (m g + N_h0) + C_Rt (m_t g - N_h0)] / (M g)",
         {{"C_R", car.tyres.rolling_resistance, ""}, {"C_Rt", t.rolling_resistance, ""}, {"N_h0", nose, "N"}},
         {"C_R'", v.tyres.rolling_resistance, ""},
         ""});
  e.Add({"Centre of gravity matching the car's " + out.matched_axle + " axle load",
         "book Eqs. 1.29, 1.31",
         front ? "b' = P L / M, h' = -S L / M" : "a' = P L / M, h' = S L / M",
         {{"P", P, "kg"}, {"S", S, "kg"}, {"L", L, "m"}},
         {"h'", cg_height, "m"},
         "N = P g cos(theta) + S (g sin(theta) + a) + V v^2 read off the combination"});
  return out;
}

}  // namespace chassis::mechanics
