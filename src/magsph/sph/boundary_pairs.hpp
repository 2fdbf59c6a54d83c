#pragma once
/// \file boundary_pairs.hpp
/// The force pass's pairs with a boundary particle on either side (sph_fluid.cpp): eq. (1)
/// between a fluid particle and a wall's or bead's boundary particle with the Morris no-slip
/// velocity on the boundary side (docs/MODEL.md, "No-slip boundaries", "Curved surfaces",
/// "Rotating bodies"), with the continuity equation's and the concentration gradient's pair
/// terms when asked for, and the background pressure between the boundary particles of two
/// bodies ("Background pressure between bodies"). The pairs of fluid particles with plane
/// walls take AVX-512 lanes where built (wall_pair_lanes.hpp), every other pair the scalar
/// loop; both give the same bits.

#include <cstddef>
#include <cstdint>
#include <span>

#include "magsph/core/body.hpp"
#include "magsph/core/box.hpp"
#include "magsph/core/particle_store.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "magsph/sph/fluid_pair_term.hpp"
#include "magsph/sph/quintic_kernel.hpp"
#include "magsph/sph/wall_pair_lanes.hpp"

namespace magsph {

/// What the Morris velocity of boundary particle \p boundary seen by fluid particle \p fluid is
/// made of: the fluid particle's separation from the body's origin, its distance outside the
/// surface d_i and the boundary particle's depth behind the tangent plane at the surface point
/// nearest it d_j (docs/MODEL.md, "Curved surfaces").
struct MorrisDepths {
  Vec3 sep_fluid;
  double d_fluid, d_boundary;
};
MorrisDepths morris_depths(const Box& box, const BodyGeometry& body, const ParticleStore& s,
                           std::size_t fluid, std::size_t boundary) noexcept;

namespace detail {

/// The options of a force pass that its boundary pairs take (SphFluid::compute_forces).
struct BoundaryPairOptions {
  double max_ratio = 1.0;    ///< cap of d_j/d_i in the Morris velocity
  bool rigid = true;         ///< no_slip_rigid
  double p_background = 0.0; ///< the background pressure between bodies; 0: none
  bool wall_lanes = true;    ///< plane walls' pairs in AVX-512 lanes, where built
};

/// Where one thread's pairs go: its copies of the accelerations, of grad C (null without it)
/// and of the rate (null without it); 1/d of every particle (grad C only) and the no-slip
/// bound's factors (null without them).
struct BoundaryPairOutputs {
  Vec3* out = nullptr;
  Vec3* gradient = nullptr;
  double* rate = nullptr;
  const double* inv_d = nullptr;
  const double* bounded = nullptr;
};

/// The pairs of one row with a boundary particle on either side, for every row of a pass.
class BoundaryPairs {
public:
  BoundaryPairs(const FluidPairConstants& c, std::span<const BodyGeometry> surfaces,
                const ParticleStore& s, const VerletList& list,
                const BoundaryPairOptions& options) noexcept;

  /// Adds the pairs of row i with entries [m_fluid, m_end) of its decoded \p row to i's sums
  /// (\p fi, \p ri, \p gi) and each one's opposite to j's entries of \p o. A boundary row's
  /// boundary neighbours (after its fluid ones) count only where they belong to another body;
  /// most are of the same wall or bead and are skipped before any geometry. Out of line, so
  /// that the fluid rows' loop stays the compact loop it is (docs/PERFORMANCE.md, "The wall
  /// pairs in registers").
  [[gnu::noinline]] void row(std::size_t i, std::span<const std::uint32_t> row, std::size_t m_fluid,
                             std::size_t m_end, const BoundaryPairOutputs& o, Vec3& fi, double& ri,
                             Vec3& gi) const;

private:
  /// v_i - v_j of a fluid-boundary pair, with the Morris velocity on the boundary side.
  Vec3 relative_velocity(std::size_t i, std::size_t j) const noexcept;
  /// Pair (i, j), j one of i's listed neighbours, added as row() says.
  void pair(std::size_t i, Vec3 xi, bool fluid_i, double inv_di2, std::uint32_t j,
            const BoundaryPairOutputs& o, Vec3& fi, double& ri, Vec3& gi) const;

  FluidPairConstants c_;
  std::span<const BodyGeometry> surfaces_;
  const ParticleStore& s_;
  const VerletList& list_;
  BoundaryPairOptions options_;
  double rc2_;
#if MAGSPH_LANE_GATHER
  WallLaneConstants wall_;
#endif
};

} // namespace detail
} // namespace magsph
