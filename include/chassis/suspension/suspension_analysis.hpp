#pragma once
/// @file
/// The suspension study of a vehicle (book Sect. 3.1-3.11): for each axle the kinematic curves of its
/// linkage, the spring, wheel, ride and roll rates; then the lateral load transfer in cornering with its
/// three parts per axle and the roll gradient, and the anti-dive / anti-squat percentages with the pitch
/// under braking or acceleration. A lumped axle contributes its given roll centre, roll stiffness and wheel
/// rate.
///
/// The wheel rate of a linkage is k_s MR^2 at design with the spring's kinematic motion ratio (or the given
/// wheel_rate); along the heave curve k_s MR(s)^2 plus the bump stop's rate beyond its gap. The roll
/// stiffness of an axle is that of its springs, k_w T^2 / 2, plus its anti-roll bar's k_t (MR_bar T / a)^2,
/// with the vehicle's track T. Without [brakes] front_share the brake balance is the ideal one at the
/// deceleration asked for, beta = (b + h D/g) / L (book Sect. 1.5.3).

#include <optional>
#include <string>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/explain.hpp"
#include "chassis/mechanics/vehicle.hpp"
#include "chassis/suspension/anti_pitch.hpp"
#include "chassis/suspension/kinematic_sweep.hpp"
#include "chassis/suspension/load_transfer.hpp"
#include "chassis/suspension/member_forces.hpp"
#include "chassis/suspension/suspension_parameters.hpp"

namespace chassis::suspension {

struct SuspensionOptions {
  double lateral_acceleration = 0.5 * kStandardGravity;  ///< A_y in m/s^2 for the load transfer, [0, 30]
  double longitudinal_acceleration =
      -0.5 * kStandardGravity;  ///< A_x in m/s^2 for the pitch, [-30, 30]; < 0 braking
  SweepOptions sweep;
  /// A target ride frequency of the sprung corners, Hz in (0, 5]: reports the wheel and spring rates that
  /// give it (book Sect. 3.9.1).
  std::optional<double> target_frequency;
};

struct AxleRates {
  std::optional<double> spring_rate;              ///< k_s in N/m
  std::optional<double> spring_motion_ratio;      ///< MR at design
  double wheel_rate = 0.0;                        ///< k_w in N/m
  std::optional<double> ride_rate;                ///< k_r in N/m (with a tyre_rate)
  double sprung_corner_mass = 0.0;                ///< kg of sprung mass per wheel at rest
  std::optional<double> natural_frequency;        ///< Hz of the sprung corner on the ride (or wheel) rate
  double spring_roll_stiffness = 0.0;             ///< N m/rad
  double bar_roll_stiffness = 0.0;                ///< N m/rad
  double beam_roll_stiffness = 0.0;               ///< N m/rad of a twist beam's cross beam (given)
  double roll_stiffness = 0.0;                    ///< N m/rad, springs, bar and beam
  std::optional<double> bar_torsional_stiffness;  ///< k_t in N m/rad
  std::optional<double> bar_motion_ratio;
  double roll_centre_height = 0.0;               ///< m above the ground at design
  double unsprung_cg_height = 0.0;               ///< m
  std::optional<double> damper_coefficient;      ///< N s/m at the damper, low-speed mean of bump and rebound
  std::optional<double> damper_motion_ratio;     ///< damper travel per wheel travel (1 for a lumped axle)
  std::optional<double> damping_ratio;           ///< zeta of the sprung corner, book Sect. 3.5
  std::optional<double> wheel_rate_for_target;   ///< N/m for SuspensionOptions::target_frequency
  std::optional<double> spring_rate_for_target;  ///< N/m, k_w / MR^2 with the spring's motion ratio
};

struct AxleAnalysis {
  std::string name;  ///< "front" / "rear"
  LinkageType type = LinkageType::kLumped;
  std::optional<KinematicSweep> kinematics;  ///< absent for a lumped axle
  std::vector<double> wheel_rate_curve;      ///< N/m at each heave point of `kinematics`, bump stop included
  AxleRates rates;
  /// Static member forces at design (book Sect. 3.10) of the left corner (a beam axle: the whole axle) for
  /// the vertical load at rest, a 3 g bump (with the bump stop by superposition), braking or driving at A_x,
  /// cornering at A_y as the outer wheel of a right-hand turn, and braking in the turn. Empty for a lumped
  /// axle.
  std::vector<MemberForceCase> member_forces;
};

struct SuspensionResult {
  AxleAnalysis front, rear;
  LateralLoadTransfer load_transfer;
  AntiPitchResult anti_pitch;
  double brake_front_share = 0.0;          ///< beta used for the anti-dive
  bool brake_share_ideal = false;          ///< true: the ideal balance, no [brakes] front_share
  double longitudinal_acceleration = 0.0;  ///< A_x in m/s^2 asked for
  double pitch_angle = 0.0;                ///< rad at A_x, positive nose down (braking) or nose up (driving)
  std::vector<std::string> notes;          ///< assumptions taken
  Explanation explanation;
};

/// @throws chassis::InputError when the suspension does not fit the vehicle (CheckSuspension) or an option is
/// out of
///         range
/// @throws chassis::SolverError when a linkage position cannot be reached or locks
SuspensionResult AnalyseSuspension(const mechanics::Vehicle& v, const SuspensionParameters& s,
                                   const SuspensionOptions& o = {});

/// The rates of one axle from its parameters and (for a linkage) its kinematics at design; `track` is the
/// vehicle's, `sprung_axle_load` the sprung weight on the axle in N.
/// @throws chassis::InputError when the spring or bar data are incomplete
AxleRates AxleRatesOf(const AxleSuspension& s, const KinematicSweep* kinematics, double track,
                      double sprung_axle_load, Explanation* explain = nullptr,
                      const std::string& axle = "front");

}  // namespace chassis::suspension
