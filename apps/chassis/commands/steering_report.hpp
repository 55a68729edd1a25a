#pragma once
// chassis steering: the report sections (one function per sub-analysis), shared by commands/steering*.cpp.

#include <optional>
#include <string>
#include <vector>

#include "chassis/steering/bicycle_model.hpp"
#include "chassis/steering/static_steering.hpp"
#include "chassis/steering/steering_layout.hpp"
#include "report/report.hpp"

namespace chassis::cli::steering_report {

/// Options of `chassis steering`, parsed to SI (the defaults are those of the command's options, in SI).
struct SteeringCliOptions {
  std::optional<double> steer_left, steer_right;  ///< --steer-angles "28 deg,45 deg"
  std::optional<double> scrub_friction;           ///< --scrub-friction
  std::optional<double> contact_patch_diameter;   ///< --contact-patch-diameter
  std::optional<double> optimise_range;           ///< --optimise-range
  double kerb_force = 5000.0;                     ///< --kerb-force
  double speed = 22.22222222222222;              ///< --speed (80 km/h)
  double radius = 40.0;                           ///< --radius
  double yaw_rate_feedback = 0.05;                ///< --yaw-damping
  double mu_high = 0.9, mu_low = 0.2;             ///< --split-mu
  double braking = 4.903325;                      ///< --braking (0.5 g)
  double bump_travel = 0.08;                      ///< --bump-travel
  double column_friction = 1.0;                   ///< --column-friction
  int pinion_teeth = 7;                           ///< --pinion-teeth (box-to-rack conversion)
  double pinion_module = 3e-3;                    ///< --pinion-module
  double rack_efficiency = 0.97;                  ///< --rack-efficiency
  int points = 41;                                ///< --points
};

struct Context {
  const steering::SteeringLayout& layout;
  const SteeringCliOptions& options;
  report::Report& report;
  Explanation* explain;  ///< null without --explain
  std::optional<steering::BicycleParameters> bicycle;
  steering::StaticSteeringResult parking;  ///< static steering with the options, without explanation
};

/// The section names in the order `chassis steering` prints them.
const std::vector<std::string>& SectionNames();

void AddRatios(Context& c);          // ratios and regulations (book 2.2)
void AddAckermann(Context& c);       // geometry and kinematics (2.3)
void AddMechanism(Context& c);       // rack, box, box-to-rack, HPAS, EPAS, steer-by-wire (2.4)
void AddErrors(Context& c);          // bicycle model, compliance, bump and roll steer (2.5)
void AddGeometry(Context& c);        // kingpin geometry, returnability, torque steer (2.6)
void AddStatic(Context& c);          // stationary vehicle (2.7)
void AddMoving(Context& c);          // moving vehicle (2.8)
void AddFourWheelSteer(Context& c);  // 4WS (2.9)
void AddActive(Context& c);          // active yaw damping and torque input (2.10)

}  // namespace chassis::cli::steering_report
