#include "chassis/suspension/kinematic_solver.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "twist_beam_rows.hpp"

namespace chassis::suspension {
namespace {

using Mat3 = Eigen::Matrix3d;
using V3 = Eigen::Vector3d;
constexpr int kMax = 7;
using MatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax>;
using VecX = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1>;

// Length scale that makes the rotation columns comparable with the translation columns when conditioning and
// the singular vectors are judged (a typical member length).
constexpr double kLengthScale = 0.3;
constexpr double kTolerance = 1e-10;  // m: the closure equations are lengths
constexpr int kMaxIterations = 25;

V3 E(Vec3 v) { return {v.x, v.y, v.z}; }
Vec3 U(const V3& v) { return {v.x(), v.y(), v.z()}; }

Mat3 Rot(const Pose& p) {
  Mat3 r;
  r << p.rotation[0], p.rotation[1], p.rotation[2], p.rotation[3], p.rotation[4], p.rotation[5],
      p.rotation[6], p.rotation[7], p.rotation[8];
  return r;
}

void SetRot(Pose& p, const Mat3& r) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.rotation[3 * i + j] = r(i, j);
}

// Rodrigues' formula: the rotation by |w| about w.
Mat3 Exp(const V3& w) {
  const double t = w.norm();
  Mat3 k;
  k << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  if (t < 1e-9) return Mat3::Identity() + k + 0.5 * k * k;
  return Mat3::Identity() + (std::sin(t) / t) * k + ((1.0 - std::cos(t)) / (t * t)) * k * k;
}

// Two unit vectors perpendicular to d and to each other.
void Basis(const V3& d, V3& e1, V3& e2) {
  const V3 trial = std::abs(d.x()) < 0.9 ? V3::UnitX() : V3::UnitY();
  e1 = d.cross(trial).normalized();
  e2 = d.cross(e1).normalized();
}

// Everything the equations need at one pose, computed once.
struct State {
  V3 p;
  Mat3 r;
  double theta;
};

State At(const Pose& pose) { return {E(pose.position), Rot(pose), pose.crank_angle}; }

// Fills the residual (and the Jacobian when j != nullptr) of every equation. Mat is a fixed-size matrix in
// the hot path (6 x 6, or 7 x 7 with a crank) and MatX elsewhere.
template <typename Mat>
void Evaluate(const LinkageModel& m, int n, const State& s, const KinematicInputs& in, double* res, Mat* j) {
  const V3 o = E(m.origin);
  int row = 0;
  auto body = [&](Vec3 design) { return V3(s.p + s.r * (E(design) - o)); };
  for (const Constraint& c : m.constraints) {
    V3 a = E(c.chassis_point);
    if (c.steered) a.y() += in.rack;
    switch (c.kind) {
      case ConstraintKind::kDistance: {
        const V3 b = body(c.body_point);
        const V3 d = b - a;
        res[row] = (d.squaredNorm() - c.length * c.length) / (2.0 * c.length);
        if (j) {
          j->template block<1, 3>(row, 0) = d.transpose() / c.length;
          j->template block<1, 3>(row, 3) = (b - s.p).cross(d).transpose() / c.length;
          if (n == 7) (*j)(row, 6) = 0.0;
        }
        ++row;
        break;
      }
      case ConstraintKind::kLineThroughPoint: {
        const V3 b = body(c.body_point);
        V3 e1, e2;
        Basis(E(c.direction), e1, e2);
        for (const V3& e0 : {e1, e2}) {
          const V3 e = s.r * e0;
          res[row] = (a - b).dot(e);
          if (j) {
            j->template block<1, 3>(row, 0) = -e.transpose();
            j->template block<1, 3>(row, 3) = e.cross(a - s.p).transpose();
            if (n == 7) (*j)(row, 6) = 0.0;
          }
          ++row;
        }
        break;
      }
      case ConstraintKind::kPointOnLine: {
        const V3 b = body(c.body_point);
        V3 e1, e2;
        Basis(E(c.direction), e1, e2);
        for (const V3& e : {e1, e2}) {
          res[row] = (b - a).dot(e);
          if (j) {
            j->template block<1, 3>(row, 0) = e.transpose();
            j->template block<1, 3>(row, 3) = (b - s.p).cross(e).transpose();
            if (n == 7) (*j)(row, 6) = 0.0;
          }
          ++row;
        }
        break;
      }
      case ConstraintKind::kCoincident: {
        const V3 b = body(c.body_point);
        const V3 rb = b - s.p;
        for (int k = 0; k < 3; ++k) res[row + k] = b(k) - a(k);
        if (j) {
          j->template block<3, 3>(row, 0) = Mat3::Identity();
          Mat3 skew;
          skew << 0, rb.z(), -rb.y(), -rb.z(), 0, rb.x(), rb.y(), -rb.x(), 0;
          j->template block<3, 3>(row, 3) = skew;
          if (n == 7) j->template block<3, 1>(row, 6).setZero();
        }
        row += 3;
        break;
      }
      case ConstraintKind::kCrankDistance: {
        const V3 pivot = body(c.body_point);
        const V3 axis0 = E(c.direction);
        const V3 arm = s.r * (Eigen::AngleAxisd(s.theta, axis0).toRotationMatrix() * E(c.crank_arm));
        const V3 end = pivot + arm;
        const V3 d = end - a;
        res[row] = (d.squaredNorm() - c.length * c.length) / (2.0 * c.length);
        if (j) {
          j->template block<1, 3>(row, 0) = d.transpose() / c.length;
          j->template block<1, 3>(row, 3) = (end - s.p).cross(d).transpose() / c.length;
          (*j)(row, 6) = (s.r * axis0).cross(arm).dot(d) / c.length;
        }
        ++row;
        break;
      }
      case ConstraintKind::kHeaveArc:
        twist_beam_rows::HeaveArcRows(body(c.body_point), E(c.body_point), a, s.p, s.theta, row, n, res, j);
        row += 2;
        break;
    }
  }
  // Travel inputs: the height of the wheel centre(s).
  auto travel_row = [&](Vec3 design, double travel) {
    const V3 w = body(design);
    res[row] = w.z() - (design.z + travel);
    if (j) {
      j->template block<1, 3>(row, 0) = V3::UnitZ().transpose();
      j->template block<1, 3>(row, 3) = (w - s.p).cross(V3::UnitZ()).transpose();
      if (n == 7) (*j)(row, 6) = 0.0;
    }
    ++row;
  };
  travel_row(m.wheel_centre, in.travel);
  if (m.solid_axle) travel_row(m.right_wheel_centre, in.travel_right);
  if (m.twist_beam)
    twist_beam_rows::RightTravelRow(s.r, s.theta, E(m.twist_beam->pivot), E(m.wheel_centre), in.travel_right,
                                    row, res, j);
}

void Apply(Pose& pose, const VecX& dq, int n) {
  pose.position = pose.position + U(dq.head<3>());
  SetRot(pose, Exp(dq.segment<3>(3)) * Rot(pose));
  if (n == 7) pose.crank_angle += dq(6);
}

std::string Mm(double m) {
  const std::string s = text::FormatNumber(m * 1000.0, 4);
  return (m > 0 ? "+" : "") + s + " mm";
}

std::string Describe(const KinematicInputs& in, bool axle) {
  std::string s = "wheel travel " + Mm(in.travel);
  if (axle) s = "left wheel travel " + Mm(in.travel) + ", right " + Mm(in.travel_right);
  if (in.rack != 0.0) s += ", rack travel " + Mm(in.rack);
  return s;
}

}  // namespace

