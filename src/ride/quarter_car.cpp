#include "chassis/ride/quarter_car.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"
#include "chassis/core/text.hpp"

namespace chassis::ride {

void CheckQuarterCar(const QuarterCarParameters& p) {
  using units::Dimension;
  ParameterChecker c;
  c.InRange("sprung_mass", p.sprung_mass, Range::Positive(5000.0), Dimension::kMass, "kg");
  c.InRange("unsprung_mass", p.unsprung_mass, Range::Positive(1000.0), Dimension::kMass, "kg");
  c.InRange("spring_stiffness", p.spring_stiffness, Range::Positive(1e7), Dimension::kStiffness, "N/m");
  c.InRange("tyre_stiffness", p.tyre_stiffness, Range::Positive(1e8), Dimension::kStiffness, "N/m");
  c.InRange("damping", p.damping, Range::NonNegative(1e6), Dimension::kDamping, "N s/m");
  c.InRange("tyre_damping", p.tyre_damping, Range::NonNegative(1e5), Dimension::kDamping, "N s/m");
  c.ThrowIfAny();
}

QuarterCarModes UndampedModes(const QuarterCarParameters& p, Explanation* explain) {
  CheckQuarterCar(p);
  const double ms = p.sprung_mass, mu = p.unsprung_mass, ks = p.spring_stiffness, kt = p.tyre_stiffness;
  // a w^4 - b w^2 + c = 0; the roots by the cancellation-free form: w1^2 = 2c / (b + sqrt(D)), w2^2 = (b + sqrt(D)) / 2a.
  const double a = ms * mu, b = ms * (ks + kt) + mu * ks, c = ks * kt;
  // b^2 - 4ac = (M_s (K_s + K_t) - M_u K_s)^2 + 4 M_s M_u K_s^2 > 0: two distinct real roots, always.
  const double root = std::sqrt(b * b - 4.0 * a * c);
  const double w2_body = 2.0 * c / (b + root), w2_hop = (b + root) / (2.0 * a);
  auto mode = [&](double w2) {
    UndampedMode m;
    m.angular_frequency = std::sqrt(w2);
    m.frequency = m.angular_frequency / (2.0 * kPi);
    m.amplitude_ratio = (ks - ms * w2) / ks;
    const double big = std::max(1.0, std::abs(m.amplitude_ratio));
    m.shape = {1.0 / big, m.amplitude_ratio / big};
    return m;
  };
  QuarterCarModes r;
  r.body = mode(w2_body);
  r.wheel_hop = mode(w2_hop);
  r.uncoupled_body = std::sqrt(ks * kt / (ks + kt) / ms) / (2.0 * kPi);
  r.uncoupled_wheel_hop = std::sqrt((ks + kt) / mu) / (2.0 * kPi);
  if (explain) {
    explain->Section("Quarter car: undamped natural frequencies (book section 3.13.1)");
    explain->Add({"Frequency determinant", "book Eqs. 3.82-3.84",
                  "M_s M_u w^4 - [M_s (K_s + K_t) + M_u K_s] w^2 + K_s K_t = 0",
                  {{"M_s", ms, "kg"}, {"M_u", mu, "kg"}, {"K_s", ks * 1e-3, "kN/m"}, {"K_t", kt * 1e-3, "kN/m"}},
                  {"sqrt(b^2 - 4ac) / 2a", root / (2.0 * a), "(rad/s)^2"},
                  "a = M_s M_u, b = M_s (K_s + K_t) + M_u K_s, c = K_s K_t"});
    explain->Add({"Body (bounce) mode", "book Eqs. 3.82-3.84", "w1^2 = [b - sqrt(b^2 - 4ac)] / 2a, Z_u/Z_s = (K_s - M_s w^2) / K_s",
                  {{"w1", r.body.angular_frequency, "rad/s"}, {"Z_u/Z_s", r.body.amplitude_ratio, ""}},
                  {"f1", r.body.frequency, "Hz"}, "ride rate K_s K_t / (K_s + K_t) alone would give " +
                  text::FormatNumber(r.uncoupled_body, 4) + " Hz"});
    explain->Add({"Wheel-hop mode", "book Eqs. 3.82-3.84", "w2^2 = [b + sqrt(b^2 - 4ac)] / 2a",
                  {{"w2", r.wheel_hop.angular_frequency, "rad/s"}, {"Z_u/Z_s", r.wheel_hop.amplitude_ratio, ""}},
                  {"f2", r.wheel_hop.frequency, "Hz"}, "the body nearly still: sqrt((K_s + K_t) / M_u) / 2 pi = " +
                  text::FormatNumber(r.uncoupled_wheel_hop, 4) + " Hz"});
  }
  return r;
}

std::vector<DampedMode> DampedModes(const QuarterCarParameters& p, Explanation* explain) {
  CheckQuarterCar(p);
  const double ms = p.sprung_mass, mu = p.unsprung_mass, ks = p.spring_stiffness, kt = p.tyre_stiffness;
  const double cs = p.damping, ct = p.tyre_damping;
  // State x = [z_s, z_u, z_s', z_u']: x' = A x with A = [0 I; -M^-1 K  -M^-1 C].
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 2) = A(1, 3) = 1.0;
  A(2, 0) = -ks / ms, A(2, 1) = ks / ms, A(2, 2) = -cs / ms, A(2, 3) = cs / ms;
  A(3, 0) = ks / mu, A(3, 1) = -(ks + kt) / mu, A(3, 2) = cs / mu, A(3, 3) = -(cs + ct) / mu;
  Eigen::EigenSolver<Eigen::Matrix4d> solver(A);
  if (solver.info() != Eigen::Success) throw SolverError("quarter car: the eigenvalue solver did not converge");
  std::vector<DampedMode> modes;
  const double scale = std::sqrt(kt / mu);  // to judge "real" relative to the problem's frequencies
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> lambda = solver.eigenvalues()(i);
    if (lambda.imag() < -1e-12 * scale) continue;  // keep one of each conjugate pair
    DampedMode m;
    m.eigenvalue = lambda;
    m.oscillatory = lambda.imag() > 1e-12 * scale;
    if (!m.oscillatory) m.eigenvalue = lambda.real();
    m.natural_frequency = std::abs(lambda) / (2.0 * kPi);
    m.damped_frequency = m.oscillatory ? lambda.imag() / (2.0 * kPi) : 0.0;
    m.damping_ratio = std::abs(lambda) > 0.0 ? -lambda.real() / std::abs(lambda) : 1.0;
    std::complex<double> zs = solver.eigenvectors()(0, i), zu = solver.eigenvectors()(1, i);
    const std::complex<double> big = std::abs(zs) >= std::abs(zu) ? zs : zu;
    m.shape = {zs / big, zu / big};
    modes.push_back(m);
  }
  std::sort(modes.begin(), modes.end(),
            [](const DampedMode& x, const DampedMode& y) { return x.natural_frequency < y.natural_frequency; });
  if (explain) {
    explain->Section("Quarter car: damped modes");
    for (std::size_t i = 0; i < modes.size(); ++i) {
      const auto& m = modes[i];
      explain->Add({"Damped mode " + std::to_string(i + 1), "eigenvalues of the state matrix",
                    "lambda = -zeta w_n +- i w_d, f_n = |lambda| / 2 pi, zeta = -Re(lambda) / |lambda|",
                    {{"Re lambda", m.eigenvalue.real(), "1/s"}, {"Im lambda", m.eigenvalue.imag(), "rad/s"},
                     {"zeta", m.damping_ratio, ""}},
                    {"f_d", m.damped_frequency, "Hz"}, m.oscillatory ? "" : "over-damped: a real root"});
    }
  }
  return modes;
}

}  // namespace chassis::ride
