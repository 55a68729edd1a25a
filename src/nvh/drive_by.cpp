#include "chassis/nvh/drive_by.hpp"

#include <cmath>
#include <string>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "nvh/check.hpp"

namespace chassis::nvh {

double PowerToMassRatio(double rated_power, double mass) {
  detail::CheckPositive("rated power", rated_power, 2e6, "W");
  detail::CheckPositive("mass in running order", mass, 1e5, "kg");
  return rated_power / 1000.0 / mass * 1000.0;
}

double UrbanAcceleration(double pmr) {
  detail::CheckPositive("PMR", pmr, 2000.0, "kW/t");
  return 0.63 * std::log10(pmr) - 0.09;
}

double ReferenceAcceleration(double pmr) {
  detail::CheckPositive("PMR", pmr, 2000.0, "kW/t");
  return pmr >= 25.0 ? 1.59 * std::log10(pmr) - 1.41 : UrbanAcceleration(pmr);
}

DriveByResult UrbanLevel(double pmr, const std::vector<GearTest>& gears) {
  DriveByResult r;
  r.pmr = pmr;
  r.reference_acceleration = ReferenceAcceleration(pmr);
  r.urban_acceleration = UrbanAcceleration(pmr);
  if (gears.empty() || gears.size() > 2)
    throw InputError("drive-by: give the results of one gear or of two bracketing gears, not " +
                     std::to_string(gears.size()));
  for (const GearTest& g : gears) {
    detail::CheckPositive("gear acceleration a_wot", g.acceleration, 10.0, "m/s^2");
    detail::CheckRange("L_wot", g.level_wot, 30.0, 130.0, "dB(A)");
    detail::CheckRange("L_crs", g.level_crs, 30.0, 130.0, "dB(A)");
  }
  const double ref = r.reference_acceleration;
  if (gears.size() == 1) {
    const GearTest& g = gears.front();
    if (std::abs(g.acceleration - ref) > 0.05 * ref)
      throw InputError("drive-by: one gear's a_wot = " + text::FormatNumber(g.acceleration, 4) +
                       " m/s^2 is not within 5 % of a_wot,ref = " + text::FormatNumber(ref, 4) +
                       " m/s^2; give two gears whose accelerations bracket it (ISO 362-1:2015, 9.2.2)");
    r.gears_used = 1;
    r.gear_weighting = 1.0;
    r.level_wot = g.level_wot;
    r.level_crs = g.level_crs;
    r.partial_power_factor = 1.0 - r.urban_acceleration / g.acceleration;
  } else {
    const GearTest &lo = gears[0], &hi = gears[1];
    if (!(lo.acceleration >= ref && hi.acceleration <= ref && lo.acceleration > hi.acceleration))
      throw InputError("drive-by: the two gears' a_wot = " + text::FormatNumber(lo.acceleration, 4) + " and " +
                       text::FormatNumber(hi.acceleration, 4) + " m/s^2 do not bracket a_wot,ref = " +
                       text::FormatNumber(ref, 4) + " m/s^2 (give the lower gear first)");
    r.gears_used = 2;
    r.gear_weighting = (ref - hi.acceleration) / (lo.acceleration - hi.acceleration);
    r.level_wot = hi.level_wot + r.gear_weighting * (lo.level_wot - hi.level_wot);
    r.level_crs = hi.level_crs + r.gear_weighting * (lo.level_crs - hi.level_crs);
    r.partial_power_factor = 1.0 - r.urban_acceleration / ref;
  }
  if (r.partial_power_factor < 0.0) r.partial_power_factor = 0.0;  // a_urban above the test acceleration
  r.level_urban = r.level_wot - r.partial_power_factor * (r.level_wot - r.level_crs);
  return r;
}

int DriveByLimit(DriveByCategory category, DriveByPhase phase, double pmr, double mass, bool sports_m1) {
  const int p = phase == DriveByPhase::kPhase1 ? 0 : phase == DriveByPhase::kPhase2 ? 1 : 2;
  if (category == DriveByCategory::kM1) {
    detail::CheckPositive("PMR", pmr, 2000.0, "kW/t");
    static const int kM1[4][3] = {{72, 70, 68}, {73, 71, 69}, {75, 73, 71}, {75, 74, 72}};
    if (sports_m1 && pmr > 200.0) return kM1[3][p];
    return pmr <= 120.0 ? kM1[0][p] : pmr <= 160.0 ? kM1[1][p] : kM1[2][p];
  }
  detail::CheckPositive("technically permissible maximum laden mass", mass, 3500.0, "kg");
  static const int kN1[2][3] = {{72, 71, 69}, {74, 73, 71}};
  return mass <= 2500.0 ? kN1[0][p] : kN1[1][p];
}

}  // namespace chassis::nvh