KinematicSolver::KinematicSolver(LinkageModel model) : model_(std::move(model)) {
  size_ = model_.crank || model_.twist_beam ? 7 : 6;
  // Hostile input (NaN or infinite coordinates) must not reach the factorisations.
  bool finite = IsFinite(model_.origin) && IsFinite(model_.wheel_centre) && IsFinite(model_.wheel_axis) &&
                std::isfinite(model_.loaded_radius);
  for (const auto& c : model_.constraints)
    finite = finite && IsFinite(c.body_point) && IsFinite(c.chassis_point) && IsFinite(c.direction) &&
             IsFinite(c.crank_arm) && std::isfinite(c.length);
  if (!finite) throw InputError(model_.label + ": a hardpoint is not a finite number");
  int equations = TravelInputCount(model_);
  for (const auto& c : model_.constraints) equations += EquationCount(c.kind);
  if (equations != size_)
    throw SolverError(model_.label + ": the linkage has " + std::to_string(equations) + " equations for " +
                      std::to_string(size_) + " coordinates (internal model error)");
  for (const auto& c : model_.constraints)
    if ((c.kind == ConstraintKind::kDistance || c.kind == ConstraintKind::kCrankDistance) &&
        !(c.length > 1e-4))
      throw SolverError(model_.label + ": the " + c.members + " has zero length; check its hardpoints");
  for (const auto& c : model_.constraints)
    if (c.kind == ConstraintKind::kHeaveArc &&
        !(std::hypot(c.body_point.x - c.chassis_point.x, c.body_point.z - c.chassis_point.z) > 1e-3))
      throw SolverError(model_.label + ": the " + c.members +
                        " lies on the bush line in side view; it must be behind or ahead of it");
  // One degree of freedom per input at design: the Jacobian must be regular there.
  MatX j(size_, size_);
  Jacobian(DesignPose(), {}, j.data());
  MatX scaled = j;
  scaled.block(0, 3, size_, 3) /= kLengthScale;
  Eigen::JacobiSVD<MatX> svd(scaled);
  const auto& sv = svd.singularValues();
  if (!(sv(size_ - 1) > 1e-8 * sv(0)))
    throw SolverError(
        model_.label +
        ": the linkage is locked or free to move at the design position (wheel travel "
        "0 mm): the constraints of the " +
        LockingMembers(DesignPose(), {}) +
        " are dependent (two members in line, or parallel where they should cross); check those "
        "hardpoints");
}

