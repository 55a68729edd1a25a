// Speed of the sound level meter chain. Goal (noise issue): a 60 s recording at 48 kHz through the A weighting, the
// F time weighting and the 31-band third-octave filter bank (20 Hz .. 20 kHz, class 1) at least 200 times faster
// than real time on one core. The signal is seeded white noise. Counter: times real time (60 s / run time).

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "chassis/nvh/acoustic_weighting.hpp"
#include "chassis/nvh/filter_bank.hpp"
#include "chassis/nvh/time_weighting.hpp"

namespace {

using namespace chassis::nvh;

constexpr double kFs = 48000.0;
constexpr double kSeconds = 60.0;

const std::vector<double>& Recording() {
  static const std::vector<double> x = [] {
    std::mt19937_64 rng(2026);
    std::normal_distribution<double> noise(0.0, 0.2);
    std::vector<double> v(static_cast<std::size_t>(kSeconds * kFs));
    for (double& s : v) s = noise(rng);
    return v;
  }();
  return x;
}

// The whole chain: A weighting and F time weighting of the signal, and the band levels of the filter bank. The
// weighted signal and the F mean square reuse their buffers from run to run (fresh 23 MB buffers cost more in page
// faults on this machine than the filtering).
void BM_MeterChain60s(benchmark::State& state) {
  const std::vector<double>& x = Recording();
  const std::vector<Biquad> a = DigitalWeighting(FrequencyWeighting::kA, kFs);
  const FilterBank bank = DesignFilterBank(kFs, {3, 20.0, 20000.0, 3});
  std::vector<double> weighted, f;
  for (auto _ : state) {
    weighted.assign(x.begin(), x.end());
    FilterInPlace(a, weighted);
    TimeWeightedMeanSquare(weighted, kFs, TimeWeighting::kFast, f);
    const std::vector<double> bands = BandMeanSquares(bank, x);
    benchmark::DoNotOptimize(f.back());
    benchmark::DoNotOptimize(bands.back());
  }
  state.counters["times_real_time"] =
      benchmark::Counter(kSeconds, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MeterChain60s)->Unit(benchmark::kMillisecond);

// The filter bank alone.
void BM_ThirdOctaveBank60s(benchmark::State& state) {
  const std::vector<double>& x = Recording();
  const FilterBank bank = DesignFilterBank(kFs, {3, 20.0, 20000.0, 3});
  for (auto _ : state) benchmark::DoNotOptimize(BandMeanSquares(bank, x).back());
  state.counters["times_real_time"] = benchmark::Counter(kSeconds, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ThirdOctaveBank60s)->Unit(benchmark::kMillisecond);

}  // namespace
