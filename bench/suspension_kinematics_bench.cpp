// Speed of the suspension kinematics. Goal (issue 6): at least one million solved positions per second per
// core for a double wishbone swept in bump and rebound with warm-started Newton (each position from the
// previous one, 0.5 mm apart: a 321-point curve over +-80 mm).

#include <benchmark/benchmark.h>

#include <cstdint>

#include "chassis/core/constants.hpp"
#include "chassis/suspension/corner_geometry.hpp"
#include "chassis/suspension/kinematic_solver.hpp"

namespace {

using namespace chassis::suspension;

AxleSuspension DoubleWishbone() {
  AxleSuspension s;
  s.type = LinkageType::kDoubleWishbone;
  s.hardpoints = {{"lower_wishbone_front", {0.20, 0.35, 0.12}}, {"lower_wishbone_rear", {-0.20, 0.35, 0.13}},
                  {"lower_ball_joint", {0.00, 0.70, 0.13}},     {"upper_wishbone_front", {0.12, 0.42, 0.45}},
                  {"upper_wishbone_rear", {-0.12, 0.42, 0.44}}, {"upper_ball_joint", {-0.01, 0.66, 0.47}},
                  {"tie_rod_inner", {-0.15, 0.36, 0.18}},       {"tie_rod_outer", {-0.14, 0.70, 0.17}},
                  {"wheel_centre", {0.00, 0.76, 0.30}}};
  s.static_camber = -1.0 * chassis::kPi / 180.0;
  return s;
}

const KinematicSolver& Solver() {
  static const KinematicSolver solver(BuildLinkageModel(DoubleWishbone(), "front"));
  return solver;
}

// Positions only: Newton from the previous position, up and down the travel.
void BM_DoubleWishboneWarmStartedSweep(benchmark::State& state) {
  const KinematicSolver& solver = Solver();
  Pose pose = solver.DesignPose();
  double travel = 0.0, step = 0.0005;
  std::int64_t solved = 0;
  for (auto _ : state) {
    travel += step;
    if (travel > 0.08 || travel < -0.08) {
      step = -step;
      travel += 2.0 * step;
    }
    const bool ok = solver.Solve({travel, 0.0, 0.0}, pose);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(pose);
    ++solved;
  }
  state.counters["positions_per_s"] =
      benchmark::Counter(static_cast<double>(solved), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DoubleWishboneWarmStartedSweep);

// Position and the full wheel geometry with the velocity analysis (camber, toe, kingpin, instant centres,
// roll centre, motion ratios) at each point.
void BM_DoubleWishboneSweepWithGeometry(benchmark::State& state) {
  const KinematicSolver& solver = Solver();
  Pose pose = solver.DesignPose();
  double travel = 0.0, step = 0.0005;
  for (auto _ : state) {
    travel += step;
    if (travel > 0.08 || travel < -0.08) {
      step = -step;
      travel += 2.0 * step;
    }
    solver.Solve({travel, 0.0, 0.0}, pose);
    benchmark::DoNotOptimize(AnalyseCorner(solver, pose, {travel, 0.0, 0.0}));
  }
  state.counters["positions_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DoubleWishboneSweepWithGeometry);

}  // namespace
