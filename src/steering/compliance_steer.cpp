#include "chassis/steering/compliance_steer.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"

namespace chassis::steering {
namespace {}

double BushComplianceSteer(const Bush& front, const Bush& rear, double fx, double fy, double cx, double cy) {
  if (!(front.stiffness > 0.0) || !(rear.stiffness > 0.0)) throw InputError("bush stiffnesses must be > 0");
  if (!(std::hypot(front.x - rear.x, front.y - rear.y) > 1e-6)) throw InputError("the two bushes coincide");
  Eigen::Matrix3d K = Eigen::Matrix3d::Zero();
  for (const Bush* b : {&front, &rear}) {
    Eigen::Matrix3d k;
    k << 1.0, 0.0, -b->y, 0.0, 1.0, b->x, -b->y, b->x, b->x * b->x + b->y * b->y;
    K += b->stiffness * k;
  }
  const Eigen::Vector3d f(fx, fy, cx * fy - cy * fx);
  return K.fullPivLu().solve(f)(2);
}

std::optional<ComplianceSteerResult> AnalyseComplianceSteer(const SteeringLayout& l, double decel,
                                                            Explanation* explain) {
  if (!l.params.compliance) return std::nullopt;
  if (!(decel >= 0.0 && decel <= 2.0 * kStandardGravity))
    throw InputError("the braking deceleration for compliance steer must lie in [0, 2] g");
  const auto& c = *l.params.compliance;
  const double n = l.castor_trail, tp = l.pneumatic_trail, d = l.params.kingpin_offset;
  ComplianceSteerResult r;
  if (c.kingpin_stiffness) {
    r.lateral_kingpin = -(n + tp) / *c.kingpin_stiffness;
    r.braking_kingpin = d / *c.kingpin_stiffness;  // left wheel: M = d F_b anticlockwise, toe-out
  }
  if (c.bush_front && c.bush_rear) {
    r.lateral_bushes = BushComplianceSteer(*c.bush_front, *c.bush_rear, 0.0, 1.0, -tp, 0.0);
    r.braking_bushes = BushComplianceSteer(*c.bush_front, *c.bush_rear, -1.0, 0.0, 0.0, 0.0);
  }
  r.lateral_total = r.lateral_kingpin.value_or(0.0) + r.lateral_bushes.value_or(0.0);
  r.braking_total = r.braking_kingpin.value_or(0.0) + r.braking_bushes.value_or(0.0);
  r.understeer_contribution = -r.lateral_total * FrontWheelLoad(l);
  r.braking_deceleration = decel;
  // Ideal braking: each axle brakes in proportion to its dynamic load.
  const double front_load =
      l.mass * (kStandardGravity * l.cg_to_rear_axle + decel * l.cg_height) / l.wheelbase;
  r.braking_force_per_wheel = front_load / (l.mass * kStandardGravity) * l.mass * decel / 2.0;
  r.braking_toe_out = r.braking_total * r.braking_force_per_wheel;
  if (explain) {
    explain->Section("Compliance steer (book section 2.5.2)");
    if (c.kingpin_stiffness)
      explain->Add({"Lateral-force steer from the steering stiffness",
                    "book section 2.5.2",
                    "delta / F_y = -(n + t_p) / k_s",
                    {{"n", n * 1000.0, "mm"},
                     {"t_p", tp * 1000.0, "mm"},
                     Shown("k_s", *c.kingpin_stiffness, units::Dimension::kAngularStiffness, "N m/deg")},
                    Shown("delta/F_y", *r.lateral_kingpin, units::Dimension::kAnglePerForce, "deg/kN"),
                    ""});
    if (r.lateral_bushes)
      explain->Add({"Lateral-force steer from the bushes",
                    "plan-view stiffness of two bushes",
                    "K q = f, psi = q_3",
                    {{"k_front", c.bush_front->stiffness / 1000.0, "N/mm"},
                     {"k_rear", c.bush_rear->stiffness / 1000.0, "N/mm"}},
                    Shown("psi/F_y", *r.lateral_bushes, units::Dimension::kAnglePerForce, "deg/kN"),
                    ""});
    explain->Add({"Understeer from compliance",
                  "",
                  "Delta K = -(delta / F_y) W_f / 2",
                  {Shown("delta/F_y", r.lateral_total, units::Dimension::kAnglePerForce, "deg/kN"),
                   {"W_f/2", FrontWheelLoad(l), "N"}},
                  Shown("Delta K", r.understeer_contribution / kStandardGravity,
                        units::Dimension::kAnglePerAcceleration, "deg/g"),
                  ""});
    explain->Add({"Toe change under braking",
                  "ideal braking distribution",
                  "delta = (delta / F_b) F_b",
                  {{"a_x", decel / kStandardGravity, "g"}, {"F_b", r.braking_force_per_wheel, "N"}},
                  Shown("toe-out", r.braking_toe_out, units::Dimension::kAngle, "deg"),
                  ""});
  }
  return r;
}

}  // namespace chassis::steering
