#include "magsph/neighbour/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "magsph/core/error.hpp"

namespace magsph {

std::vector<std::uint32_t> spatial_order(const Box& box, std::span<const Vec3> x, double cell) {
  if (!(cell > 0.0))
    throw SetupError("spatial_order: the cell width must be > 0");
  const std::size_t n = x.size();
  // Cells from 0 to L in a periodic direction, from the lowest to the highest particle in the
  // others.
  Vec3 lo{}, hi = box.length();
  for (int d = 0; d < 3; ++d) {
    if (box.periodic(d) || n == 0)
      continue;
    double mn = std::numeric_limits<double>::max(), mx = std::numeric_limits<double>::lowest();
    for (const Vec3& p : x)
      mn = std::min(mn, p[d]), mx = std::max(mx, p[d]);
    lo[d] = mn, hi[d] = mx;
  }
  constexpr double kMaxCoord = (1 << 20) - 1;
  const auto coord = [&](double v, int d) {
    return static_cast<std::uint64_t>(std::clamp(std::floor((v - lo[d]) / cell), 0.0, kMaxCoord));
  };
  const std::uint64_t nx = coord(hi.x, 0) + 1, ny = coord(hi.y, 1) + 1;
  std::vector<std::uint64_t> key(n);
  for (std::size_t s = 0; s < n; ++s)
    key[s] = cell_row_key(coord(x[s].x, 0), coord(x[s].y, 1), coord(x[s].z, 2), nx, ny);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return order;
}

} // namespace magsph
