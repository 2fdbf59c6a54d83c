#pragma once
/// \file verlet_list.hpp
/// Half neighbour list (each pair once, j > i) in compressed-row form, built from a cell grid
/// at radius r_cut + skin and reused until some particle may have moved by more than skin/2.
/// Works for boxes only a few r_cut wide: neighbour cells are visited once each even when a
/// periodic direction has few cells, and pairs use the minimum image.
/// Given the particles' kinds, each row lists its fluid neighbours first and its boundary
/// neighbours after them, each part in ascending order, so that the fluid-fluid pairs of the
/// force pass run as one branch-free (vectorised) loop.
/// Storage: each entry is j - i in 16 bits; a neighbour 65536 or more slots away (none once
/// the particles are in spatial_order in a box of up to about 11 000 lattice sites a plane,
/// except across a periodic face in z) takes an escape 0 and the index in two more 16-bit
/// words. About 2 bytes an entry instead of 4; decode_row() expands a row for the passes
/// (row_decoder.hpp).

#include <cstdint>
#include <span>
#include <vector>

#include "magsph/core/box.hpp"
#include "magsph/core/particle_store.hpp"
#include "magsph/core/vec3.hpp"
#include "magsph/neighbour/row_decoder.hpp"

namespace magsph {

class VerletList {
public:
  /// \param cutoff interaction radius [L]; \param skin extra list radius [L]
  VerletList(const Box& box, double cutoff, double skin);

  /// Rebuilds the list from the current positions with \p threads OpenMP threads
  /// (0: the OpenMP default). Without \p kind every particle counts as fluid.
  void build(std::span<const Vec3> x, int threads = 0, std::span<const Kind> kind = {});

  /// Records one step's motion: no particle moved more than \p absolute, nor more than
  /// \p deviation beyond the reference motion (reference_shear.hpp), whose rate times the
  /// step is \p rate_dt.
  void note_motion(double absolute, double deviation, double rate_dt) noexcept {
    moved_ += absolute, deviated_ += deviation, sheared_ += rate_dt;
  }
  /// A motion with no reference (a displacement that is all deviation: particle shifting).
  void note_displacement(double distance) noexcept { note_motion(distance, distance, 0.0); }
  /// Whether a pair that was not listed may have come within the cut-off; two bounds, and the
  /// list is stale only when both fail. With A the summed absolute bound, two particles
  /// approach by at most 2A. With D the summed deviation and G the summed rate_dt since the
  /// build, a pair's distance along the walls' normal changes by at most 2D, and the shear moves
  /// a pair less than r_cut + 4D apart in that direction by at most (r_cut + 4D) G, so the list
  /// is also safe while 2D + (r_cut + 4D) G <= skin (docs/MODEL.md, "Neighbour search").
  bool stale() const noexcept {
    return moved_ > 0.5 * skin_ && 2.0 * deviated_ + (cutoff_ + 4.0 * deviated_) * sheared_ > skin_;
  }

  /// Writes the neighbours j > i of particle i (within cutoff + skin at the last build) to
  /// \p out, which holds at least max_row() entries: the fluid_count(i) fluid neighbours
  /// first, then the boundary ones. Returns the row's length.
  std::size_t decode_row(std::size_t i, std::uint32_t* out) const noexcept {
    return decode_row_words(index_.data() + offset_[i], index_.data() + offset_[i + 1],
                            static_cast<std::uint32_t>(i), out);
  }
  /// Row i decoded into a new vector (tests, diagnostics; the passes use decode_row).
  std::vector<std::uint32_t> row(std::size_t i) const;
  /// Number of fluid neighbours at the head of row i.
  std::size_t fluid_count(std::size_t i) const noexcept { return fluid_count_[i]; }
  /// False when row i has no boundary neighbours; true when it may have some (its words hold
  /// more than its fluid entries: boundary entries, or escapes), known without decoding it.
  bool may_list_boundary(std::size_t i) const noexcept {
    return offset_[i + 1] - offset_[i] > fluid_count_[i];
  }
  /// The longest row.
  std::size_t max_row() const noexcept { return max_row_; }
  /// Bounds (team + 1, from 0 to size()) that cut the rows into \p team contiguous ranges of
  /// equal work, a row counted as its entries plus kRowCost: a half list lists each pair in the
  /// row of its lower index, so the even split gives the first thread the pairs across the
  /// middle of the order and across the periodic faces (ThreadScratch::set_split). Entries, not
  /// words: the pairs across a periodic face are escapes of three words each, all in the first
  /// thread's rows, and counted as words they had left it 5% fewer pairs than the second in
  /// the 10^5-particle bench.
  std::vector<std::size_t> balanced_split(int team) const;
  /// A row's fixed cost in the passes (decode, set-up, sums), in entries of the list.
  static constexpr std::size_t kRowCost = 6;
  /// Whether the last build was given the kinds (otherwise every row is all "fluid").
  bool split_by_kind() const noexcept { return split_by_kind_; }
  /// Whether the last build was given a boundary particle (false without the kinds): when it
  /// was given the kinds and none, no row lists a boundary neighbour and there is no boundary
  /// density to sum.
  bool has_boundary() const noexcept { return has_boundary_; }
  std::size_t size() const noexcept { return offset_.empty() ? 0 : offset_.size() - 1; }
  std::size_t pair_count() const noexcept { return pairs_; }
  double cutoff() const noexcept { return cutoff_; }
  double radius() const noexcept { return cutoff_ + skin_; }
  std::int64_t builds() const noexcept { return builds_; }
  std::size_t bytes() const noexcept;

private:
  Box box_;
  double cutoff_, skin_;
  double moved_ = 0.0, deviated_ = 0.0, sheared_ = 0.0;
  bool split_by_kind_ = false;
  bool has_boundary_ = false;
  std::int64_t builds_ = 0;
  std::size_t pairs_ = 0, max_row_ = 0;
  std::vector<std::uint32_t> offset_;      ///< size N+1, in 16-bit words
  std::vector<std::uint16_t> index_;       ///< encoded rows
  std::vector<std::uint16_t> fluid_count_; ///< fluid neighbours at the head of each row
};

} // namespace magsph
