#include "quarter_car_exact.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "linear_step.hpp"

namespace chassis::ride::detail {
namespace {

// Augmented state y = [z_s, z_u, z_s', z_u', z_r, z_r'] (quarter_car.hpp, measured from static equilibrium).
constexpr int kN = 6;
using Mat = SquareMatrix<kN>;
using Vec = Eigen::Matrix<double, kN, 1>;

}  // namespace

Mat QuarterCarRoadSystem(const QuarterCarParameters& p, double c) {
  const double ms = p.sprung_mass, mu = p.unsprung_mass, ks = p.spring_stiffness, kt = p.tyre_stiffness,
               ct = p.tyre_damping;
  Mat f = Mat::Zero();
  f(0, 2) = 1.0;
  f(1, 3) = 1.0;
  // M_s z_s'' = K_s (z_u - z_s) + C_s (z_u' - z_s')
  f(2, 0) = -ks / ms;
  f(2, 1) = ks / ms;
  f(2, 2) = -c / ms;
  f(2, 3) = c / ms;
  // M_u z_u'' = K_t (z_r - z_u) + C_t (z_r' - z_u') - K_s (z_u - z_s) - C_s (z_u' - z_s')
  f(3, 0) = ks / mu;
  f(3, 1) = -(ks + kt) / mu;
  f(3, 2) = c / mu;
  f(3, 3) = -(c + ct) / mu;
  f(3, 4) = kt / mu;
  f(3, 5) = ct / mu;
  f(4, 5) = 1.0;  // z_r' = rate, constant within the step
  return f;
}

RunLength CheckRunLength(const RoadProfile& road, const SimulationOptions& o) {
  const double end = road.start + ProfileLength(road);
  if (!(o.start_distance >= road.start && o.start_distance < end))
    throw InputError("start distance " + text::FormatNumber(o.start_distance) + " m is outside the road [" +
                     text::FormatNumber(road.start) + ", " + text::FormatNumber(end) + ") m");
  if (!(o.duration >= 0.0) || !std::isfinite(o.duration))
    throw InputError("duration " + text::FormatNumber(o.duration) + " s must be >= 0 (0: to the end of the road)");
  const double duration = o.duration > 0.0 ? o.duration : (end - o.start_distance) / o.speed;
  if (!(duration > o.settle_time))
    throw InputError("the run of " + text::FormatNumber(duration) + " s is not longer than the settling time of " +
                     text::FormatNumber(o.settle_time) + " s; use a longer road or a shorter settling time");
  return {duration, static_cast<std::size_t>(std::floor(duration * o.output_rate + 1e-9)) + 1};
}

double LinearDamping(const QuarterCarParameters& p, const SimulationOptions& o) {
  if (o.control) return -1.0;
  const TravelStops& s = o.stops;
  if ((s.bump_clearance > 0.0 && s.bump_stiffness > 0.0) || (s.rebound_clearance > 0.0 && s.rebound_stiffness > 0.0))
    return -1.0;
  if (!o.damper) return p.damping;
  const DamperCharacteristic& d = *o.damper;
  const bool bump_linear = d.bump_knee == 0.0 || d.bump_high == d.bump;
  const bool rebound_linear = d.rebound_knee == 0.0 || d.rebound_high == d.rebound;
  return d.bump == d.rebound && bump_linear && rebound_linear ? d.bump : -1.0;
}

struct ExactQuarterCarStep::Matrices {
  Mat f, g_work, g_damper, g_tyre;
  double c = 0.0, ct = 0.0, kt = 0.0;
  static constexpr int kBlock = 512;
  Mat outer = Mat::Zero();
  Eigen::Matrix<double, kN, kBlock> history;
  int filled = 0;
  double part_work = 0.0, part_damper = 0.0, part_tyre = 0.0;  // of the part steps
  void Flush() {
    if (filled == 0) return;
    const auto y_block = history.leftCols(filled);
    outer.noalias() += y_block * y_block.transpose();
    filled = 0;
  }
  // The quadratic forms of the energy flows (road work beyond the preload's, damper, tyre damping).
  std::array<Mat, 3> Forms() const {
    Vec e_rate, e_tyre_rate, e_road_rate, e_tyre;
    e_rate << 0, 0, -1, 1, 0, 0;
    e_tyre_rate << 0, 0, 0, -1, 0, 1;
    e_road_rate << 0, 0, 0, 0, 0, 1;
    e_tyre << 0, -kt, 0, -ct, kt, ct;  // dynamic tyre force K_t (z_r - z_u) + C_t (z_r' - z_u')
    return {Mat(0.5 * (e_road_rate * e_tyre.transpose() + e_tyre * e_road_rate.transpose())),
            Mat(c * e_rate * e_rate.transpose()), Mat(ct * e_tyre_rate * e_tyre_rate.transpose())};
  }
};

ExactQuarterCarStep::ExactQuarterCarStep(const QuarterCarParameters& p, double c, double h)
    : m_(std::make_unique<Matrices>()) {
  m_->f = QuarterCarRoadSystem(p, c);
  m_->c = c;
  m_->ct = p.tyre_damping;
  m_->kt = p.tyre_stiffness;
  const Mat phi = StepMatrix<kN>(m_->f, h);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < kN; ++j) step_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = phi(i, j);
  const auto forms = m_->Forms();
  m_->g_work = QuadraticStepIntegral<kN>(m_->f, forms[0], h);
  m_->g_damper = QuadraticStepIntegral<kN>(m_->f, forms[1], h);
  m_->g_tyre = QuadraticStepIntegral<kN>(m_->f, forms[2], h);
}

ExactQuarterCarStep::~ExactQuarterCarStep() = default;

void ExactQuarterCarStep::Accept(const std::array<double, 6>& y) {
  std::copy(y.begin(), y.end(), m_->history.col(m_->filled).data());
  if (++m_->filled == Matrices::kBlock) m_->Flush();
}

std::array<double, 4> ExactQuarterCarStep::PartStep(const std::array<double, 6>& y, double tau, bool accept) {
  const Vec y0 = Eigen::Map<const Vec>(y.data());
  const Vec x = StepMatrix<kN>(m_->f, tau) * y0;
  if (accept) {
    const auto forms = m_->Forms();
    m_->part_work += y0.dot(QuadraticStepIntegral<kN>(m_->f, forms[0], tau) * y0);
    m_->part_damper += y0.dot(QuadraticStepIntegral<kN>(m_->f, forms[1], tau) * y0);
    m_->part_tyre += y0.dot(QuadraticStepIntegral<kN>(m_->f, forms[2], tau) * y0);
  }
  return {x(0), x(1), x(2), x(3)};
}

std::array<double, 3> ExactQuarterCarStep::EnergyFlows() {
  m_->Flush();
  auto integral = [&](const Mat& gm) { return gm.cwiseProduct(m_->outer).sum(); };
  return {integral(m_->g_work) + m_->part_work, integral(m_->g_damper) + m_->part_damper,
          integral(m_->g_tyre) + m_->part_tyre};
}

}  // namespace chassis::ride::detail
