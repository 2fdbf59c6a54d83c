#pragma once
/// \file shared_row_forces.hpp
/// An experiment for the continuity force pass, kept for the benchmark that measures it
/// (docs/PERFORMANCE.md, "Where the time goes"): the rows of the half list taken G at a time,
/// i0 .. i0 + G - 1, over one shared list, the union of their entries above i0 + G - 1; the
/// pairs inside the group come first, from the rows' own lists. Each block of eight shared j
/// is loaded once for the G rows and each j's record is read and written once for its G
/// pairs, where the list's pass does both once per pair. A j beyond the cut-off of one of the
/// rows adds an exact zero to it, and every shared j lies above all G rows, so each pair is
/// counted once; summed and scattered in the same order per address, the accelerations and
/// rates are those of SphFluid::compute_forces with a density rate, to the bit. Group 0 is
/// group 1 with each row decoded from the list as the pass does (VerletList::decode_row) instead
/// of read from a 32-bit copy: the decode's cost. The pair kernel is pair_lanes.hpp's.
/// Fluid only, the literal viscous term, a periodic box, one thread, AVX-512 builds.

#include <cstdint>
#include <span>
#include <vector>

#include "magsph/core/particle_store.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "magsph/sph/fluid_pair_term.hpp"

namespace magsph::bench {

class SharedRowForces {
public:
  static constexpr int kMaxGroup = 4;

  /// \param group rows per shared list, 1 to kMaxGroup, or 0 (above)
  SharedRowForces(const FluidPairConstants& c, int group);

  /// The shared lists from the list's rows (every particle fluid); not timed.
  void build(const VerletList& list, std::span<const Vec3> x);

  /// a and dd/dt (overwritten) as SphFluid::compute_forces gives them with density_rate.
  void compute(std::span<const Vec3> x, std::span<const Vec3> v, std::span<const PairFactors> f,
               std::span<Vec3> a, std::span<double> rate) const;

  /// Shared entries per particle (each shared list counted once for its G rows).
  double entries_per_particle() const noexcept;

private:
  template <int G, bool Decode>
  void compute_groups(const Vec3* x, const Vec3* v, const PairFactors* f, Vec3* a, double* rate,
                      bool wrapped) const;

  FluidPairConstants c_;
  const VerletList* list_ = nullptr;
  int group_;
  double radius_ = 0.0;
  std::size_t n_ = 0, groups_ = 0;
  std::vector<std::uint32_t> start_, entry_; ///< group g: entry_[start_[g] .. start_[g+1])
  std::vector<std::uint32_t> inner_start_,
      inner_;                                    ///< pairs inside group g, as (row, j) in row order
  std::vector<std::vector<std::uint32_t>> tail_; ///< the rows after the last whole group
};

} // namespace magsph::bench
