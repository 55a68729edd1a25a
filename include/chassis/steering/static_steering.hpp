#pragma once
/// @file
/// Forces of steering a stationary vehicle (book section 2.7): the tyre scrub moment, the jacking moment of
/// the kingpin inclination, their total about each kingpin (book Eq. 2.17), the track-rod and rack forces,
/// the steering-box moment and the steering-wheel torque, and the feedback torque of a kerb strike.
///
///   scrub (2.7.1):    M_S = mu_e W h,  h = sqrt(d^2 + (a/3)^2)
///   jacking (2.7.2):  M_J = W d sin(lambda) cos(lambda) sin(delta)
///   total (Eq. 2.17): M_T = M_S + M_J, for each wheel at its own steer angle
///   wheel (2.7.3):    T_SW = M_SB / (n eta) = F (dx/d theta) / eta_f
/// with W the static load on the wheel, d the kingpin offset at the ground, a the contact patch diameter (a/3
/// the mean radius of a uniformly loaded disc about its centre), lambda the kingpin inclination, mu_e the
/// effective interface friction (which falls as d/a grows because the tyre then rolls round the kingpin
/// instead of twisting on the spot: the book's Fig. 2.38), F the force the rack or centre link must apply
/// (book: F = F1 + F2) and M_SB the moment at the steering box. A kerb strike fed back through the linkage is
/// reduced by the reverse efficiency: T_SW = M_SB eta_r / n.

#include <optional>
#include <string>

#include "chassis/core/explain.hpp"
#include "chassis/core/interpolation.hpp"
#include "chassis/steering/steering_layout.hpp"

namespace chassis::steering {

/// Chassis's default mu_e against d/a: 0.62 at d/a = 0, 0.58 at 0.1 (the one value the book reads from its
/// Fig. 2.38 in example E2.1), falling to 0.24 at d/a = 1 and held beyond. Only the point at 0.1 is the
/// book's; the rest of the shape is Chassis's assumption (a scrub friction that falls as the tyre rolls more
/// round the kingpin). Give steering.scrub_friction or --scrub-friction for a measured value.
const LinearTable& DefaultScrubFrictionCurve();

/// Effective radius of the scrub moment, h = sqrt(d^2 + (a/3)^2), in m.
/// @param kingpin_offset  d in m (its sign does not matter here)
/// @param contact_patch_diameter  a in m, > 0
double EffectiveScrubRadius(double kingpin_offset, double contact_patch_diameter);

/// M_S = mu_e W h in N m. @param mu_e > 0, @param load W in N >= 0, @param h in m >= 0
double ScrubMoment(double mu_e, double load, double h);

/// M_J = W d sin(lambda) cos(lambda) sin(|delta|) in N m (book section 2.7.2); lambda and delta in rad.
double JackingMoment(double load, double kingpin_offset, double kingpin_inclination, double steer_angle);

struct StaticSteeringOptions {
  /// Steer-angle magnitudes of the left and right wheels in rad, [0, 90) deg, both or neither. The turn goes
  /// towards the wheel with the larger angle (the inner one). Neither: full lock to the right, the right
  /// wheel at the inner lock and the left at the linkage's outer angle (the book's example E2.1 has left 28,
  /// right 45 deg).
  std::optional<double> steer_left;
  std::optional<double> steer_right;
  std::optional<double> scrub_friction;          ///< mu_e, (0, 1.5]; overrides the layout's and the curve
  std::optional<double> contact_patch_diameter;  ///< a in m, (0.05, 0.6]; overrides the layout's
  /// N of a longitudinal kerb strike at one wheel's hub, for the feedback torque, >= 0
  double kerb_force = 5000.0;
  /// s to move the rack (or link) lock to lock, for the mean power P = F travel / t (book section 2.7), (0,
  /// 30]
  double lock_to_lock_time = 2.0;
};

struct StaticWheel {
  double steer_angle = 0.0;      ///< rad (magnitude)
  double load = 0.0;             ///< W in N
  double scrub_moment = 0.0;     ///< M_S in N m
  double jacking_moment = 0.0;   ///< M_J in N m
  double total_moment = 0.0;     ///< M_T in N m (Eq. 2.17)
  double track_rod_force = 0.0;  ///< N in this wheel's rod (the drag link for the left wheel of a four-bar)
};

struct StaticSteeringResult {
  double contact_patch_diameter = 0.0;  ///< a in m
  std::string contact_patch_source;
  double effective_radius = 0.0;      ///< h in m
  double d_over_a = 0.0;              ///< |d| / a
  double scrub_friction = 0.0;        ///< mu_e
  std::string scrub_friction_source;  ///< "option" (StaticSteeringOptions), "steering.scrub_friction" or "default curve"
  bool right_turn = true;
  StaticWheel left, right;
  double input_force = 0.0;            ///< N the rack or centre (drag) link applies: the book's F = F1 + F2
  double steering_box_moment = 0.0;    ///< M_SB in N m at the box (or the pinion torque of a rack)
  double steering_wheel_torque = 0.0;  ///< T_SW in N m without assistance, forward efficiency
  double rim_force = 0.0;              ///< N at the rim for T_SW
  double kerb_moment = 0.0;            ///< N m about the kingpin from the kerb force at the hub, F r_a
  double kerb_feedback_torque = 0.0;   ///< N m felt at the steering wheel (reverse efficiency)
  double rack_power = 0.0;             ///< W to move the rack lock to lock in the given time against F
  LinkageState position;               ///< the linkage where the forces were resolved
};

/// @throws chassis::InputError when there is no contact patch diameter (no tyre size and none given), or an
/// option
///         is out of range
StaticSteeringResult AnalyseStaticSteering(const SteeringLayout& layout,
                                           const StaticSteeringOptions& options = {},
                                           Explanation* explain = nullptr);

}  // namespace chassis::steering
