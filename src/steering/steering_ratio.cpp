#include "chassis/steering/steering_ratio.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/steering/rack_and_pinion.hpp"

namespace chassis::steering {
namespace {}

double RimForce(double torque, double wheel_diameter) {
  if (!(wheel_diameter > 0.0)) throw InputError("the steering wheel diameter must be > 0");
  return torque / (wheel_diameter / 2.0);
}

RackFigures AnalyseRack(const SteeringLayout& l, Explanation* explain) {
  if (l.params.type != GearType::kRackAndPinion) throw InputError("the layout has no rack and pinion");
  RackFigures f;
  f.rack_gain = l.rack_gain;
  f.pcd = l.rack_gain / kPi;
  f.travel = l.params.rack_travel.value_or(2.0 * l.lock_input);
  f.revolutions = PinionRevolutions(f.travel, f.pcd);
  f.torque_per_kN = PinionTorqueForRackForce(1000.0, f.pcd, l.params.efficiency_forward);
  if (explain) {
    explain->Section("Rack and pinion (book section 2.4.2)");
    explain->Add({"Pinion pitch circle and rack gain",
                  "book section 2.4.2",
                  "PCD = c / pi = z m, c = pi PCD",
                  {{"c", f.rack_gain * 1000.0, "mm/rev"}},
                  {"PCD", f.pcd * 1000.0, "mm"},
                  ""});
    explain->Add({"Pinion revolutions lock to lock",
                  "book section 2.4.2",
                  "N = travel / (pi PCD)",
                  {{"travel", f.travel * 1000.0, "mm"}, {"PCD", f.pcd * 1000.0, "mm"}},
                  {"N", f.revolutions, "rev"},
                  ""});
    explain->Add(
        {"Steering-wheel torque per rack force",
         "book section 2.4.2",
         "T = F (PCD / 2) / eta",
         {{"F", 1000.0, "N"}, {"PCD", f.pcd * 1000.0, "mm"}, {"eta", l.params.efficiency_forward, ""}},
         {"T", f.torque_per_kN, "N m"},
         ""});
  }
  return f;
}

RatioResult AnalyseRatios(const SteeringLayout& l, int points, Explanation* explain) {
  if (points < 2 || points > 10000) throw InputError("the ratio curve needs 2 to 10000 points");
  const auto& p = l.params;
  RatioResult r;
  const LinkageState centre = l.linkage.AtInput(0.0);
  const double mean_rate0 = 0.5 * (centre.rate_left + centre.rate_right);  // d delta_mean / dx
  r.overall_ratio = SteeringWheelRate(l, 0.0) / mean_rate0;
  const LinkageState lock = l.linkage.AtInput(l.lock_input);
  r.steering_wheel_at_lock = SteeringWheelAngle(l, l.lock_input);
  r.mean_ratio_to_lock = r.steering_wheel_at_lock / (0.5 * (lock.steer_left + lock.steer_right));
  r.rim_force_per_torque = RimForce(1.0, p.steering_wheel_diameter);
  r.input_travel_lock_to_lock = 2.0 * l.lock_input;
  if (p.type == GearType::kRackAndPinion) {
    r.rack_gain = l.rack_gain;
    if (p.pinion_teeth && p.pinion_module) r.pinion_pcd = *p.pinion_teeth * *p.pinion_module;
    if (p.rack_travel) r.input_travel_lock_to_lock = *p.rack_travel;
    r.turns_lock_to_lock = r.input_travel_lock_to_lock / l.rack_gain;
  } else {
    r.pitman_sweep = std::asin(l.lock_input / p.pitman_arm_length);
    r.turns_lock_to_lock = 2.0 * r.steering_wheel_at_lock / (2.0 * kPi);
  }
  for (int i = 0; i < points; ++i) {
    const double x = l.lock_input * i / (points - 1);
    const LinkageState s = l.linkage.AtInput(x);
    RatioPoint q;
    q.steering_wheel = SteeringWheelAngle(l, x);
    q.inner = s.steer_left;
    q.outer = s.steer_right;
    q.local_ratio = SteeringWheelRate(l, x) / (0.5 * (s.rate_left + s.rate_right));
    r.curve.push_back(q);
  }

  if (explain) {
    explain->Section("Steering ratio (book section 2.2.2)");
    if (p.type == GearType::kRackAndPinion) {
      if (r.pinion_pcd)
        explain->Add(
            {"Rack gain",
             "book section 2.4.2",
             "c = pi PCD = pi z m",
             {{"z", static_cast<double>(*p.pinion_teeth), ""}, {"m", *p.pinion_module * 1000.0, "mm"}},
             {"c", r.rack_gain * 1000.0, "mm/rev"},
             ""});
      explain->Add({"Overall ratio on centre",
                    "book section 2.2.2",
                    "i = (d theta / dx) / (d delta_mean / dx) = (2 pi / c) / (d delta_mean / dx)",
                    {{"c", r.rack_gain * 1000.0, "mm/rev"},
                     Shown("d delta_mean/dx", mean_rate0, units::Dimension::kAnglePerLength, "deg/mm")},
                    {"i", r.overall_ratio, ""},
                    ""});
      explain->Add(
          {"Turns lock to lock",
           "book section 2.4.2",
           "N = rack travel / c",
           {{"travel", r.input_travel_lock_to_lock * 1000.0, "mm"}, {"c", r.rack_gain * 1000.0, "mm/rev"}},
           {"N", r.turns_lock_to_lock, "rev"},
           ""});
    } else {
      explain->Add({"Overall ratio on centre",
                    "book section 2.4.3",
                    "i = n / (r_p d delta_mean / dx)",
                    {{"n", p.box_ratio, ""},
                     {"r_p", p.pitman_arm_length * 1000.0, "mm"},
                     Shown("d delta_mean/dx", mean_rate0, units::Dimension::kAnglePerLength, "deg/mm")},
                    {"i", r.overall_ratio, ""},
                    ""});
      explain->Add({"Pitman-arm swing to the lock",
                    "book section 2.7.3 example",
                    "phi = asin(x_lock / r_p)",
                    {{"x_lock", l.lock_input * 1000.0, "mm"}, {"r_p", p.pitman_arm_length * 1000.0, "mm"}},
                    Shown("phi", *r.pitman_sweep, units::Dimension::kAngle, "deg"),
                    ""});
      explain->Add({"Turns lock to lock",
                    "book section 2.4.3",
                    "N = 2 n phi / 360",
                    {{"n", p.box_ratio, ""}, Shown("phi", *r.pitman_sweep, units::Dimension::kAngle, "deg")},
                    {"N", r.turns_lock_to_lock, "rev"},
                    ""});
    }
    explain->Add({"Rim force per unit torque",
                  "book section 2.2.1",
                  "F = T / (D / 2)",
                  {{"D", p.steering_wheel_diameter * 1000.0, "mm"}},
                  {"F/T", r.rim_force_per_torque, "N/(N m)"},
                  ""});
  }
  return r;
}

}  // namespace chassis::steering
