#include "chassis/suspension/linkage_model.hpp"

#include <cmath>
#include <tuple>

#include "chassis/core/error.hpp"

namespace chassis::suspension {

int EquationCount(ConstraintKind k) {
  switch (k) {
    case ConstraintKind::kDistance:
      return 1;
    case ConstraintKind::kLineThroughPoint:
      return 2;
    case ConstraintKind::kPointOnLine:
      return 2;
    case ConstraintKind::kCoincident:
      return 3;
    case ConstraintKind::kCrankDistance:
      return 1;
    case ConstraintKind::kHeaveArc:
      return 2;
  }
  return 1;
}

int TravelInputCount(const LinkageModel& m) { return m.solid_axle || m.twist_beam ? 2 : 1; }

Vec3 WheelAxis(double camber, double toe) {
  return {std::sin(toe) * std::cos(camber), std::cos(toe) * std::cos(camber), -std::sin(camber)};
}

namespace {

class Builder {
 public:
  Builder(const AxleSuspension& s, std::string label) : s_(s) {
    m_.type = s.type;
    m_.label = std::move(label) + " " + LinkageTypeName(s.type);
  }

  Vec3 P(const std::string& name) const {
    const auto it = s_.hardpoints.find(name);
    if (it == s_.hardpoints.end())
      throw InputError(m_.label + ": the hardpoint " + name +
                       " is missing (docs/vehicle-file.md lists them)");
    return it->second;
  }
  bool Has(const std::string& name) const { return s_.hardpoints.count(name) > 0; }

  void Link(const std::string& members, Vec3 body, Vec3 chassis, bool steered = false) {
    Constraint c;
    c.kind = ConstraintKind::kDistance;
    c.members = members;
    c.body_point = body;
    c.chassis_point = chassis;
    c.length = Norm(body - chassis);
    c.steered = steered;
    m_.constraints.push_back(c);
  }
  // A revolute joint to the chassis about the axis a-b: the body point at a coincides, the one at b stays on
  // the axis.
  void Revolute(const std::string& members, Vec3 a, Vec3 b) {
    Constraint c;
    c.kind = ConstraintKind::kCoincident;
    c.members = members + " (pivot at the first point)";
    c.body_point = a;
    c.chassis_point = a;
    m_.constraints.push_back(c);
    Constraint d;
    d.kind = ConstraintKind::kPointOnLine;
    d.members = members + " (pivot axis)";
    d.body_point = b;
    d.chassis_point = a;
    d.direction = Normalized(b - a);
    m_.constraints.push_back(d);
  }

  MountedPoint Mounted(MountBody body, Vec3 p) const { return {body, p}; }

  void Elastic(MountBody default_body) {
    if (Has("spring_lower"))
      m_.spring = ElasticElement{Mounted(s_.spring_mount, P("spring_lower")), P("spring_upper")};
    if (Has("damper_lower"))
      m_.damper = ElasticElement{Mounted(s_.damper_mount, P("damper_lower")), P("damper_upper")};
    if (Has("anti_roll_bar_link")) {
      const Vec3 p = P("anti_roll_bar_link");
      m_.bar_link = ElasticElement{Mounted(s_.bar_mount, p), p + Vec3{0.0, 0.0, 0.2}};
    }
    (void)default_body;
  }

  void Wheel() {
    m_.wheel_centre = P("wheel_centre");
    m_.wheel_axis = WheelAxis(s_.static_camber, s_.static_toe);
    m_.origin = m_.wheel_centre;
    // Contact patch on the ground (z = 0) at design, below the centre in the wheel plane: r = z_W /
    // cos(gamma).
    m_.loaded_radius = m_.wheel_centre.z / std::cos(s_.static_camber);
  }

