#pragma once
/// \file spatial_order.hpp
/// A spatial ordering of particles: cells of a given width are numbered row by row (x fastest,
/// then y, then z), and particles are sorted by their cell's number, keeping their present
/// order inside a cell. Particles close in space then sit close in memory, in a few long runs
/// of slots that the pair passes read in order, and a neighbour is never more than about four
/// planes of cells away in slots (except across a periodic face in z): with cells r_cut/2
/// wide, the list's 16-bit entries (VerletList) hold every pair without an escape in a box of
/// up to about 11 000 lattice sites a plane (the paper's cell has 83 x 83). A Morton order,
/// used before, puts neighbours nearer on average, but across the curve's large blocks tens of
/// thousands of slots apart: 6% of the entries of the paper's 6.5e5-particle cell escaped, and a
/// step took 10-20% longer (docs/PERFORMANCE.md, "Space-filling order").

#include <cstdint>
#include <span>
#include <vector>

#include "magsph/core/box.hpp"
#include "magsph/core/vec3.hpp"

namespace magsph {

/// Number of cell (i, j, k) in a grid of nx by ny cells a plane: (k ny + j) nx + i.
constexpr std::uint64_t cell_row_key(std::uint64_t i, std::uint64_t j, std::uint64_t k,
                                     std::uint64_t nx, std::uint64_t ny) noexcept {
  return (k * ny + j) * nx + i;
}

/// The new order: slot s of the reordered arrays takes the particle now in slot result[s].
/// \param cell width of the ordering cells [L], > 0; positions outside [0, L) in a
/// non-periodic direction are measured from the lowest one.
std::vector<std::uint32_t> spatial_order(const Box& box, std::span<const Vec3> x, double cell);

} // namespace magsph
