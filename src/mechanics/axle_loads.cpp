#include "chassis/mechanics/axle_loads.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"

namespace chassis::mechanics {

double LoadTransferPerAcceleration(const Vehicle& v) {
  return v.mass.total * v.mass.cg_height / v.dimensions.wheelbase;
}

AxleLoads DynamicAxleLoads(const Vehicle& v, double acceleration, double speed, const RoadConditions& road,
                           Explanation* explain) {
  const double m = v.mass.total;
  const double g = kStandardGravity;
  const double L = v.dimensions.wheelbase;
  const double a = v.mass.cg_to_front_axle;
  const double b = CgToRearAxle(v);
  const double h = v.mass.cg_height;
  const auto& aero = v.aero;
  const double air_speed = speed + road.headwind;
  const double drag = AerodynamicDrag(aero.air_density, aero.drag_coefficient, aero.frontal_area, air_speed);
  const double lift_f = AerodynamicLift(aero.air_density, aero.lift_coefficient_front, aero.frontal_area, air_speed);
  const double lift_r = AerodynamicLift(aero.air_density, aero.lift_coefficient_rear, aero.frontal_area, air_speed);
  const double along = m * g * std::sin(road.grade) + m * acceleration;  // force at the CG along the road
  const double normal = m * g * std::cos(road.grade);
  const double h_a = aero.centre_of_pressure_height;

  AxleLoads out;
  out.front = (normal * b - along * h - drag * h_a) / L - lift_f;
  out.rear = (normal * a + along * h + drag * h_a) / L - lift_r;
  out.transfer = m * g * b / L - out.front;

  if (explain) {
    const std::vector<ExplainValue> inputs = {{"m", m, "kg"},
                                              Shown("theta", road.grade, units::Dimension::kAngle, "deg"),
                                              {"a_x", acceleration, "m/s^2"},
                                              {"a", a, "m"},
                                              {"b", b, "m"},
                                              {"h", h, "m"},
                                              {"L", L, "m"},
                                              {"D", drag, "N"},
                                              {"h_a", h_a, "m"},
                                              {"L_f", lift_f, "N"}};
    explain->Add({"Front axle load", "book Eqs. 1.15-1.24 (moments about the rear contact)",
                  "N_1 = [m g cos(theta) b - (m g sin(theta) + m a_x) h - D h_a] / L - L_f", inputs,
                  {"N_1", out.front, "N"}, ""});
    explain->Add({"Rear axle load", "book Eqs. 1.15-1.24", "N_2 = m g cos(theta) - L_f - L_r - N_1",
                  {{"m g cos(theta)", normal, "N"}, {"L_f + L_r", lift_f + lift_r, "N"}, {"N_1", out.front, "N"}},
                  {"N_2", out.rear, "N"}, ""});
  }
  return out;
}

}  // namespace chassis::mechanics
