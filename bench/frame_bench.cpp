// Speed of the frame analyses. Goals (structures issue 16): a 6,000-DoF spaceframe's static solve under 20 ms and
// its lowest 10 modes under 200 ms on one core; a 120,000-DoF frame's static solve under 1 s. The frames are long
// triangulated tubes like a vehicle body: a ring of R nodes around a 1.2 x 0.8 m section repeated over B bays of
// 0.25 m along x, ring members, longitudinals and one diagonal on every face of every bay (25.4 x 1.6 mm tubes);
// one end clamped, a vertical load and a torque at the other. Each run includes the check, the assembly, the
// factorisation, the solution and the member stresses.

#include <benchmark/benchmark.h>

#include <string>

#include "chassis/structures/frame_modes.hpp"
#include "chassis/structures/frame_solve.hpp"

namespace {

using namespace chassis::structures;

FrameModel Tube(int ring, int bays) {
  FrameModel m;
  m.name = "bench";
  Material steel;
  steel.name = "steel";
  steel.youngs_modulus = 210e9;
  steel.shear_modulus = 81e9;
  steel.density = 7850.0;
  steel.yield_strength = 350e6;
  m.materials.push_back(steel);
  m.sections.push_back({"tube", RoundTube(0.0254, 0.0016)});
  // Ring nodes around the rectangle's perimeter (4 corners and evenly spaced nodes between them).
  const double w = 1.2, h = 0.8, perimeter = 2 * (w + h);
  for (int b = 0; b <= bays; ++b)
    for (int k = 0; k < ring; ++k) {
      double s = perimeter * k / ring, y = 0.0, z = 0.0;
      if (s < w) {
        y = -w / 2 + s, z = -h / 2;
      } else if (s < w + h) {
        y = w / 2, z = -h / 2 + (s - w);
      } else if (s < 2 * w + h) {
        y = w / 2 - (s - w - h), z = h / 2;
      } else {
        y = -w / 2, z = h / 2 - (s - 2 * w - h);
      }
      m.nodes.push_back({std::to_string(b) + "_" + std::to_string(k), 0.25 * b, y, z});
    }
  auto id = [&](int b, int k) { return static_cast<std::size_t>(b * ring + (k % ring)); };
  for (int b = 0; b <= bays; ++b)
    for (int k = 0; k < ring; ++k) {
      m.members.push_back({"r", id(b, k), id(b, k + 1), 0, 0, 0.0});
      if (b < bays) {
        m.members.push_back({"l", id(b, k), id(b + 1, k), 0, 0, 0.0});
        m.members.push_back({"d", id(b, k), id(b + 1, k + 1), 0, 0, 0.0});
      }
    }
  for (int k = 0; k < ring; ++k) {
    FrameSupport s;
    s.node = id(0, k);
    s.fixed.fill(true);
    m.supports.push_back(s);
  }
  FrameLoadCase c;
  c.name = "tip";
  c.nodal.push_back({id(bays, 0), {0, 0, -1000}, {}});
  c.nodal.push_back({id(bays, ring / 2), {0, 0, 1000}, {}});
  m.load_cases.push_back(c);
  return m;
}

void BM_FrameStatic(benchmark::State& state) {
  const FrameModel m = Tube(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    const FrameResult r = SolveFrame(m);
    benchmark::DoNotOptimize(r.cases[0].max_displacement);
  }
  state.counters["dofs"] = static_cast<double>(m.nodes.size() * 6);
  state.counters["members"] = static_cast<double>(m.members.size());
}
// 8 x 125 = 1,000 nodes (6,000 DoF); 16 x 1,250 = 20,000 nodes (120,000 DoF).
BENCHMARK(BM_FrameStatic)->Args({8, 124})->Args({16, 1249})->Unit(benchmark::kMillisecond);

void BM_FrameModes(benchmark::State& state) {
  const FrameModel m = Tube(8, 124);
  ModeOptions o;
  o.count = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const FrameModes r = ComputeModes(m, o);
    benchmark::DoNotOptimize(r.modes[0].frequency);
  }
  state.counters["dofs"] = static_cast<double>(m.nodes.size() * 6);
}
BENCHMARK(BM_FrameModes)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace
