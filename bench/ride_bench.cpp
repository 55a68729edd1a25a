// Speed of the ride models. Goal (ride issue): the time-domain quarter car over a 10 km road at 1 kHz output in under
// 50 ms. The run reuses one result, so its time histories are allocated once (fresh pages are slow to fault in on
// some systems: the first run of each size also pays for touching ~25 MB). Counters: integration steps per second.

#include <benchmark/benchmark.h>

#include "chassis/ride/frequency_weighting.hpp"
#include "chassis/ride/full_car_simulation.hpp"
#include "chassis/ride/quarter_car_response.hpp"
#include "chassis/ride/quarter_car_simulation.hpp"
#include "chassis/ride/road_classification.hpp"
#include "chassis/ride/road_synthesis.hpp"

namespace {

using namespace chassis::ride;

const QuarterCarParameters kCar{317.5, 45.4, 22e3, 192e3, 1500.0, 0.0};

const RoadProfile& TenKilometres() {
  static const RoadProfile road = [] {
    SynthesisOptions o;
    o.length = 10000.0;
    o.spacing = 0.05;
    return GenerateProfile(IsoRoadSpectrum(RoadClass::kC), o);
  }();
  return road;
}

// 10 km at 80 km/h = 450 s, 450000 RK4 steps at 1 kHz, with lift-off, Wk weighting and VDV streamed.
void BM_QuarterCarTimeDomain10km(benchmark::State& state) {
  const RoadProfile& road = TenKilometres();
  SimulationOptions o;
  o.speed = 80.0 / 3.6;
  o.record = state.range(0) != 0;
  QuarterCarSimulation result;
  for (auto _ : state) {
    SimulateQuarterCar(kCar, road, o, result);
    benchmark::DoNotOptimize(result.body_acceleration_rms);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(result.steps), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_QuarterCarTimeDomain10km)->Arg(1)->Arg(0)->ArgName("record")->Unit(benchmark::kMillisecond);

// The 7-DOF full car over 10 km of two isotropic tracks at 80 km/h, 1 kHz (450000 RK4 steps of 17 states).
void BM_FullCarTimeDomain10km(benchmark::State& state) {
  static const TwoTrackProfile road = [] {
    SynthesisOptions o;
    o.length = 10010.0;
    return GenerateTwoTracks(IsoRoadSpectrum(RoadClass::kC), 1.5, o);
  }();
  FullCarSimulationOptions o;
  o.record = false;
  FullCarParameters car;
  std::size_t steps = 0;
  for (auto _ : state) {
    const FullCarSimulation r = SimulateFullCar(car, road, o);
    steps = r.steps;
    benchmark::DoNotOptimize(r.seat_acceleration_rms);
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FullCarTimeDomain10km)->Unit(benchmark::kMillisecond);

// Spectral r.m.s. on an ISO road (the Simpson grid of the sharpest mode, 4000+ FRF evaluations).
void BM_QuarterCarSpectralRms(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(SpectralRms(kCar, IsoRoadSpectrum(RoadClass::kC)));
}
BENCHMARK(BM_QuarterCarSpectralRms)->Unit(benchmark::kMicrosecond);

// Profile synthesis (one FFTW inverse transform of 200001 points) and its classification (Welch, 96 segments).
void BM_GenerateProfile10km(benchmark::State& state) {
  SynthesisOptions o;
  o.length = 10000.0;
  for (auto _ : state) benchmark::DoNotOptimize(GenerateProfile(IsoRoadSpectrum(RoadClass::kC), o));
}
BENCHMARK(BM_GenerateProfile10km)->Unit(benchmark::kMillisecond);

void BM_ClassifyProfile10km(benchmark::State& state) {
  const RoadProfile& road = TenKilometres();
  for (auto _ : state) benchmark::DoNotOptimize(ClassifyProfile(road));
}
BENCHMARK(BM_ClassifyProfile10km)->Unit(benchmark::kMillisecond);

// Wk digital filter, per sample.
void BM_WeightingFilterSample(benchmark::State& state) {
  WeightingFilter filter(Weighting::kWk, 1000.0);
  double x = 0.1;
  for (auto _ : state) {
    x = filter.Step(x) + 0.1;
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_WeightingFilterSample);

}  // namespace
