#pragma once
/// @file
/// The suspension as plain, immutable data: what the vehicle file's [suspension.front] and [suspension.rear]
/// sections describe, in SI (docs/vehicle-file.md lists every key). A linkage is given by its hardpoints, 3D
/// points of the LEFT-hand corner in ISO 8855 vehicle axes (x forward, y left, z up, metres; the ground is z
/// = 0 at the design ride height and the origin is where the vehicle file puts it, usually the front axle
/// line or a point ahead of the car). The right-hand corner is the mirror image (y -> -y). A concept-study
/// axle without hardpoints is `type = "lumped"`: its roll centre height, roll stiffness and wheel rate are
/// given directly. Ranges are checked by CheckSuspension, keyed by the file's key paths
/// ("suspension.front.spring_rate").

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "chassis/core/parameter_check.hpp"
#include "chassis/mechanics/vehicle.hpp"
#include "chassis/suspension/damper.hpp"
#include "chassis/suspension/vec3.hpp"

namespace chassis::suspension {

/// Suspension types of book Sect. 3.3 that Chassis can solve.
enum class LinkageType {
  kLumped,            ///< "lumped": no hardpoints; roll centre, roll stiffness and wheel rate given directly
  kDoubleWishbone,    ///< "double_wishbone": two A-arms and a track (or toe) rod, book Sect. 3.3.2
  kMacPherson,        ///< "macpherson": a strut through the top mount, a lower arm and a track rod
  kMultilink5,        ///< "multilink_5": five two-force links between body and upright
  kTrailingArm,       ///< "trailing_arm": the wheel carrier pivots on a lateral axis (book Sect. 3.3.3)
  kSemiTrailingArm,   ///< "semi_trailing_arm": as the trailing arm, on a skewed axis
  kSwingAxle,         ///< "swing_axle": the half-shaft and wheel swing about a longitudinal axis
  kSolidAxle4Link,    ///< "solid_axle_4link": a beam axle on two lower and two angled upper links
  kSolidAxlePanhard,  ///< "solid_axle_panhard": a beam axle on two lower links, a central upper link, a
                      ///< Panhard rod
  kSolidAxleWatts,    ///< "solid_axle_watts": as the Panhard axle, with a Watt's linkage for lateral location
  kTwistBeam,         ///< "twist_beam": two trailing arms joined by a torsionally soft cross beam (compound
                      ///< crank axle); a trailing arm in heave, a semi-trailing arm about the axis from each
                      ///< bush to the beam's shear centre in roll (twist_beam.hpp)
};

/// The name of a type as written in the vehicle file, e.g. "double_wishbone".
std::string LinkageTypeName(LinkageType t);
/// Every accepted type name, in the order of the enum.
std::vector<std::string> LinkageTypeNames();
/// True for the beam axles (both wheels on one body).
bool IsSolidAxle(LinkageType t);

/// One hardpoint a linkage type reads from the vehicle file.
struct HardpointSpec {
  std::string name;      ///< the key, e.g. "lower_ball_joint"
  bool required = true;  ///< false: optional (springs, dampers, the anti-roll bar link)
  std::string
      description;  ///< for docs and messages, e.g. "outer ball joint of the lower wishbone (on the upright)"
};

/// The hardpoints of a type, required first. Empty for kLumped.
const std::vector<HardpointSpec>& HardpointSpecs(LinkageType t);

/// Which body a spring, damper or anti-roll-bar link acts on at its lower end.
enum class MountBody {
  kUpright,  ///< "upright": the wheel carrier (the strut of a MacPherson, the arm of a trailing arm, the
             ///< axle)
  kLowerWishbone,  ///< "lower_wishbone": the lower A-arm (lower control arm) of a double wishbone or
                   ///< MacPherson
  kUpperWishbone,  ///< "upper_wishbone": the upper A-arm of a double wishbone
};
std::string MountBodyName(MountBody b);

/// A torsion anti-roll bar (book Sect. 3.4.2): a bar of length L_a twisted by two arms of length a, connected
/// to the left and right wheels by drop links.
struct AntiRollBar {
  double diameter = 0.0;          ///< outer diameter d in m, (0, 0.1]
  double inner_diameter = 0.0;    ///< bore d_i in m of a tubular bar, [0, d); 0 for a solid bar
  double shear_modulus = 79.3e9;  ///< G in Pa, (0, 500 GPa]; 79.3 GPa for spring steel
  double arm_length = 0.0;        ///< a in m, effective lever from the bar axis to the drop link, (0, 1]
  double active_length = 0.0;     ///< L_a in m of bar that twists (between the body bushes), (0, 3]
  /// Drop-link travel per wheel travel, (0, 2]. When absent the linkage's anti_roll_bar_link hardpoint gives
  /// it.
  std::optional<double> motion_ratio;
};

/// The suspension of one axle.
struct AxleSuspension {
  LinkageType type = LinkageType::kLumped;
  std::map<std::string, Vec3> hardpoints;  ///< left-hand corner, m, ISO 8855; keys of HardpointSpecs(type)
  MountBody spring_mount = MountBody::kLowerWishbone;  ///< body of spring_lower (linkages with wishbones)
  MountBody damper_mount = MountBody::kLowerWishbone;  ///< body of damper_lower
  MountBody bar_mount = MountBody::kLowerWishbone;     ///< body of anti_roll_bar_link
  double static_camber = 0.0;  ///< rad at design, negative with the top of the wheel inboard, [-10, 10] deg
  double static_toe = 0.0;     ///< rad at design, positive toe-in, [-5, 5] deg

