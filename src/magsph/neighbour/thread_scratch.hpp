#pragma once
/// \file thread_scratch.hpp
/// Per-thread accumulation arrays for half-list pair loops. A pair (i, j) writes to both i and
/// j, so threads other than the first accumulate into private arrays that are summed into the
/// result afterwards: no atomics, no false sharing, and a fixed summation order for a fixed
/// thread count (runs are reproducible bit for bit at the same thread count).
/// Thread t takes the contiguous rows rows(n, t, team) of a pass: the split set by set_split
/// (Simulation sets the list's balanced split, VerletList::balanced_split), or the even
/// thread_rows. With a half list (j > i) it writes no index below its first row, so a private
/// array is nonzero, and is reduced, only from there.

#include <cstddef>
#include <utility>
#include <vector>

#include "magsph/core/vec3.hpp"

namespace magsph {

/// The rows [first, last) of \p n that thread \p t of a team of \p team takes in a pair pass:
/// contiguous, ascending in t, sizes differing by at most one (the earlier threads taking the
/// extra rows).
inline std::pair<std::size_t, std::size_t> thread_rows(std::size_t n, int t, int team) noexcept {
  const auto parts = static_cast<std::size_t>(team), k = static_cast<std::size_t>(t);
  const std::size_t size = n / parts, extra = n % parts;
  const std::size_t first = k * size + (k < extra ? k : extra);
  return {first, first + size + (k < extra ? 1 : 0)};
}

class ThreadScratch {
public:
  /// Arrays for \p threads - 1 helper threads, \p n particles each.
  void resize(int threads, std::size_t n);
  int threads() const noexcept { return threads_; }

  /// The rows [first, last) of \p n that thread \p t of a team of \p team takes: those of
  /// the split when it was set for this team and n rows, thread_rows otherwise.
  std::pair<std::size_t, std::size_t> rows(std::size_t n, int t, int team) const noexcept {
    if (split_.size() == static_cast<std::size_t>(team) + 1 && split_.back() == n)
      return {split_[static_cast<std::size_t>(t)], split_[static_cast<std::size_t>(t) + 1]};
    return thread_rows(n, t, team);
  }
  /// Sets the split: team + 1 ascending bounds from 0 to n (empty: the even split).
  void set_split(std::vector<std::size_t> bounds);
  const std::vector<std::size_t>& split() const noexcept { return split_; }

  /// Destination of thread t: the result itself for t = 0, a private array otherwise.
  double* scalar(int t, double* result) noexcept {
    return t == 0 ? result : scalars_[t - 1].data();
  }
  Vec3* vector(int t, Vec3* result) noexcept { return t == 0 ? result : vectors_[t - 1].data(); }

  /// Helper-thread arrays, for zeroing and reduction inside a parallel region.
  std::vector<std::vector<double>>& scalars() noexcept { return scalars_; }
  std::vector<std::vector<Vec3>>& vectors() noexcept { return vectors_; }

  std::size_t bytes() const noexcept;

private:
  int threads_ = 1;
  std::vector<std::size_t> split_;
  std::vector<std::vector<double>> scalars_;
  std::vector<std::vector<Vec3>> vectors_;
};

} // namespace magsph
