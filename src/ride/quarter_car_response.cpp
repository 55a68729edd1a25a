#include "chassis/ride/quarter_car_response.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::ride {
namespace {

void CheckSpeed(double speed) {
  if (!(speed > 0.0) || !std::isfinite(speed) || speed > 150.0)
    throw InputError("speed " + ShownText(speed, units::Dimension::kSpeed, "km/h") +
                     ": a spectral analysis of the ride on a road needs a speed in (0, 540] km/h");
}

void CheckHooks(const HookDamping& h) {
  if (!(h.skyhook >= 0.0) || h.skyhook > 1e6 || !(h.groundhook >= 0.0) || h.groundhook > 1e6)
    throw InputError("skyhook " + text::FormatNumber(h.skyhook) + " and groundhook " + text::FormatNumber(h.groundhook) +
                     " N s/m must lie in [0, 1e6] N s/m");
}

// The smallest modal damping ratio of the car with its hooks (the state matrix with C acting on [z_s', z_u']).
double SmallestDampingRatio(const QuarterCarParameters& p, const HookDamping& h) {
  const double ms = p.sprung_mass, mu = p.unsprung_mass, ks = p.spring_stiffness, kt = p.tyre_stiffness;
  const double c11 = p.damping + h.skyhook, c12 = -p.damping - h.groundhook;
  const double c21 = -p.damping - h.skyhook, c22 = p.damping + p.tyre_damping + h.groundhook;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 2) = A(1, 3) = 1.0;
  A(2, 0) = -ks / ms, A(2, 1) = ks / ms, A(2, 2) = -c11 / ms, A(2, 3) = -c12 / ms;
  A(3, 0) = ks / mu, A(3, 1) = -(ks + kt) / mu, A(3, 2) = -c21 / mu, A(3, 3) = -c22 / mu;
  Eigen::EigenSolver<Eigen::Matrix4d> solver(A, false);
  double z = 1.0;
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> l = solver.eigenvalues()(i);
    if (std::abs(l.imag()) > 1e-9 && std::abs(l) > 0.0) z = std::min(z, -l.real() / std::abs(l));
  }
  return z;
}

}  // namespace

QuarterCarFrf FrequencyResponse(const QuarterCarParameters& p, double f, const HookDamping& hooks) {
  CheckQuarterCar(p);
  CheckHooks(hooks);
  if (!(f >= 0.0) || !std::isfinite(f)) throw InputError("frequency " + text::FormatNumber(f) + " Hz must be >= 0");
  using C = std::complex<double>;
  const C s(0.0, 2.0 * kPi * f);
  const C ks = p.damping * s + p.spring_stiffness;     // suspension impedance C_s s + K_s
  const C kt = p.tyre_damping * s + p.tyre_stiffness;  // tyre impedance C_t s + K_t
  const C sky = hooks.skyhook * s, gnd = hooks.groundhook * s;
  const C a11 = p.sprung_mass * s * s + ks + sky, a12 = -ks - gnd;
  const C a21 = -ks - sky, a22 = p.unsprung_mass * s * s + ks + kt + gnd;
  // Cramer's rule on [a11 a12; a21 a22] [Zs; Zu] = [0; kt].
  const C det = a11 * a22 - a12 * a21;
  QuarterCarFrf r;
  r.frequency = f;
  r.wheel_displacement = a11 * kt / det;
  r.body_displacement = -a12 * kt / det;
  r.body_acceleration = s * s * r.body_displacement;
  r.suspension_travel = r.wheel_displacement - r.body_displacement;
  r.tyre_load = kt * (1.0 - r.wheel_displacement);
  return r;
}

std::vector<QuarterCarFrf> FrequencyResponse(const QuarterCarParameters& p, double f1, double f2, int points) {
  if (!(f1 > 0.0) || !(f2 > f1) || points < 2 || points > 100000)
    throw InputError("frequency response range [" + text::FormatNumber(f1) + ", " + text::FormatNumber(f2) +
                     "] Hz with " + std::to_string(points) + " points: need 0 < f1 < f2 and 2 to 100000 points");
  std::vector<QuarterCarFrf> out;
  out.reserve(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) out.push_back(FrequencyResponse(p, f1 * std::pow(f2 / f1, double(i) / (points - 1))));
  return out;
}

