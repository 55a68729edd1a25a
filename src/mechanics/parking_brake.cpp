#include "chassis/mechanics/parking_brake.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/mechanics/straight_line_loads.hpp"

namespace chassis::mechanics {
namespace {

void CheckFriction(double mu) {
  ParameterChecker c;
  c.InRange("friction", mu, Range::Positive(2.0), units::Dimension::kDimensionless, "");
  c.ThrowIfAny();
}

// atan of mu x / (L -/+ mu h), or the vertical when the denominator vanishes (friction never limits).
double SlopeAngle(double numerator, double denominator) {
  if (denominator <= 0.0) return kPi / 2.0;
  return std::atan(numerator / denominator);
}

}  // namespace

const char* ParkingBrakeAxleName(ParkingBrakeAxle axle) {
  return axle == ParkingBrakeAxle::kFront ? "front" : "rear";
}

ParkingBrakeSlopes SteepestParkingSlopes(const Vehicle& v, ParkingBrakeAxle axle, double mu) {
  CheckFriction(mu);
  const double L = v.dimensions.wheelbase, a = v.mass.cg_to_front_axle, b = CgToRearAxle(v);
  const double h = v.mass.cg_height;
  ParkingBrakeSlopes s;
  if (axle == ParkingBrakeAxle::kRear) {
    s.facing_uphill = SlopeAngle(mu * a, L - mu * h);
    s.facing_downhill = SlopeAngle(mu * a, L + mu * h);
  } else {
    s.facing_uphill = SlopeAngle(mu * b, L + mu * h);
    s.facing_downhill = SlopeAngle(mu * b, L - mu * h);
  }
  // The vehicle tips over its lower axle when the CG passes over it: front uphill, tan = b / h.
  const double tip_up = std::atan(b / h), tip_down = std::atan(a / h);
  if (s.facing_uphill > tip_up) {
    s.facing_uphill = tip_up;
    s.uphill_tip_limited = true;
  }
  if (s.facing_downhill > tip_down) {
    s.facing_downhill = tip_down;
    s.downhill_tip_limited = true;
  }
  return s;
}

ParkingBrakeResult ParkingBrakeHold(const Vehicle& v, double grade, double mu,
                                    std::optional<ParkingBrakeAxle> axle, Explanation* explain) {
  CheckFriction(mu);
  ParkingBrakeResult r;
  r.axle = axle ? *axle : (v.brakes ? v.brakes->parking_brake : ParkingBrakeAxle::kRear);
  r.grade = grade;
  const StraightLineLoads loads = StaticLoadsOnSlope(v, grade);  // checks the grade
  r.front_load = loads.front;
  r.rear_load = loads.rear;
  r.brake_force = std::abs(loads.gradient);
  const double braked = r.axle == ParkingBrakeAxle::kFront ? r.front_load : r.rear_load;
  r.friction_demand = braked > 0.0 ? r.brake_force / braked : std::numeric_limits<double>::infinity();
  r.holds = r.friction_demand <= mu && r.front_load >= 0.0 && r.rear_load >= 0.0;
  r.steepest = SteepestParkingSlopes(v, r.axle, mu);

  if (explain) {
    const double L = v.dimensions.wheelbase, h = v.mass.cg_height;
    const bool rear = r.axle == ParkingBrakeAxle::kRear;
    explain->Add({"Static axle loads on the slope",
                  "book Eqs. 1.13-1.14 (D = 0, parked)",
                  "N_1 = m g (b cos(theta) - h sin(theta)) / L, N_2 = m g cos(theta) - N_1",
                  {{"m", v.mass.total, "kg"},
                   Shown("theta", grade, units::Dimension::kAngle, "deg"),
                   {"h", h, "m"},
                   {"L", L, "m"}},
                  {rear ? "N_2" : "N_1", braked, "N"},
                  ""});
    explain->Add({"Force the parking brake holds",
                  "book section 1.5.1",
                  "F_pb = m g sin(theta)",
                  {{"m", v.mass.total, "kg"}, Shown("theta", grade, units::Dimension::kAngle, "deg")},
                  {"F_pb", r.brake_force, "N"},
                  std::string("all of it at the ") + ParkingBrakeAxleName(r.axle) + " axle"});
    explain->Add({"Friction demand at the braked axle",
                  "book Eq. 1.10",
                  "mu_pb = F_pb / N",
                  {{"F_pb", r.brake_force, "N"}, {"N", braked, "N"}},
                  {"mu_pb", std::isfinite(r.friction_demand) ? r.friction_demand : 0.0, ""},
                  r.holds ? "held: mu_pb <= mu" : "not held at this mu"});
    explain->Add({"Steepest slope held, facing uphill",
                  "closed form of Eqs. 1.13-1.14",
                  rear ? "tan(theta) = mu a / (L - mu h)" : "tan(theta) = mu b / (L + mu h)",
                  {{"mu", mu, ""}, {"L", L, "m"}, {"h", h, "m"}},
                  {"tan(theta)", std::tan(r.steepest.facing_uphill) * 100.0, "%"},
                  r.steepest.uphill_tip_limited ? "limited by tipping over the rear axle" : ""});
    explain->Add({"Steepest slope held, facing downhill",
                  "closed form of Eqs. 1.13-1.14",
                  rear ? "tan(theta) = mu a / (L + mu h)" : "tan(theta) = mu b / (L - mu h)",
                  {{"mu", mu, ""}, {"L", L, "m"}, {"h", h, "m"}},
                  {"tan(theta)", std::tan(r.steepest.facing_downhill) * 100.0, "%"},
                  r.steepest.downhill_tip_limited ? "limited by tipping over the front axle" : ""});
  }
  return r;
}

}  // namespace chassis::mechanics
