#pragma once
// A trailer built in code for the towing tests, with the numbers the tests depend on.

#include "chassis/mechanics/trailer.hpp"

namespace chassis::mechanics::testing {

/// A single-axle caravan: 1400 kg, CG 3.75 m behind the coupling and 0.9 m high, axle 4.0 m behind the
/// coupling, so the static nose weight is 1400 x 0.25 / 4 = 87.5 kg; coupling 1.0 m behind the car's rear
/// axle, 0.40 m high.
inline Trailer Caravan() {
  Trailer t;
  t.name = "test caravan";
  t.mass = 1400.0;
  t.cg_behind_hitch = 3.75;
  t.cg_height = 0.90;
  t.axle_behind_hitch = 4.0;
  t.hitch_behind_rear_axle = 1.0;
  t.hitch_height = 0.40;
  t.drag_coefficient = 0.40;
  t.frontal_area = 5.0;
  t.centre_of_pressure_height = 1.40;
  t.rolling_resistance = 0.012;
  t.starting_resistance = 0.012;
  t.nose_weight_min = 56.0;
  t.nose_weight_max = 100.0;
  return t;
}

}  // namespace chassis::mechanics::testing
