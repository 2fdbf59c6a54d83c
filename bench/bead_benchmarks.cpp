/// \file bead_benchmarks.cpp
/// Google Benchmark cases for the bead stages of a time step, on 49 beads (7 chains of 7
/// touching beads, a = 1) at the paper's resolution dx = 0.3a in a 16a walled cell:
///   BM_BeadPlaceGather  rigid-body upkeep: boundary particles placed on the rigid motion,
///                       then the SPH force and torque gathered (eq. 3);
///   BM_BeadForces       repulsion (eq. 6) and induced dipoles (eq. 10) in a rotating field;
///   BM_Lubrication      the pairwise semi-implicit lubrication split over one time step.
/// items_per_second is beads per second; the counter bead_particles is the boundary particles
/// the first case moves.

#include <benchmark/benchmark.h>

#include "magsph/interactions/bead_interactions.hpp"
#include "magsph/setup/derived.hpp"
#include "magsph/setup/lattice_builder.hpp"

namespace magsph::bench {
namespace {

constexpr int kChains = 7, kBeadsPerChain = 7;

SimulationParams chains_case() {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Walls;
  p.box.lx = p.box.ly = p.box.lz = 16.2;
  p.fluid.dx = 0.3;
  p.fluid.eta0 = 0.5;
  p.threads = 1;
  for (int c = 0; c < kChains; ++c)
    for (int k = 0; k < kBeadsPerChain; ++k) {
      BeadSpec b;
      b.center = {2.1 + 2.0 * k, 1.3 + 2.2 * c, 3.0 + 1.5 * c};
      b.chain = c;
      p.beads.beads.push_back(b);
    }
  p.magnetics.field = MagneticParams::Field::Rotating;
  p.magnetics.f0 = 1.1846;
  p.magnetics.omega = 3.5e-4;
  return p;
}

struct BeadSetup {
  BeadSetup()
      : params(chains_case()), derived(derive(params)), state(build_lattice(params, derived)),
        interactions(params, state.surfaces, state.bodies) {
    state.bodies.place(state.particles, state.surfaces, state.box);
  }
  SimulationParams params;
  DerivedQuantities derived;
  InitialState state;
  BeadInteractions interactions;
};

void report_beads(benchmark::State& st, const BeadSetup& s) {
  const auto beads = static_cast<std::int64_t>(s.interactions.spheres().size());
  st.SetItemsProcessed(st.iterations() * beads);
  std::size_t particles = 0;
  for (std::size_t b = 2; b < s.state.bodies.size(); ++b) // bodies 0 and 1 are the walls
    particles += s.state.bodies.particles(static_cast<int>(b)).size();
  st.counters["beads"] = static_cast<double>(beads);
  st.counters["bead_particles"] = static_cast<double>(particles);
}

void BM_BeadPlaceGather(benchmark::State& st) {
  BeadSetup s;
  for (auto _ : st) {
    s.state.bodies.place(s.state.particles, s.state.surfaces, s.state.box);
    s.state.bodies.gather(s.state.particles, s.derived.mass);
    benchmark::ClobberMemory();
  }
  report_beads(st, s);
}

void BM_BeadForces(benchmark::State& st) {
  BeadSetup s;
  double t = 0.0;
  for (auto _ : st) {
    s.interactions.add_forces(t, s.state.surfaces, s.state.bodies, s.state.box);
    t += s.derived.dt.chosen;
    benchmark::ClobberMemory();
  }
  report_beads(st, s);
}

void BM_Lubrication(benchmark::State& st) {
  BeadSetup s;
  for (auto _ : st) {
    benchmark::DoNotOptimize(s.interactions.lubricate(s.derived.dt.chosen, s.state.surfaces,
                                                      s.state.bodies, s.state.box));
    benchmark::ClobberMemory();
  }
  report_beads(st, s);
}

BENCHMARK(BM_BeadPlaceGather)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BeadForces)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Lubrication)->Unit(benchmark::kMicrosecond);

} // namespace
} // namespace magsph::bench
