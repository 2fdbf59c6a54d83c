#pragma once
/// \file cell_loop_density.hpp
/// The alternative to the Verlet list, kept for the benchmark that measured the choice
/// (docs/PERFORMANCE.md, "Cell loops or lists"): the density sum computed straight from a cell
/// grid, rebinned every step. Particles are counting-sorted into cells at least r_cut wide
/// and copied into coordinate arrays (x, y, z apart); each particle then sums W over the 27
/// cells around its own, each a contiguous range, in a vector loop without gathers or
/// scatters (a full stencil: every pair twice, no write to j). Periodic boxes with at least
/// three cells a side only.

#include <cstdint>
#include <span>
#include <vector>

#include "magsph/core/box.hpp"
#include "magsph/core/vec3.hpp"
#include "magsph/sph/quintic_kernel.hpp"

namespace magsph::bench {

class CellLoopDensity {
public:
  CellLoopDensity(const Box& box, const QuinticKernel& kernel);

  /// d_i = sum_j W(r_ij), self included, for every particle, with \p threads threads.
  void compute(std::span<const Vec3> x, std::span<double> d, int threads);

  /// Candidate pairs per particle in the last call (27 cells' worth).
  double candidates_per_particle() const noexcept { return candidates_; }
  std::size_t bytes() const noexcept;

private:
  Box box_;
  QuinticKernel kernel_;
  int n_[3]{};
  double inv_size_[3]{};
  double candidates_ = 0.0;
  std::vector<std::uint32_t> cell_start_, cell_of_, order_;
  std::vector<double> sx_, sy_, sz_, sd_;
};

} // namespace magsph::bench
