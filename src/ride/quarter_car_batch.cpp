#include "chassis/ride/quarter_car_batch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "quarter_car_exact.hpp"

namespace chassis::ride {
namespace {

constexpr int kLanes = 8;  // variants advanced together: two AVX2 vectors, four SSE2 ones

// One block of lanes, structure of arrays: the recursion rows of exp(F h) (quarter_car_exact.cpp's augmented
// system), the output coefficients, the state and the running statistics.
struct Block {
  alignas(64) double step[4][6][kLanes];
  alignas(64) double ks_ms[kLanes], c_ms[kLanes], kt[kLanes], ct[kLanes], static_tyre[kLanes];
  alignas(64) double x[4][kLanes];
  alignas(64) double s_acc[kLanes], s_travel[kLanes], s_tyre[kLanes], max_c[kLanes], max_e[kLanes], min_t[kLanes];
};

// The road under the wheel at the step ends, shared by every lane: z_r at the start of each step and its rate.
struct RoadSteps {
  std::vector<double> start, rate;
};

// Advances one block over all steps. The loops over lanes have no dependence between lanes, so the compiler
// vectorises them; target_clones gives an AVX2 copy chosen at load time on processors that have it.
__attribute__((target_clones("avx2", "default"))) void Run(Block& b, const RoadSteps& road, int substeps,
                                                             std::size_t first_counted) {
  const std::size_t steps = road.rate.size();
  for (std::size_t k = 0; k < steps; ++k) {
    const double z = road.start[k], r = road.rate[k];
    double n[4][kLanes];
    for (int i = 0; i < 4; ++i)
      for (int l = 0; l < kLanes; ++l)
        n[i][l] = b.step[i][0][l] * b.x[0][l] + b.step[i][1][l] * b.x[1][l] + b.step[i][2][l] * b.x[2][l] +
                  b.step[i][3][l] * b.x[3][l] + b.step[i][4][l] * z + b.step[i][5][l] * r;
    for (int i = 0; i < 4; ++i)
      for (int l = 0; l < kLanes; ++l) b.x[i][l] = n[i][l];
    // Statistics at the output samples after the settling time (every substeps-th step end).
    if ((k + 1) % static_cast<std::size_t>(substeps) != 0 || (k + 1) / static_cast<std::size_t>(substeps) < first_counted)
      continue;
    const double z_end = road.start[k + 1];  // the road at the step end
    for (int l = 0; l < kLanes; ++l) {
      const double d = b.x[1][l] - b.x[0][l];
      const double a = b.ks_ms[l] * d + b.c_ms[l] * (b.x[3][l] - b.x[2][l]);
      const double dyn = b.kt[l] * (z_end - b.x[1][l]) + b.ct[l] * (r - b.x[3][l]);
      b.s_acc[l] += a * a;
      b.s_travel[l] += d * d;
      b.s_tyre[l] += dyn * dyn;
      b.max_c[l] = std::max(b.max_c[l], d);
      b.max_e[l] = std::max(b.max_e[l], -d);
      b.min_t[l] = std::min(b.min_t[l], b.static_tyre[l] + dyn);
    }
  }
}

}  // namespace

std::vector<QuarterCarBatchResult> SimulateQuarterCarBatch(const std::vector<QuarterCarParameters>& variants,
                                                           const RoadProfile& road, const SimulationOptions& o) {
  if (variants.empty() || variants.size() > 1000000)
    throw InputError(std::to_string(variants.size()) + " variants: give 1 to 10^6");
  for (std::size_t v = 0; v < variants.size(); ++v) {
    try {
      CheckQuarterCar(variants[v]);
    } catch (const InputError& e) {
      throw InputError("variant " + std::to_string(v + 1) + ": " + e.what());
    }
  }
  CheckRoadProfile(road);
  if (o.damper || o.control || o.stops.bump_clearance > 0.0 || o.stops.rebound_clearance > 0.0)
    throw InputError("the quarter-car batch runs the linear model: no damper characteristic, travel stops or "
                     "semi-active control (SimulateQuarterCar runs those)");
  if (!(o.speed > 0.0) || o.speed > 150.0)
    throw InputError("speed " + ShownText(o.speed, units::Dimension::kSpeed, "km/h") +
                     " is outside (0, 540] km/h");
  if (!(o.output_rate >= 50.0) || o.output_rate > 1e5)
    throw InputError("output rate " + text::FormatNumber(o.output_rate) + " Hz is outside [50, 100000] Hz");
  if (o.substeps < 1 || o.substeps > 100)
    throw InputError("substeps " + std::to_string(o.substeps) + " is outside [1, 100]");
  if (!(o.settle_time >= 0.0) || !std::isfinite(o.settle_time))
    throw InputError("settling time " + text::FormatNumber(o.settle_time) + " s must be >= 0");
  const auto [duration, samples] = detail::CheckRunLength(road, o);
  const double sample_dt = 1.0 / o.output_rate;
  const double steps = static_cast<double>(samples - 1) * o.substeps;
  if (steps > 2e8 || steps * static_cast<double>(variants.size()) > 1e11)
    throw InputError("the batch needs more than 1e11 variant-steps (or one run more than 2e8 steps): fewer "
                     "variants, a lower output rate or a shorter road");

  // The road at the step ends, once for all variants (the step times of SimulateQuarterCar).
  RoadSteps rs;
  const auto n_steps = static_cast<std::size_t>(steps);
  rs.start.resize(n_steps + 1);
  rs.rate.resize(n_steps);
  std::vector<double> times(n_steps + 1, 0.0);
  for (std::size_t k = 1; k < samples; ++k)
    for (int j = 0; j < o.substeps; ++j)
      times[(k - 1) * static_cast<std::size_t>(o.substeps) + static_cast<std::size_t>(j) + 1] =
          (static_cast<double>(k - 1) + static_cast<double>(j + 1) / o.substeps) * sample_dt;
  for (std::size_t k = 0; k <= n_steps; ++k) rs.start[k] = HeightAt(road, o.start_distance + o.speed * times[k]);
  for (std::size_t k = 0; k < n_steps; ++k) rs.rate[k] = (rs.start[k + 1] - rs.start[k]) / (times[k + 1] - times[k]);
  // The first sample counted: the first with t >= settle_time.
  std::size_t first_counted = 0;
  while (first_counted < samples && static_cast<double>(first_counted) * sample_dt < o.settle_time) ++first_counted;
  const double counted = static_cast<double>(std::max<std::size_t>(samples - first_counted, 1));
  const double h = sample_dt / o.substeps;

  std::vector<QuarterCarBatchResult> out(variants.size());
  Block b{};
  for (std::size_t first = 0; first < variants.size(); first += kLanes) {
    const std::size_t lanes = std::min<std::size_t>(kLanes, variants.size() - first);
    for (int l = 0; l < kLanes; ++l) {
      // Lanes past the end repeat the last variant (their results are not read).
      const QuarterCarParameters& p = variants[first + std::min<std::size_t>(static_cast<std::size_t>(l), lanes - 1)];
      const double c = p.damping, ms = p.sprung_mass, mu = p.unsprung_mass, ks = p.spring_stiffness,
                   kt = p.tyre_stiffness, ct = p.tyre_damping;
      const detail::SquareMatrix<6> f = detail::QuarterCarRoadSystem(p, c);
      const detail::SquareMatrix<6> phi = detail::StepMatrix<6>(f, h);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 6; ++j) b.step[i][j][l] = phi(i, j);
      b.ks_ms[l] = ks / ms;
      b.c_ms[l] = c / ms;
      b.kt[l] = kt;
      b.ct[l] = ct;
      b.static_tyre[l] = (ms + mu) * kStandardGravity;
      for (int i = 0; i < 4; ++i) b.x[i][l] = 0.0;
      b.s_acc[l] = b.s_travel[l] = b.s_tyre[l] = b.max_c[l] = b.max_e[l] = 0.0;
      b.min_t[l] = b.static_tyre[l];
    }
    // The first sample (t = 0, at rest) when it counts: zero motion, the static load, the first step's road rate.
    if (first_counted == 0 && n_steps > 0)
      for (int l = 0; l < kLanes; ++l) {
        const double dyn = b.ct[l] * rs.rate[0];
        b.s_tyre[l] += dyn * dyn;
        b.min_t[l] = std::min(b.min_t[l], b.static_tyre[l] + dyn);
      }
    Run(b, rs, o.substeps, std::max<std::size_t>(first_counted, 1));
    for (std::size_t l = 0; l < lanes; ++l) {
      QuarterCarBatchResult& r = out[first + l];
      r.body_acceleration_rms = std::sqrt(b.s_acc[l] / counted);
      r.suspension_travel_rms = std::sqrt(b.s_travel[l] / counted);
      r.dynamic_tyre_load_rms = std::sqrt(b.s_tyre[l] / counted);
      r.max_compression = b.max_c[l];
      r.max_extension = b.max_e[l];
      r.min_tyre_load = b.min_t[l];
      r.contact_lost = !(b.min_t[l] > 0.0);
    }
  }
  return out;
}

}  // namespace chassis::ride
