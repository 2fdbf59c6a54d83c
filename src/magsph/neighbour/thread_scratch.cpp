#include "magsph/neighbour/thread_scratch.hpp"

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

std::size_t ThreadScratch::bytes() const noexcept {
  std::size_t b = 0;
  for (const auto& s : scalars_)
    b += s.capacity() * sizeof(double);
  for (const auto& v : vectors_)
    b += v.capacity() * sizeof(Vec3);
  return b;
}

} // namespace magsph