Pose KinematicSolver::DesignPose() const {
  Pose p;
  p.position = model_.origin;
  return p;
}

Vec3 KinematicSolver::Point(const Pose& pose, Vec3 design_point) const {
  return U(E(pose.position) + Rot(pose) * (E(design_point) - E(model_.origin)));
}

Vec3 KinematicSolver::Direction(const Pose& pose, Vec3 design_direction) const {
  return U(Rot(pose) * E(design_direction));
}

Vec3 KinematicSolver::ChassisPoint(const Constraint& c, double rack) const {
  Vec3 a = c.chassis_point;
  if (c.steered) a.y += rack;
  return a;
}

void KinematicSolver::Residual(const Pose& pose, const KinematicInputs& in, double* residual) const {
  Evaluate<MatX>(model_, size_, At(pose), in, residual, nullptr);
}

void KinematicSolver::Jacobian(const Pose& pose, const KinematicInputs& in, double* jacobian) const {
  MatX j(size_, size_);
  double r[kMax];
  Evaluate(model_, size_, At(pose), in, r, &j);
  for (int a = 0; a < size_; ++a)
    for (int b = 0; b < size_; ++b) jacobian[a * size_ + b] = j(a, b);
}

Pose KinematicSolver::Perturb(const Pose& pose, const double* delta) const {
  Pose out = pose;
  VecX dq(size_);
  for (int i = 0; i < size_; ++i) dq(i) = delta[i];
  Apply(out, dq, size_);
  return out;
}

namespace {

// Newton's method with the Jacobian refreshed only when needed (Shamanskii's modification): a step that cut
// the largest residual by at least 100 times keeps the factorised Jacobian for the next step. From a warm
// start the first full step usually leaves so small an error that one more step with the same Jacobian closes
// the linkage.
template <int N>
bool NewtonSolve(const LinkageModel& model, const KinematicInputs& in, Pose& pose, SolveStats* stats) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  Mat j;
  Vec r;
  Eigen::PartialPivLU<Mat> lu;
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it <= kMaxIterations; ++it) {
    Evaluate<Mat>(model, N, At(pose), in, r.data(), nullptr);
    const double worst = r.cwiseAbs().maxCoeff();
    if (stats) *stats = {it, worst};
    if (!std::isfinite(worst)) return false;
    if (worst < kTolerance) return true;
    if (it == kMaxIterations) return false;
    if (it == 0 || !(worst < 0.01 * previous)) {
      Evaluate<Mat>(model, N, At(pose), in, r.data(), &j);
      lu.compute(j);
      // A vanishing pivot means a singular Jacobian: a locked position or the edge of the workspace.
      const auto& f = lu.matrixLU();
      double lo = std::abs(f(0, 0)), hi = lo;
      for (int k = 1; k < N; ++k) {
        lo = std::min(lo, std::abs(f(k, k)));
        hi = std::max(hi, std::abs(f(k, k)));
      }
      if (!(lo > 1e-12 * hi)) return false;
    }
    previous = worst;
    Vec dq = -lu.solve(r);
    // Damping: a full step of more than 50 mm or 0.3 rad leaves the neighbourhood Newton is good for.
    const double scale =
        std::max({1.0, dq.template head<3>().norm() / 0.05, dq.template segment<3>(3).norm() / 0.3});
    if (scale > 1.0) dq /= scale;
    pose.position = pose.position + U(dq.template head<3>());
    SetRot(pose, Exp(dq.template segment<3>(3)) * Rot(pose));
    if constexpr (N == 7) pose.crank_angle += dq(6);
  }
  return false;
}

}  // namespace

bool KinematicSolver::Solve(const KinematicInputs& in, Pose& pose, SolveStats* stats) const {
  return size_ == 7 ? NewtonSolve<7>(model_, in, pose, stats) : NewtonSolve<6>(model_, in, pose, stats);
}

