#include "chassis/nvh/powertrain_mounts.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::nvh {
namespace {
using units::Dimension;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Mat3 Skew(const Eigen::Vector3d& r) {
  Mat3 s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

Mat3 Rotation(const std::array<double, 3>& a) {
  return (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Mat3 Inertia(const PowertrainOnMounts& p) { return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(p.inertia.data()); }

// T_i = [I, -[r]x]: the mount's displacement from the CG's six coordinates.
Eigen::Matrix<double, 3, 6> Transfer(const PowertrainOnMounts& p, const EngineMount& m) {
  const Eigen::Vector3d r(m.position[0] - p.cg[0], m.position[1] - p.cg[1], m.position[2] - p.cg[2]);
  Eigen::Matrix<double, 3, 6> t;
  t << Mat3::Identity(), -Skew(r);
  return t;
}

Mat3 MountStiffness(const EngineMount& m) {
  const Mat3 r = Rotation(m.orientation);
  return r * Eigen::Vector3d(m.stiffness[0], m.stiffness[1], m.stiffness[2]).asDiagonal() * r.transpose();
}

Mat6 Stiffness(const PowertrainOnMounts& p) {
  Mat6 k = Mat6::Zero();
  for (const auto& m : p.mounts) {
    const auto t = Transfer(p, m);
    k += t.transpose() * MountStiffness(m) * t;
  }
  return k;
}

Mat6 Mass(const PowertrainOnMounts& p) {
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = p.mass * Mat3::Identity();
  m.bottomRightCorner<3, 3>() = Inertia(p);
  return m;
}

Vec6 TorqueLoad(const PowertrainOnMounts& p, double torque) {
  const Eigen::Vector3d e = Eigen::Vector3d(p.crank_axis[0], p.crank_axis[1], p.crank_axis[2]).normalized();
  Vec6 f = Vec6::Zero();
  f.tail<3>() = torque * e;
  return f;
}

MountLoad Loads(const PowertrainOnMounts& p, const Vec6& q) {
  MountLoad out;
  for (int i = 0; i < 6; ++i) out.displacement[i] = q(i);
  for (const auto& m : p.mounts) {
    // The mount's spring force on the body opposes its deflection.
    const Eigen::Vector3d f = -MountStiffness(m) * (Transfer(p, m) * q);
    out.forces.push_back({f.x(), f.y(), f.z()});
  }
  return out;
}
}  // namespace

void CheckPowertrain(const PowertrainOnMounts& p) {
  ParameterChecker c;
  c.InRange("mass", p.mass, Range::Positive(1e4), Dimension::kMass, "kg");
  for (int i = 0; i < 3; ++i)
    c.InRange("cg[" + std::to_string(i) + "]", p.cg[i], Range::Closed(-10.0, 10.0), Dimension::kLength, "m");
  for (int i = 0; i < 9; ++i)
    c.InRange("inertia[" + std::to_string(i) + "]", p.inertia[i], Range::Closed(-1e4, 1e4),
              Dimension::kMomentOfInertia, "kg m^2");
  const std::size_t n = p.mounts.size();
  c.Require(n >= 3 && n <= 12, "mounts", "the powertrain has " + std::to_string(n) + " mounts; give 3 to 12");
  for (std::size_t i = 0; i < n && n <= 12; ++i) {
    const std::string k = "mounts[" + std::to_string(i) + "].";
    for (int a = 0; a < 3; ++a) {
      c.InRange(k + "position", p.mounts[i].position[a], Range::Closed(-10.0, 10.0), Dimension::kLength, "m");
      c.InRange(k + "orientation", p.mounts[i].orientation[a], Range::Closed(-kPi, kPi), Dimension::kAngle, "deg");
      c.InRange(k + "stiffness", p.mounts[i].stiffness[a], Range::Positive(1e9), Dimension::kStiffness, "N/mm");
    }
  }
  c.ThrowIfAny();
  const Mat3 i = Inertia(p);
  if ((i - i.transpose()).norm() > 1e-12 * i.norm() || Eigen::LLT<Mat3>(i).info() != Eigen::Success)
    throw InputError("inertia: the tensor must be symmetric positive definite (Ixx, Iyy, Izz > 0 and the products "
                     "of inertia small enough)");
  const Eigen::Vector3d e(p.crank_axis[0], p.crank_axis[1], p.crank_axis[2]);
  if (!(e.norm() > 1e-9) || !e.allFinite()) throw InputError("crank_axis: give a non-zero direction");
}

MountAnalysis AnalyseMounts(const PowertrainOnMounts& p) {
  CheckPowertrain(p);
  const Mat6 k = Stiffness(p), m = Mass(p);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> es(k, m);
  if (es.info() != Eigen::Success) throw InputError("the mount eigenproblem did not converge");
  if (!(es.eigenvalues()(0) > 1e-9 * es.eigenvalues()(5)))
    throw InputError("the mounts do not restrain all six rigid-body motions (a zero-frequency mode)");
  MountAnalysis out;
  Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(out.stiffness.data()) = k;
  for (int j = 0; j < 6; ++j) {
    MountMode mode;
    mode.frequency = std::sqrt(es.eigenvalues()(j)) / (2.0 * kPi);
    Vec6 v = es.eigenvectors().col(j);
    Eigen::Index at = 0;
    v.cwiseAbs().maxCoeff(&at);
    v /= v(at);
    const Vec6 mv = m * v;
    const double total = v.dot(mv);
    double best = -1.0;
    for (int i = 0; i < 6; ++i) {
      mode.shape[i] = v(i);
      mode.energy_fraction[i] = v(i) * mv(i) / total;
      if (mode.energy_fraction[i] > best) best = mode.energy_fraction[i], mode.dominant = i;
    }
    out.modes.push_back(mode);
  }
  const Eigen::Vector3d e = Eigen::Vector3d(p.crank_axis[0], p.crank_axis[1], p.crank_axis[2]).normalized();
  const Eigen::Vector3d tra = Inertia(p).llt().solve(e).normalized();
  out.torque_roll_axis = {tra.x(), tra.y(), tra.z()};
  out.torque_roll_axis_angle = std::acos(std::min(1.0, std::abs(tra.dot(e))));
  return out;
}

MountLoad StaticTorqueResponse(const PowertrainOnMounts& p, double torque) {
  AnalyseMounts(p);  // checks, and that K is positive definite
  ParameterChecker c;
  c.InRange("torque", torque, Range::Closed(-1e5, 1e5), Dimension::kTorque, "N m");
  c.ThrowIfAny();
  return Loads(p, Stiffness(p).ldlt().solve(TorqueLoad(p, torque)));
}

MountLoad HarmonicTorqueResponse(const PowertrainOnMounts& p, double torque, double f) {
  const MountAnalysis a = AnalyseMounts(p);
  ParameterChecker c;
  c.InRange("torque", torque, Range::Closed(-1e5, 1e5), Dimension::kTorque, "N m");
  c.InRange("frequency", f, Range::NonNegative(1e4), Dimension::kFrequency, "Hz");
  c.ThrowIfAny();
  for (const auto& m : a.modes)
    if (std::abs(m.frequency - f) < 1e-9 * m.frequency)
      throw InputError("frequency = " + FormatQuantity(f, Dimension::kFrequency, "Hz") +
                       " is a natural frequency of the undamped mounts: the response is unbounded");
  const double w = 2.0 * kPi * f;
  const Mat6 d = Stiffness(p) - w * w * Mass(p);
  MountLoad out = Loads(p, d.fullPivLu().solve(TorqueLoad(p, torque)));
  for (auto& fi : out.forces)
    for (double& x : fi) x = std::abs(x);
  for (double& x : out.displacement) x = std::abs(x);
  return out;
}

}  // namespace chassis::nvh
