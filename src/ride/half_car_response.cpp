#include "chassis/ride/half_car_response.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::ride {
namespace {

struct Matrices {
  Eigen::Matrix4d M, K, C;
};

// q = [z, theta, z_uf, z_ur]; the springs and dampers act on d_f = [-1, -a, 1, 0] q and d_r = [-1, b, 0, 1] q.
Matrices Build(const HalfCarParameters& p) {
  Matrices m;
  m.M = Eigen::Vector4d(p.sprung_mass, p.pitch_inertia, p.front_unsprung_mass, p.rear_unsprung_mass).asDiagonal();
  const Eigen::Vector4d df(-1.0, -p.cg_to_front, 1.0, 0.0), dr(-1.0, p.cg_to_rear, 0.0, 1.0);
  m.K = p.front_spring * df * df.transpose() + p.rear_spring * dr * dr.transpose();
  m.K(2, 2) += p.front_tyre;
  m.K(3, 3) += p.rear_tyre;
  m.C = p.front_damping * df * df.transpose() + p.rear_damping * dr * dr.transpose();
  return m;
}

void CheckSpeed(double v) {
  if (!(v > 0.0) || v > 150.0)
    throw InputError("speed " + ShownText(v, units::Dimension::kSpeed, "km/h") +
                     ": the half car on a road needs a speed in (0, 540] km/h (it sets the wheelbase delay)");
}

}  // namespace

HalfCarFrf HalfCarResponse(const HalfCarParameters& p, double v, double f) {
  CheckHalfCar(p);
  CheckSpeed(v);
  if (!(f >= 0.0) || !std::isfinite(f)) throw InputError("frequency " + text::FormatNumber(f) + " Hz must be >= 0");
  const Matrices m = Build(p);
  using C = std::complex<double>;
  const double w = 2 * kPi * f, L = p.cg_to_front + p.cg_to_rear;
  const C delay = std::polar(1.0, -w * L / v);
  Eigen::Matrix4cd A = (-w * w) * m.M.cast<C>() + C(0.0, w) * m.C.cast<C>() + m.K.cast<C>();
  Eigen::Vector4cd rhs(0.0, 0.0, p.front_tyre, p.rear_tyre * delay);
  const Eigen::Vector4cd q = A.fullPivLu().solve(rhs);
  HalfCarFrf r;
  r.frequency = f;
  r.heave = q(0);
  r.pitch = q(1);
  r.front_travel = q(2) - q(0) - p.cg_to_front * q(1);
  r.rear_travel = q(3) - q(0) + p.cg_to_rear * q(1);
  r.front_tyre_load = p.front_tyre * (1.0 - q(2));
  r.rear_tyre_load = p.rear_tyre * (delay - q(3));
  r.heave_filter = std::abs(std::cos(kPi * f * L / v));
  r.pitch_filter = std::abs(std::sin(kPi * f * L / v));
  return r;
}

std::vector<HalfCarMode> HalfCarModes(const HalfCarParameters& p) {
  CheckHalfCar(p);
  const Matrices m = Build(p);
  Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
  const Eigen::Matrix4d mi = m.M.inverse();
  A.topRightCorner<4, 4>() = Eigen::Matrix4d::Identity();
  A.bottomLeftCorner<4, 4>() = -mi * m.K;
  A.bottomRightCorner<4, 4>() = -mi * m.C;
  Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> solver(A);
  if (solver.info() != Eigen::Success) throw SolverError("half car: the eigenvalue solver did not converge");
  std::vector<HalfCarMode> modes;
  const char* names[] = {"heave", "pitch", "front wheel hop", "rear wheel hop"};
  for (int i = 0; i < 8; ++i) {
    const std::complex<double> lambda = solver.eigenvalues()(i);
    if (lambda.imag() < 0.0) continue;
    HalfCarMode md;
    md.natural_frequency = std::abs(lambda) / (2 * kPi);
    md.damping_ratio = std::abs(lambda) > 0.0 ? -lambda.real() / std::abs(lambda) : 1.0;
    // Dominant coordinate by kinetic share M_jj |v_j|^2 of the eigenvector's displacement part.
    int best = 0;
    double share = -1.0;
    for (int j = 0; j < 4; ++j) {
      const double e = m.M(j, j) * std::norm(solver.eigenvectors()(j, i));
      if (e > share) {
        share = e;
        best = j;
      }
    }
    md.dominant = names[best];
    modes.push_back(md);
  }
  std::sort(modes.begin(), modes.end(),
            [](const HalfCarMode& x, const HalfCarMode& y) { return x.natural_frequency < y.natural_frequency; });
  return modes;
}