Pose KinematicSolver::SolveFrom(const KinematicInputs& from, const Pose& start,
                                const KinematicInputs& in) const {
  const double dt = in.travel - from.travel, dr = in.travel_right - from.travel_right,
               dk = in.rack - from.rack;
  const double nominal =
      1.0 /
      std::max(1.0, std::ceil(std::max({std::abs(dt) / 0.005, std::abs(dr) / 0.005, std::abs(dk) / 0.002})));
  auto inputs = [&](double lambda) {
    return KinematicInputs{from.travel + lambda * dt, from.travel_right + lambda * dr,
                           from.rack + lambda * dk};
  };
  Pose pose = start;
  double lambda = 0.0, step = nominal;
  while (lambda < 1.0) {
    const double next = std::min(1.0, lambda + step);
    Pose trial = pose;
    if (Solve(inputs(next), trial)) {
      pose = trial;
      lambda = next;
      step = std::min(nominal, 2.0 * step);
      continue;
    }
    step *= 0.5;
    const double span = std::max({std::abs(dt), std::abs(dr), std::abs(dk)});
    if (step * span < 1e-5) {
      throw SolverError(
          model_.label + ": cannot reach " + Describe(in, TravelInputCount(model_) == 2) +
          ": the linkage stops at " + Describe(inputs(lambda), TravelInputCount(model_) == 2) +
          ", where the " + LockingMembers(pose, inputs(lambda)) +
          " lock (a member straightens or a joint runs out of reach); reduce the travel or check "
          "those hardpoints");
    }
  }
  return pose;
}

Twist KinematicSolver::Rate(const Pose& pose, const KinematicInputs& in, RateInput which) const {
  const int n = size_;
  MatX j(n, n);
  VecX r(n), rhs = VecX::Zero(n);
  Evaluate(model_, n, At(pose), in, r.data(), &j);
  const bool two = TravelInputCount(model_) == 2;
  const int travel_row = n - TravelInputCount(model_);
  switch (which) {
    case RateInput::kTravel:
      rhs(travel_row) = 1.0;
      break;
    case RateInput::kTravelRight:
      if (two) rhs(travel_row + 1) = 1.0;
      break;
    case RateInput::kHeave:
      rhs(travel_row) = 1.0;
      if (two) rhs(travel_row + 1) = 1.0;
      break;
    case RateInput::kRoll:
      rhs(travel_row) = 1.0;
      if (two) rhs(travel_row + 1) = -1.0;
      break;
    case RateInput::kRack: {
      // -dPhi/drack: a steered link's residual (|d|^2 - l^2)/2l changes by -d_y/l per unit rack.
      int row = 0;
      const V3 o = E(model_.origin);
      const State s = At(pose);
      for (const Constraint& c : model_.constraints) {
        if (c.steered && c.kind == ConstraintKind::kDistance) {
          const V3 b = s.p + s.r * (E(c.body_point) - o);
          rhs(row) = (b.y() - (c.chassis_point.y + in.rack)) / c.length;
        }
        row += EquationCount(c.kind);
      }
      break;
    }
  }
  const Eigen::FullPivLU<MatX> lu(j);
  if (!lu.isInvertible())
    throw SolverError(model_.label + ": the linkage locks at " + Describe(in, TravelInputCount(model_) == 2) +
                      " (the " + LockingMembers(pose, in) + "): no velocity analysis is possible there");
  const VecX q = lu.solve(rhs);
  Twist t;
  t.velocity = U(q.head<3>());
  t.angular_velocity = U(q.segment<3>(3));
  if (n == 7) t.crank_rate = q(6);
  return t;
}

std::string KinematicSolver::LockingMembers(const Pose& pose, const KinematicInputs& in) const {
  MatX j(size_, size_);
  double r[kMax];
  Evaluate(model_, size_, At(pose), in, r, &j);
  j.block(0, 3, size_, 3) /= kLengthScale;
  Eigen::JacobiSVD<MatX> svd(j, Eigen::ComputeFullU);
  const auto u = svd.matrixU().col(size_ - 1);
  // The equations that carry most of the dependency, strongest first; an input is not a member.
  std::vector<std::pair<double, std::string>> weights;
  int row = 0;
  for (const auto& c : model_.constraints) {
    double w = 0.0;
    for (int k = 0; k < EquationCount(c.kind); ++k) w = std::max(w, std::abs(u(row + k)));
    row += EquationCount(c.kind);
    bool merged = false;
    for (auto& [weight, name] : weights)
      if (name == c.members) {
        weight = std::max(weight, w);
        merged = true;
      }
    if (!merged) weights.emplace_back(w, c.members);
  }
  std::stable_sort(weights.begin(), weights.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::string> names;
  for (const auto& [weight, name] : weights)
    if (weight > 0.5 * weights.front().first && names.size() < 3) names.push_back(name);
  if (names.empty()) return "linkage";
  if (names.size() == 1) return names.front();
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : (i + 1 == names.size() ? " and " : ", ")) + names[i];
  return out;
}

}  // namespace chassis::suspension
