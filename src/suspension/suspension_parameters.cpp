#include "chassis/suspension/suspension_parameters.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::suspension {

using units::Dimension;

namespace {

struct TypeEntry {
  LinkageType type;
  const char* name;
};
constexpr std::array kTypes = {
    TypeEntry{LinkageType::kLumped, "lumped"},
    TypeEntry{LinkageType::kDoubleWishbone, "double_wishbone"},
    TypeEntry{LinkageType::kMacPherson, "macpherson"},
    TypeEntry{LinkageType::kMultilink5, "multilink_5"},
    TypeEntry{LinkageType::kTrailingArm, "trailing_arm"},
    TypeEntry{LinkageType::kSemiTrailingArm, "semi_trailing_arm"},
    TypeEntry{LinkageType::kSwingAxle, "swing_axle"},
    TypeEntry{LinkageType::kSolidAxle4Link, "solid_axle_4link"},
    TypeEntry{LinkageType::kSolidAxlePanhard, "solid_axle_panhard"},
    TypeEntry{LinkageType::kSolidAxleWatts, "solid_axle_watts"},
    TypeEntry{LinkageType::kTwistBeam, "twist_beam"},
};

// Optional hardpoints every linkage may carry: the road spring, the damper and the anti-roll bar's drop link.
void AddElasticPoints(std::vector<HardpointSpec>& v) {
  v.push_back({"spring_lower", false, "lower seat of the road spring (on the body named by spring_mount)"});
  v.push_back({"spring_upper", false, "upper seat of the road spring (on the body)"});
  v.push_back({"damper_lower", false, "lower eye of the damper (on the body named by damper_mount)"});
  v.push_back({"damper_upper", false, "upper mount of the damper (on the body)"});
  v.push_back({"anti_roll_bar_link", false, "lower end of the anti-roll bar's drop link (on bar_mount)"});
}

std::vector<HardpointSpec> Specs(LinkageType t) {
  std::vector<HardpointSpec> v;
  switch (t) {
    case LinkageType::kLumped:
      return v;
    case LinkageType::kDoubleWishbone:
      v = {{"lower_wishbone_front", true, "front inner pivot of the lower wishbone (on the body)"},
           {"lower_wishbone_rear", true, "rear inner pivot of the lower wishbone (on the body)"},
           {"lower_ball_joint", true, "outer ball joint of the lower wishbone (on the upright)"},
           {"upper_wishbone_front", true, "front inner pivot of the upper wishbone (on the body)"},
           {"upper_wishbone_rear", true, "rear inner pivot of the upper wishbone (on the body)"},
           {"upper_ball_joint", true, "outer ball joint of the upper wishbone (on the upright)"},
           {"tie_rod_inner", true, "inner joint of the track rod (on the rack) or toe link (on the body)"},
           {"tie_rod_outer", true, "outer joint of the track rod or toe link (on the upright)"},
           {"wheel_centre", true, "centre of the wheel (on the upright)"}};
      break;
    case LinkageType::kMacPherson:
      v = {{"lower_arm_front", true, "front inner pivot of the lower arm (on the body)"},
           {"lower_arm_rear", true, "rear inner pivot of the lower arm (on the body)"},
           {"lower_ball_joint", true, "outer ball joint of the lower arm (on the upright)"},
           {"strut_top", true, "top mount of the strut (on the body)"},
           {"strut_lower", true,
            "a point on the strut axis fixed to the upright (the damper tube's lower end)"},
           {"tie_rod_inner", true, "inner joint of the track rod (on the rack) or toe link (on the body)"},
           {"tie_rod_outer", true, "outer joint of the track rod or toe link (on the upright)"},
           {"wheel_centre", true, "centre of the wheel (on the upright)"}};
      break;
    case LinkageType::kMultilink5:
      for (int i = 1; i <= 5; ++i) {
        const std::string n = std::to_string(i);
        const std::string what = i == 5 ? " (the track rod or toe link: moved by the rack when steered)" : "";
        v.push_back({"link_" + n + "_inner", true, "body end of link " + n + what});
        v.push_back({"link_" + n + "_outer", true, "upright end of link " + n});
      }
      v.push_back({"wheel_centre", true, "centre of the wheel (on the upright)"});
      break;
    case LinkageType::kTrailingArm:
    case LinkageType::kSemiTrailingArm:
      v = {{"arm_pivot_inner", true, "inner pivot bush of the arm (on the body)"},
           {"arm_pivot_outer", true,
            "outer pivot bush of the arm (on the body); the arm turns about the line through both"},
           {"wheel_centre", true, "centre of the wheel (on the arm)"}};
      break;
    case LinkageType::kSwingAxle:
      v = {{"pivot_front", true, "front point of the swing axis (on the body)"},
           {"pivot_rear", true, "rear point of the swing axis (on the body)"},
           {"wheel_centre", true, "centre of the wheel (on the swinging half-axle)"}};
      break;
    case LinkageType::kSolidAxle4Link:
      v = {{"lower_link_chassis", true, "body end of the left lower trailing link (mirrored for the right)"},
           {"lower_link_axle", true, "axle end of the left lower trailing link"},
           {"upper_link_chassis", true, "body end of the left upper angled link (mirrored for the right)"},
           {"upper_link_axle", true, "axle end of the left upper angled link"},
           {"wheel_centre", true, "centre of the left wheel (on the axle)"}};
      break;
    case LinkageType::kSolidAxlePanhard:
    case LinkageType::kSolidAxleWatts:
      v = {{"lower_link_chassis", true, "body end of the left lower trailing link (mirrored for the right)"},
           {"lower_link_axle", true, "axle end of the left lower trailing link"},
           {"upper_link_chassis", true, "body end of the single central upper link (torque arm)"},
           {"upper_link_axle", true, "axle end of the central upper link"}};
      if (t == LinkageType::kSolidAxlePanhard) {
        v.push_back({"panhard_chassis", true, "body end of the Panhard rod"});
        v.push_back({"panhard_axle", true, "axle end of the Panhard rod"});
      } else {
        v.push_back(
            {"watts_pivot", true, "pivot of the Watt's linkage crank on the axle (its axis is along x)"});
        v.push_back({"watts_crank_top", true, "upper end of the crank at design"});
        v.push_back({"watts_crank_bottom", true, "lower end of the crank at design"});
        v.push_back({"watts_link_top_chassis", true, "body end of the link from the crank's upper end"});
        v.push_back({"watts_link_bottom_chassis", true, "body end of the link from the crank's lower end"});
      }
      v.push_back({"wheel_centre", true, "centre of the left wheel (on the axle)"});
      break;
    case LinkageType::kTwistBeam:
      v = {{"pivot", true, "body bush of the left trailing arm (mirrored for the right)"},
           {"beam_shear_centre", true,
            "shear centre of the cross beam at the vehicle centreline (y = 0); each wheel rolls about the "
            "line from its bush to it"},
           {"wheel_centre", true, "centre of the left wheel (on the trailing arm)"}};
      break;
  }
  AddElasticPoints(v);
  return v;
}

void Length(ParameterChecker& c, const std::string& key, double v, const Range& r) {
  c.InRange(key, v, r, Dimension::kLength, "mm");
}

std::string Mm(double m) { return text::FormatNumber(m * 1000.0, 4) + " mm"; }

// The pairs of hardpoints that form one member; a member of (almost) zero length cannot work.
std::vector<std::pair<std::string, std::string>> Members(LinkageType t) {
  switch (t) {
    case LinkageType::kDoubleWishbone:
      return {{"lower_wishbone_front", "lower_ball_joint"},
              {"lower_wishbone_rear", "lower_ball_joint"},
              {"lower_wishbone_front", "lower_wishbone_rear"},
              {"upper_wishbone_front", "upper_ball_joint"},
              {"upper_wishbone_rear", "upper_ball_joint"},
              {"upper_wishbone_front", "upper_wishbone_rear"},
              {"tie_rod_inner", "tie_rod_outer"},
              {"lower_ball_joint", "upper_ball_joint"}};
    case LinkageType::kMacPherson:
      return {{"lower_arm_front", "lower_ball_joint"}, {"lower_arm_rear", "lower_ball_joint"},
              {"lower_arm_front", "lower_arm_rear"},   {"strut_top", "strut_lower"},
              {"tie_rod_inner", "tie_rod_outer"},      {"lower_ball_joint", "strut_top"}};
    case LinkageType::kMultilink5: {
      std::vector<std::pair<std::string, std::string>> m;
      for (int i = 1; i <= 5; ++i)
        m.push_back({"link_" + std::to_string(i) + "_inner", "link_" + std::to_string(i) + "_outer"});
      return m;
    }
    case LinkageType::kTrailingArm:
    case LinkageType::kSemiTrailingArm:
      return {{"arm_pivot_inner", "arm_pivot_outer"}};
    case LinkageType::kSwingAxle:
      return {{"pivot_front", "pivot_rear"}};
    case LinkageType::kSolidAxle4Link:
      return {{"lower_link_chassis", "lower_link_axle"}, {"upper_link_chassis", "upper_link_axle"}};
    case LinkageType::kSolidAxlePanhard:
      return {{"lower_link_chassis", "lower_link_axle"},
              {"upper_link_chassis", "upper_link_axle"},
              {"panhard_chassis", "panhard_axle"}};
    case LinkageType::kSolidAxleWatts:
      return {{"lower_link_chassis", "lower_link_axle"},
              {"upper_link_chassis", "upper_link_axle"},
              {"watts_crank_top", "watts_crank_bottom"},
              {"watts_crank_top", "watts_link_top_chassis"},
              {"watts_crank_bottom", "watts_link_bottom_chassis"}};
    case LinkageType::kTwistBeam:
      return {{"pivot", "beam_shear_centre"}, {"pivot", "wheel_centre"}};
    case LinkageType::kLumped:
      return {};
  }
  return {};
}

void CheckAxle(ParameterChecker& c, const std::string& axle, const AxleSuspension& s, double track) {
  const std::string p = "suspension." + axle + ".";
  const bool lumped = s.type == LinkageType::kLumped;
  c.InRange(p + "unsprung_mass", s.unsprung_mass, Range::Positive(500.0), Dimension::kMass, "kg");
  if (s.unsprung_cg_height) Length(c, p + "unsprung_cg_height", *s.unsprung_cg_height, Range::Positive(1.5));
  if (s.tyre_rate)
    c.InRange(p + "tyre_rate", *s.tyre_rate, Range::Positive(1e7), Dimension::kStiffness, "N/mm");
  c.InRange(p + "static_camber", s.static_camber, Range::Closed(-10 * kDegree, 10 * kDegree),
            Dimension::kAngle, "deg");
  c.InRange(p + "static_toe", s.static_toe, Range::Closed(-5 * kDegree, 5 * kDegree), Dimension::kAngle,
            "deg");
  if (s.spring_rate)
    c.InRange(p + "spring_rate", *s.spring_rate, Range::Positive(1e7), Dimension::kStiffness, "N/mm");
  if (s.spring_free_length) Length(c, p + "spring_free_length", *s.spring_free_length, Range::Positive(2.0));
  if (s.bump_stop_gap) Length(c, p + "bump_stop_gap", *s.bump_stop_gap, Range::Positive(0.5));
  if (s.bump_stop_rate)
    c.InRange(p + "bump_stop_rate", *s.bump_stop_rate, Range::Positive(1e8), Dimension::kStiffness, "N/mm");
  c.Require(s.bump_stop_gap.has_value() == s.bump_stop_rate.has_value(),
            p + (s.bump_stop_gap ? "bump_stop_gap" : "bump_stop_rate"),
            p + "bump_stop_gap and bump_stop_rate go together: give both or neither");
  Length(c, p + "bump_travel", s.bump_travel, Range::Positive(0.3));
  Length(c, p + "rebound_travel", s.rebound_travel, Range::Positive(0.3));
  Length(c, p + "rack_travel", s.rack_travel, Range::NonNegative(0.2));
  if (s.wheel_rate)
    c.InRange(p + "wheel_rate", *s.wheel_rate, Range::Positive(1e7), Dimension::kStiffness, "N/mm");
  if (s.anti_roll_bar) {
    const AntiRollBar& b = *s.anti_roll_bar;
    const std::string q = p + "anti_roll_bar.";
    Length(c, q + "diameter", b.diameter, Range::Positive(0.1));
    Length(c, q + "inner_diameter", b.inner_diameter, Range{0.0, b.diameter, true, false});
    c.InRange(q + "shear_modulus", b.shear_modulus, Range::Positive(500e9), Dimension::kPressure, "GPa");
    Length(c, q + "arm_length", b.arm_length, Range::Positive(1.0));
    Length(c, q + "active_length", b.active_length, Range::Positive(3.0));
    if (b.motion_ratio)
      c.InRange(q + "motion_ratio", *b.motion_ratio, Range::Positive(2.0), Dimension::kDimensionless, "");
    else
      c.Require(
          lumped || s.hardpoints.count("anti_roll_bar_link") > 0, q + "motion_ratio",
          q + "motion_ratio is missing: give the bar's drop-link travel per wheel travel, e.g. 0.6, or the "
              "linkage's anti_roll_bar_link hardpoint");
    c.Require(
        !lumped, q + "diameter",
        p + "anti_roll_bar: a lumped axle's roll_stiffness already includes its anti-roll bar; remove one");
  }
  c.Require(!s.beam_roll_stiffness || s.type == LinkageType::kTwistBeam, p + "beam_roll_stiffness",
            p + "beam_roll_stiffness belongs to a twist_beam; a " + LinkageTypeName(s.type) +
                " takes an anti_roll_bar instead");
  if (s.beam_roll_stiffness)
    c.InRange(p + "beam_roll_stiffness", *s.beam_roll_stiffness, Range::Positive(1e7),
              Dimension::kAngularStiffness, "N m/deg");
  if (lumped) {
    c.Require(s.roll_centre_height.has_value(), p + "roll_centre_height",
              p + "roll_centre_height is missing: a lumped axle needs it, e.g. \"60 mm\"");
    c.Require(s.roll_stiffness.has_value(), p + "roll_stiffness",
              p + "roll_stiffness is missing: a lumped axle needs it (springs and bar together), e.g. "
                  "\"40000 N m/rad\"");
    c.Require(s.wheel_rate.has_value(), p + "wheel_rate",
              p + "wheel_rate is missing: a lumped axle needs it, e.g. \"25 N/mm\"");
    c.Require(s.unsprung_cg_height.has_value(), p + "unsprung_cg_height",
              p + "unsprung_cg_height is missing: a lumped axle needs it (about the wheel centre height), "
                  "e.g. \"0.30 m\"");
    if (s.roll_centre_height)
      Length(c, p + "roll_centre_height", *s.roll_centre_height, Range::Closed(-0.5, 1.5));
    if (s.roll_stiffness)
      c.InRange(p + "roll_stiffness", *s.roll_stiffness, Range::Positive(1e7), Dimension::kAngularStiffness,
                "N m/deg");
    c.Require(s.hardpoints.empty(), p + "type", p + "type = \"lumped\" takes no hardpoints");
    return;
  }
  // A linkage: its hardpoints, its spring.
  c.Require(s.spring_rate.has_value() || s.wheel_rate.has_value(), p + "spring_rate",
            p + "spring_rate is missing: give the road spring's rate, e.g. \"30 N/mm\" (or wheel_rate at the "
                "wheel)");
  for (const auto& spec : HardpointSpecs(s.type)) {
    const auto it = s.hardpoints.find(spec.name);
    if (it == s.hardpoints.end()) {
      c.Require(!spec.required, p + spec.name,
                p + spec.name + " is missing: a " + LinkageTypeName(s.type) + " needs the " +
                    spec.description + ", e.g. [\"0.10 m\", \"0.70 m\", \"0.12 m\"]");
      continue;
    }
    const Vec3 q = it->second;
    c.Require(
        IsFinite(q) && std::abs(q.x) <= 20.0 && std::abs(q.y) <= 2.0 && q.z >= -0.5 && q.z <= 3.0,
        p + spec.name,
        p + spec.name + " = [" + Mm(q.x) + ", " + Mm(q.y) + ", " + Mm(q.z) +
            "] is outside the vehicle: |x| <= 20 m, |y| <= 2 m and z in [-0.5, 3] m (did you give mm as m?)");
  }
  for (const auto& [name, point] : s.hardpoints) {
    bool known = false;
    for (const auto& spec : HardpointSpecs(s.type)) known = known || spec.name == name;
    c.Require(known, p + name, p + name + " is not a hardpoint of a " + LinkageTypeName(s.type));
  }
  if (!c.ok()) return;
  for (const auto& [a, b] : Members(s.type)) {
    const auto ia = s.hardpoints.find(a), ib = s.hardpoints.find(b);
    if (ia == s.hardpoints.end() || ib == s.hardpoints.end()) continue;
    c.Require(Norm(ia->second - ib->second) >= 0.005, p + b,
              p + a + " and " + p + b + " are " + Mm(Norm(ia->second - ib->second)) +
                  " apart: the member between them needs at least 5 mm");
  }
  const auto both = [&](const char* a, const char* b) {
    return s.hardpoints.count(a) && s.hardpoints.count(b);
  };
  c.Require(both("spring_lower", "spring_upper") ||
                (!s.hardpoints.count("spring_lower") && !s.hardpoints.count("spring_upper")),
            p + "spring_lower", p + "spring_lower and spring_upper go together: give both or neither");
  c.Require(both("damper_lower", "damper_upper") ||
                (!s.hardpoints.count("damper_lower") && !s.hardpoints.count("damper_upper")),
            p + "damper_lower", p + "damper_lower and damper_upper go together: give both or neither");
  const bool wishbones = s.type == LinkageType::kDoubleWishbone || s.type == LinkageType::kMacPherson;
  for (const auto& [key, body] :
       {std::pair{"spring_mount", s.spring_mount}, std::pair{"damper_mount", s.damper_mount},
        std::pair{"bar_mount", s.bar_mount}}) {
    c.Require(body == MountBody::kUpright || (wishbones && (body == MountBody::kLowerWishbone ||
                                                            s.type == LinkageType::kDoubleWishbone)),
              p + key,
              p + key + " = \"" + MountBodyName(body) + "\" is not a body of a " + LinkageTypeName(s.type));
  }
  const bool has_springs = s.hardpoints.count("spring_lower") || s.type == LinkageType::kMacPherson;
  c.Require(has_springs || s.wheel_rate.has_value(), p + "spring_lower",
            p + "spring_lower and spring_upper are missing: give the spring's seats for its motion ratio, or "
                "wheel_rate at the wheel");
  if (s.type == LinkageType::kTwistBeam) {
    // The roll axis runs from the bush to the shear centre at the centreline: off the centreline the two
    // halves would not meet, and on the bush line (in side view) the beam would add no roll kinematics.
    const Vec3 pivot = s.hardpoints.at("pivot"), sc = s.hardpoints.at("beam_shear_centre");
    c.Require(std::abs(sc.y) <= 1e-3, p + "beam_shear_centre",
              p + "beam_shear_centre = [" + Mm(sc.x) + ", " + Mm(sc.y) + ", " + Mm(sc.z) +
                  "] is off the vehicle centreline: its y must be 0 mm (within 1 mm); the cross beam's shear "
                  "centre of a symmetric twist beam lies on the centreline");
    c.Require(pivot.y > 0.05, p + "pivot",
              p + "pivot = [" + Mm(pivot.x) + ", " + Mm(pivot.y) + ", " + Mm(pivot.z) +
                  "] must be the LEFT bush, at least 50 mm left of the centreline (y > 0)");
    const double side = std::hypot(sc.x - pivot.x, sc.z - pivot.z);
    c.Require(side >= 0.02, p + "beam_shear_centre",
              p + "beam_shear_centre is " + Mm(side) +
                  " from the line through the pivots in side view: it "
                  "must lie at least 20 mm behind or ahead of it (on that line the axle is two trailing "
                  "arms: use type = \"trailing_arm\")");
  }
  const Vec3 wc = s.hardpoints.at("wheel_centre");
  Length(c, p + "wheel_centre", wc.z, Range{0.1, 1.0, false, true});
  c.Require(std::abs(2.0 * wc.y - track) <= 0.1 * track, p + "wheel_centre",
            p + "wheel_centre is " + Mm(wc.y) + " from the centreline, a track of " + Mm(2.0 * wc.y) +
                "; dimensions.track_" + axle + " is " + Mm(track) +
                " (they must agree within 10 %; the "
                "hardpoints are the LEFT corner, y > 0)");
}

}  // namespace

