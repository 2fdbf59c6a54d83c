#pragma once
/// \file spatial_order.hpp
/// A space-filling (Morton, Z-order) ordering of particles: cells of a given width are
/// numbered by interleaving the bits of their coordinates, and particles are sorted by their
/// cell's number, keeping their present order inside a cell. Particles close in space then
/// sit close in memory, so the pair passes read their neighbours from cache.

#include <cstdint>
#include <span>
#include <vector>

#include "magsph/core/box.hpp"
#include "magsph/core/vec3.hpp"

namespace magsph {

/// Morton number of cell (i, j, k), each coordinate below 2^21.
std::uint64_t morton_key(std::uint32_t i, std::uint32_t j, std::uint32_t k) noexcept;

/// The new order: slot s of the reordered arrays takes the particle now in slot result[s].
/// \param cell width of the ordering cells [L], > 0; positions outside [0, L) in a
/// non-periodic direction are measured from the lowest one.
std::vector<std::uint32_t> spatial_order(const Box& box, std::span<const Vec3> x, double cell);

} // namespace magsph