HalfCarRms HalfCarSpectralRms(const HalfCarParameters& p, const RoadSpectrum& road, const HalfCarRmsOptions& o,
                              Explanation* explain) {
  CheckHalfCar(p);
  CheckRoadSpectrum(road);
  CheckSpeed(o.speed);
  if (!(p.front_damping > 0.0) || !(p.rear_damping > 0.0))
    throw InputError("the half car needs damping on both axles for a response to a random road (it is infinite at "
                     "an undamped natural frequency)");
  if (!(o.n_min > 0.0) || !(o.n_max > o.n_min))
    throw InputError("road band [" + text::FormatNumber(o.n_min) + ", " + text::FormatNumber(o.n_max) +
                     "] cycles/m must satisfy 0 < n_min < n_max");
  if (o.curve_points < 2 || o.curve_points > 100000)
    throw InputError("curve points " + std::to_string(o.curve_points) + " outside [2, 100000]");
  const double v = o.speed, f1 = o.n_min * v, f2 = o.n_max * v;
  double zmin = 1.0;
  for (const auto& md : HalfCarModes(p)) zmin = std::min(zmin, md.damping_ratio);
  // The wheelbase filter oscillates with period v / L in f: resolve it too, with 20 points a period at the top.
  const double span = std::log(f2 / f1);
  const double L = p.cg_to_front + p.cg_to_rear;
  const double for_modes = 40.0 * span / (2.0 * std::max(zmin, 1e-6));
  const double for_filter = 20.0 * span * f2 * L / v;
  int n = static_cast<int>(std::min(2e6, std::max({4000.0, for_modes, for_filter})));
  n += n % 2;
  const double h = span / n;
  HalfCarRms r;
  double s[10] = {0};
  for (int i = 0; i <= n; ++i) {
    const double f = f1 * std::exp(h * i);
    const double weight = (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * h / 3.0 * f * TemporalPsd(road, f, v);
    const HalfCarFrf q = HalfCarResponse(p, v, f);
    const double w2 = std::pow(2 * kPi * f, 4);
    const double wk = std::norm(WeightingResponse(Weighting::kWk, f));
    const double front = std::norm(q.heave + o.front_seat * q.pitch) * w2, rear = std::norm(q.heave + o.rear_seat * q.pitch) * w2;
    const double terms[10] = {std::norm(q.heave) * w2, std::norm(q.pitch) * w2, front, rear, front * wk, rear * wk,
                              std::norm(q.front_travel), std::norm(q.rear_travel), std::norm(q.front_tyre_load),
                              std::norm(q.rear_tyre_load)};
    for (int k = 0; k < 10; ++k) s[k] += weight * terms[k];
  }
  double* out[10] = {&r.heave_acceleration, &r.pitch_acceleration, &r.front_seat_acceleration, &r.rear_seat_acceleration,
                     &r.front_seat_weighted, &r.rear_seat_weighted, &r.front_travel, &r.rear_travel,
                     &r.front_tyre_load, &r.rear_tyre_load};
  for (int k = 0; k < 10; ++k) *out[k] = std::sqrt(s[k]);
  for (int i = 0; i < o.curve_points; ++i)
    r.curve.push_back(HalfCarResponse(p, v, f1 * std::pow(f2 / f1, double(i) / (o.curve_points - 1))));
  if (explain) {
    explain->Section("Half car on a road: wheelbase filtering and spectral integration");
    explain->Add({"Wheelbase delay",
                  "Gillespie ch. 5",
                  "Z_r,rear = Z_r,front e^(-i w L / v), tau = L / v",
                  {{"L", L, "m"}, Shown("v", v, units::Dimension::kSpeed, "km/h")},
                  {"tau", L / v, "s"},
                  "heave input vanishes at f = v / (2 L) = " + text::FormatNumber(v / (2 * L), 4) + " Hz"});
    explain->Add({"Vertical acceleration at the seats", "spectral integration", "a(x) = -w^2 (Z + x Theta)",
                  {{"x front", o.front_seat, "m"}, {"x rear", o.rear_seat, "m"},
                   {"a_w front (Wk)", r.front_seat_weighted, "m/s^2"}},
                  {"a_w rear (Wk)", r.rear_seat_weighted, "m/s^2"}, ""});
  }
  return r;
}

}  // namespace chassis::ride