std::string LinkageTypeName(LinkageType t) {
  for (const auto& e : kTypes)
    if (e.type == t) return e.name;
  return "lumped";
}

std::vector<std::string> LinkageTypeNames() {
  std::vector<std::string> out;
  for (const auto& e : kTypes) out.emplace_back(e.name);
  return out;
}

bool IsSolidAxle(LinkageType t) {
  return t == LinkageType::kSolidAxle4Link || t == LinkageType::kSolidAxlePanhard ||
         t == LinkageType::kSolidAxleWatts;
}

const std::vector<HardpointSpec>& HardpointSpecs(LinkageType t) {
  static const std::array<std::vector<HardpointSpec>, kTypes.size()> table = [] {
    std::array<std::vector<HardpointSpec>, kTypes.size()> out;
    for (std::size_t i = 0; i < kTypes.size(); ++i) out[i] = Specs(kTypes[i].type);
    return out;
  }();
  for (std::size_t i = 0; i < kTypes.size(); ++i)
    if (kTypes[i].type == t) return table[i];
  return table[0];
}

std::string MountBodyName(MountBody b) {
  switch (b) {
    case MountBody::kUpright:
      return "upright";
    case MountBody::kLowerWishbone:
      return "lower_wishbone";
    case MountBody::kUpperWishbone:
      return "upper_wishbone";
  }
  return "upright";
}