QuarterCarRms SpectralRms(const QuarterCarParameters& p, const RoadSpectrum& road, const SpectralOptions& o,
                          Explanation* explain) {
  CheckQuarterCar(p);
  CheckRoadSpectrum(road);
  CheckSpeed(o.speed);
  CheckHooks(o.hooks);
  if (!(p.damping > 0.0) && !(o.hooks.skyhook > 0.0 && o.hooks.groundhook > 0.0))
    throw InputError("the quarter car has no suspension damping: its response to a random road is infinite at the "
                     "natural frequencies; give a damper rate > 0 N s/m");
  if (!(o.n_min > 0.0) || !(o.n_max > o.n_min) || !std::isfinite(o.n_max))
    throw InputError("road band [" + text::FormatNumber(o.n_min) + ", " + text::FormatNumber(o.n_max) +
                     "] cycles/m must satisfy 0 < n_min < n_max");
  if (o.curve_points < 2 || o.curve_points > 100000)
    throw InputError("curve points " + std::to_string(o.curve_points) + " outside [2, 100000]");
  const double v = o.speed, f1 = o.n_min * v, f2 = o.n_max * v;
  // Grid: Simpson in ln f with at least 40 points across the half-power width 2 zeta of the sharpest mode.
  const double zeta_min = SmallestDampingRatio(p, o.hooks);
  const double span = std::log(f2 / f1);
  int n = static_cast<int>(std::min(2e6, std::max(4000.0, 40.0 * span / (2.0 * std::max(zeta_min, 1e-6)))));
  n += n % 2;
  const double h = span / n;

  QuarterCarRms r;
  r.speed = v;
  r.integration_points = n + 1;
  double s_disp = 0, s_acc = 0, s_w = 0, s_travel = 0, s_tyre = 0, s_road = 0;
  for (int i = 0; i <= n; ++i) {
    const double f = f1 * std::exp(h * i);
    const double weight = (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * h / 3.0 * f;  // df = f d(ln f)
    const double g = TemporalPsd(road, f, v);
    const QuarterCarFrf frf = FrequencyResponse(p, f, o.hooks);
    const double wf = WeightingFactor(o.weighting, f);
    s_road += weight * g;
    s_disp += weight * std::norm(frf.body_displacement) * g;
    s_acc += weight * std::norm(frf.body_acceleration) * g;
    s_w += weight * std::norm(frf.body_acceleration) * wf * wf * g;
    s_travel += weight * std::norm(frf.suspension_travel) * g;
    s_tyre += weight * std::norm(frf.tyre_load) * g;
  }
  r.road_elevation = std::sqrt(s_road);
  r.body_displacement = std::sqrt(s_disp);
  r.body_acceleration = std::sqrt(s_acc);
  r.weighted_acceleration = std::sqrt(s_w);
  r.suspension_travel = std::sqrt(s_travel);
  r.dynamic_tyre_load = std::sqrt(s_tyre);
  r.static_tyre_load = (p.sprung_mass + p.unsprung_mass) * kStandardGravity;
  r.tyre_load_ratio = r.dynamic_tyre_load / r.static_tyre_load;
  r.lift_off_probability = 0.5 * std::erfc(1.0 / (r.tyre_load_ratio * std::sqrt(2.0)));

  for (int i = 0; i < o.curve_points; ++i) {
    const double f = f1 * std::pow(f2 / f1, double(i) / (o.curve_points - 1));
    const double g = TemporalPsd(road, f, v);
    const QuarterCarFrf frf = FrequencyResponse(p, f, o.hooks);
    const double wf = WeightingFactor(o.weighting, f);
    r.psd.push_back({f, g, std::norm(frf.body_acceleration) * g, std::norm(frf.body_acceleration) * wf * wf * g,
                     std::norm(frf.suspension_travel) * g, std::norm(frf.tyre_load) * g});
  }

  if (explain) {
    explain->Section("Quarter car on a random road: spectral integration");
    explain->Add(
        {"Road input spectrum at the vehicle speed",
         "ISO 8608; f = n v",
         "G_r(f) = G_d(f / v) / v",
         {Shown("v", v, units::Dimension::kSpeed, "km/h"),
          {"G_d(n0)", road.gd_n0 * 1e6, "1e-6 m^3"},
          {"w", road.waviness, ""},
          {"f1", f1, "Hz"},
          {"f2", f2, "Hz"}},
         {"sigma_r", r.road_elevation * 1e3, "mm"},
         "band n = " + text::FormatNumber(o.n_min) + " to " + text::FormatNumber(o.n_max) + " cycles/m"});
    explain->Add({"Body acceleration", "Gillespie ch. 5; Wong ch. 7", "sigma^2 = integral |s^2 Z_s / Z_r|^2 G_r(f) df",
                  {{"grid points", static_cast<double>(n + 1), ""}}, {"sigma_a", r.body_acceleration, "m/s^2"},
                  "Simpson's rule in ln f"});
    explain->Add({"Weighted body acceleration", Parameters(o.weighting).source,
                  "a_w^2 = integral |W(f)|^2 |s^2 Z_s / Z_r|^2 G_r(f) df", {},
                  {"a_w", r.weighted_acceleration, "m/s^2"}, WeightingName(o.weighting)});
    explain->Add({"Suspension working space", "", "sigma^2 = integral |(Z_u - Z_s) / Z_r|^2 G_r(f) df", {},
                  {"sigma_travel", r.suspension_travel * 1e3, "mm"}, ""});
    explain->Add({"Dynamic tyre load", "", "sigma^2 = integral |(K_t + C_t s)(1 - Z_u / Z_r)|^2 G_r(f) df",
                  {{"static load", r.static_tyre_load, "N"}}, {"sigma_F", r.dynamic_tyre_load, "N"},
                  "ratio " + text::FormatNumber(r.tyre_load_ratio, 3) + "; Gaussian lift-off probability " +
                  text::FormatNumber(r.lift_off_probability, 3)});
  }
  return r;
}

QuarterCarRms WhiteVelocityRms(const QuarterCarParameters& p, const RoadSpectrum& road, double speed) {
  CheckQuarterCar(p);
  CheckRoadSpectrum(road);
  CheckSpeed(speed);
  if (std::abs(road.waviness - 2.0) > 1e-12)
    throw InputError("the white-velocity solution needs the ISO waviness w = 2 (the road has w = " +
                     text::FormatNumber(road.waviness) + ")");
  if (p.tyre_damping != 0.0) throw InputError("the white-velocity solution needs zero tyre damping");
  if (!(p.damping > 0.0)) throw InputError("the white-velocity solution needs suspension damping > 0");
  const double ms = p.sprung_mass, mu = p.unsprung_mass, ks = p.spring_stiffness, kt = p.tyre_stiffness;
  const double cs = p.damping;
  // x = [z_s - z_u, z_u - z_r, z_s', z_u'], input w = z_r' (white).
  Eigen::Matrix4d A;
  A << 0, 0, 1, -1,   //
      0, 0, 0, 1,     //
      -ks / ms, 0, -cs / ms, cs / ms,  //
      ks / mu, -kt / mu, cs / mu, -cs / mu;
  Eigen::Vector4d B(0, -1, 0, 0);
  const double gv = 4.0 * kPi * kPi * road.gd_n0 * road.n0 * road.n0 * speed;  // one-sided (m/s)^2/Hz
  const Eigen::Matrix4d Q = 0.5 * gv * B * B.transpose();
  // Kronecker form of A P + P A^T = -Q: (I (x) A + A (x) I) vec(P) = -vec(Q).
  Eigen::Matrix<double, 16, 16> L = Eigen::Matrix<double, 16, 16>::Zero();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        L(4 * j + i, 4 * j + k) += A(i, k);  // (A P)_ij
        L(4 * j + i, 4 * k + i) += A(j, k);  // (P A^T)_ij
      }
  Eigen::Matrix<double, 16, 1> q;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) q(4 * j + i) = -Q(i, j);
  const Eigen::Matrix<double, 16, 1> vp = L.fullPivLu().solve(q);
  Eigen::Matrix4d P;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) P(i, j) = vp(4 * j + i);
  // Body acceleration = -(K_s x1 + C_s (x3 - x4)) / M_s = c^T x.
  const Eigen::Vector4d c(-ks / ms, 0, -cs / ms, cs / ms);
  QuarterCarRms r;
  r.speed = speed;
  r.body_acceleration = std::sqrt(c.dot(P * c));
  r.suspension_travel = std::sqrt(P(0, 0));
  r.dynamic_tyre_load = kt * std::sqrt(P(1, 1));
  r.static_tyre_load = (ms + mu) * kStandardGravity;
  r.tyre_load_ratio = r.dynamic_tyre_load / r.static_tyre_load;
  r.lift_off_probability = 0.5 * std::erfc(1.0 / (r.tyre_load_ratio * std::sqrt(2.0)));
  return r;
}

}  // namespace chassis::ride
