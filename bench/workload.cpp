#include "workload.hpp"

#include "magsph/setup/fluid_factory.hpp"

namespace magsph::bench {

PassSetup::PassSetup(std::int64_t particles, int threads)
    : params(reference_params(particles, threads)), derived(derive(params)),
      state(reference_state(params, derived, kJitterOverDx)),
      list(state.box, derived.r_cut, params.neighbour.skin_over_dx * params.fluid.dx),
      fluid(make_sph_fluid(state.box, params, derived)) {
  scratch.resize(threads, state.particles.size());
  list.build(state.particles.x, threads, state.particles.kind);
  fluid.compute_density(list, state.particles, scratch);
}

std::size_t PassSetup::bytes() const noexcept {
  return state.particles.bytes() + list.bytes() + scratch.bytes();
}

void report(benchmark::State& st, std::size_t particles, int threads, std::size_t pairs,
            std::size_t bytes) {
  const double n = static_cast<double>(particles);
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(particles));
  st.counters["particles"] = n;
  st.counters["threads"] = threads;
  st.counters["neighbours"] = 2.0 * static_cast<double>(pairs) / n;
  st.counters["bytes_per_particle"] = static_cast<double>(bytes) / n;
}

} // namespace magsph::bench
