#include "chassis/steering/static_steering.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::steering {
namespace {}

const LinearTable& DefaultScrubFrictionCurve() {
  static const LinearTable curve({0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.75, 1.0},
                                 {0.62, 0.58, 0.52, 0.45, 0.39, 0.34, 0.27, 0.24});
  return curve;
}

double EffectiveScrubRadius(double d, double a) {
  if (!(a > 0.0)) throw InputError("the contact patch diameter must be > 0");
  return std::sqrt(d * d + (a / 3.0) * (a / 3.0));
}

double ScrubMoment(double mu_e, double load, double h) { return mu_e * load * h; }

double JackingMoment(double load, double d, double lambda, double delta) {
  return load * d * std::sin(lambda) * std::cos(lambda) * std::sin(std::abs(delta));
}

StaticSteeringResult AnalyseStaticSteering(const SteeringLayout& l, const StaticSteeringOptions& o,
                                           Explanation* explain) {
  const auto& p = l.params;
  if (o.steer_left.has_value() != o.steer_right.has_value())
    throw InputError("give both static steer angles (left and right) or neither");
  for (const auto& a : {o.steer_left, o.steer_right})
    if (a && !(*a >= 0.0 && *a < kPi / 2.0))
      throw InputError("a static steer angle of " + ShownText(*a, units::Dimension::kAngle, "deg") +
                       " is outside [0, 90) deg");
  if (o.scrub_friction && !(*o.scrub_friction > 0.0 && *o.scrub_friction <= 1.5))
    throw InputError("the effective scrub friction mu_e = " + text::FormatNumber(*o.scrub_friction) +
                     " is outside (0, 1.5]");
  if (o.contact_patch_diameter && !(*o.contact_patch_diameter > 0.05 && *o.contact_patch_diameter <= 0.6))
    throw InputError("the contact patch diameter " +
                     ShownText(*o.contact_patch_diameter, units::Dimension::kLength, "mm") +
                     " is outside (50, 600] mm");
  if (!(o.kerb_force >= 0.0 && std::isfinite(o.kerb_force)))
    throw InputError("the kerb force must be >= 0 N");
  if (!(o.lock_to_lock_time > 0.0 && o.lock_to_lock_time <= 30.0))
    throw InputError("the lock-to-lock time must lie in (0, 30] s");

  StaticSteeringResult r;
  if (o.contact_patch_diameter) {
    r.contact_patch_diameter = *o.contact_patch_diameter;
    r.contact_patch_source = "option";
  } else if (l.contact_patch_diameter) {
    r.contact_patch_diameter = *l.contact_patch_diameter;
    r.contact_patch_source = l.contact_patch_source;
  } else {
    throw InputError(
        "steering.contact_patch_diameter is needed for the scrub moment when the vehicle has no "
        "tyres.size; give it, e.g. contact_patch_diameter = \"200 mm\", or the option of the analysis");
  }
  const double d = p.kingpin_offset, a = r.contact_patch_diameter;
  r.effective_radius = EffectiveScrubRadius(d, a);
  r.d_over_a = std::abs(d) / a;
  if (o.scrub_friction) {
    r.scrub_friction = *o.scrub_friction;
    r.scrub_friction_source = "option";
  } else if (p.scrub_friction) {
    r.scrub_friction = *p.scrub_friction;
    r.scrub_friction_source = "steering.scrub_friction";
  } else {
    r.scrub_friction = DefaultScrubFrictionCurve()(r.d_over_a);
    r.scrub_friction_source = "default curve of d/a";
  }

  // The position: towards the wheel with the larger angle; by default full lock to the right.
  double left_angle = 0.0, right_angle = 0.0;
  if (o.steer_left) {
    left_angle = *o.steer_left;
    right_angle = *o.steer_right;
    r.right_turn = right_angle >= left_angle;
    const double inner = std::fmax(left_angle, right_angle);
    r.position = l.linkage.AtInnerAngle(inner, !r.right_turn);
  } else {
    r.right_turn = true;
    r.position = l.linkage.AtInnerAngle(l.lock_inner, false);
    right_angle = std::abs(r.position.steer_right);
    left_angle = std::abs(r.position.steer_left);
  }

  const double W = FrontWheelLoad(l);
  const double lambda = p.kingpin_inclination;
  auto wheel = [&](double angle) {
    StaticWheel w;
    w.steer_angle = angle;
    w.load = W;
    w.scrub_moment = ScrubMoment(r.scrub_friction, W, r.effective_radius);
    w.jacking_moment = JackingMoment(W, d, lambda, angle);
    w.total_moment = w.scrub_moment + w.jacking_moment;
    return w;
  };
  r.left = wheel(left_angle);
  r.right = wheel(right_angle);

  // The road's moments resist the motion: anticlockwise (+) while steering to the right.
  const double sign = r.right_turn ? 1.0 : -1.0;
  const LinkageForces f =
      SteeringLinkage::Forces(r.position, sign * r.left.total_moment, sign * r.right.total_moment);
  r.left.track_rod_force = f.rod_force_left;
  r.right.track_rod_force = f.rod_force_right;
  r.input_force = std::abs(f.input_force);
  const double x = r.position.x;
  const double dtheta_dx = SteeringWheelRate(l, x);
  r.steering_wheel_torque = r.input_force / dtheta_dx / p.efficiency_forward;
  r.steering_box_moment = p.type == GearType::kBox
                              ? r.steering_wheel_torque * p.box_ratio * p.efficiency_forward
                              : r.input_force * l.rack_gain / (2.0 * kPi);
  r.rim_force = r.steering_wheel_torque / (p.steering_wheel_diameter / 2.0);

  // Kerb strike at the hub of the outer (left, for the default right turn) wheel, fed back through the
  // linkage.
  r.kerb_moment = o.kerb_force * l.hub_lever;
  const double rate = r.right_turn ? r.position.rate_left : r.position.rate_right;
  r.kerb_feedback_torque = r.kerb_moment * std::abs(rate) / dtheta_dx * p.efficiency_reverse;
  const double travel = p.rack_travel.value_or(2.0 * l.lock_input);
  r.rack_power = r.input_force * travel / o.lock_to_lock_time;

  if (explain) {
    explain->Section("Steering a stationary vehicle (book section 2.7)");
    explain->Add({"Effective scrub radius",
                  "book section 2.7.1, example E2.1",
                  "h = sqrt(d^2 + (a/3)^2)",
                  {{"d", d * 1000.0, "mm"}, {"a", a * 1000.0, "mm"}},
                  {"h", r.effective_radius * 1000.0, "mm"},
                  "a from " + r.contact_patch_source});
    explain->Add({"Effective interface friction",
                  "book Fig. 2.38",
                  "mu_e = f(d/a)",
                  {{"d/a", r.d_over_a, ""}},
                  {"mu_e", r.scrub_friction, ""},
                  "from " + r.scrub_friction_source});
    explain->Add({"Scrub moment per wheel",
                  "book section 2.7.1",
                  "M_S = mu_e W h",
                  {{"mu_e", r.scrub_friction, ""}, {"W", W, "N"}, {"h", r.effective_radius, "m"}},
                  {"M_S", r.left.scrub_moment, "N m"},
                  "W = m g b / (2 L), the static front wheel load"});
    for (const auto* w : {&r.left, &r.right}) {
      const std::string side = w == &r.left ? "left" : "right";
      explain->Add({"Jacking moment, " + side + " wheel",
                    "book section 2.7.2",
                    "M_J = W d sin(lambda) cos(lambda) sin(delta)",
                    {{"W", W, "N"},
                     {"d", d, "m"},
                     Shown("lambda", lambda, units::Dimension::kAngle, "deg"),
                     Shown("delta", w->steer_angle, units::Dimension::kAngle, "deg")},
                    {"M_J", w->jacking_moment, "N m"},
                    ""});
      explain->Add({"Total moment, " + side + " wheel",
                    "book Eq. 2.17",
                    "M_T = M_S + M_J",
                    {{"M_S", w->scrub_moment, "N m"}, {"M_J", w->jacking_moment, "N m"}},
                    {"M_T", w->total_moment, "N m"},
                    ""});
    }
    explain->Add({"Force at the rack (or centre link)",
                  "book section 2.7.3 (F = F1 + F2), by virtual work",
                  "F = |M_T,L d delta_L/dx + M_T,R d delta_R/dx|",
                  {{"M_T,L", r.left.total_moment, "N m"},
                   {"d delta_L/dx", r.position.rate_left / 1000.0, "rad/mm"},
                   {"M_T,R", r.right.total_moment, "N m"},
                   {"d delta_R/dx", r.position.rate_right / 1000.0, "rad/mm"}},
                  {"F", r.input_force, "N"},
                  ""});
    if (p.type == GearType::kBox)
      explain->Add({"Steering-wheel torque",
                    "book section 2.7.3",
                    "T_SW = M_SB / (n eta), M_SB = F r_p cos(phi)",
                    {{"M_SB", r.steering_box_moment, "N m"},
                     {"n", p.box_ratio, ""},
                     {"eta", p.efficiency_forward, ""}},
                    {"T_SW", r.steering_wheel_torque, "N m"},
                    ""});
    else
      explain->Add({"Steering-wheel torque",
                    "book sections 2.4.2 and 2.7.3",
                    "T_SW = F (c / 2 pi) / eta",
                    {{"F", r.input_force, "N"},
                     {"c", l.rack_gain * 1000.0, "mm/rev"},
                     {"eta", p.efficiency_forward, ""}},
                    {"T_SW", r.steering_wheel_torque, "N m"},
                    ""});
    explain->Add({"Rim force",
                  "book section 2.2",
                  "F_rim = T_SW / (D / 2)",
                  {{"T_SW", r.steering_wheel_torque, "N m"}, {"D", p.steering_wheel_diameter * 1000.0, "mm"}},
                  {"F_rim", r.rim_force, "N"},
                  ""});
    explain->Add(
        {"Kerb-strike feedback torque",
         "book section 2.7.3 note",
         "T_SW = M eta_r (d delta/d theta), M = F r_a",
         {{"F", o.kerb_force, "N"}, {"r_a", l.hub_lever * 1000.0, "mm"}, {"eta_r", p.efficiency_reverse, ""}},
         {"T_SW", r.kerb_feedback_torque, "N m"},
         ""});
    explain->Add(
        {"Power to move the rack lock to lock",
         "book section 2.7",
         "P = F travel / t",
         {{"F", r.input_force, "N"}, {"travel", travel * 1000.0, "mm"}, {"t", o.lock_to_lock_time, "s"}},
         {"P", r.rack_power, "W"},
         "at the full-lock force: an upper bound of the mean"});
  }
  return r;
}

}  // namespace chassis::steering
