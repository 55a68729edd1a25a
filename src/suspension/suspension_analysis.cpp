#include "chassis/suspension/suspension_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/mechanics/braking.hpp"
#include "chassis/mechanics/drive_traction.hpp"
#include "chassis/suspension/anti_roll_bar.hpp"
#include "chassis/suspension/damper.hpp"
#include "chassis/suspension/kinematic_solver.hpp"
#include "chassis/suspension/twist_beam.hpp"
#include "chassis/suspension/wheel_rate.hpp"

namespace chassis::suspension {
namespace {

using units::Dimension;
constexpr double kMm = 1000.0;

ExplainStep Step(std::string title, std::string reference, std::string equation,
                 std::vector<ExplainValue> inputs, ExplainValue result, std::string note = "") {
  return {std::move(title),  std::move(reference), std::move(equation),
          std::move(inputs), std::move(result),    std::move(note)};
}

// The axle's sweeps, from its linkage model; `solver` keeps the model for the member forces (built once).
AxleAnalysis Kinematics(const AxleSuspension& s, const std::string& name, const SuspensionOptions& o,
                        std::optional<KinematicSolver>& solver) {
  AxleAnalysis a;
  a.name = name;
  a.type = s.type;
  if (s.type == LinkageType::kLumped) return a;
  SweepOptions so = o.sweep;
  so.front_axle = name == "front";
  solver.emplace(BuildLinkageModel(s, name));
  a.kinematics = SweepKinematics(*solver, s, so);
  return a;
}

}  // namespace

AxleRates AxleRatesOf(const AxleSuspension& s, const KinematicSweep* k, double track, double sprung_axle_load,
                      Explanation* e, const std::string& axle) {
  AxleRates r;
  r.unsprung_cg_height = UnsprungCgHeight(s);
  r.sprung_corner_mass = sprung_axle_load / (2.0 * kStandardGravity);
  if (s.type == LinkageType::kLumped || !k) {
    if (!s.wheel_rate || !s.roll_stiffness || !s.roll_centre_height)
      throw InputError("suspension." + axle +
                       ": a lumped axle needs wheel_rate, roll_stiffness and roll_centre_height");
    r.wheel_rate = *s.wheel_rate;
    r.roll_stiffness = *s.roll_stiffness;
    r.spring_roll_stiffness = *s.roll_stiffness;
    r.roll_centre_height = *s.roll_centre_height;
    if (e) {
      e->Add(Step("Roll centre height, " + axle, "given (lumped axle)", "h_rc", {},
                  {"h_rc", r.roll_centre_height * kMm, "mm"}));
      e->Add(Step("Roll stiffness, " + axle, "given (lumped axle: springs and bar)", "K", {},
                  Shown("K", r.roll_stiffness, units::Dimension::kAngularStiffness, "N m/deg")));
    }
  } else {
    const CornerGeometry& g = k->design;
    r.roll_centre_height = k->design_roll_centre_height;
    r.spring_rate = s.spring_rate;
    r.spring_motion_ratio = g.spring_motion_ratio;
    if (s.wheel_rate) {
      r.wheel_rate = *s.wheel_rate;
    } else {
      if (!s.spring_rate || !g.spring_motion_ratio)
        throw InputError("suspension." + axle +
                         ": give spring_rate with spring_lower/spring_upper, or wheel_rate");
      r.wheel_rate = WheelRate(*s.spring_rate, *g.spring_motion_ratio);
    }
    if (e) {
      if (!IsSolidAxle(s.type) && s.type != LinkageType::kTwistBeam)
        e->Add(
            Step("Roll centre height, " + axle + " (3D kinematics)", "book Sect. 3.7.1",
                 "h_rc = y_C v_y(C) / v_z(C)",
                 {{"y_C", g.contact_patch.y * kMm, "mm"},
                  {"v_y", g.carrier_rate_at_patch.y, "m/m"},
                  {"v_z", g.carrier_rate_at_patch.z, "m/m"}},
                 {"h_rc", r.roll_centre_height * kMm, "mm"},
                 "the line from the contact patch through the front-view instant centre, at the centreline"));
      else
        e->Add(Step("Roll centre height, " + axle + " (3D kinematics)", "book Sect. 3.7.1",
                    "h_rc = height of the axle's front-view instant centre in roll", {},
                    {"h_rc", r.roll_centre_height * kMm, "mm"}));
      if (g.spring_motion_ratio)
        e->Add(Step("Spring motion ratio, " + axle + " (3D kinematics)", "book Sect. 3.9.2",
                    "MR = -dL_s / ds", {{"L_s", *g.spring_length * kMm, "mm"}},
                    {"MR", *g.spring_motion_ratio, ""},
                    "spring compression per wheel-centre travel at design"));
      if (s.wheel_rate)
        e->Add(Step("Wheel rate, " + axle, "given", "k_w", {}, {"k_w", r.wheel_rate / kMm, "N/mm"}));
      else
        e->Add(Step("Wheel rate, " + axle, "book Sect. 3.9.2", "k_w = k_s MR^2",
                    {{"k_s", *s.spring_rate / kMm, "N/mm"}, {"MR", *g.spring_motion_ratio, ""}},
                    {"k_w", r.wheel_rate / kMm, "N/mm"}));
    }
    // In roll the springs of a beam axle move by their own (smaller) motion ratio; of an independent axle by
    // the heave one, so that the wheel rate in roll is the wheel rate.
    const bool beam = (IsSolidAxle(s.type) || s.type == LinkageType::kTwistBeam) && s.spring_rate &&
                      k->roll_spring_motion_ratio && !s.wheel_rate;
    const double roll_rate = beam ? WheelRate(*s.spring_rate, *k->roll_spring_motion_ratio) : r.wheel_rate;
    r.spring_roll_stiffness = SpringRollStiffness(roll_rate, track);
    if (e && beam)
      e->Add(Step("Wheel rate in roll, " + axle + " (beam axle)", "book Sect. 3.9.2",
                  "k_w,roll = k_s MR_roll^2",
                  {{"k_s", *s.spring_rate / kMm, "N/mm"}, {"MR_roll", *k->roll_spring_motion_ratio, ""}},
                  {"k_w,roll", roll_rate / kMm, "N/mm"}, "the springs sit inboard of the wheels"));
    if (e)
      e->Add(Step("Roll stiffness of the springs, " + axle, "book Sect. 3.8", "K_s = k_w T^2 / 2",
                  {{"k_w", roll_rate / kMm, "N/mm"}, {"T", track * kMm, "mm"}},
                  Shown("K_s", r.spring_roll_stiffness, units::Dimension::kAngularStiffness, "N m/deg")));
    if (s.anti_roll_bar) {
      const AntiRollBar& bar = *s.anti_roll_bar;
      const std::optional<double> mr = bar.motion_ratio ? bar.motion_ratio : k->roll_bar_motion_ratio;
      if (!mr || !(*mr > 0.0))
        throw InputError("suspension." + axle +
                         ".anti_roll_bar: no motion ratio (give motion_ratio or the "
                         "anti_roll_bar_link hardpoint, which must move up with the wheel)");
      r.bar_motion_ratio = mr;
      r.bar_torsional_stiffness = BarTorsionalStiffness(bar);
      r.bar_roll_stiffness = BarRollStiffness(bar, track, *mr);
      if (e) ExplainBarRollStiffness(bar, track, *mr, axle, *e);
    }
    r.beam_roll_stiffness = s.beam_roll_stiffness.value_or(0.0);
    r.roll_stiffness = r.spring_roll_stiffness + r.bar_roll_stiffness + r.beam_roll_stiffness;
    if (e && s.beam_roll_stiffness)
      e->Add(Step("Roll stiffness, " + axle, "book Sect. 3.4.2, 3.8", "K = K_s + K_bar + K_beam",
                  {Shown("K_s", r.spring_roll_stiffness, units::Dimension::kAngularStiffness, "N m/deg"),
                   Shown("K_bar", r.bar_roll_stiffness, units::Dimension::kAngularStiffness, "N m/deg"),
                   Shown("K_beam", r.beam_roll_stiffness, units::Dimension::kAngularStiffness, "N m/deg")},
                  Shown("K", r.roll_stiffness, units::Dimension::kAngularStiffness, "N m/deg"),
                  "the twist beam's torsion given"));
    else if (e)
      e->Add(Step("Roll stiffness, " + axle, "book Sect. 3.4.2, 3.8", "K = K_s + K_bar",
                  {Shown("K_s", r.spring_roll_stiffness, units::Dimension::kAngularStiffness, "N m/deg"),
                   Shown("K_bar", r.bar_roll_stiffness, units::Dimension::kAngularStiffness, "N m/deg")},
                  Shown("K", r.roll_stiffness, units::Dimension::kAngularStiffness, "N m/deg")));
  }
  if (s.tyre_rate) {
    r.ride_rate = RideRate(r.wheel_rate, *s.tyre_rate);
    if (e)
      e->Add(Step("Ride rate, " + axle, "book Sect. 3.9", "k_r = k_w k_t / (k_w + k_t)",
                  {{"k_w", r.wheel_rate / kMm, "N/mm"}, {"k_t", *s.tyre_rate / kMm, "N/mm"}},
                  {"k_r", *r.ride_rate / kMm, "N/mm"}));
  }
  if (s.damper && r.sprung_corner_mass > 0.0) {
    r.damper_coefficient = LowSpeedCoefficient(*s.damper);
    r.damper_motion_ratio = k && k->design.damper_motion_ratio ? *k->design.damper_motion_ratio : 1.0;
    const double rate = r.ride_rate.value_or(r.wheel_rate);
    r.damping_ratio =
        CornerDampingRatio(*r.damper_coefficient, *r.damper_motion_ratio, rate, r.sprung_corner_mass);
    if (e)
      e->Add(Step("Damping ratio of the sprung corner, " + axle, "book Sect. 3.5",
                  "zeta = c MR^2 / (2 sqrt(k m))",
                  {{"c", *r.damper_coefficient, "N s/m"},
                   {"MR", *r.damper_motion_ratio, ""},
                   {"k", rate / kMm, "N/mm"},
                   {"m", r.sprung_corner_mass, "kg"}},
                  {"zeta", *r.damping_ratio, ""},
                  k && k->design.damper_motion_ratio ? "c: low-speed mean of bump and rebound"
                                                     : "no damper hardpoints: motion ratio 1 taken"));
  }
  if (r.sprung_corner_mass > 0.0) {
    const double rate = r.ride_rate.value_or(r.wheel_rate);
    r.natural_frequency = NaturalFrequency(rate, r.sprung_corner_mass);
    if (e)
      e->Add(Step(
          "Natural frequency of the sprung corner, " + axle, "book Sect. 3.9.1", "f = sqrt(k / m) / (2 pi)",
          {{"k", rate / kMm, "N/mm"}, {"m", r.sprung_corner_mass, "kg"}}, {"f", *r.natural_frequency, "Hz"},
          r.ride_rate ? "on the ride rate (tyre in series)" : "on the wheel rate (no tyre_rate given)"));
  }
  return r;
}

SuspensionResult AnalyseSuspension(const mechanics::Vehicle& v, const SuspensionParameters& s,
                                   const SuspensionOptions& o) {
  ValidateSuspension(v, s);
  ParameterChecker c;
  c.InRange("lateral acceleration A_y", o.lateral_acceleration, Range::Closed(0.0, 30.0),
            Dimension::kAcceleration, "m/s^2");
  c.InRange("longitudinal acceleration A_x", o.longitudinal_acceleration, Range::Closed(-30.0, 30.0),
            Dimension::kAcceleration, "m/s^2");
  c.ThrowIfAny();
  SuspensionResult out;
  out.longitudinal_acceleration = o.longitudinal_acceleration;
  std::optional<KinematicSolver> front_solver, rear_solver;
  out.front = Kinematics(s.front, "front", o, front_solver);
  out.rear = Kinematics(s.rear, "rear", o, rear_solver);

  AxleRoll front{v.dimensions.track_front, 0.0, 1.0, 2.0 * s.front.unsprung_mass, UnsprungCgHeight(s.front)};
  AxleRoll rear{v.dimensions.track_rear, 0.0, 1.0, 2.0 * s.rear.unsprung_mass, UnsprungCgHeight(s.rear)};
  const SprungMass sprung = SprungMassOf(v, front, rear);
  const double l = sprung.wheelbase, g = kStandardGravity;
  Explanation& e = out.explanation;
  e.Section("Sprung mass");
  e.Add(Step(
      "Sprung mass", "book Sect. 3.8", "m_s = m - m_uf - m_ur",
      {{"m", v.mass.total, "kg"}, {"m_uf", front.unsprung_mass, "kg"}, {"m_ur", rear.unsprung_mass, "kg"}},
      {"m_s", sprung.mass, "kg"}));
  e.Add(Step("Sprung CG behind the front axle", "", "a_s = (m a - m_ur L) / m_s",
             {{"a", v.mass.cg_to_front_axle * kMm, "mm"}, {"L", l * kMm, "mm"}},
             {"a_s", sprung.cg_to_front_axle * kMm, "mm"}));
  e.Add(Step("Sprung CG height", "", "h_s = (m h - m_uf h_uf - m_ur h_ur) / m_s",
             {{"h", v.mass.cg_height * kMm, "mm"},
              {"h_uf", front.unsprung_cg_height * kMm, "mm"},
              {"h_ur", rear.unsprung_cg_height * kMm, "mm"}},
             {"h_s", sprung.cg_height * kMm, "mm"}));
  const double sprung_front = sprung.mass * g * (l - sprung.cg_to_front_axle) / l;
  const double sprung_rear = sprung.mass * g * sprung.cg_to_front_axle / l;
  e.Section("Rates and roll stiffness");
  out.front.rates = AxleRatesOf(s.front, out.front.kinematics ? &*out.front.kinematics : nullptr,
                                v.dimensions.track_front, sprung_front, &e, "front");
  out.rear.rates = AxleRatesOf(s.rear, out.rear.kinematics ? &*out.rear.kinematics : nullptr,
                               v.dimensions.track_rear, sprung_rear, &e, "rear");
  if (o.target_frequency) {
    if (!(*o.target_frequency > 0.0 && *o.target_frequency <= 5.0))
      throw InputError("target ride frequency " +
                       FormatQuantity(*o.target_frequency, Dimension::kFrequency, "Hz") +
                       " is outside (0, 5] Hz");
    for (auto* axle : {&out.front, &out.rear}) {
      const AxleSuspension& p = axle == &out.front ? s.front : s.rear;
      AxleRates& r = axle->rates;
      r.wheel_rate_for_target = WheelRateForFrequency(*o.target_frequency, r.sprung_corner_mass, p.tyre_rate);
      if (r.spring_motion_ratio)
        r.spring_rate_for_target = SpringRateForWheelRate(*r.wheel_rate_for_target, *r.spring_motion_ratio);
      e.Add(Step("Wheel rate for " + FormatQuantity(*o.target_frequency, Dimension::kFrequency, "Hz") + ", " +
                     axle->name,
                 "book Sect. 3.9.1", "k_r = (2 pi f)^2 m, k_w = k_r k_t / (k_t - k_r)",
                 {{"f", *o.target_frequency, "Hz"},
                  {"m", r.sprung_corner_mass, "kg"},
                  {"k_t", p.tyre_rate.value_or(0.0) / kMm, "N/mm"}},
                 {"k_w", *r.wheel_rate_for_target / kMm, "N/mm"},
                 p.tyre_rate ? "" : "no tyre_rate: k_w = k_r"));
      if (r.spring_rate_for_target)
        e.Add(Step("Spring rate for it, " + axle->name, "book Sect. 3.9.2", "k_s = k_w / MR^2",
                   {{"k_w", *r.wheel_rate_for_target / kMm, "N/mm"}, {"MR", *r.spring_motion_ratio, ""}},
                   {"k_s", *r.spring_rate_for_target / kMm, "N/mm"}));
    }
  }
  for (auto* axle : {&out.front, &out.rear}) {
    const AxleSuspension& p = axle == &out.front ? s.front : s.rear;
    if (!axle->kinematics) continue;
    for (const auto& h : axle->kinematics->heave) {
      double k = axle->rates.wheel_rate;
      if (p.spring_rate && h.geometry.spring_motion_ratio && !p.wheel_rate)
        k = *p.spring_rate * *h.geometry.spring_motion_ratio * *h.geometry.spring_motion_ratio;
      if (p.bump_stop_gap && h.travel > *p.bump_stop_gap) k += *p.bump_stop_rate;
      axle->wheel_rate_curve.push_back(k);
    }
  }
  front.roll_centre_height = out.front.rates.roll_centre_height;
  front.roll_stiffness = out.front.rates.roll_stiffness;
  rear.roll_centre_height = out.rear.rates.roll_centre_height;
  rear.roll_stiffness = out.rear.rates.roll_stiffness;
  out.load_transfer = AnalyseLateralLoadTransfer(sprung, front, rear, o.lateral_acceleration);
  e.Append(out.load_transfer.explanation);

  // Anti-dive and anti-squat from the side-view paths at design.
  AntiPitchInput ap;
  ap.mass = v.mass.total;
  ap.cg_height = v.mass.cg_height;
  ap.wheelbase = l;
  const double deceleration = std::max(0.0, -o.longitudinal_acceleration);
  if (v.brakes && v.brakes->front_share) {
    out.brake_front_share = *v.brakes->front_share;
  } else {
    // The ideal balance: both axles at the same friction demand (book Sect. 1.6, mechanics/braking.hpp).
    out.brake_front_share =
        std::clamp(mechanics::IdealBrakeDistribution(v, deceleration).front_share, 0.0, 1.0);
    out.brake_share_ideal = true;
    out.notes.push_back("no [brakes] front_share: the anti-dive uses the ideal brake balance at " +
                        FormatQuantity(deceleration / g, Dimension::kDimensionless, "") +
                        " g, beta = " + FormatQuantity(out.brake_front_share, Dimension::kDimensionless, ""));
  }
  ap.brake_front_share = out.brake_front_share;
  ap.drive_front_share = mechanics::DriveDistributionOf(v).front_share;
  auto pitch_geometry = [&](const AxleAnalysis& a, const AxleSuspension& p) {
    AxlePitchGeometry x;
    if (a.kinematics) {
      x.patch_path_slope = a.kinematics->design.patch_path_slope;
      x.centre_path_slope = a.kinematics->design.centre_path_slope;
    } else {
      out.notes.push_back("the " + a.name + " axle is lumped: no anti-dive or anti-squat geometry (0 %)");
    }
    x.inboard_brakes = p.inboard_brakes;
    x.beam_axle = IsSolidAxle(p.type);
    x.wheel_rate = a.rates.wheel_rate;
    x.tyre_rate = p.tyre_rate;
    return x;
  };
  ap.front = pitch_geometry(out.front, s.front);
  ap.rear = pitch_geometry(out.rear, s.rear);
  out.anti_pitch = AnalyseAntiPitch(ap);
  out.pitch_angle = o.longitudinal_acceleration < 0.0
                        ? out.anti_pitch.pitch_per_braking * deceleration
                        : out.anti_pitch.pitch_per_acceleration * o.longitudinal_acceleration;
  e.Append(out.anti_pitch.explanation);
  e.Add(Step(o.longitudinal_acceleration < 0.0 ? "Pitch angle under braking (nose down)"
                                               : "Pitch angle under acceleration (nose up)",
             "book Sect. 3.11", "theta = (theta / A_x) |A_x|",
             {{"A_x", o.longitudinal_acceleration, "m/s^2"}},
             Shown("theta", out.pitch_angle, units::Dimension::kAngle, "deg")));

  // Member forces of each linkage at design.
  e.Section("Forces in the suspension members");
  for (auto* axle : {&out.front, &out.rear}) {
    const bool is_front = axle == &out.front;
    const AxleSuspension& p = is_front ? s.front : s.rear;
    if (!axle->kinematics) continue;
    const KinematicSolver& solver = is_front ? *front_solver : *rear_solver;
    const AxleLoadTransfer& lt = is_front ? out.load_transfer.front : out.load_transfer.rear;
    const double w = lt.static_wheel_load;
    const double dw = v.mass.total * std::abs(o.longitudinal_acceleration) * v.mass.cg_height / l / 2.0;
    const double sign = is_front ? 1.0 : -1.0;  // braking loads the front, driving the rear
    std::vector<WheelLoad> loads;
    loads.push_back({"vertical at rest", {0, 0, w}, false, std::nullopt, 0.0});
    double bump_stop = 0.0;
    if (p.bump_stop_gap) bump_stop = std::max(0.0, 3.0 * w - (w + axle->rates.wheel_rate * *p.bump_stop_gap));
    loads.push_back({"bump, 3 g", {0, 0, 3.0 * w}, false, std::nullopt, bump_stop});
    if (o.longitudinal_acceleration < 0.0) {
      const double share = is_front ? out.brake_front_share : 1.0 - out.brake_front_share;
      const double fx = -share * v.mass.total * deceleration / 2.0;
      loads.push_back({"braking", {fx, 0, w + sign * dw}, p.inboard_brakes, std::nullopt, 0.0});
    } else if (o.longitudinal_acceleration > 0.0) {
      const double share = is_front ? ap.drive_front_share : 1.0 - ap.drive_front_share;
      if (share > 0.0)
        loads.push_back({"driving",
                         {share * v.mass.total * o.longitudinal_acceleration / 2.0, 0, w - sign * dw},
                         !IsSolidAxle(p.type),
                         std::nullopt,
                         0.0});
    }
    if (o.lateral_acceleration > 0.0) {
      // The axle's lateral force m_axle A_y, shared in proportion to the wheel loads (equal friction use).
      const double outer = std::max(0.0, lt.outer_wheel_load), inner = std::max(0.0, lt.inner_wheel_load);
      const double lateral = 2.0 * w / g * o.lateral_acceleration;
      const Vec3 f_outer{0, -lateral * outer / (outer + inner), outer};
      const Vec3 f_inner{0, -lateral * inner / (outer + inner), inner};
      // Both tyres push towards the centre of the turn: the inner (right) wheel's force is in vehicle axes as
      // the outer one's, not mirrored.
      loads.push_back({"cornering (outer wheel)", f_outer, false, f_inner, 0.0});
      if (o.longitudinal_acceleration < 0.0) {
        const double share = is_front ? out.brake_front_share : 1.0 - out.brake_front_share;
        const double fx = -share * v.mass.total * deceleration / 2.0;
        loads.push_back({"braking in the turn (outer wheel)", f_outer + Vec3{fx, 0, sign * dw},
                         p.inboard_brakes, f_inner + Vec3{fx, 0, sign * dw}, 0.0});
      }
    }
    const bool twist_beam = p.type == LinkageType::kTwistBeam;
    // The road spring's rate: given, or from the wheel rate through the motion ratio (an equivalent spring at
    // the wheel centre, of the wheel rate, when the file has no spring hardpoints).
    const double spring_rate =
        p.spring_rate ? *p.spring_rate
        : axle->rates.spring_motion_ratio
            ? SpringRateForWheelRate(axle->rates.wheel_rate, *axle->rates.spring_motion_ratio)
            : axle->rates.wheel_rate;
    for (WheelLoad& load : loads) {
      if (!IsSolidAxle(p.type) && !twist_beam) load.right_force.reset();
      MemberForceCase c = twist_beam
                              ? AnalyseTwistBeamMemberForces(solver, solver.DesignPose(), {}, load,
                                                             spring_rate, p.beam_roll_stiffness.value_or(0.0))
                              : AnalyseMemberForces(solver, solver.DesignPose(), {}, load);
      const MemberForce* spring = nullptr;
      for (const auto& m : c.members)
        if (m.member.find("spring") != std::string::npos && !spring) spring = &m;
      if (spring)
        e.Add(Step("Spring force, " + axle->name + ": " + load.name, "book Sect. 3.10; virtual work",
                   "G^T T - C grad(l) = Q",
                   {{"F_x", load.force.x, "N"}, {"F_y", load.force.y, "N"}, {"F_z", load.force.z, "N"}},
                   {"C", spring->axial, "N"}, "compression positive; every member force is in the report"));
      axle->member_forces.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace chassis::suspension
