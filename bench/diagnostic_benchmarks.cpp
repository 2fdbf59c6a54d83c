/// \file diagnostic_benchmarks.cpp
/// What the stress split of stress_planes.csv costs beside the step it samples, on the tall
/// cell's fluid (examples/validation/couette_disordered.toml: 10 x 5 x 20 at dx = 0.5, walls,
/// a jittered start in shear; 10,400 particles), one thread:
///   BM_WallCellStep    one full time step;
///   BM_PlaneStress     plane_stress() over 16 planes, one sample of stress_planes.csv.
/// A run samples every output.every steps: the overhead is the ratio of the two over that.
/// items_per_second is particles per second.

#include <benchmark/benchmark.h>

#include "magsph/diagnostics/stress_planes.hpp"

namespace magsph::bench {
namespace {

SimulationParams wall_cell() {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Walls;
  p.box.lx = 10.0;
  p.box.ly = 5.0;
  p.box.lz = 20.0;
  p.fluid.dx = 0.5;
  p.fluid.eta0 = 0.5;
  p.flow.shear_rate = 0.003858;
  p.flow.initial = FlowParams::Initial::Shear;
  p.flow.jitter = 0.2;
  p.threads = 1;
  return p;
}

void BM_WallCellStep(benchmark::State& st) {
  Simulation sim(wall_cell());
  for (auto _ : st)
    sim.step();
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(sim.particles().size()));
  st.counters["particles"] = static_cast<double>(sim.particles().size());
}

void BM_PlaneStress(benchmark::State& st) {
  Simulation sim(wall_cell());
  sim.advance(10);
  for (auto _ : st)
    benchmark::DoNotOptimize(plane_stress(sim, static_cast<int>(st.range(0))));
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(sim.particles().size()));
  st.counters["particles"] = static_cast<double>(sim.particles().size());
}

BENCHMARK(BM_WallCellStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaneStress)->Arg(16)->Arg(8)->Arg(4)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace magsph::bench
