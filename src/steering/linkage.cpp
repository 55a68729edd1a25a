#include "chassis/steering/linkage.hpp"

#include <cmath>
#include <optional>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::steering {
namespace {

struct Vec {
  double x = 0.0, y = 0.0;
};
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y}; }
double Cross(Vec a, Vec b) { return a.x * b.y - a.y * b.x; }
double Dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y; }
double Norm(Vec a) { return std::hypot(a.x, a.y); }
Vec Polar(double r, double angle) { return {r * std::cos(angle), r * std::sin(angle)}; }

std::string Deg(double rad) { return ShownText(rad, units::Dimension::kAngle, "deg", 4); }
std::string Mm(double m) { return text::FormatNumber(m * 1000.0, 4) + " mm"; }

// Side s = +1 (left) or -1 (right). The arm direction at straight ahead: sigma (-cos b, -s sin b), with sigma
// = +1 for rearward arms and -1 for forward arms (a forward arm is the rearward one turned through 180 deg).
double ArmBaseAngle(const TrapezoidGeometry& g, int s) {
  const double sigma = g.position == ArmPosition::kRearward ? 1.0 : -1.0;
  return std::atan2(-sigma * s * std::sin(g.arm_angle), -sigma * std::cos(g.arm_angle));
}

Vec Kingpin(const TrapezoidGeometry& g, int s) { return {0.0, s * g.kingpin_track / 2.0}; }

Vec ArmEnd(const TrapezoidGeometry& g, int s, double steer) {
  return Kingpin(g, s) + Polar(g.arm_length, ArmBaseAngle(g, s) + steer);
}

// Rack joint of side s for rack displacement x (positive to the right, -y).
Vec RackJoint(const TrapezoidGeometry& g, const RackGeometry& r, int s, double x) {
  const double sigma = g.position == ArmPosition::kRearward ? 1.0 : -1.0;
  return {-sigma * r.offset, s * r.length / 2.0 - x};
}

double Wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// The arm angle (absolute, rad) of an arm of length l about kingpin k whose rod of length r ends at p, on the
// branch `branch` (+1 or -1). Empty when p is out of reach (beyond a dead centre).
std::optional<double> ArmAngle(Vec k, double l, Vec p, double r, double branch) {
  const Vec d = p - k;
  const double dist = Norm(d);
  if (!(dist > 0.0)) return std::nullopt;
  const double c = (l * l + dist * dist - r * r) / (2.0 * l * dist);
  if (!(std::abs(c) <= 1.0)) return std::nullopt;
  return std::atan2(d.y, d.x) + branch * std::acos(c);
}

// The branch of the arm of side s at straight ahead, its rod ending at p0.
double Branch(Vec k, double base_angle, Vec p0) {
  const Vec d = p0 - k;
  return Wrap(base_angle - std::atan2(d.y, d.x)) >= 0.0 ? 1.0 : -1.0;
}

double TransmissionAngle(Vec arm, Vec rod) {
  const double c = Dot(arm, rod) / (Norm(arm) * Norm(rod));
  return std::acos(std::fmax(-1.0, std::fmin(1.0, c)));
}

}  // namespace

std::string ArmPositionName(ArmPosition p) { return p == ArmPosition::kRearward ? "rearward" : "forward"; }

namespace {

void CheckTrapezoid(const TrapezoidGeometry& g) {
  if (!(g.kingpin_track > 0.0) || !std::isfinite(g.kingpin_track))
    throw InputError("the kingpin track " + Mm(g.kingpin_track) + " must be > 0");
  if (!(g.arm_length > 0.0) || !std::isfinite(g.arm_length))
    throw InputError("the steering arm length " + Mm(g.arm_length) + " must be > 0");
  if (!(std::abs(g.arm_angle) < kPi / 4.0))
    throw InputError("the steering arm angle " + Deg(g.arm_angle) + " is outside (-45, 45) deg");
}

}  // namespace

SteeringLinkage SteeringLinkage::FourBar(const TrapezoidGeometry& trapezoid) {
  CheckTrapezoid(trapezoid);
  SteeringLinkage k;
  k.kind_ = LinkageKind::kFourBar;
  k.trapezoid_ = trapezoid;
  k.rod_length_ = Norm(ArmEnd(trapezoid, 1, 0.0) - ArmEnd(trapezoid, -1, 0.0));
  const double sigma = trapezoid.position == ArmPosition::kRearward ? 1.0 : -1.0;
  if (!(k.rod_length_ > 1e-3) ||
      trapezoid.kingpin_track - 2.0 * sigma * trapezoid.arm_length * std::sin(trapezoid.arm_angle) <= 1e-3)
    throw InputError("the steering arms (" + Mm(trapezoid.arm_length) + " at " + Deg(trapezoid.arm_angle) +
                     ") meet or cross within the kingpin track of " + Mm(trapezoid.kingpin_track) +
                     ": no room for a track rod");
  return k;
}