  LinkageModel Build() {
    Wheel();
    switch (s_.type) {
      case LinkageType::kLumped:
        throw InputError(m_.label + ": a lumped axle has no linkage to solve");
      case LinkageType::kDoubleWishbone: {
        const Vec3 lbj = P("lower_ball_joint"), ubj = P("upper_ball_joint");
        Link("lower wishbone, front leg", lbj, P("lower_wishbone_front"));
        Link("lower wishbone, rear leg", lbj, P("lower_wishbone_rear"));
        Link("upper wishbone, front leg", ubj, P("upper_wishbone_front"));
        Link("upper wishbone, rear leg", ubj, P("upper_wishbone_rear"));
        Link("track rod", P("tie_rod_outer"), P("tie_rod_inner"), true);
        m_.kingpin_lower = lbj;
        m_.kingpin_upper = ubj;
        m_.lower_arm = Arm{P("lower_wishbone_front"), P("lower_wishbone_rear"), lbj};
        m_.upper_arm = Arm{P("upper_wishbone_front"), P("upper_wishbone_rear"), ubj};
        Elastic(MountBody::kLowerWishbone);
        break;
      }
      case LinkageType::kMacPherson: {
        const Vec3 lbj = P("lower_ball_joint"), top = P("strut_top"), lower = P("strut_lower");
        Link("lower arm, front leg", lbj, P("lower_arm_front"));
        Link("lower arm, rear leg", lbj, P("lower_arm_rear"));
        Constraint strut;
        strut.kind = ConstraintKind::kLineThroughPoint;
        strut.members = "strut (through the top mount)";
        strut.body_point = lower;
        strut.chassis_point = top;
        strut.direction = Normalized(top - lower);
        m_.constraints.push_back(strut);
        Link("track rod", P("tie_rod_outer"), P("tie_rod_inner"), true);
        m_.kingpin_lower = lbj;
        m_.kingpin_upper = top;
        m_.kingpin_upper_on_chassis = true;
        m_.lower_arm = Arm{P("lower_arm_front"), P("lower_arm_rear"), lbj};
        Elastic(MountBody::kUpright);
        // Spring and damper default to the strut itself: their length changes as the strut slides in its
        // mount.
        if (!m_.spring) m_.spring = ElasticElement{{MountBody::kUpright, lower}, top};
        if (!m_.damper) m_.damper = ElasticElement{{MountBody::kUpright, lower}, top};
        break;
      }
      case LinkageType::kMultilink5:
        for (int i = 1; i <= 5; ++i) {
          const std::string n = std::to_string(i);
          Link("link " + n + (i == 5 ? " (track rod / toe link)" : ""), P("link_" + n + "_outer"),
               P("link_" + n + "_inner"), i == 5);
        }
        Elastic(MountBody::kUpright);
        break;
      case LinkageType::kTrailingArm:
      case LinkageType::kSemiTrailingArm:
        Revolute("arm pivot bushes", P("arm_pivot_inner"), P("arm_pivot_outer"));
        Elastic(MountBody::kUpright);
        break;
      case LinkageType::kSwingAxle:
        Revolute("swing axis", P("pivot_front"), P("pivot_rear"));
        Elastic(MountBody::kUpright);
        break;
      case LinkageType::kTwistBeam: {
        const Vec3 pivot = P("pivot"), centre = P("beam_shear_centre");
        Constraint bush;
        bush.kind = ConstraintKind::kCoincident;
        bush.members = "trailing arm bush";
        bush.body_point = pivot;
        bush.chassis_point = pivot;
        m_.constraints.push_back(bush);
        Constraint beam;
        beam.kind = ConstraintKind::kHeaveArc;
        beam.members = "cross beam (shear centre)";
        beam.body_point = centre;
        beam.chassis_point = pivot;
        beam.direction = {0.0, 1.0, 0.0};
        m_.constraints.push_back(beam);
        m_.twist_beam = TwistBeamAxes{pivot, centre};
        Elastic(MountBody::kUpright);
        break;
      }
      case LinkageType::kSolidAxle4Link:
      case LinkageType::kSolidAxlePanhard:
      case LinkageType::kSolidAxleWatts: {
        m_.solid_axle = true;
        m_.right_wheel_centre = MirrorY(m_.wheel_centre);
        m_.right_wheel_axis = MirrorY(m_.wheel_axis);
        m_.origin = 0.5 * (m_.wheel_centre + m_.right_wheel_centre);
        const Vec3 la = P("lower_link_axle"), lc = P("lower_link_chassis");
        Link("left lower link", la, lc);
        Link("right lower link", MirrorY(la), MirrorY(lc));
        const Vec3 ua = P("upper_link_axle"), uc = P("upper_link_chassis");
        if (s_.type == LinkageType::kSolidAxle4Link) {
          Link("left upper link", ua, uc);
          Link("right upper link", MirrorY(ua), MirrorY(uc));
        } else {
          Link("upper link", ua, uc);
        }
        if (s_.type == LinkageType::kSolidAxlePanhard)
          Link("Panhard rod", P("panhard_axle"), P("panhard_chassis"));
        if (s_.type == LinkageType::kSolidAxleWatts) {
          m_.crank = true;
          const Vec3 pivot = P("watts_pivot");
          for (const auto& [end, chassis, what] :
               {std::tuple{"watts_crank_top", "watts_link_top_chassis", "Watt's linkage, upper link"},
                std::tuple{"watts_crank_bottom", "watts_link_bottom_chassis",
                           "Watt's linkage, lower link"}}) {
            Constraint c;
            c.kind = ConstraintKind::kCrankDistance;
            c.members = what;
            c.body_point = pivot;
            c.chassis_point = P(chassis);
            c.direction = {1.0, 0.0, 0.0};
            c.crank_arm = P(end) - pivot;
            c.length = Norm(P(end) - P(chassis));
            m_.constraints.push_back(c);
          }
        }
        Elastic(MountBody::kUpright);
        break;
      }
    }
    return m_;
  }

 private:
  const AxleSuspension& s_;
  LinkageModel m_;
};

}  // namespace

LinkageModel BuildLinkageModel(const AxleSuspension& s, const std::string& label) {
  return Builder(s, label).Build();
}

}  // namespace chassis::suspension
