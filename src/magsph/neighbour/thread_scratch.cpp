#include "magsph/neighbour/thread_scratch.hpp"

#include <algorithm>

#include "magsph/core/error.hpp"

namespace magsph {

void ThreadScratch::resize(int threads, std::size_t n) {
  threads_ = threads < 1 ? 1 : threads;
  scalars_.resize(threads_ - 1);
  vectors_.resize(threads_ - 1);
  for (auto& s : scalars_)
    s.assign(n, 0.0);
  for (auto& v : vectors_)
    v.assign(n, Vec3{});
}

void ThreadScratch::set_split(std::vector<std::size_t> bounds) {
  if (!bounds.empty() &&
      (bounds.size() < 2 || bounds.front() != 0 || !std::is_sorted(bounds.begin(), bounds.end())))
    throw SetupError("ThreadScratch::set_split: the bounds must ascend from 0");
  split_ = std::move(bounds);
}

std::size_t ThreadScratch::bytes() const noexcept {
  std::size_t b = 0;
  for (const auto& s : scalars_)
    b += s.capacity() * sizeof(double);
  for (const auto& v : vectors_)
    b += v.capacity() * sizeof(Vec3);
  return b;
}

} // namespace magsph