SteeringLinkage SteeringLinkage::SixBar(const TrapezoidGeometry& trapezoid, const RackGeometry& rack) {
  CheckTrapezoid(trapezoid);
  if (!(rack.length > 0.0) || !(rack.length < trapezoid.kingpin_track))
    throw InputError("the rack length " + Mm(rack.length) + " between its ball joints must lie in (0, " +
                     Mm(trapezoid.kingpin_track) + "), inside the kingpin track");
  if (!(std::abs(rack.offset) <= 0.5))
    throw InputError("the rack offset " + Mm(rack.offset) +
                     " from the kingpin line is outside [-500, 500] mm");
  SteeringLinkage k;
  k.kind_ = LinkageKind::kSixBar;
  k.trapezoid_ = trapezoid;
  k.rack_ = rack;
  k.rod_length_ = Norm(ArmEnd(trapezoid, 1, 0.0) - RackJoint(trapezoid, rack, 1, 0.0));
  if (!(k.rod_length_ > 1e-3))
    throw InputError("the rack joints (rack length " + Mm(rack.length) + ", offset " + Mm(rack.offset) +
                     ") coincide with the steering arm ends: the track rods would have no length");
  return k;
}

namespace {

// The state, or empty when x is out of reach. `why` names the side that failed.
std::optional<LinkageState> Solve(const SteeringLinkage& k, double x, std::string* why) {
  const auto& g = k.trapezoid();
  const double l = g.arm_length;
  const double r = k.track_rod_length();
  LinkageState s;
  s.kind = k.kind();
  s.x = x;
  if (k.kind() == LinkageKind::kSixBar) {
    for (int side : {1, -1}) {
      const Vec kp = Kingpin(g, side);
      const double base = ArmBaseAngle(g, side);
      const double branch = Branch(kp, base, RackJoint(g, k.rack(), side, 0.0));
      const Vec p = RackJoint(g, k.rack(), side, x);
      const auto angle = ArmAngle(kp, l, p, r, branch);
      if (!angle) {
        if (why) *why = side > 0 ? "left" : "right";
        return std::nullopt;
      }
      const double steer = x == 0.0 ? 0.0 : Wrap(*angle - base);  // exactly straight ahead at x = 0
      const Vec arm = Polar(l, *angle);
      const Vec a = kp + arm;
      const Vec e{(a.x - p.x) / r, (a.y - p.y) / r};
      const double cross = Cross(arm, e);
      const double rate = -e.y / cross;
      (side > 0 ? s.steer_left : s.steer_right) = steer;
      (side > 0 ? s.rate_left : s.rate_right) = rate;
      (side > 0 ? s.lever_left : s.lever_right) = std::abs(cross);
      (side > 0 ? s.transmission_left : s.transmission_right) = TransmissionAngle(arm, e);
    }
    return s;
  }
  // Four-bar: the drag link turns the left arm, x = l sin(delta_L); the track rod carries the right wheel.
  if (!(std::abs(x) < l)) {
    if (why) *why = "left";
    return std::nullopt;
  }
  s.steer_left = std::asin(x / l);
  s.rate_left = 1.0 / (l * std::cos(s.steer_left));
  const Vec kl = Kingpin(g, 1), kr = Kingpin(g, -1);
  const Vec al = ArmEnd(g, 1, s.steer_left);
  const double base_r = ArmBaseAngle(g, -1);
  const double branch = Branch(kr, base_r, ArmEnd(g, 1, 0.0));
  const auto angle = ArmAngle(kr, l, al, r, branch);
  if (!angle) {
    if (why) *why = "right";
    return std::nullopt;
  }
  s.steer_right = x == 0.0 ? 0.0 : Wrap(*angle - base_r);
  const Vec arm_r = Polar(l, *angle);
  const Vec ar = kr + arm_r;
  const Vec e{(ar.x - al.x) / r, (ar.y - al.y) / r};  // along the rod, left to right
  const Vec arm_l = al - kl;
  const double cross_l = Cross(arm_l, e), cross_r = Cross(arm_r, e);
  s.rate_right = s.rate_left * cross_l / cross_r;
  s.lever_left = l * std::cos(s.steer_left);  // the drag link's arm
  s.lever_right = std::abs(cross_r);
  s.transmission_left = TransmissionAngle(arm_l, e);
  s.transmission_right = TransmissionAngle(arm_r, Vec{-e.x, -e.y});
  return s;
}

// Sign of the lever (rod force moment per unit force) of the rod on side s; it changes at a dead centre.
double LeverSign(const SteeringLinkage& k, int side, double steer, double x) {
  const auto& g = k.trapezoid();
  const Vec kp = Kingpin(g, side);
  const Vec a = ArmEnd(g, side, steer);
  Vec other;
  if (k.kind() == LinkageKind::kSixBar) {
    other = RackJoint(g, k.rack(), side, x);
  } else {
    return 1.0;  // the four-bar's levers are checked through its circle solution
  }
  return Cross(a - kp, a - other) >= 0.0 ? 1.0 : -1.0;
}

// x for a turn whose inner wheel is at inner_angle, or empty when out of reach.
std::optional<double> InputForInner(const SteeringLinkage& k, double inner_angle, bool left_turn) {
  const auto& g = k.trapezoid();
  const int side = left_turn ? 1 : -1;
  const double steer = left_turn ? inner_angle : -inner_angle;
  const double r = k.track_rod_length();
  if (k.kind() == LinkageKind::kSixBar) {
    const Vec a = ArmEnd(g, side, steer);
    const Vec a0 = ArmEnd(g, side, 0.0);
    const Vec p0 = RackJoint(g, k.rack(), side, 0.0);
    const double dx = a.x - p0.x;
    const double radicand = r * r - dx * dx;
    if (!(radicand >= 0.0)) return std::nullopt;
    const double b = a0.y - p0.y >= 0.0 ? 1.0 : -1.0;
    const double x = side * k.rack().length / 2.0 - a.y + b * std::sqrt(radicand);
    // Past a dead centre the rod would have to pull the arm the other way: the rack cannot get there.
    if (LeverSign(k, side, steer, x) != LeverSign(k, side, 0.0, 0.0)) return std::nullopt;
    return x;
  }
  if (left_turn) return g.arm_length * std::sin(inner_angle);
  // Right turn: the right wheel is inner; find the left arm from the track rod.
  const Vec kl = Kingpin(g, 1);
  const Vec ar = ArmEnd(g, -1, steer);
  const double base_l = ArmBaseAngle(g, 1);
  const double branch = Branch(kl, base_l, ArmEnd(g, -1, 0.0));
  const auto angle = ArmAngle(kl, g.arm_length, ar, r, branch);
  if (!angle) return std::nullopt;
  return g.arm_length * std::sin(Wrap(*angle - base_l));
}

std::optional<LinkageState> TryInner(const SteeringLinkage& k, double inner_angle, bool left_turn) {
  const auto x = InputForInner(k, inner_angle, left_turn);
  if (!x) return std::nullopt;
  auto s = Solve(k, *x, nullptr);
  if (!s) return std::nullopt;
  // On the assembly branch the inner wheel comes back at the angle asked for.
  const double inner = left_turn ? s->steer_left : -s->steer_right;
  if (!(std::abs(inner - inner_angle) < 1e-7)) return std::nullopt;
  return s;
}

}  // namespace

