#include "magsph/neighbour/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "magsph/core/error.hpp"

namespace magsph {
namespace {

/// Spreads the low 21 bits of v so that two zero bits follow each one.
std::uint64_t spread3(std::uint64_t v) noexcept {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

} // namespace

std::uint64_t morton_key(std::uint32_t i, std::uint32_t j, std::uint32_t k) noexcept {
  return spread3(i) | spread3(j) << 1 | spread3(k) << 2;
}

std::vector<std::uint32_t> spatial_order(const Box& box, std::span<const Vec3> x, double cell) {
  if (!(cell > 0.0))
    throw SetupError("spatial_order: the cell width must be > 0");
  const std::size_t n = x.size();
  Vec3 lo{};
  for (int d = 0; d < 3; ++d) {
    if (box.periodic(d) || n == 0)
      continue;
    double mn = std::numeric_limits<double>::max();
    for (const Vec3& p : x)
      mn = std::min(mn, p[d]);
    lo[d] = mn;
  }
  constexpr double kMaxCoord = (1 << 21) - 1;
  const auto coord = [&](const Vec3& p, int d) {
    const double c = std::floor((p[d] - lo[d]) / cell);
    return static_cast<std::uint32_t>(std::clamp(c, 0.0, kMaxCoord));
  };
  std::vector<std::uint64_t> key(n);
  for (std::size_t s = 0; s < n; ++s)
    key[s] = morton_key(coord(x[s], 0), coord(x[s], 1), coord(x[s], 2));
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return order;
}

} // namespace magsph
