#pragma once
/// \file verlet_list.hpp
/// Half neighbour list (each pair once, j > i) in compressed-row form, built from a cell grid
/// at radius r_cut + skin and reused until some particle may have moved by more than skin/2.
/// Works for boxes only a few r_cut wide: neighbour cells are visited once each even when a
/// periodic direction has fewer than three cells, and pairs use the minimum image.
/// Given the particles' kinds, each row lists its fluid neighbours first and its boundary
/// neighbours after them, each part in ascending order, so that the fluid-fluid pairs of the
/// force pass run as one branch-free (vectorised) loop.

#include <cstdint>
#include <span>
#include <vector>

#include "magsph/core/box.hpp"
#include "magsph/core/particle_store.hpp"
#include "magsph/core/vec3.hpp"

namespace magsph {

class VerletList {
public:
  /// \param cutoff interaction radius [L]; \param skin extra list radius [L]
  VerletList(const Box& box, double cutoff, double skin);

  /// Rebuilds the list from the current positions with \p threads OpenMP threads
  /// (0: the OpenMP default). Without \p kind every particle counts as fluid.
  void build(std::span<const Vec3> x, int threads = 0, std::span<const Kind> kind = {});

  /// Records that no particle moved more than \p distance since the last call; the list is
  /// stale once the accumulated bound passes skin/2.
  void note_displacement(double distance) noexcept { moved_ += distance; }
  bool stale() const noexcept { return moved_ > 0.5 * skin_; }

  /// Neighbours j > i of particle i, within cutoff + skin at the last build.
  std::span<const std::uint32_t> neighbours(std::size_t i) const noexcept {
    return {index_.data() + offset_[i], index_.data() + offset_[i + 1]};
  }
  /// The fluid part of row i, then the boundary part: together neighbours(i).
  std::span<const std::uint32_t> fluid_neighbours(std::size_t i) const noexcept {
    return {index_.data() + offset_[i], index_.data() + split_[i]};
  }
  std::span<const std::uint32_t> boundary_neighbours(std::size_t i) const noexcept {
    return {index_.data() + split_[i], index_.data() + offset_[i + 1]};
  }
  /// Whether the last build was given the kinds (otherwise every row is all "fluid").
  bool split_by_kind() const noexcept { return split_by_kind_; }
  std::size_t size() const noexcept { return offset_.empty() ? 0 : offset_.size() - 1; }
  std::size_t pair_count() const noexcept { return index_.size(); }
  double cutoff() const noexcept { return cutoff_; }
  double radius() const noexcept { return cutoff_ + skin_; }
  std::int64_t builds() const noexcept { return builds_; }
  std::size_t bytes() const noexcept;

private:
  Box box_;
  double cutoff_, skin_;
  double moved_ = 0.0;
  bool split_by_kind_ = false;
  std::int64_t builds_ = 0;
  std::vector<std::uint32_t> offset_; ///< size N+1
  std::vector<std::uint32_t> index_;  ///< neighbour indices
  std::vector<std::uint32_t> split_;  ///< start of the boundary part of each row
  std::vector<std::uint32_t> cell_start_, cell_particles_, cell_of_;
};

} // namespace magsph
