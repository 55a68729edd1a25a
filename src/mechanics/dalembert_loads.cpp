#include "chassis/mechanics/dalembert_loads.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"

namespace chassis::mechanics {

AxleLoads DAlembertAxleLoads(const Vehicle& v, double acceleration, double speed, const RoadConditions& road,
                             Explanation* explain) {
  const double m = v.mass.total, g = kStandardGravity, L = v.dimensions.wheelbase;
  const double a = v.mass.cg_to_front_axle, b = CgToRearAxle(v), h = v.mass.cg_height;
  const auto& aero = v.aero;
  const double h_a = aero.centre_of_pressure_height;
  const double air = speed + road.headwind;
  const double drag = AerodynamicDrag(aero.air_density, aero.drag_coefficient, aero.frontal_area, air);
  const double lift_f =
      AerodynamicLift(aero.air_density, aero.lift_coefficient_front, aero.frontal_area, air);
  const double lift_r = AerodynamicLift(aero.air_density, aero.lift_coefficient_rear, aero.frontal_area, air);
  const double weight_normal = m * g * std::cos(road.grade);
  // The pseudo-force m a and the downhill weight component both act along the road at the CG height.
  const double along = m * acceleration + m * g * std::sin(road.grade);

  AxleLoads out;
  // About the front contact line (the front lift acts on it): the rear load.
  out.rear = (weight_normal * a + along * h + drag * h_a) / L - lift_r;
  // About the rear contact line: the front load.
  out.front = (weight_normal * b - along * h - drag * h_a) / L - lift_f;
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
                                              {"h_a", h_a, "m"}};
    explain->Add({"Rear axle load, moments about the front contact (d'Alembert)",
                  "book Eqs. 1.28-1.29",
                  "N_2 = [m g cos(theta) a + (m g sin(theta) + m a_x) h + D h_a] / L - L_r",
                  inputs,
                  {"N_2", out.rear, "N"},
                  "the inertia pseudo-force m a_x acts rearwards at the CG"});
    explain->Add({"Front axle load, moments about the rear contact (d'Alembert)",
                  "book Eqs. 1.30-1.31",
                  "N_1 = [m g cos(theta) b - (m g sin(theta) + m a_x) h - D h_a] / L - L_f",
                  inputs,
                  {"N_1", out.front, "N"},
                  ""});
  }
  return out;
}

}  // namespace chassis::mechanics