  double unsprung_mass = 0.0;  ///< kg per wheel (half an axle), (0, 500]
  /// m above the ground, (0, 1.5]; required for a lumped axle, else the wheel centre height when absent
  std::optional<double> unsprung_cg_height;
  std::optional<double> tyre_rate;  ///< vertical stiffness of one tyre in N/m, (0, 1e7]

  // Springs (book Sect. 3.4, 3.9): one road spring per wheel. Linkages need spring_rate; lumped axles
  // wheel_rate.
  std::optional<double> spring_rate;         ///< k_s in N/m, (0, 1e7]
  std::optional<double> spring_free_length;  ///< m, (0, 2]
  std::optional<double> bump_stop_gap;       ///< m of wheel travel from design to first contact, (0, 0.5]
  std::optional<double> bump_stop_rate;      ///< N/m at the wheel once in contact, (0, 1e8]
  std::optional<AntiRollBar> anti_roll_bar;
  std::optional<Damper> damper;  ///< the damper's characteristic (its motion ratio from damper_lower/_upper)

  // Lumped axle.
  std::optional<double> roll_centre_height;  ///< m above the ground, [-0.5, 1.5]
  std::optional<double> roll_stiffness;      ///< N m/rad of the axle, springs and bar together, (0, 1e7]
  std::optional<double> wheel_rate;  ///< N/m at each wheel, (0, 1e7]; linkages: from spring and motion ratio

  // Kinematic sweep (book Sect. 3.6).
  double bump_travel = 0.08;     ///< m of wheel-centre travel up from design, (0, 0.3]
  double rebound_travel = 0.08;  ///< m of wheel-centre travel down from design, (0, 0.3]
  double rack_travel = 0.0;      ///< m of rack travel each way for the steering sweep, [0, 0.2]; 0: none
  bool inboard_brakes = false;   ///< brakes on the body (torque reacted by the body, not by the upright)
  /// twist_beam only: roll stiffness the cross beam's torsion adds to the axle, N m/rad of body roll, (0,
  /// 1e7]; it acts as an anti-roll bar in parallel with the springs.
  std::optional<double> beam_roll_stiffness;
};

/// The unsprung CG height of an axle: unsprung_cg_height, else the height of the wheel centre hardpoint.
double UnsprungCgHeight(const AxleSuspension& s);

/// [suspension.front] and [suspension.rear].
struct SuspensionParameters {
  AxleSuspension front;
  AxleSuspension rear;
};

/// Every range and consistency issue of the suspension on its vehicle, keyed "suspension.front.<key>": types
/// and hardpoints, masses against the vehicle mass, the contact patch against the track. A linkage that
/// cannot be assembled is found later, by the solver, with the members named.
std::vector<ParameterIssue> CheckSuspension(const mechanics::Vehicle& v, const SuspensionParameters& s);

/// @throws chassis::InputError with the first issue of CheckSuspension
void ValidateSuspension(const mechanics::Vehicle& v, const SuspensionParameters& s);

}  // namespace chassis::suspension
