#include "chassis/steering/steering_box.hpp"

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/steering/rack_and_pinion.hpp"

namespace chassis::steering {
namespace {

void Positive(double v, const std::string& what) {
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError(what + " must be > 0");
}
void Efficiency(double v, const std::string& what) {
  if (!(v > 0.0 && v <= 1.0)) throw InputError(what + " must lie in (0, 1]");
}

}  // namespace

double PitmanTravel(double arm_length, double half_sweep) {
  Positive(arm_length, "the Pitman arm length");
  if (!(half_sweep > 0.0 && half_sweep < kPi / 2.0))
    throw InputError("the Pitman arm's swing either side of centre must lie in (0, 90) deg");
  return 2.0 * arm_length * std::sin(half_sweep);
}

double BoxSteeringWheelTorque(double box_moment, double box_ratio, double efficiency) {
  Positive(box_ratio, "the box ratio");
  Efficiency(efficiency, "the box efficiency");
  return box_moment / (box_ratio * efficiency);
}

double BoxFeedbackTorque(double box_moment, double box_ratio, double reverse_efficiency) {
  Positive(box_ratio, "the box ratio");
  Efficiency(reverse_efficiency, "the reverse efficiency");
  return box_moment * reverse_efficiency / box_ratio;
}

const std::vector<double>& StandardModules() {
  static const std::vector<double> modules = {0.5e-3, 0.6e-3, 0.8e-3, 1e-3, 1.25e-3, 1.5e-3, 2e-3,
                                              2.5e-3, 3e-3,   4e-3,   5e-3, 6e-3,    8e-3,   10e-3};
  return modules;
}

double NearestStandardModule(double module) {
  double best = StandardModules().front();
  for (double m : StandardModules())
    if (std::abs(m - module) < std::abs(best - module)) best = m;
  return best;
}

BoxToRackResult ConvertBoxToRack(const BoxToRackInput& in, Explanation* explain) {
  Positive(in.box_torque, "the box's steering-wheel torque");
  Efficiency(in.box_efficiency, "the box efficiency");
  Positive(in.box_turns, "the box's turns lock to lock");
  Efficiency(in.rack_efficiency, "the rack efficiency");
  BoxToRackResult r;
  r.travel = PitmanTravel(in.pitman_arm_length, in.pitman_half_sweep);
  // First analysis: the trial pinion. Equal work at the wheels: T N eta is the same for both gears.
  r.pcd = PinionPitchDiameter(in.pinion_teeth, in.pinion_module);
  r.revolutions = PinionRevolutions(r.travel, r.pcd);
  r.torque = in.box_torque * in.box_efficiency * in.box_turns / (in.rack_efficiency * r.revolutions);
  r.torque_change_pct = 100.0 * (r.torque / in.box_torque - 1.0);
  // Second analysis: the turns that keep the torque, and the pinion that gives them with the same teeth.
  r.turns_for_equal_torque = in.box_turns * in.box_efficiency / in.rack_efficiency;
  r.pcd_for_equal_torque = r.travel / (kPi * r.turns_for_equal_torque);
  r.module_exact = r.pcd_for_equal_torque / in.pinion_teeth;
  r.module_standard = NearestStandardModule(r.module_exact);
  r.pcd_standard = in.pinion_teeth * r.module_standard;
  r.revolutions_standard = PinionRevolutions(r.travel, r.pcd_standard);
  r.torque_standard =
      in.box_torque * in.box_efficiency * in.box_turns / (in.rack_efficiency * r.revolutions_standard);
  r.torque_change_standard_pct = 100.0 * (r.torque_standard / in.box_torque - 1.0);
  if (explain) {
    explain->Section("Replacing the box by a rack and pinion (book section 2.7.3 example)");
    explain->Add({"Rack travel",
                  "book section 2.7.3",
                  "L = 2 r_p sin(phi)",
                  {{"r_p", in.pitman_arm_length * 1000.0, "mm"},
                   Shown("phi", in.pitman_half_sweep, units::Dimension::kAngle, "deg")},
                  {"L", r.travel * 1000.0, "mm"},
                  "the rack must travel as far as the Pitman arm's end"});
    explain->Add({"Trial pinion",
                  "book section 2.4.2",
                  "PCD = z m, N = L / (pi PCD)",
                  {{"z", static_cast<double>(in.pinion_teeth), ""}, {"m", in.pinion_module * 1000.0, "mm"}},
                  {"N", r.revolutions, "rev"},
                  ""});
    explain->Add({"Steering-wheel torque with the trial rack",
                  "book section 2.7.3",
                  "T_rack = T_box eta_b N_b / (eta_r N_r)",
                  {{"T_box", in.box_torque, "N m"},
                   {"eta_b", in.box_efficiency, ""},
                   {"N_b", in.box_turns, "rev"},
                   {"eta_r", in.rack_efficiency, ""},
                   {"N_r", r.revolutions, "rev"}},
                  {"T_rack", r.torque, "N m"},
                  ""});
    explain->Add(
        {"Turns for the box's torque",
         "book section 2.7.3",
         "N_r = N_b eta_b / eta_r",
         {{"N_b", in.box_turns, "rev"}, {"eta_b", in.box_efficiency, ""}, {"eta_r", in.rack_efficiency, ""}},
         {"N_r", r.turns_for_equal_torque, "rev"},
         ""});
    explain->Add({"Module for those turns",
                  "book section 2.7.3",
                  "m = L / (pi N_r z), rounded to ISO 54 series I",
                  {{"L", r.travel * 1000.0, "mm"},
                   {"N_r", r.turns_for_equal_torque, "rev"},
                   {"z", static_cast<double>(in.pinion_teeth), ""}},
                  {"m", r.module_standard * 1000.0, "mm"},
                  "exact " + text::FormatNumber(r.module_exact * 1000.0, 4) + " mm"});
    explain->Add({"Steering-wheel torque with the standard module",
                  "book section 2.7.3",
                  "T = T_box eta_b N_b / (eta_r N)",
                  {{"N", r.revolutions_standard, "rev"}},
                  {"T", r.torque_standard, "N m"},
                  ""});
  }
  return r;
}

}  // namespace chassis::steering
