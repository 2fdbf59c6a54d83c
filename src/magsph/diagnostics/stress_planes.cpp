#include "magsph/diagnostics/stress_planes.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "magsph/core/error.hpp"

namespace magsph {

double plane_height(const Simulation& sim, int k, int planes) {
  const double rc = sim.derived().r_cut, lz = sim.params().box.lz;
  return planes == 1 ? 0.5 * lz : rc + k * (lz - 2.0 * rc) / (planes - 1);
}

PlaneStress plane_stress(const Simulation& sim, int planes) {
  const SimulationParams& prm = sim.params();
  if (prm.box.kind != BoxParams::Kind::Walls)
    throw SetupError("plane_stress: the box has no walls");
  if (prm.flow.shear_rate == 0.0)
    throw SetupError("plane_stress: no shear rate to scale the stress by");
  if (planes < 1)
    throw SetupError("plane_stress: at least one plane is needed");
  const VerletList& list = sim.neighbours();
  if (!list.split_by_kind())
    throw SetupError("plane_stress: the neighbour list was built without kinds");
  const double rc = sim.derived().r_cut;
  const ParticleStore& s = sim.particles();
  const std::size_t n = s.size();
  // The planes used: of the requested ones, those with no boundary particle within r_cut (its
  // wall or bead pairs across the plane follow the no-slip rule, not eq. (1) between fluid
  // particles), in increasing z.
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  PlaneStress out;
  std::vector<double> z0;
  std::vector<std::size_t> used; // index among the requested planes of each z0
  for (int k = 0; k < planes; ++k) {
    const double z = plane_height(sim, k, planes);
    bool clear = true;
    for (std::size_t i = 0; i < n && clear; ++i)
      clear = s.kind[i] != Kind::Boundary || std::abs(s.x[i].z - z) >= rc;
    if (clear) {
      z0.push_back(z);
      used.push_back(static_cast<std::size_t>(k));
    }
  }
  out.planes = static_cast<int>(z0.size());
  out.pressure_at.assign(static_cast<std::size_t>(planes), kNaN);
  out.viscous_at.assign(static_cast<std::size_t>(planes), kNaN);
  if (z0.empty()) {
    out.pressure = out.viscous = kNaN;
    return out;
  }

  const SphFluid& fluid = sim.fluid();
  // Per-thread sums, added in thread order afterwards: with the static schedule each thread
  // sums the same particles every time, so a resumed run writes the same digits.
  const int threads = sim.threads();
  std::vector<std::vector<double>> parts(static_cast<std::size_t>(threads),
                                         std::vector<double>(2 * z0.size(), 0.0));
#pragma omp parallel num_threads(threads)
  {
    std::vector<double>& local = parts[static_cast<std::size_t>(omp_get_thread_num())];
    std::vector<std::uint32_t> row(list.max_row());
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (s.kind[i] != Kind::Fluid)
        continue;
      list.decode_row(i, row.data());
      const std::size_t m = list.fluid_count(i);
      for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t j = row[k];
        const double zi = s.x[i].z, zj = s.x[j].z;
        // The planes with z_lower < z0 <= z_upper, as in the script.
        const auto first = std::upper_bound(z0.begin(), z0.end(), std::min(zi, zj));
        const auto last = std::upper_bound(z0.begin(), z0.end(), std::max(zi, zj));
        if (first == last)
          continue;
        const PairForce f = fluid.fluid_pair_force(s, i, j);
        // The force on the lower particle from the upper one.
        const double sign = zi < zj ? 1.0 : -1.0;
        for (auto it = first; it != last; ++it) {
          const auto plane = static_cast<std::size_t>(it - z0.begin());
          local[2 * plane] += sign * f.pressure.x;
          local[2 * plane + 1] += sign * f.viscous.x;
        }
      }
    }
  }

  const double scale = prm.fluid.eta0 * prm.flow.shear_rate * prm.box.lx * prm.box.ly;
  double sp = 0.0, sv = 0.0; // summed as before the per-plane parts, for the same digits
  for (std::size_t k = 0; k < z0.size(); ++k) {
    double pk = 0.0, vk = 0.0;
    for (const std::vector<double>& local : parts) {
      sp += local[2 * k], sv += local[2 * k + 1];
      pk += local[2 * k], vk += local[2 * k + 1];
    }
    out.pressure_at[used[k]] = pk / scale;
    out.viscous_at[used[k]] = vk / scale;
  }
  out.pressure = sp / (out.planes * scale);
  out.viscous = sv / (out.planes * scale);
  return out;
}

} // namespace magsph
