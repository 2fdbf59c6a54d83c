/// \file fluid_benchmarks.cpp
/// Google Benchmark cases for the SPH fluid core on the reference workload (workload.hpp).
/// Arguments: particle count (approximate: a cube of round(cbrt(N)) sites per side) and thread
/// count. items_per_second is particles (or particle-steps) per second of wall time. The
/// 5e5-particle cases are a separate registration; skip them with
///   --benchmark_filter=-/500000/
/// Setup runs only for the cases the filter selects.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <vector>

#include "cell_loop_density.hpp"
#include "cluster_pair_forces.hpp"
#include "magsph/core/error.hpp"
#include "magsph/neighbour/row_decoder.hpp"
#include "magsph/run/simulation.hpp"
#include "shared_row_forces.hpp"
#include "workload.hpp"

namespace magsph::bench {
namespace {

int thread_arg(const benchmark::State& st) {
  return static_cast<int>(st.range(1));
}

/// VerletList::build (cell grid, two-pass compressed rows) at radius r_cut + skin.
void BM_NeighbourBuild(benchmark::State& st) {
  PassSetup s(st.range(0), thread_arg(st));
  for (auto _ : st) {
    s.list.build(s.state.particles.x, s.scratch.threads(), s.state.particles.kind);
    benchmark::DoNotOptimize(s.list.pair_count());
    benchmark::ClobberMemory();
  }
  report(st, s.state.particles.size(), thread_arg(st), s.list.pair_count(), s.bytes());
}

/// The rows of the reference list decoded one after the other into one buffer, as a pass does
/// (decode_row_words): the decode's own cost, against the pass that follows it. The rows are
/// encoded here by VerletList's encode_entry.
void BM_RowDecode(benchmark::State& st) {
  PassSetup s(st.range(0), 1);
  const std::size_t n = s.state.particles.size();
  std::vector<std::uint16_t> words;
  std::vector<std::size_t> start{0};
  for (std::size_t i = 0; i < n; ++i) {
    for (const std::uint32_t j : s.list.row(i)) {
      const std::size_t at = words.size();
      words.resize(at + encoded_words(i, j));
      encode_entry(words.data() + at, i, j);
    }
    start.push_back(words.size());
  }
  std::vector<std::uint32_t> row(s.list.max_row());
  std::uint64_t check = 0;
  for (auto _ : st) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t m = decode_row_words(words.data() + start[i], words.data() + start[i + 1],
                                             static_cast<std::uint32_t>(i), row.data());
      check += m ? row[m - 1] : 0;
    }
    benchmark::DoNotOptimize(check);
  }
  report(st, n, 1, s.list.pair_count(), s.bytes());
}

/// SphFluid::compute_density: d_i = sum_j W_ij and the EOS pressure.
void BM_DensityPass(benchmark::State& st) {
  PassSetup s(st.range(0), thread_arg(st));
  for (auto _ : st) {
    s.fluid.compute_density(s.list, s.state.particles, s.scratch);
    benchmark::DoNotOptimize(s.state.particles.factors.data());
    benchmark::ClobberMemory();
  }
  report(st, s.state.particles.size(), thread_arg(st), s.list.pair_count(), s.bytes());
}

/// The same density sum from cell loops rebinned every step (cell_loop_density.hpp): the
/// alternative to the list, measured against BM_DensityPass. The list's figure excludes its
/// rebuilds (every few hundred steps here); this one includes the binning it needs each step.
void BM_DensityCellLoop(benchmark::State& st) {
  PassSetup s(st.range(0), thread_arg(st));
  CellLoopDensity cells(s.state.box, s.fluid.kernel());
  std::vector<double> d(s.state.particles.size());
  for (auto _ : st) {
    cells.compute(s.state.particles.x, d, s.scratch.threads());
    benchmark::DoNotOptimize(d.data());
    benchmark::ClobberMemory();
  }
  // The same sums as the list's pass, to round-off.
  double worst = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i)
    worst = std::max(worst, std::abs(d[i] - s.state.particles.d[i]) / s.state.particles.d[i]);
  if (worst > 1e-12)
    st.SkipWithError("cell-loop density differs from the list's");
  report(st, s.state.particles.size(), thread_arg(st), s.list.pair_count(),
         s.state.particles.bytes() + cells.bytes());
  st.counters["candidates"] = cells.candidates_per_particle();
}

