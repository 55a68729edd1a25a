#include "chassis/suspension/anti_roll_bar.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::suspension {
namespace {

using units::Dimension;

void CheckBar(const AntiRollBar& b) {
  ParameterChecker c;
  c.InRange("anti_roll_bar.diameter", b.diameter, Range::Positive(0.1), Dimension::kLength, "mm");
  c.InRange("anti_roll_bar.inner_diameter", b.inner_diameter, Range{0.0, b.diameter, true, false},
            Dimension::kLength, "mm");
  c.InRange("anti_roll_bar.shear_modulus", b.shear_modulus, Range::Positive(500e9), Dimension::kPressure,
            "GPa");
  c.InRange("anti_roll_bar.arm_length", b.arm_length, Range::Positive(1.0), Dimension::kLength, "mm");
  c.InRange("anti_roll_bar.active_length", b.active_length, Range::Positive(3.0), Dimension::kLength, "mm");
  c.ThrowIfAny();
}

double PolarMoment(const AntiRollBar& b) {
  return kPi * (std::pow(b.diameter, 4) - std::pow(b.inner_diameter, 4)) / 32.0;
}

}  // namespace

double BarTorsionalStiffness(const AntiRollBar& b) {
  CheckBar(b);
  return b.shear_modulus * PolarMoment(b) / b.active_length;
}

double BarEndRate(const AntiRollBar& b) { return BarTorsionalStiffness(b) / (b.arm_length * b.arm_length); }

double BarRollStiffness(const AntiRollBar& b, double track, double motion_ratio) {
  ParameterChecker c;
  c.InRange("track", track, Range{0.3, 3.5, false, true}, Dimension::kLength, "mm");
  c.InRange("anti_roll_bar.motion_ratio", motion_ratio, Range::Positive(2.0), Dimension::kDimensionless, "");
  c.ThrowIfAny();
  const double lever = motion_ratio * track / b.arm_length;
  return BarTorsionalStiffness(b) * lever * lever;
}

void ExplainBarRollStiffness(const AntiRollBar& b, double track, double mr, const std::string& axle,
                             Explanation& e) {
  const double kt = BarTorsionalStiffness(b);
  e.Add({"Anti-roll bar torsional stiffness, " + axle,
         "book Sect. 3.4.2",
         "k_t = G pi (d^4 - d_i^4) / (32 L_a)",
         {{"G", b.shear_modulus / 1e9, "GPa"},
          {"d", b.diameter * 1000.0, "mm"},
          {"d_i", b.inner_diameter * 1000.0, "mm"},
          {"L_a", b.active_length * 1000.0, "mm"}},
         {"k_t", kt, "N m/rad"},
         ""});
  e.Add({"Anti-roll bar roll stiffness, " + axle,
         "book Sect. 3.4.2",
         "K_bar = k_t (MR t / a)^2",
         {{"k_t", kt, "N m/rad"},
          {"MR", mr, ""},
          {"t", track * 1000.0, "mm"},
          {"a", b.arm_length * 1000.0, "mm"}},
         Shown("K_bar", BarRollStiffness(b, track, mr), units::Dimension::kAngularStiffness, "N m/deg"),
         "arm bending and bush compliance neglected"});
}

}  // namespace chassis::suspension
