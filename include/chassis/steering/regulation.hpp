#pragma once
/// @file
/// Steering requirements (book section 2.2): the steering-effort limits of UN Regulation No. 79 (steering
/// equipment) and the manoeuvrability circle of EU Regulation 1230/2012.
///
/// UN R79 (Rev. 3, 2017), its table of steering control effort (for the vehicle driven from
/// straight ahead into a spiral at 10 km/h until the turning radius in the table is reached, within the time
/// given):
///   category  intact: effort  time  radius     with a failure: effort  time  radius
///   M1                150 N   4 s   12 m                       300 N   4 s   20 m
///   M2                150 N   4 s   12 m                       300 N   4 s   20 m
///   M3                200 N   4 s   12 m (*)                   450 N   6 s   20 m
///   N1                200 N   4 s   12 m                       300 N   4 s   20 m
///   N2                250 N   4 s   12 m                       400 N   4 s   20 m
///   N3                200 N   4 s   12 m (*)                   450 N   6 s   20 m
///   (*) or full lock if 12 m cannot be reached.
/// These are the values as Chassis records them; check them against the current text of the regulation before
/// relying on them for approval. EU Regulation 1230/2012 (Annex I, Part C; formerly Directive 97/27/EC)
/// requires M2, M3, N2 and N3 vehicles to turn within a circle of 12.5 m outer radius (and 5.3 m inner); M1
/// and N1 have no statutory turning circle.

#include <optional>
#include <string>

#include "chassis/core/explain.hpp"
#include "chassis/steering/steering_layout.hpp"

namespace chassis::steering {

struct EffortLimits {
  std::string category;
  double intact_effort = 0.0;                      ///< N at the rim
  double intact_time = 0.0;                        ///< s
  double intact_radius = 0.0;                      ///< m
  double failed_effort = 0.0;                      ///< N
  double failed_time = 0.0;                        ///< s
  double failed_radius = 0.0;                      ///< m
  std::optional<double> max_outer_turning_radius;  ///< m (EU 1230/2012) for M2, M3, N2, N3
};

/// @param category "M1", "M2", "M3", "N1", "N2" or "N3"
/// @throws chassis::InputError for another category
EffortLimits R79EffortLimits(const std::string& category);

struct RegulationCheck {
  EffortLimits limits;
  double intact_rim_force = 0.0;  ///< N, with assistance, at the intact test radius (10 km/h)
  double failed_rim_force = 0.0;  ///< N, without assistance, at the failure test radius (10 km/h)
  bool intact_ok = false, failed_ok = false;
  bool reaches_intact_radius =
      false;  ///< the lock reaches the 12 m test radius (else the test runs at full lock)
  std::optional<bool> turning_circle_ok;  ///< against the 12.5 m outer radius where it applies
  double parking_rim_force = 0.0;     ///< N unassisted at full lock, standing (an upper bound, informative)
  double outer_turning_radius = 0.0;  ///< m: wall to wall when the body is known, else kerb to kerb
};

/// The R79 effort check from the moving-vehicle model (aligning_moments.hpp) at 10 km/h on the test radii (or
/// at full lock when the lock cannot reach them), the intact case with the assist of the layout (EPAS at 10
/// km/h, HPAS), the failure case without; and the turning circle against EU 1230/2012 where it applies.
/// @param parking_torque  unassisted steering-wheel torque in N m standing at full lock (static_steering.hpp)
RegulationCheck CheckSteeringRegulations(const SteeringLayout& layout, double parking_torque,
                                         Explanation* explain = nullptr);

}  // namespace chassis::steering
