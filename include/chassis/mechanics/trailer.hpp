#pragma once
/// @file
/// A trailer or caravan as plain data: what a trailer file describes (docs/vehicle-file.md, "Trailer files"),
/// in SI, with the coupling's place on the towing car. Lengths along the road are horizontal distances
/// measured rearwards from the coupling (hitch) point; heights are above the ground.

#include <optional>
#include <string>
#include <vector>

#include "chassis/core/parameter_check.hpp"

namespace chassis::mechanics {

/// An overrun (inertia) brake: the trailer pushing on the coupling when the car slows applies the trailer's
/// brakes through the drawbar linkage, so that the trailer brakes itself in proportion to the push.
struct OverrunBrake {
  /// k: brake force at the trailer's tyres per newton of push at the coupling, (0, 100]. A trailer braking
  /// itself fully would need an infinite k; k = 9 leaves a tenth of the trailer's braking to the car (B_t /
  /// (B_t + P) = k / (1 + k)).
  double force_ratio = 9.0;
};

struct Trailer {
  std::string name;
  double mass = 0.0;               ///< m_t in kg, laden, (0, 40000]
  double cg_behind_hitch = 0.0;    ///< x_g in m, coupling to the trailer's CG, (0, 20]
  double cg_height = 0.0;          ///< h_t in m above the ground, (0, 5]
  double axle_behind_hitch = 0.0;  ///< l_t in m, coupling to the axle (the middle of a tandem), (0.3, 20]
  double hitch_behind_rear_axle = 0.0;  ///< e in m, the car's rear axle to the coupling, [0, 6]
  double hitch_height = 0.0;            ///< h_h in m, the coupling's height above the ground, (0, 2]
  double drag_coefficient =
      0.0;                    ///< C_Dt: the combination's extra drag referred to the trailer's area, [0, 2]
  double frontal_area = 0.0;  ///< A_t in m^2, [0, 20]
  double centre_of_pressure_height = 0.0;     ///< c_t in m where the trailer's drag acts, [0, 6]
  double rolling_resistance = 0.0;            ///< C_Rt of the trailer's tyres, [0, 0.1]
  double starting_resistance = 0.0;           ///< C_Rt at standstill, [C_Rt, 0.2]
  std::optional<OverrunBrake> overrun_brake;  ///< absent: an unbraked trailer, the car brakes it all
  std::optional<double> nose_weight_min;      ///< kg, the least static coupling load recommended, [0, 1000]
  std::optional<double> nose_weight_max;      ///< kg, the most the coupling and towbar may carry, (0, 1000]
  /// The towing car's kerb mass in kg for the 85 % guideline; the car's mass.total when absent, (0, 60000].
  std::optional<double> car_kerb_mass;
};

/// Every range and plausibility issue of a trailer, keyed by its path in the trailer file.
std::vector<ParameterIssue> CheckTrailer(const Trailer& t);

/// @throws chassis::InputError with the first issue of CheckTrailer
void ValidateTrailer(const Trailer& t);

}  // namespace chassis::mechanics
