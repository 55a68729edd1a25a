#include "chassis/suspension/kinematic_sweep.hpp"

#include <algorithm>
#include <cmath>

#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/suspension/twist_beam.hpp"

namespace chassis::suspension {
namespace {

void CheckCount(const char* name, int n, int hi) {
  if (n < 3 || n > hi)
    throw InputError(std::string("kinematic sweep: ") + name + " = " + std::to_string(n) +
                     " is outside [3, " + std::to_string(hi) + "]");
}

bool Steered(const LinkageModel& m) {
  for (const auto& c : m.constraints)
    if (c.steered) return true;
  return false;
}

// The mirror image of a left corner's geometry: the right corner's, with its lateral quantities mirrored.
Vec3 Patch(const CornerGeometry& g) { return g.contact_patch; }

double GroundCamber(Vec3 axis, double roll) {
  // The body is rolled by phi about x relative to the ground: a_ground,z = a_y sin(phi) + a_z cos(phi).
  const double az = axis.y * std::sin(roll) + axis.z * std::cos(roll);
  return -std::asin(std::clamp(az, -1.0, 1.0));
}

}  // namespace

KinematicSweep SweepKinematics(const AxleSuspension& s, const std::string& axle_name, const SweepOptions& o) {
  return SweepKinematics(KinematicSolver(BuildLinkageModel(s, axle_name)), s, o);
}

KinematicSweep SweepKinematics(const KinematicSolver& solver, const AxleSuspension& s,
                               const SweepOptions& o) {
  CheckCount("heave_points", o.heave_points, 10001);
  CheckCount("roll_points", o.roll_points, 1001);
  CheckCount("steer_points", o.steer_points, 1001);
  if (!(o.max_roll > 0.0 && o.max_roll <= 10.0 * kDegree))
    throw InputError("kinematic sweep: max_roll = " + ShownText(o.max_roll, units::Dimension::kAngle, "deg") +
                     " is outside (0, 10] deg");
  const LinkageModel& m = solver.model();
  const bool axle = m.solid_axle;
  const bool twist = m.twist_beam.has_value();
  const bool two = TravelInputCount(m) == 2;  // a solid axle or a twist beam: both wheels are inputs
  const RateInput heave_input = two ? RateInput::kHeave : RateInput::kTravel;
  KinematicSweep out;
  out.label = m.label;
  out.type = m.type;

  auto inputs = [&](double left, double right, double rack) {
    return KinematicInputs{left, two ? right : 0.0, rack};
  };
  auto heave_point = [&](double travel, const Pose& pose) {
    const KinematicInputs in = inputs(travel, travel, 0.0);
    HeavePoint h;
    h.travel = travel;
    h.geometry = AnalyseCorner(solver, pose, in, heave_input);
    if (two) {
      const auto rc = axle ? RollCentreOfAxle(solver, pose, in) : RollCentreOfTwistBeam(solver, pose, in);
      h.roll_centre_height = rc ? rc->height : 0.0;
    } else {
      h.roll_centre_height = h.geometry.roll_centre_height;
    }
    return h;
  };

  // Heave: continuation from design up to full bump, then down to full rebound.
  const Pose design = solver.DesignPose();
  const int intervals = o.heave_points - 1;
  const double span = s.bump_travel + s.rebound_travel;
  const int up =
      std::clamp(static_cast<int>(std::lround(intervals * s.bump_travel / span)), 1, intervals - 1);
  const int down = intervals - up;
  std::vector<HeavePoint> below, above;
  auto sweep_error = [&](const SolverError& e, const char* key, double travel) {
    return SolverError(std::string(e.what()) + " (on the sweep to " + key + " = " +
                       text::FormatNumber(travel * 1000.0, 4) + " mm)");
  };
  try {
    Pose pose = design;
    double last = 0.0;
    for (int i = 1; i <= up; ++i) {
      const double travel = s.bump_travel * i / up;
      pose = solver.SolveFrom(inputs(last, last, 0.0), pose, inputs(travel, travel, 0.0));
      last = travel;
      above.push_back(heave_point(travel, pose));
    }
  } catch (const SolverError& e) {
    throw sweep_error(e, "bump_travel", s.bump_travel);
  }
  try {
    Pose pose = design;
    double last = 0.0;
    for (int i = 1; i <= down; ++i) {
      const double travel = -s.rebound_travel * i / down;
      pose = solver.SolveFrom(inputs(last, last, 0.0), pose, inputs(travel, travel, 0.0));
      last = travel;
      below.push_back(heave_point(travel, pose));
    }
  } catch (const SolverError& e) {
    throw sweep_error(e, "rebound_travel", s.rebound_travel);
  }
  const HeavePoint zero = heave_point(0.0, design);
  out.design = zero.geometry;
  out.design_roll_centre_height = zero.roll_centre_height;
  out.roll_spring_motion_ratio = zero.geometry.spring_motion_ratio;
  out.roll_bar_motion_ratio = zero.geometry.bar_motion_ratio;
  if (two) {
    const Twist roll = solver.Rate(design, inputs(0.0, 0.0, 0.0), RateInput::kRoll);
    if (m.spring) out.roll_spring_motion_ratio = ElementCompressionRate(solver, design, roll, *m.spring);
    if (m.bar_link)
      out.roll_bar_motion_ratio = ElementCompressionRate(solver, design, roll, *m.bar_link, true);
  }
  std::reverse(below.begin(), below.end());
  out.heave = below;
  out.heave.push_back(zero);
  out.heave.insert(out.heave.end(), above.begin(), above.end());
  const Vec3 c0 = zero.geometry.contact_patch;
  for (auto& h : out.heave) {
    h.track_change = 2.0 * (h.geometry.contact_patch.y - c0.y);
    h.wheelbase_change = (o.front_axle ? 1.0 : -1.0) * (h.geometry.contact_patch.x - c0.x);
  }

  // Roll: opposite wheel travel; the roll centre from both contact patches.
  const double half_track = c0.y;
  for (int i = 0; i < o.roll_points; ++i) {
    const double roll = -o.max_roll + 2.0 * o.max_roll * i / (o.roll_points - 1);
    RollPoint r;
    r.roll_angle = roll;
    r.travel_left = -half_track * std::tan(roll);
    r.travel_right = -r.travel_left;
    if (axle) {
      const KinematicInputs in = inputs(r.travel_left, r.travel_right, 0.0);
      const Pose pose = solver.SolveFromDesign(in);
      r.roll_centre = RollCentreOfAxle(solver, pose, in);
      const Vec3 left_axis = solver.Direction(pose, m.wheel_axis);
      const Vec3 right_axis = MirrorY(solver.Direction(pose, m.right_wheel_axis));
      r.camber_left = GroundCamber(left_axis, roll);
      r.camber_right = GroundCamber(right_axis, -roll);
    } else if (twist) {
      // The left half is the body; the right half is its mirror image twisted the other way.
      const KinematicInputs in = inputs(r.travel_left, r.travel_right, 0.0);
      const Pose pose = solver.SolveFromDesign(in);
      r.roll_centre = RollCentreOfTwistBeam(solver, pose, in);
      r.camber_left = GroundCamber(solver.Direction(pose, m.wheel_axis), roll);
      r.camber_right = GroundCamber(solver.Direction(TwistBeamRightHalf(solver, pose), m.wheel_axis), -roll);
    } else {
      const KinematicInputs in_left = inputs(r.travel_left, 0.0, 0.0),
                            in_right = inputs(r.travel_right, 0.0, 0.0);
      const Pose left_pose = solver.SolveFromDesign(in_left), right_pose = solver.SolveFromDesign(in_right);
      const CornerGeometry left = AnalyseCorner(solver, left_pose, in_left);
      const CornerGeometry right = AnalyseCorner(solver, right_pose, in_right);  // the left corner, to mirror
      r.roll_centre = IntersectRollCentreLines(Patch(left), left.carrier_rate_at_patch, MirrorY(Patch(right)),
                                               MirrorY(right.carrier_rate_at_patch));
      r.camber_left = GroundCamber(left.wheel_axis, roll);
      // The right wheel seen in its own mirror image: the body roll appears reversed.
      r.camber_right = GroundCamber(right.wheel_axis, -roll);
    }
    out.roll.push_back(r);
  }

  // Steering: rack travel at zero wheel travel.
  if (s.rack_travel > 0.0 && !two && Steered(m)) {
    const int n = o.steer_points;
    std::vector<Pose> poses(n);
    const int mid = n / 2;
    auto rack_at = [&](int i) { return -s.rack_travel + 2.0 * s.rack_travel * i / (n - 1); };
    // Continuation outwards from the middle in both directions.
    {
      Pose pose = design;
      KinematicInputs last{};
      for (int i = mid; i < n; ++i) {
        const KinematicInputs in = inputs(0.0, 0.0, rack_at(i));
        pose = solver.SolveFrom(last, pose, in);
        last = in;
        poses[i] = pose;
      }
      pose = design;
      last = {};
      for (int i = mid - 1; i >= 0; --i) {
        const KinematicInputs in = inputs(0.0, 0.0, rack_at(i));
        pose = solver.SolveFrom(last, pose, in);
        last = in;
        poses[i] = pose;
      }
    }
    std::vector<CornerGeometry> geometry(n);
    for (int i = 0; i < n; ++i) geometry[i] = AnalyseCorner(solver, poses[i], inputs(0.0, 0.0, rack_at(i)));
    for (int i = 0; i < n; ++i) {
      SteerPoint p;
      p.rack = rack_at(i);
      p.left = geometry[i];
      p.steer_left = -geometry[i].toe;
      p.steer_right = geometry[n - 1 - i].toe;  // right at +r = left at -r, mirrored
      out.steer.push_back(p);
    }
  }
  return out;
}

}  // namespace chassis::suspension
