#include "chassis/steering/kingpin_geometry.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/steering/aligning_moments.hpp"

namespace chassis::steering {
namespace {}

GeometryResult AnalyseGeometry(const SteeringLayout& l, const GeometryOptions& o, Explanation* explain) {
  if (!(o.return_speed > 0.0)) throw InputError("the returnability speed must be > 0");
  if (!(o.friction_torque >= 0.0)) throw InputError("the column friction torque must be >= 0 N m");
  if (o.points < 2 || o.points > 10000) throw InputError("the returnability curve needs 2 to 10000 points");
  const auto& p = l.params;
  const double r = l.rolling_radius;
  GeometryResult g;
  g.kingpin_inclination = p.kingpin_inclination;
  g.castor = p.castor;
  g.kingpin_offset = p.kingpin_offset;
  g.castor_trail = l.castor_trail;
  g.hub_offset = p.kingpin_offset + r * std::tan(p.kingpin_inclination);
  g.hub_lever = l.hub_lever;
  g.castor_offset_at_hub = r * std::tan(p.castor) - l.castor_trail;

  // Returnability: a slow left turn at each steer angle, its moments fed back to the wheel.
  for (int i = 1; i <= o.points; ++i) {
    const double inner = l.lock_inner * i / o.points;
    const LinkageState s = l.linkage.AtInnerAngle(inner, true);
    const double mean = 0.5 * (s.steer_left + s.steer_right);
    const double radius = l.wheelbase / std::tan(mean);
    ReturnPoint q;
    q.inner = inner;
    try {
      const MovingPoint m = SteadyTurnSteering(l, o.return_speed, radius);
      q.centring_moment = -(m.moments_left.total + m.moments_right.total);
      q.return_torque = m.input_force / SteeringWheelRate(l, m.input) * p.efficiency_reverse;
    } catch (const InputError&) {
      continue;  // a bicycle-model steer beyond the lock: no slow turn at this angle
    }
    g.returning.push_back(q);
  }
  for (const auto& q : g.returning)
    if (q.return_torque < o.friction_torque) g.return_dead_band = q.inner;

  if (l.front_drive_torque_per_wheel && p.driveshaft_angle_left && p.driveshaft_angle_right) {
    TorqueSteer t;
    t.drive_torque_per_wheel = *l.front_drive_torque_per_wheel;
    t.shaft_angle_left = *p.driveshaft_angle_left;
    t.shaft_angle_right = *p.driveshaft_angle_right;
    const double lambda = p.kingpin_inclination, T = t.drive_torque_per_wheel;
    t.moment_left = -T * std::sin(t.shaft_angle_left + lambda);
    t.moment_right = T * std::sin(t.shaft_angle_right + lambda);
    const LinkageState c = l.linkage.AtInput(0.0);
    const LinkageForces f = SteeringLinkage::Forces(c, t.moment_left, t.moment_right);
    // The road-side moments back-drive the steering: felt with the reverse efficiency, pulling towards -Q.
    t.steering_wheel_torque = -f.input_force / SteeringWheelRate(l, 0.0) * p.efficiency_reverse;
    g.torque_steer = t;
  }

  if (explain) {
    explain->Section("Steering-axis geometry (book section 2.6)");
    explain->Add({"Kingpin offset at the hub",
                  "book section 2.6.2",
                  "d_h = d + r tan(lambda)",
                  {{"d", p.kingpin_offset * 1000.0, "mm"},
                   {"r", r * 1000.0, "mm"},
                   Shown("lambda", p.kingpin_inclination, units::Dimension::kAngle, "deg")},
                  {"d_h", g.hub_offset * 1000.0, "mm"},
                  ""});
    explain->Add({"Disturbing-force lever arm",
                  "book section 2.6.2",
                  "r_a = d_h cos(lambda)",
                  {{"d_h", g.hub_offset * 1000.0, "mm"},
                   Shown("lambda", p.kingpin_inclination, units::Dimension::kAngle, "deg")},
                  {"r_a", g.hub_lever * 1000.0, "mm"},
                  ""});
    explain->Add({"Castor trail",
                  "book section 2.6.3",
                  p.castor_trail ? "n (given)" : "n = r tan(nu)",
                  {{"r", r * 1000.0, "mm"}, Shown("nu", p.castor, units::Dimension::kAngle, "deg")},
                  {"n", l.castor_trail * 1000.0, "mm"},
                  ""});
    if (g.torque_steer)
      explain->Add({"Torque steer from unequal driveshaft angles",
                    "simple model (see the header)",
                    "M = T (sin(theta_R + lambda) - sin(theta_L + lambda))",
                    {{"T", g.torque_steer->drive_torque_per_wheel, "N m"},
                     Shown("theta_L", g.torque_steer->shaft_angle_left, units::Dimension::kAngle, "deg"),
                     Shown("theta_R", g.torque_steer->shaft_angle_right, units::Dimension::kAngle, "deg")},
                    {"T_SW", g.torque_steer->steering_wheel_torque, "N m"},
                    "at the steering wheel, reverse efficiency"});
  }
  return g;
}

}  // namespace chassis::steering
