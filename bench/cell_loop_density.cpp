#include "cell_loop_density.hpp"

#include <algorithm>
#include <cmath>

#include "magsph/core/error.hpp"

namespace magsph::bench {

CellLoopDensity::CellLoopDensity(const Box& box, const QuinticKernel& kernel)
    : box_(box), kernel_(kernel) {
  for (int k = 0; k < 3; ++k) {
    if (!box.periodic(k))
      throw SetupError("CellLoopDensity: periodic boxes only");
    n_[k] = static_cast<int>(std::floor(box.length()[k] / kernel.cutoff()));
    if (n_[k] < 3)
      throw SetupError("CellLoopDensity: at least three cells a side");
    inv_size_[k] = n_[k] / box.length()[k];
  }
}

void CellLoopDensity::compute(std::span<const Vec3> x, std::span<double> d, int threads) {
  const std::size_t n = x.size();
  const std::size_t cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  // Counting sort into cells, then the coordinates in cell order.
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t c = 0;
    for (int k = 2; k >= 0; --k)
      c = c * n_[k] + std::min(static_cast<int>(x[i][k] * inv_size_[k]), n_[k] - 1);
    cell_of_[i] = static_cast<std::uint32_t>(c);
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c)
    cell_start_[c + 1] += cell_start_[c];
  order_.resize(n);
  sx_.resize(n), sy_.resize(n), sz_.resize(n), sd_.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t s = fill[cell_of_[i]]++;
      order_[s] = static_cast<std::uint32_t>(i);
      sx_[s] = x[i].x, sy_[s] = x[i].y, sz_[s] = x[i].z;
    }
  }
  const double lx = box_.length().x, ly = box_.length().y, lz = box_.length().z;
  const double ilx = 1.0 / lx, ily = 1.0 / ly, ilz = 1.0 / lz;
  const QuinticKernel kernel = kernel_;
  const double* __restrict sx = sx_.data();
  const double* __restrict sy = sy_.data();
  const double* __restrict sz = sz_.data();
  double* __restrict sd = sd_.data();
  const std::uint32_t* __restrict start = cell_start_.data();
  const int nx = n_[0], ny = n_[1], nz = n_[2];
  std::uint64_t candidates = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : candidates)
  for (std::size_t c = 0; c < cells; ++c) {
    const int cx = static_cast<int>(c % nx), cy = static_cast<int>(c / nx % ny),
              cz = static_cast<int>(c / (static_cast<std::size_t>(nx) * ny));
    std::uint32_t begin[27], end[27];
    int m = 0;
    for (int oz = -1; oz <= 1; ++oz)
      for (int oy = -1; oy <= 1; ++oy)
        for (int ox = -1; ox <= 1; ++ox) {
          const std::size_t nc =
              (static_cast<std::size_t>((cz + oz + nz) % nz) * ny + (cy + oy + ny) % ny) * nx +
              (cx + ox + nx) % nx;
          begin[m] = start[nc], end[m] = start[nc + 1];
          candidates += static_cast<std::uint64_t>(end[m] - begin[m]) * (start[c + 1] - start[c]);
          ++m;
        }
    for (std::uint32_t i = start[c]; i < start[c + 1]; ++i) {
      const double xi = sx[i], yi = sy[i], zi = sz[i];
      double di = 0.0;
      for (int q = 0; q < 27; ++q) {
        const std::uint32_t b = begin[q], e = end[q];
#pragma omp simd reduction(+ : di)
        for (std::uint32_t j = b; j < e; ++j) {
          double rx = xi - sx[j], ry = yi - sy[j], rz = zi - sz[j];
          rx -= lx * std::nearbyint(rx * ilx);
          ry -= ly * std::nearbyint(ry * ily);
          rz -= lz * std::nearbyint(rz * ilz);
          di += kernel.value(std::sqrt(rx * rx + ry * ry + rz * rz));
        }
      }
      sd[i] = di;
    }
  }
  for (std::size_t s = 0; s < n; ++s)
    d[order_[s]] = sd_[s];
  candidates_ = static_cast<double>(candidates) / static_cast<double>(n);
}

std::size_t CellLoopDensity::bytes() const noexcept {
  const auto u = [](const std::vector<std::uint32_t>& v) { return v.capacity() * 4; };
  const auto f = [](const std::vector<double>& v) { return v.capacity() * 8; };
  return u(cell_start_) + u(cell_of_) + u(order_) + f(sx_) + f(sy_) + f(sz_) + f(sd_);
}

} // namespace magsph::bench
