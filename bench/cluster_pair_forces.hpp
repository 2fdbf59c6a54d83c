#pragma once
/// \file cluster_pair_forces.hpp
/// An experiment for the force pass, kept for the benchmark that measures it
/// (docs/PERFORMANCE.md, "Where the time goes"): the fluid-fluid pressure and viscous forces
/// of eq. (1) computed over pairs of clusters instead of a per-particle list. Particles are
/// binned into cells about 2 dx wide and each cell is cut into clusters of 8 (padded), stored
/// as structure of arrays in cluster order; a half list of cluster pairs whose bounding boxes
/// come within r_cut + skin is built once. The kernel takes each i of cluster I in turn and
/// the 8 j of cluster J as one vector of contiguous loads, masked by the cut-off: no gathers,
/// and the writes to j are one vector store per cluster pair. Periodic boxes with at least
/// three cells a side, fluid only, one thread.

#include <cstdint>
#include <span>
#include <vector>

#include "magsph/core/box.hpp"
#include "magsph/core/particle_store.hpp"
#include "magsph/core/vec3.hpp"
#include "magsph/sph/quintic_kernel.hpp"

namespace magsph::bench {

class ClusterPairForces {
public:
  static constexpr int kWidth = 8; ///< particles per cluster

  /// \param visc (D + 2) eta0; \param inv_m 1 / particle mass; \param cell about 2 dx [L]
  ClusterPairForces(const Box& box, const QuinticKernel& kernel, double visc, double inv_m,
                    double cell, double skin);

  /// Bins the particles, builds the clusters and the cluster-pair list.
  void build(std::span<const Vec3> x);

  /// The fluid-fluid accelerations of eq. (1) into \p a (overwritten), from the positions,
  /// velocities, 1/d^2 and P/d^2 of the particles (in their own order).
  void compute(std::span<const Vec3> x, std::span<const Vec3> v, std::span<const PairFactors> f,
               std::span<Vec3> a);

  /// Particle pairs evaluated (masked lanes included) per particle, both directions counted.
  double candidates_per_particle() const noexcept;
  std::size_t cluster_pairs() const noexcept { return pair_j_.size(); }

private:
  Box box_;
  QuinticKernel kernel_;
  double visc_, inv_m_, cell_, skin_;
  std::size_t particles_ = 0, clusters_ = 0;
  std::vector<std::int64_t> slot_of_; ///< slot (8 * cluster + lane) of each particle
  std::vector<double> real_;          ///< per slot: 1 for a particle, 0 for padding (the lane mask)
  std::vector<std::uint32_t> pair_start_, pair_j_; ///< half list: J >= I for each cluster I
  std::vector<double> sx_, sy_, sz_, svx_, svy_, svz_, sp_, sd_, sax_, say_, saz_;
};

} // namespace magsph::bench