/// SphFluid::compute_forces: pressure and viscous accelerations of eq. (1).
void BM_ForcePass(benchmark::State& st) {
  PassSetup s(st.range(0), thread_arg(st));
  for (auto _ : st) {
    s.fluid.compute_forces(s.list, s.state.surfaces, s.state.particles, s.scratch);
    benchmark::DoNotOptimize(s.state.particles.a.data());
    benchmark::ClobberMemory();
  }
  report(st, s.state.particles.size(), thread_arg(st), s.list.pair_count(), s.bytes());
}

/// compute_forces with the continuity equation's rate dd/dt from the same pairs
/// (fluid.density = "continuity"): what the force pass costs when it is the step's only pass.
void BM_ForcePassWithRate(benchmark::State& st) {
  PassSetup s(st.range(0), thread_arg(st));
  std::vector<double> rate(s.state.particles.size());
  for (auto _ : st) {
    s.fluid.compute_forces(s.list, s.state.surfaces, s.state.particles, s.scratch, nullptr, rate);
    benchmark::DoNotOptimize(rate.data());
    benchmark::ClobberMemory();
  }
  report(st, s.state.particles.size(), thread_arg(st), s.list.pair_count(),
         s.bytes() + rate.capacity() * sizeof(double));
}

/// The continuity force pass over rows shared by groups of st.range(1) (shared_row_forces.hpp),
/// one thread: the experiment against BM_ForcePassWithRate. The shared lists are built once
/// (not timed), as the Verlet list is; the results must be the list pass's to the bit.
void BM_ForcePassSharedRows(benchmark::State& st) {
  PassSetup s(st.range(0), 1);
  const SphFluid& fl = s.fluid;
  const double rc2 = fl.kernel().cutoff() * fl.kernel().cutoff();
  const FluidPairConstants c{
      s.state.box, fl.kernel(), 5.0 * fl.params().eta0, 1.0 / fl.params().mass, 1e-30 * rc2, 0.0};
  std::optional<SharedRowForces> made;
  try {
    made.emplace(c, static_cast<int>(st.range(1)));
  } catch (const SetupError& e) { // a build without AVX-512
    st.SkipWithError(e.what());
    return;
  }
  SharedRowForces& pairs = *made;
  ParticleStore& ps = s.state.particles;
  pairs.build(s.list, ps.x);
  std::vector<Vec3> a(ps.size());
  std::vector<double> rate(ps.size());
  for (auto _ : st) {
    pairs.compute(ps.x, ps.v, ps.factors, a, rate);
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  std::vector<double> list_rate(ps.size());
  fl.compute_forces(s.list, s.state.surfaces, ps, s.scratch, nullptr, list_rate);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    differ += a[i].x != ps.a[i].x || a[i].y != ps.a[i].y || a[i].z != ps.a[i].z ||
              rate[i] != list_rate[i];
  if (differ)
    st.SkipWithError("shared-row forces differ from the list's");
  report(st, ps.size(), 1, s.list.pair_count(), s.bytes());
  st.counters["shared_entries"] = pairs.entries_per_particle();
  st.counters["differing"] = static_cast<double>(differ);
}

/// The fluid-fluid forces over cluster pairs (cluster_pair_forces.hpp), one thread: the
/// experiment against BM_ForcePass. The cluster list is built once (not timed), as the
/// Verlet list is for BM_ForcePass; the copy into cluster order is timed.
void BM_ForcePassClusters(benchmark::State& st) {
  PassSetup s(st.range(0), 1);
  const SphFluid& f = s.fluid;
  ClusterPairForces clusters(s.state.box, f.kernel(), 5.0 * f.params().eta0, 1.0 / f.params().mass,
                             2.0 * s.params.fluid.dx,
                             s.params.neighbour.skin_over_dx * s.params.fluid.dx);
  ParticleStore& ps = s.state.particles;
  clusters.build(ps.x);
  std::vector<Vec3> a(ps.size());
  for (auto _ : st) {
    clusters.compute(ps.x, ps.v, ps.factors, a);
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  // The same accelerations as the list's pass, to round-off.
  f.compute_forces(s.list, s.state.surfaces, ps, s.scratch);
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    scale = std::max(scale, norm(ps.a[i]));
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, norm(a[i] - ps.a[i]) / scale);
  if (worst > 1e-9)
    st.SkipWithError("cluster-pair forces differ from the list's");
  report(st, ps.size(), 1, s.list.pair_count(), s.bytes());
  st.counters["candidates"] = clusters.candidates_per_particle();
  st.counters["worst_relative_difference"] = worst;
}

/// Simulation::step on exactly the workload of `magsph bench` (no position noise), after the
/// same three warm-up steps; list rebuilds happen when the skin is used up and are amortised.
void full_step(benchmark::State& st, FluidParams::Density density) {
  SimulationParams p = reference_params(st.range(0), thread_arg(st));
  p.fluid.density = density;
  const DerivedQuantities q = derive(p);
  Simulation sim(p, reference_state(p, q, 0.0));
  sim.advance(3);
  const std::int64_t builds = sim.neighbours().builds();
  for (auto _ : st) {
    sim.step();
    benchmark::DoNotOptimize(sim.particles().x.data());
    benchmark::ClobberMemory();
  }
  report(st, sim.particles().size(), sim.threads(), sim.neighbours().pair_count(), sim.bytes());
  st.counters["rebuilds_per_step"] = benchmark::Counter(
      static_cast<double>(sim.neighbours().builds() - builds), benchmark::Counter::kAvgIterations);
}
void BM_FullStep(benchmark::State& st) {
  full_step(st, FluidParams::Density::Summation);
}
/// The same with fluid.density = "continuity" (`magsph bench --continuity`): one pair pass.
void BM_FullStepContinuity(benchmark::State& st) {
  full_step(st, FluidParams::Density::Continuity);
}

/// Simulation::reorder: the Morton sort, the permutation of every particle array and the
/// list rebuild it forces (done every neighbour.reorder_every steps).
void BM_Reorder(benchmark::State& st) {
  const SimulationParams p = reference_params(st.range(0), thread_arg(st));
  Simulation sim(p, reference_state(p, derive(p), kJitterOverDx));
  for (auto _ : st) {
    sim.reorder();
    benchmark::ClobberMemory();
  }
  report(st, sim.particles().size(), sim.threads(), sim.neighbours().pair_count(), sim.bytes());
}

void add_args(benchmark::internal::Benchmark* b, std::initializer_list<std::int64_t> sizes) {
  for (const std::int64_t n : sizes)
    for (const std::int64_t t : {1, 2})
      b->Args({n, t});
  b->UseRealTime()->Unit(benchmark::kMillisecond);
}

void standard_sizes(benchmark::internal::Benchmark* b) {
  add_args(b, {20000, 100000});
}
void large_sizes(benchmark::internal::Benchmark* b) {
  add_args(b, {500000});
}

BENCHMARK(BM_NeighbourBuild)->Apply(standard_sizes);
BENCHMARK(BM_DensityPass)->Apply(standard_sizes);
BENCHMARK(BM_DensityCellLoop)->Apply(standard_sizes);
BENCHMARK(BM_ForcePass)->Apply(standard_sizes);
BENCHMARK(BM_ForcePassWithRate)->Apply(standard_sizes);
BENCHMARK(BM_RowDecode)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ForcePassSharedRows)
    ->ArgsProduct({{20000, 100000}, {0, 1, 2, 3, 4}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_ForcePassClusters)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FullStep)->Apply(standard_sizes);
BENCHMARK(BM_FullStepContinuity)->Apply(standard_sizes);
BENCHMARK(BM_Reorder)->Apply(standard_sizes);

BENCHMARK(BM_NeighbourBuild)->Apply(large_sizes);
BENCHMARK(BM_DensityPass)->Apply(large_sizes);
BENCHMARK(BM_ForcePass)->Apply(large_sizes);
BENCHMARK(BM_FullStep)->Apply(large_sizes);

} // namespace
} // namespace magsph::bench
