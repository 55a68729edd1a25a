#pragma once
/// @file
/// The steering system as plain, immutable data: what the vehicle file's [steering] section describes, in SI
/// (docs/vehicle-file.md lists every key). Ranges are checked by CheckSteering, keyed by the file's key
/// paths.

#include <optional>
#include <string>
#include <vector>

#include "chassis/core/interpolation.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/steering/linkage.hpp"

namespace chassis::steering {

enum class GearType {
  kRackAndPinion,  ///< "rack_and_pinion": the pinion drives the rack, which drives two track rods (six-bar)
  kBox,            ///< "box": recirculating ball or worm box with a Pitman arm
};

enum class AssistType { kNone, kHpas, kEpas };

/// Hydraulic power assistance: a rotary valve opened by the torsion-bar torque, feeding a cylinder on the
/// rack. Boost characteristic (a parabola between the valve's threshold and full-open torques, a common valve
/// shape):
///   p(T) = 0 for |T| <= T0;  p_max ((|T| - T0)/(T1 - T0))^2 for T0 < |T| < T1;  p_max beyond.
struct HpasParameters {
  double piston_area = 0.0;       ///< A in m^2, effective area of the rack cylinder, (0, 0.01]
  double relief_pressure = 0.0;   ///< p_max in Pa, (0, 250 bar]
  double threshold_torque = 0.0;  ///< T0 in N m at the steering wheel where the valve starts to open, [0, 10]
  double full_torque = 0.0;       ///< T1 in N m where the pressure reaches p_max, (T0, 30]
};

/// Electric power assistance: a motor on the column (or pinion) adding torque according to an assist map.
///   T_a = min(T_max, G (|T_d| - T_db)) f(v) for |T_d| > T_db, else 0,
/// with the driver's torque T_d, boost gain G, deadband T_db and a speed factor f(v) in [0, 1].
struct EpasParameters {
  double gain = 0.0;               ///< G, assist N m per driver N m above the deadband, [0, 50]
  double deadband_torque = 0.0;    ///< T_db in N m, [0, 10]
  double max_assist_torque = 0.0;  ///< T_max in N m at the steering column, (0, 300]
  LinearTable speed_factor;        ///< v in m/s -> f(v) in [0, 1]; empty means f = 1
  double motor_reduction = 0.0;    ///< n_m, motor to column gear ratio, (0, 200]
  double gear_efficiency = 0.9;    ///< eta_g of the reduction gear, (0, 1]
  double motor_efficiency = 0.8;   ///< eta_m, electrical to mechanical, (0, 1]
  double supply_voltage = 12.0;    ///< V in volts, (0, 1000]
  double lock_to_lock_time = 2.0;  ///< s to steer from lock to lock when parking, (0, 30]
};

/// Steer-by-wire: the overall ratio scheduled against vehicle speed.
struct SteerByWireParameters {
  LinearTable ratio;  ///< v in m/s -> overall ratio steering-wheel angle / road-wheel angle, each in [3, 40]
};

/// A rubber bush of the suspension link that carries the left wheel, in plan view.
struct Bush {
  double x = 0.0;  ///< m forward of the wheel centre, [-1, 1]
  double y = 0.0;  ///< m to the left of the wheel centre (negative: inboard for the left wheel), [-1, 1]
  double stiffness = 0.0;  ///< radial stiffness in N/m, (0, 1e9]
};

/// Compliance steer (book section 2.5.2): the steering system's torsional stiffness about each kingpin, and
/// optionally the two bushes of the link (lower arm or subframe) that locates the wheel carrier in plan view.
struct ComplianceParameters {
  std::optional<double>
      kingpin_stiffness;  ///< N m/rad about one kingpin with the steering wheel held, (0, 1e7]
  std::optional<Bush> bush_front;
  std::optional<Bush> bush_rear;
};

/// Front-view geometry of the left wheel for bump and roll steer (book section 2.5.3), lateral positions y
/// from the vehicle centreline (outwards positive) and heights z above the ground, all at the static ride
/// height. The track rod's outer joint moves with the wheel carrier on an arc about `pivot` (the front-view
/// instant centre of the carrier, or the arm's inner pivot of a swing-arm model); its inner joint stays on
/// the rack.
struct BumpSteerGeometry {
  double inner_y = 0.0, inner_z = 0.0;  ///< m, inner track-rod joint (on the rack)
  double outer_y = 0.0, outer_z = 0.0;  ///< m, outer track-rod joint (on the steering arm)
  double pivot_y = 0.0, pivot_z = 0.0;  ///< m, centre of the arc of the carrier
};

struct SteeringParameters {
  GearType type = GearType::kRackAndPinion;
  double steering_wheel_diameter = 0.0;  ///< D in m, (0.2, 0.7]
  // Rack gain: one of pinion_teeth with pinion_module, rack_gain, or overall_ratio (rack and pinion).
  std::optional<int> pinion_teeth;      ///< z, [5, 40]
  std::optional<double> pinion_module;  ///< m in m, (0, 0.01]
  std::optional<double> rack_gain;      ///< c in m of rack travel per pinion revolution, (0, 0.2]
  std::optional<double> overall_ratio;  ///< i, on-centre steering-wheel / road-wheel angle, [3, 40]
  std::optional<double> rack_travel;    ///< m, total lock to lock, (0, 0.4]
  std::optional<double> rack_length;    ///< m between the rack's (or centre link's) inner ball joints, (0, t)
  std::optional<double>
      rack_offset;                 ///< m from the kingpin line to the rack axis towards the arms, [-0.5, 0.5]
  double box_ratio = 0.0;          ///< n, steering-wheel angle / Pitman-arm angle, [5, 40], type box
  double pitman_arm_length = 0.0;  ///< r_p in m, (0, 0.5], type box
  double efficiency_forward = 0.9;   ///< eta_f, driver to wheels, (0, 1]
  double efficiency_reverse = 0.8;   ///< eta_r, wheels to driver, (0, 1]
  double steering_arm_length = 0.0;  ///< l in m, (0, 0.5]
  double steering_arm_angle = 0.0;   ///< beta in rad, (-45, 45) deg
  ArmPosition arm_position = ArmPosition::kRearward;
  std::optional<double> kingpin_track;  ///< t in m between the kingpin axes at ground; else track - 2 d
  double kingpin_inclination = 0.0;     ///< lambda in rad, [0, 25] deg
  double castor = 0.0;                  ///< castor angle nu in rad, [-5, 15] deg
  double kingpin_offset = 0.0;          ///< d in m, scrub radius at ground, outboard positive, [-0.1, 0.15]
  std::optional<double> castor_trail;   ///< n in m at ground; else r tan(nu), [-0.05, 0.15]
  double max_steer_inner = 0.0;         ///< inner-wheel lock in rad, (5, 65] deg
  std::optional<double> contact_patch_diameter;  ///< a in m, (0.05, 0.6]; else the tyre's section width
  std::optional<double>
      scrub_friction;  ///< mu_e for the stationary scrub moment, (0, 1.5]; else a curve of d/a
  std::optional<double> pneumatic_trail;  ///< t_p in m at small slip, [0, 0.15]; else from the contact patch
  std::optional<double> front_overhang;   ///< m from the front axle to the front of the body, [0, 3]
  std::optional<double> overall_width;    ///< m of the body, (0.5, 3]
  std::string vehicle_category = "M1";    ///< UN category for the R79 limits: M1, M2, M3, N1, N2, N3
  std::optional<double> yaw_inertia;      ///< I_z in kg m^2, (0, 1e6]; else m a b (dynamic index 1)
  std::optional<double>
      driveshaft_angle_left;  ///< rad, front view, outer end below inner positive, [-20, 20] deg
  std::optional<double> driveshaft_angle_right;  ///< rad, as the left
  AssistType assist = AssistType::kNone;
  std::optional<HpasParameters> hpas;  ///< when assist is HPAS
  std::optional<EpasParameters> epas;  ///< when assist is EPAS
  std::optional<SteerByWireParameters> steer_by_wire;
  std::optional<ComplianceParameters> compliance;
  std::optional<BumpSteerGeometry> bump_steer;
};

/// "rack_and_pinion" / "box".
std::string GearTypeName(GearType t);
/// "none" / "HPAS" / "EPAS".
std::string AssistTypeName(AssistType t);

/// Every range and consistency issue of the steering parameters on their own, keyed "steering.<key>". Issues
/// that need the vehicle (the track, the linkage's reach) are found by CheckSteeringOnVehicle
/// (steering_layout.hpp).
std::vector<ParameterIssue> CheckSteering(const SteeringParameters& s);

}  // namespace chassis::steering