double UnsprungCgHeight(const AxleSuspension& s) {
  if (s.unsprung_cg_height) return *s.unsprung_cg_height;
  const auto wc = s.hardpoints.find("wheel_centre");
  return wc != s.hardpoints.end() ? wc->second.z : 0.0;
}

std::vector<ParameterIssue> CheckSuspension(const mechanics::Vehicle& v, const SuspensionParameters& s) {
  ParameterChecker c;
  CheckAxle(c, "front", s.front, v.dimensions.track_front);
  CheckAxle(c, "rear", s.rear, v.dimensions.track_rear);
  const double unsprung = 2.0 * (s.front.unsprung_mass + s.rear.unsprung_mass);
  c.Require(!(unsprung >= 0.5 * v.mass.total), "suspension.rear.unsprung_mass",
            "suspension: the four unsprung masses (" + text::FormatNumber(unsprung, 4) +
                " kg) must be less than half of mass.total (" + text::FormatNumber(v.mass.total, 5) +
                " kg); unsprung_mass is per wheel");
  if (c.ok() && s.front.type != LinkageType::kLumped && s.rear.type != LinkageType::kLumped) {
    const double wheelbase = s.front.hardpoints.at("wheel_centre").x - s.rear.hardpoints.at("wheel_centre").x;
    const double l = v.dimensions.wheelbase;
    c.Require(
        std::abs(wheelbase - l) <= 0.05 * l, "suspension.rear.wheel_centre",
        "suspension.front.wheel_centre and suspension.rear.wheel_centre are " + Mm(wheelbase) +
            " apart in x; dimensions.wheelbase is " + Mm(l) +
            " (they must agree within 5 %; x points forward, so the rear wheel centre has the smaller x)");
  }
  return c.issues();
}

void ValidateSuspension(const mechanics::Vehicle& v, const SuspensionParameters& s) {
  const auto issues = CheckSuspension(v, s);
  if (!issues.empty()) throw InputError(issues.front().message);
}

}  // namespace chassis::suspension
