#include "chassis/steering/regulation.hpp"

#include <array>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/steering/ackermann.hpp"
#include "chassis/steering/aligning_moments.hpp"
#include "chassis/steering/power_assist.hpp"

namespace chassis::steering {

EffortLimits R79EffortLimits(const std::string& category) {
  static const std::array<EffortLimits, 6> table = {{
      {"M1", 150.0, 4.0, 12.0, 300.0, 4.0, 20.0, std::nullopt},
      {"M2", 150.0, 4.0, 12.0, 300.0, 4.0, 20.0, 12.5},
      {"M3", 200.0, 4.0, 12.0, 450.0, 6.0, 20.0, 12.5},
      {"N1", 200.0, 4.0, 12.0, 300.0, 4.0, 20.0, std::nullopt},
      {"N2", 250.0, 4.0, 12.0, 400.0, 4.0, 20.0, 12.5},
      {"N3", 200.0, 4.0, 12.0, 450.0, 6.0, 20.0, 12.5},
  }};
  std::vector<std::string> names;
  for (const auto& e : table) {
    if (e.category == category) return e;
    names.push_back(e.category);
  }
  throw InputError("vehicle category \"" + category + "\" is not one of " + text::Join(names) +
                   text::DidYouMean(category, names));
}

namespace {

// The 10 km/h turn on radius R, or at full lock when R is tighter than the lock allows.
MovingPoint TestTurn(const SteeringLayout& l, double R, bool* reached) {
  const double v = 10.0 * kKilometrePerHour;
  const LinkageState lock = l.linkage.AtInput(l.lock_input);
  const double lock_radius = l.wheelbase / std::tan(0.5 * (lock.steer_left + lock.steer_right));
  *reached = R >= lock_radius;
  // Just inside the lock when it cannot reach R (the bicycle's understeer term at 10 km/h is negligible).
  return SteadyTurnSteering(l, v, *reached ? R : lock_radius * 1.02);
}

}  // namespace

RegulationCheck CheckSteeringRegulations(const SteeringLayout& l, double parking_torque,
                                         Explanation* explain) {
  const auto& p = l.params;
  RegulationCheck c;
  c.limits = R79EffortLimits(p.vehicle_category);
  const double rim = p.steering_wheel_diameter / 2.0;
  bool reached_failed = false;
  const MovingPoint intact = TestTurn(l, c.limits.intact_radius, &c.reaches_intact_radius);
  const MovingPoint failed = TestTurn(l, c.limits.failed_radius, &reached_failed);
  const double k = 1.0 / SteeringWheelRate(l, intact.input) / p.efficiency_forward;
  double intact_torque = std::abs(intact.steering_wheel_torque);
  if (p.assist == AssistType::kEpas && p.epas)
    intact_torque = SolveEpas(*p.epas, intact_torque, k, 10.0 * kKilometrePerHour).driver_torque;
  if (p.assist == AssistType::kHpas && p.hpas)
    intact_torque = SolveHpas(*p.hpas, intact_torque, k).driver_torque;
  c.intact_rim_force = intact_torque / rim;
  c.failed_rim_force = std::abs(failed.steering_wheel_torque) / rim;
  c.intact_ok = c.intact_rim_force <= c.limits.intact_effort;
  c.failed_ok = c.failed_rim_force <= c.limits.failed_effort;
  c.parking_rim_force = parking_torque / rim;
  const LinkageState lock = l.linkage.AtInput(l.lock_input);
  const TurningCircle circle = TurningCircleFor(lock.steer_right, l.kingpin_track, l.wheelbase,
                                                p.kingpin_offset, p.front_overhang, p.overall_width);
  c.outer_turning_radius = circle.wall_to_wall.value_or(circle.kerb_to_kerb) / 2.0;
  if (c.limits.max_outer_turning_radius)
    c.turning_circle_ok = c.outer_turning_radius <= *c.limits.max_outer_turning_radius;
  if (explain) {
    explain->Section("Steering requirements (book section 2.2; UN R79, EU 1230/2012)");
    explain->Add({"Rim force, intact steering",
                  "UN R79 steering-effort table (10 km/h spiral)",
                  "F = T_driver / (D / 2)",
                  {{"R", intact.radius, "m"},
                   {"T_driver", intact_torque, "N m"},
                   {"D", p.steering_wheel_diameter, "m"}},
                  {"F", c.intact_rim_force, "N"},
                  "limit " + text::FormatNumber(c.limits.intact_effort) + " N for " + c.limits.category});
    explain->Add({"Rim force, assistance failed",
                  "UN R79 steering-effort table",
                  "F = T_manual / (D / 2)",
                  {{"R", failed.radius, "m"}, {"T_manual", std::abs(failed.steering_wheel_torque), "N m"}},
                  {"F", c.failed_rim_force, "N"},
                  "limit " + text::FormatNumber(c.limits.failed_effort) + " N for " + c.limits.category});
  }
  return c;
}

}  // namespace chassis::steering