LinkageState SteeringLinkage::AtInput(double x) const {
  std::string side;
  if (auto s = Solve(*this, x, &side)) return *s;
  throw InputError("the steering linkage cannot reach an input travel of " + Mm(x) + ": the " + side +
                   " steering arm and its rod would have to pass their dead centre (collinear)");
}

LinkageState SteeringLinkage::AtInnerAngle(double inner_angle, bool left_turn) const {
  if (!(inner_angle >= 0.0) || !(inner_angle < kPi / 2.0))
    throw InputError("an inner steer angle of " + Deg(inner_angle) + " is outside [0, 90) deg");
  if (auto s = TryInner(*this, inner_angle, left_turn)) return *s;
  throw InputError("an inner wheel angle of " + Deg(inner_angle) +
                   " is beyond the dead centre of the steering " + "linkage, which reaches at most " +
                   Deg(MaxInnerAngle()) + " before a steering arm and its rod become collinear");
}

double SteeringLinkage::MaxInnerAngle() const {
  double lo = 0.0, hi = kPi / 2.0 - 1e-12;
  if (TryInner(*this, hi, true)) return hi;
  while (hi - lo > 1e-9) {
    const double mid = 0.5 * (lo + hi);
    (TryInner(*this, mid, true) ? lo : hi) = mid;
  }
  return lo;
}

LinkageForces SteeringLinkage::Forces(const LinkageState& s, double moment_left, double moment_right) {
  LinkageForces f;
  f.input_force = -(moment_left * s.rate_left + moment_right * s.rate_right);
  f.rod_force_left =
      s.kind == LinkageKind::kFourBar ? std::abs(f.input_force) : std::abs(moment_left) / s.lever_left;
  f.rod_force_right = std::abs(moment_right) / s.lever_right;
  return f;
}

}  // namespace chassis::steering
