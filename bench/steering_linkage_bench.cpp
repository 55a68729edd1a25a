// The steering linkage solver (steering/linkage.hpp) over a full lock sweep: every inner angle from straight
// ahead to a 40 deg lock, as the Ackermann error curve and the arm-angle optimiser evaluate it.

#include <benchmark/benchmark.h>

#include "chassis/core/constants.hpp"
#include "chassis/steering/linkage.hpp"

namespace {

using chassis::kPi;
using namespace chassis::steering;

const TrapezoidGeometry kTrapezoid{1.49, 0.13, 10.0 * kPi / 180.0, ArmPosition::kRearward};

void Sweep(benchmark::State& state, const SteeringLinkage& k) {
  const int points = static_cast<int>(state.range(0));
  const double lock = 40.0 * kPi / 180.0;
  for (auto _ : state) {
    double sum = 0.0;
    for (int i = 0; i < points; ++i) sum += k.AtInnerAngle(lock * i / (points - 1), true).steer_right;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * points);
}

void BM_SixBarLockSweep(benchmark::State& state) {
  Sweep(state, SteeringLinkage::SixBar(kTrapezoid, {0.76, 0.128}));
}
void BM_FourBarLockSweep(benchmark::State& state) { Sweep(state, SteeringLinkage::FourBar(kTrapezoid)); }

// The rack-driven direction alone (AtInput), as the ratio and moving-vehicle analyses use it.
void BM_SixBarRackTravelSweep(benchmark::State& state) {
  const auto k = SteeringLinkage::SixBar(kTrapezoid, {0.76, 0.128});
  const int points = static_cast<int>(state.range(0));
  for (auto _ : state) {
    double sum = 0.0;
    for (int i = 0; i < points; ++i) sum += k.AtInput(0.075 * i / (points - 1)).steer_left;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * points);
}

BENCHMARK(BM_SixBarLockSweep)->Arg(41)->Arg(401);
BENCHMARK(BM_FourBarLockSweep)->Arg(41)->Arg(401);
BENCHMARK(BM_SixBarRackTravelSweep)->Arg(401);

}  // namespace
