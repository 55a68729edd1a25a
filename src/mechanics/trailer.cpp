#include "chassis/mechanics/trailer.hpp"

#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::mechanics {

using units::Dimension;

std::vector<ParameterIssue> CheckTrailer(const Trailer& t) {
  ParameterChecker c;
  c.InRange("mass.total", t.mass, Range::Positive(40000.0), Dimension::kMass, "kg");
  c.InRange("mass.cg_behind_hitch", t.cg_behind_hitch, Range::Positive(20.0), Dimension::kLength, "m");
  c.InRange("mass.cg_height", t.cg_height, Range::Positive(5.0), Dimension::kLength, "m");
  c.InRange("axle.behind_hitch", t.axle_behind_hitch, Range{0.3, 20.0, false, true}, Dimension::kLength, "m");
  c.InRange("hitch.behind_rear_axle", t.hitch_behind_rear_axle, Range::Closed(0.0, 6.0), Dimension::kLength,
            "m");
  c.InRange("hitch.height", t.hitch_height, Range::Positive(2.0), Dimension::kLength, "m");
  c.InRange("aero.drag_coefficient", t.drag_coefficient, Range::Closed(0.0, 2.0), Dimension::kDimensionless,
            "");
  c.InRange("aero.frontal_area", t.frontal_area, Range::Closed(0.0, 20.0), Dimension::kArea, "m^2");
  c.InRange("aero.centre_of_pressure_height", t.centre_of_pressure_height, Range::Closed(0.0, 6.0),
            Dimension::kLength, "m");
  c.InRange("tyres.rolling_resistance", t.rolling_resistance, Range::Closed(0.0, 0.1),
            Dimension::kDimensionless, "");
  c.InRange("tyres.starting_resistance", t.starting_resistance, Range::Closed(0.0, 0.2),
            Dimension::kDimensionless, "");
  c.Require(!(t.starting_resistance < t.rolling_resistance), "tyres.starting_resistance",
            "tyres.starting_resistance = " + text::FormatNumber(t.starting_resistance) +
                " is below tyres.rolling_resistance = " + text::FormatNumber(t.rolling_resistance) +
                "; the starting value is the larger");
  // The CG of a trailer sits ahead of its axle (a positive nose weight); well behind it the trailer is
  // unsafe, and the numbers are most likely a mix-up of the two distances.
  if (std::isfinite(t.axle_behind_hitch) && std::isfinite(t.cg_behind_hitch))
    c.Require(t.cg_behind_hitch < t.axle_behind_hitch + 1.0, "mass.cg_behind_hitch",
              "mass.cg_behind_hitch = " + FormatQuantity(t.cg_behind_hitch, Dimension::kLength, "m") +
                  " is more than 1 m behind the axle (axle.behind_hitch = " +
                  FormatQuantity(t.axle_behind_hitch, Dimension::kLength, "m") +
                  "); the CG of a trailer lies ahead of its axle, giving a downward nose weight");
  if (t.overrun_brake)
    c.InRange("overrun_brake.force_ratio", t.overrun_brake->force_ratio, Range::Positive(100.0),
              Dimension::kDimensionless, "");
  if (t.nose_weight_min)
    c.InRange("hitch.nose_weight_min", *t.nose_weight_min, Range::Closed(0.0, 1000.0), Dimension::kMass,
              "kg");
  if (t.nose_weight_max)
    c.InRange("hitch.nose_weight_max", *t.nose_weight_max, Range::Positive(1000.0), Dimension::kMass, "kg");
  if (t.nose_weight_min && t.nose_weight_max)
    c.Require(!(*t.nose_weight_min > *t.nose_weight_max), "hitch.nose_weight_min",
              "hitch.nose_weight_min = " + FormatQuantity(*t.nose_weight_min, Dimension::kMass, "kg") +
                  " is above hitch.nose_weight_max = " +
                  FormatQuantity(*t.nose_weight_max, Dimension::kMass, "kg"));
  if (t.car_kerb_mass)
    c.InRange("towing.car_kerb_mass", *t.car_kerb_mass, Range::Positive(60000.0), Dimension::kMass, "kg");
  return c.issues();
}

void ValidateTrailer(const Trailer& t) {
  const auto issues = CheckTrailer(t);
  if (!issues.empty()) throw InputError(issues.front().message);
}

}  // namespace chassis::mechanics
