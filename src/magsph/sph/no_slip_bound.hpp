#pragma once
/// \file no_slip_bound.hpp
/// A bound on each fluid particle's viscous coupling to the bodies beside it (docs/MODEL.md,
/// "The no-slip coupling's bound"). Through its pairs with boundary particles, eq. (1)'s
/// viscous term pulls a fluid particle's velocity towards the bodies' with the matrix
///   B_i = sum_j c_ij (1 + d_j/d_i) e_ij e_ij^T,
///   c_ij = (D + 2) eta0 (1/d_i^2 + 1/d_j^2) |W'(r_ij)| / (r_ij m),
/// (1 + d_j/d_i, capped, is the Morris velocity's derivative with respect to v_i). Velocity
/// Verlet evaluates the forces with the half-kicked velocity, so over a step this coupling
/// maps the velocity relative to the bodies by 1 - dt B_i: beyond dt lambda_max(B_i) = 1 it
/// overshoots the bodies' velocity, and with the particle's fluid pairs beside it the step
/// can grow without bound. That happens only where a fluid particle is caught in a gap
/// narrower than the lattice spacing between two bodies at contact (docs/VALIDATION.md,
/// "Close-range interactions"). There the viscous term of every one of its boundary pairs is
/// scaled by 1 / (dt lambda_max(B_i)), on both sides of the pair, so momentum is kept; every
/// other particle keeps the factor 1, and its pairs their bits. B_i is summed for the fluid
/// particles with a bead neighbour only, over all their boundary pairs, the walls' included (a
/// bead near a wall catches fluid between the two): the walls' pairs are most of a walled
/// cell's boundary pairs, a flat wall alone catches no fluid, and visiting only the rows beside
/// a bead keeps the pass to a small part of the step.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace magsph {

/// A symmetric 3x3 matrix as xx, yy, zz, xy, xz, yz.
using Symmetric3 = std::array<double, 6>;

/// The largest eigenvalue of a symmetric 3x3 matrix (the trigonometric solution of its
/// characteristic cubic).
double largest_eigenvalue(const Symmetric3& m) noexcept;

/// The factor on a particle's boundary pairs' viscous term for its coupling \p b and the time
/// step \p dt: 1 while dt lambda_max(b) <= 1, 1 / (dt lambda_max(b)) beyond.
double no_slip_factor(const Symmetric3& b, double dt) noexcept;

/// Per-thread arrays of B for the pass that sums it (SphFluid::no_slip_bound), touched only
/// where a fluid particle has a bead neighbour: each thread sums into its own array and lists
/// the particles it touched; the pass sums the arrays in thread order for those and zeroes them
/// again, and the factors are 1 but where the last pass set them.
class NoSlipScratch {
public:
  void resize(int threads, std::size_t n);
  int threads() const noexcept { return static_cast<int>(parts_.size()); }
  Symmetric3* part(int t) noexcept { return parts_[static_cast<std::size_t>(t)].data(); }
  std::vector<std::size_t>& touched(int t) noexcept {
    return touched_[static_cast<std::size_t>(t)];
  }
  /// The particles whose factor the last pass set below 1.
  std::vector<std::size_t>& bounded() noexcept { return bounded_; }
  /// The rows that list a pair of a boundary particle and a fluid particle with a bead
  /// neighbour, found once for each build of a list (\p list and its build count \p builds):
  /// which rows they are changes only when the list does.
  std::vector<std::size_t>& rows() noexcept { return rows_; }
  /// 1 for the fluid particles with a bead neighbour at the last build of the rows, else 0.
  std::vector<std::uint8_t>& near_bead() noexcept { return near_; }
  bool rows_of(const void* list, std::int64_t builds) const noexcept {
    return list == list_ && builds == builds_;
  }
  void set_rows_of(const void* list, std::int64_t builds) noexcept {
    list_ = list;
    builds_ = builds;
  }
  /// The factor of every particle, after the pass.
  std::span<const double> factors() const noexcept { return factors_; }
  std::vector<double>& factors() noexcept { return factors_; }
  std::size_t bytes() const noexcept;

private:
  std::vector<std::vector<Symmetric3>> parts_;
  std::vector<std::vector<std::size_t>> touched_;
  std::vector<std::size_t> bounded_;
  std::vector<std::size_t> rows_;
  std::vector<std::uint8_t> near_;
  const void* list_ = nullptr;
  std::int64_t builds_ = -1;
  std::vector<double> factors_;
};

} // namespace magsph
