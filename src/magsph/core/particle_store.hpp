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

/// Surface index of a fluid particle.
inline constexpr std::int32_t kNoSurface = -1;

struct ParticleStore {
  std::vector<Vec3> x;        ///< position [L]
  std::vector<Vec3> v;        ///< velocity [L T^-1] (fluid); rigid velocity of the body (boundary)
  std::vector<Vec3> a;        ///< acceleration from the last force pass [L T^-2]
  std::vector<double> d;      ///< number density sum_j W_ij [L^-3]
  std::vector<double> p;      ///< pressure [M L^-1 T^-2]
  std::vector<double> inv_d2; ///< 1/d^2 [L^6], cached by the density pass for the force pass
  std::vector<double> depth;  ///< boundary particles: distance inside the body surface [L]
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
