#include "chassis/nvh/torsional_chain.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::nvh {
namespace {
using units::Dimension;

// Holzer's residual torque beyond the free end at w (rad/s), for theta_1 = 1.
double Residual(const TorsionalChain& c, double w) {
  double theta = 1.0, torque = 0.0;
  const std::size_t n = c.inertias.size();
  for (std::size_t i = 0; i < n; ++i) {
    torque += c.inertias[i] * w * w * theta;
    if (i + 1 < n) theta -= torque / c.stiffnesses[i];
  }
  return torque;
}
}  // namespace

void CheckTorsionalChain(const TorsionalChain& c) {
  const std::size_t n = c.inertias.size();
  if (n < 2 || n > 500) throw InputError("the chain has " + std::to_string(n) + " inertias; give 2 to 500");
  if (c.stiffnesses.size() != n - 1)
    throw InputError("the chain has " + std::to_string(n) + " inertias and " + std::to_string(c.stiffnesses.size()) +
                     " shaft stiffnesses; give one stiffness fewer than inertias");
  ParameterChecker k;
  for (std::size_t i = 0; i < n; ++i)
    k.InRange("inertias[" + std::to_string(i) + "]", c.inertias[i], Range::Positive(1e4), Dimension::kMomentOfInertia,
              "kg m^2");
  for (std::size_t i = 0; i + 1 < n; ++i)
    k.InRange("stiffnesses[" + std::to_string(i) + "]", c.stiffnesses[i], Range::Positive(1e10),
              Dimension::kAngularStiffness, "N m/rad");
  k.ThrowIfAny();
}

std::vector<TorsionalMode> TorsionalModes(const TorsionalChain& c) {
  CheckTorsionalChain(c);
  const int n = static_cast<int>(c.inertias.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n), m = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) m(i, i) = c.inertias[i];
  for (int i = 0; i + 1 < n; ++i) {
    const double s = c.stiffnesses[i];
    k(i, i) += s, k(i + 1, i + 1) += s, k(i, i + 1) -= s, k(i + 1, i) -= s;
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(k, m);
  if (es.info() != Eigen::Success) throw InputError("the torsional eigenproblem did not converge");
  std::vector<TorsionalMode> modes(n);
  for (int j = 0; j < n; ++j) {
    const double lambda = std::max(0.0, es.eigenvalues()[j]);  // the rigid mode's -1e-10 is rounding
    modes[j].frequency = j == 0 ? 0.0 : std::sqrt(lambda) / (2.0 * kPi);
    Eigen::VectorXd v = es.eigenvectors().col(j);
    Eigen::Index at = 0;
    v.cwiseAbs().maxCoeff(&at);
    v /= v(at);
    modes[j].shape.assign(v.data(), v.data() + n);
    for (int i = 0; i + 1 < n; ++i)
      if (v(i) * v(i + 1) < 0.0) ++modes[j].nodes;
  }
  return modes;
}

std::vector<HolzerRow> HolzerTable(const TorsionalChain& c, double f) {
  CheckTorsionalChain(c);
  ParameterChecker k;
  k.InRange("frequency", f, Range::NonNegative(1e5), Dimension::kFrequency, "Hz");
  k.ThrowIfAny();
  const double w = 2.0 * kPi * f;
  std::vector<HolzerRow> rows;
  double theta = 1.0, torque = 0.0;
  for (std::size_t i = 0; i < c.inertias.size(); ++i) {
    HolzerRow r;
    r.inertia = c.inertias[i];
    r.twist = theta;
    r.inertia_torque = c.inertias[i] * w * w * theta;
    torque += r.inertia_torque;
    r.shaft_torque = torque;
    rows.push_back(r);
    if (i + 1 < c.inertias.size()) theta -= torque / c.stiffnesses[i];
  }
  return rows;
}

std::vector<double> HolzerFrequencies(const TorsionalChain& c, double f_max, int steps) {
  CheckTorsionalChain(c);
  ParameterChecker k;
  k.InRange("max_frequency", f_max, Range::Positive(1e5), Dimension::kFrequency, "Hz");
  k.Require(steps >= 100 && steps <= 1000000, "steps",
            "steps = " + std::to_string(steps) + " is outside the allowed range [100, 1000000]");
  k.ThrowIfAny();
  std::vector<double> roots{0.0};
  const double w_max = 2.0 * kPi * f_max, dw = w_max / steps;
  // The residual is J_total w^2 near 0 (the rigid mode): start the scan one step away from it.
  double w0 = dw, r0 = Residual(c, w0);
  for (int s = 2; s <= steps; ++s) {
    const double w1 = dw * s, r1 = Residual(c, w1);
    if (r0 == 0.0) {
      roots.push_back(w0 / (2.0 * kPi));
    } else if (r0 * r1 < 0.0) {
      double lo = w0, hi = w1, rlo = r0;
      for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
        const double mid = 0.5 * (lo + hi), rm = Residual(c, mid);
        if (rm * rlo <= 0.0) {
          hi = mid;
        } else {
          lo = mid, rlo = rm;
        }
      }
      roots.push_back(0.5 * (lo + hi) / (2.0 * kPi));
    }
    w0 = w1, r0 = r1;
  }
  return roots;
}

double CriticalSpeed(double f, double q) {
  ParameterChecker k;
  k.InRange("frequency", f, Range::Positive(1e5), Dimension::kFrequency, "Hz");
  k.InRange("order", q, Range::Positive(48.0), Dimension::kDimensionless, "");
  k.ThrowIfAny();
  return 2.0 * kPi * f / q;
}

}  // namespace chassis::nvh
