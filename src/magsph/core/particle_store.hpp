#pragma once
/// \file particle_store.hpp
/// Particle data as a structure of arrays with named fields; the index is the particle's
/// slot. Kernels receive spans of the fields they need, never the store itself.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "magsph/core/vec3.hpp"

namespace magsph {

/// What a particle is. Fluid particles move by the SPH equations; boundary particles belong
/// to a body (a wall, later a bead) and move with it.
enum class Kind : std::uint8_t { Fluid = 0, Boundary = 1 };

/// What the force pass reads of a particle's density, cached by the density pass, in one
/// 16-byte record so that a block of neighbours takes one load each for both.
struct PairFactors {
  double inv_d2 = 0.0;    ///< 1/d^2 [L^6]
  double p_over_d2 = 0.0; ///< P/d^2 [M L^5 T^-2], P the equation of state's pressure
};

/// Surface index of a fluid particle.
inline constexpr std::int32_t kNoSurface = -1;

struct ParticleStore {
  std::vector<Vec3> x;   ///< position [L]
  std::vector<Vec3> v;   ///< velocity [L T^-1] (fluid); rigid velocity of the body (boundary)
  std::vector<Vec3> a;   ///< acceleration from the last force pass [L T^-2]
  std::vector<double> d; ///< number density sum_j W_ij [L^-3]
  std::vector<PairFactors> factors; ///< 1/d^2 and P/d^2, cached by the density pass
  std::vector<double> depth;        ///< boundary particles: distance inside the body surface [L]
  std::vector<Kind> kind;
  std::vector<std::int32_t>
      surface; ///< surface (plane or sphere) of a boundary particle, kNoSurface for fluid
  std::vector<std::int64_t> id; ///< stable identity across reorderings

  std::size_t size() const noexcept { return x.size(); }

  void reserve(std::size_t n);
  /// Appends one particle; the returned slot index is its position in every array.
  std::size_t add(const Vec3& pos, const Vec3& vel, Kind k, std::int32_t surface_id, double dep);
  /// Reorders every array: slot s takes the particle now in slot order[s] (a permutation).
  void permute(std::span<const std::uint32_t> order);
  /// Bytes held by the arrays (capacity, not size).
  std::size_t bytes() const noexcept;
};

} // namespace magsph
