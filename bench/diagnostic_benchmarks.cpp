/// \file diagnostic_benchmarks.cpp
/// What the stress split of stress_planes.csv costs beside the step it samples, on the tall
/// cell's fluid (examples/validation/couette_disordered.toml: 10 x 5 x 20 at dx = 0.5, walls,
/// a jittered start in shear; 10,400 particles), one thread:
///   BM_WallCellStep    one full time step;
///   BM_PlaneStress     plane_stress() over 16 planes, one sample of stress_planes.csv;
///   BM_WallCellStepShifting  the step with particle shifting (fluid.shifting = 0.1), whose
///                      force pass also gives the concentration gradient every step.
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

/// Steps of the wall cell after 200 steps (the jittered start's fast rearrangement, with its
/// frequent list builds and, with shifting, its large first shifts, is over), with the list
/// builds they took as a counter.
void time_steps(benchmark::State& st, const SimulationParams& p) {
  Simulation sim(p);
  sim.advance(200);
  const std::int64_t builds = sim.neighbours().builds();
  for (auto _ : st)
    sim.step();
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(sim.particles().size()));
  st.counters["particles"] = static_cast<double>(sim.particles().size());
  st.counters["list_builds"] = static_cast<double>(sim.neighbours().builds() - builds);
}

void BM_WallCellStep(benchmark::State& st) {
  time_steps(st, wall_cell());
}

void BM_WallCellStepShifting(benchmark::State& st) {
  SimulationParams p = wall_cell();
  p.fluid.shifting = 0.1;
  time_steps(st, p);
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
BENCHMARK(BM_WallCellStepShifting)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaneStress)->Arg(16)->Arg(8)->Arg(4)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace magsph::bench
