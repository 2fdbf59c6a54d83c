#include "magsph/neighbour/verlet_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <omp.h>

#include "magsph/core/error.hpp"

namespace magsph {
namespace {

/// The cell grid covering the particles: cells at least `radius` wide.
struct Grid {
  std::array<int, 3> n{1, 1, 1};
  Vec3 lo{}, inv_size{};

  int cell_coord(const Vec3& x, int k) const noexcept {
    const int c = static_cast<int>((x[k] - lo[k]) * inv_size[k]);
    return std::clamp(c, 0, n[k] - 1);
  }
  std::uint32_t cell(const Vec3& x) const noexcept {
    return static_cast<std::uint32_t>((cell_coord(x, 2) * n[1] + cell_coord(x, 1)) * n[0] +
                                      cell_coord(x, 0));
  }
};

Grid make_grid(const Box& box, std::span<const Vec3> x, double radius) {
  Grid g;
  for (int k = 0; k < 3; ++k) {
    double lo = 0.0, extent = box.length()[k];
    if (!box.periodic(k)) {
      double mn = std::numeric_limits<double>::max(), mx = std::numeric_limits<double>::lowest();
      for (const auto& p : x)
        mn = std::min(mn, p[k]), mx = std::max(mx, p[k]);
      if (x.empty())
        mn = mx = 0.0;
      lo = mn;
      extent = std::max(mx - mn, radius) * (1.0 + 1e-12) + 1e-300;
    }
    const double cells = std::floor(extent / radius);
    g.n[k] = static_cast<int>(std::clamp(cells, 1.0, 1024.0));
    g.lo[k] = lo;
    g.inv_size[k] = g.n[k] / extent;
  }
  return g;
}

/// The distinct neighbouring cell coordinates of c along one direction.
int neighbour_coords(int c, int n, bool periodic, std::array<int, 3>& out) {
  int count = 0;
  for (int o = -1; o <= 1; ++o) {
    int q = c + o;
    if (periodic)
      q = (q + n) % n;
    else if (q < 0 || q >= n)
      continue;
    if (std::find(out.begin(), out.begin() + count, q) == out.begin() + count)
      out[count++] = q;
  }
  return count;
}

} // namespace

VerletList::VerletList(const Box& box, double cutoff, double skin)
    : box_(box), cutoff_(cutoff), skin_(skin) {
  if (!(cutoff > 0.0) || !(skin >= 0.0))
    throw SetupError("VerletList: cutoff must be > 0 and skin >= 0");
}

void VerletList::build(std::span<const Vec3> x, int threads, std::span<const Kind> kind) {
  if (threads <= 0)
    threads = omp_get_max_threads();
  const std::size_t n = x.size();
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw SetupError("VerletList: too many particles for 32-bit indices");
  if (!kind.empty() && kind.size() != n)
    throw SetupError("VerletList: one kind per particle expected");
  const double r_list = radius();
  const Grid g = make_grid(box_, x, r_list);
  const std::size_t n_cells = static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2];

  // Counting sort of the particles into cells.
  cell_of_.resize(n);
  cell_start_.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    ++cell_start_[(cell_of_[i] = g.cell(x[i])) + 1];
  for (std::size_t c = 0; c < n_cells; ++c)
    cell_start_[c + 1] += cell_start_[c];
  cell_particles_.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      cell_particles_[fill[cell_of_[i]]++] = std::uint32_t(i);
  }

  const double r2 = r_list * r_list;
  // visit(i, f) calls f(j) for every j > i within r_list.
  auto visit = [&](std::size_t i, auto&& f) {
    const Vec3& xi = x[i];
    std::array<int, 3> cx{}, cy{}, cz{};
    const int nx = neighbour_coords(g.cell_coord(xi, 0), g.n[0], box_.periodic(0), cx);
    const int ny = neighbour_coords(g.cell_coord(xi, 1), g.n[1], box_.periodic(1), cy);
    const int nz = neighbour_coords(g.cell_coord(xi, 2), g.n[2], box_.periodic(2), cz);
    for (int a = 0; a < nz; ++a)
      for (int b = 0; b < ny; ++b)
        for (int c = 0; c < nx; ++c) {
          const std::size_t cell =
              (static_cast<std::size_t>(cz[a]) * g.n[1] + cy[b]) * g.n[0] + cx[c];
          for (std::uint32_t s = cell_start_[cell]; s < cell_start_[cell + 1]; ++s) {
            const std::uint32_t j = cell_particles_[s];
            if (j <= i)
              continue;
            if (norm2(box_.separation(xi, x[j])) < r2)
              f(j);
          }
        }
  };

  // Two passes: count each row into offset_[i + 1], then fill the rows.
  offset_.resize(n + 1);
  offset_[0] = 0;
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t c = 0;
    visit(i, [&](std::uint32_t) { ++c; });
    offset_[i + 1] = c;
  }
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total += offset_[i + 1];
    if (total >= std::numeric_limits<std::uint32_t>::max())
      throw SetupError("VerletList: too many pairs for 32-bit offsets");
    offset_[i + 1] = static_cast<std::uint32_t>(total);
  }
  index_.resize(total);
  split_.resize(n);
  const auto is_fluid = [&](std::uint32_t j) { return kind.empty() || kind[j] == Kind::Fluid; };
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t* const first = index_.data() + offset_[i];
    std::uint32_t* out = first;
    visit(i, [&](std::uint32_t j) { *out++ = j; });
    // Fluid part first; each part ascending, so the order does not depend on the cell visits.
    std::uint32_t* const mid = std::partition(first, out, is_fluid);
    std::sort(first, mid);
    std::sort(mid, out);
    split_[i] = static_cast<std::uint32_t>(mid - index_.data());
  }
  split_by_kind_ = !kind.empty();
  moved_ = 0.0;
  ++builds_;
}

std::size_t VerletList::bytes() const noexcept {
  const auto b = [](const std::vector<std::uint32_t>& v) { return v.capacity() * 4; };
  return b(offset_) + b(index_) + b(split_) + b(cell_start_) + b(cell_particles_) + b(cell_of_);
}

} // namespace magsph
