#include "magsph/neighbour/verlet_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <omp.h>

#include "magsph/core/error.hpp"

namespace magsph {
namespace {

/// Offsets along one direction of the sub-cells around a particle's own: up to five distinct
/// cell coordinates (offsets -2..2), each with the smallest distance between the two cells
/// along that direction (0 where the grid is too coarse for it to matter).
struct Reach {
  int count = 0;
  std::array<int, 5> coord{};
  std::array<double, 5> gap{};
};

/// The cell grid covering the particles: cells at least radius/2 wide, so that a particle's
/// neighbours lie in the 5 x 5 x 5 cells around its own, less the corners beyond the radius.
struct Grid {
  std::array<int, 3> n{1, 1, 1};
  std::array<bool, 3> periodic{};
  Vec3 lo{}, inv_size{}, size{};

  int cell_coord(const Vec3& x, int k) const noexcept {
    const int c = static_cast<int>((x[k] - lo[k]) * inv_size[k]);
    return std::clamp(c, 0, n[k] - 1);
  }
  std::uint32_t cell(const Vec3& x) const noexcept {
    return static_cast<std::uint32_t>((cell_coord(x, 2) * n[1] + cell_coord(x, 1)) * n[0] +
                                      cell_coord(x, 0));
  }
  Reach reach(int c, int k) const noexcept {
    Reach r;
    for (int o = -2; o <= 2; ++o) {
      int q = c + o;
      if (periodic[k])
        q = ((q % n[k]) + n[k]) % n[k];
      else if (q < 0 || q >= n[k])
        continue;
      if (std::find(r.coord.begin(), r.coord.begin() + r.count, q) != r.coord.begin() + r.count)
        continue;
      // With fewer than five cells a coordinate may be reached both ways: no gap then.
      r.gap[r.count] = n[k] >= 5 ? std::max(std::abs(o) - 1, 0) * size[k] : 0.0;
      r.coord[r.count++] = q;
    }
    return r;
  }
};

Grid make_grid(const Box& box, std::span<const Vec3> x, double radius) {
  Grid g;
  const double width = 0.5 * radius;
  for (int k = 0; k < 3; ++k) {
    double lo = 0.0, extent = box.length()[k];
    g.periodic[k] = box.periodic(k);
    if (!box.periodic(k)) {
      double mn = std::numeric_limits<double>::max(), mx = std::numeric_limits<double>::lowest();
      for (const auto& p : x)
        mn = std::min(mn, p[k]), mx = std::max(mx, p[k]);
      if (x.empty())
        mn = mx = 0.0;
      lo = mn;
      extent = std::max(mx - mn, radius) * (1.0 + 1e-12) + 1e-300;
    }
    const double cells = std::floor(extent / width);
    g.n[k] = static_cast<int>(std::clamp(cells, 1.0, 1024.0));
    g.lo[k] = lo;
    g.inv_size[k] = g.n[k] / extent;
    g.size[k] = extent / g.n[k];
  }
  return g;
}

/// Writes the 16-bit encoding of neighbour j of particle i (j > i) at out.
std::uint16_t* encode(std::uint16_t* out, std::size_t i, std::uint32_t j) noexcept {
  const std::size_t delta = j - i;
  if (delta <= 0xffff) {
    *out++ = static_cast<std::uint16_t>(delta);
  } else {
    *out++ = 0;
    *out++ = static_cast<std::uint16_t>(j >> 16);
    *out++ = static_cast<std::uint16_t>(j & 0xffff);
  }
  return out;
}

std::size_t encoded_words(std::size_t i, std::uint32_t j) noexcept {
  return j - i <= 0xffff ? 1 : 3;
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

  // Counting sort of the particles into cells (build-time arrays, freed on return).
  std::vector<std::uint32_t> cell_of(n), cell_start(n_cells + 1, 0), cell_particles(n);
  for (std::size_t i = 0; i < n; ++i)
    ++cell_start[(cell_of[i] = g.cell(x[i])) + 1];
  for (std::size_t c = 0; c < n_cells; ++c)
    cell_start[c + 1] += cell_start[c];
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      cell_particles[fill[cell_of[i]]++] = std::uint32_t(i);
  }

  const double r2 = r_list * r_list;
  // visit(i, f) calls f(j) for every j > i within r_list.
  auto visit = [&](std::size_t i, auto&& f) {
    const Vec3& xi = x[i];
    const Reach rx = g.reach(g.cell_coord(xi, 0), 0), ry = g.reach(g.cell_coord(xi, 1), 1),
                rz = g.reach(g.cell_coord(xi, 2), 2);
    for (int a = 0; a < rz.count; ++a)
      for (int b = 0; b < ry.count; ++b) {
        const double gap2 = rz.gap[a] * rz.gap[a] + ry.gap[b] * ry.gap[b];
        if (gap2 >= r2)
          continue;
        for (int c = 0; c < rx.count; ++c) {
          if (gap2 + rx.gap[c] * rx.gap[c] >= r2)
            continue;
          const std::size_t cell =
              (static_cast<std::size_t>(rz.coord[a]) * g.n[1] + ry.coord[b]) * g.n[0] + rx.coord[c];
          for (std::uint32_t s = cell_start[cell]; s < cell_start[cell + 1]; ++s) {
            const std::uint32_t j = cell_particles[s];
            if (j > i && norm2(box_.min_image(xi - x[j])) < r2)
              f(j);
          }
        }
      }
  };

  // One pass: each thread takes a contiguous block of rows, gathers each row, orders it
  // (fluid part first, each part ascending, so that the order does not depend on the cell
  // visits) and encodes it into a buffer of its own; the buffers are then concatenated.
  offset_.resize(n + 1);
  offset_[0] = 0;
  fluid_count_.resize(n);
  const auto is_fluid = [&](std::uint32_t j) { return kind.empty() || kind[j] == Kind::Fluid; };
  std::vector<std::vector<std::uint16_t>> words(static_cast<std::size_t>(threads));
  std::vector<std::size_t> block(static_cast<std::size_t>(threads) + 1, n);
  std::size_t pairs = 0, longest = 0;
#pragma omp parallel num_threads(threads) reduction(+ : pairs) reduction(max : longest)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
    block[t] = lo;
    std::vector<std::uint16_t>& w = words[t];
    w.reserve((hi - lo) * 64);
    std::vector<std::uint32_t> row;
    for (std::size_t i = lo; i < hi; ++i) {
      row.clear();
      visit(i, [&](std::uint32_t j) { row.push_back(j); });
      const auto mid = std::partition(row.begin(), row.end(), is_fluid);
      std::sort(row.begin(), mid);
      std::sort(mid, row.end());
      fluid_count_[i] = static_cast<std::uint16_t>(mid - row.begin()); // checked below
      for (const std::uint32_t j : row) {
        const std::size_t at = w.size();
        w.resize(at + encoded_words(i, j));
        encode(w.data() + at, i, j);
      }
      offset_[i + 1] = static_cast<std::uint32_t>(w.size()); // the total is checked below
      pairs += row.size();
      longest = std::max(longest, row.size());
    }
  }
  if (longest > 0xffff)
    throw SetupError("VerletList: a row of more than 65535 neighbours");
  std::uint64_t total = 0;
  for (std::size_t t = 0; t < words.size(); ++t) {
    // Thread t's row ends are offsets into its own buffer; shift them by what precedes it.
    if (total + words[t].size() >= std::numeric_limits<std::uint32_t>::max())
      throw SetupError("VerletList: too many pairs for 32-bit offsets");
    for (std::size_t i = block[t]; i < block[t + 1]; ++i)
      offset_[i + 1] += static_cast<std::uint32_t>(total);
    total += words[t].size();
  }
  index_.resize(total);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t t = 0; t < words.size(); ++t)
    std::copy(words[t].begin(), words[t].end(),
              index_.begin() + (block[t] == 0 ? 0 : offset_[block[t]]));
  pairs_ = pairs, max_row_ = longest;
  split_by_kind_ = !kind.empty();
  moved_ = 0.0;
  ++builds_;
}

std::vector<std::uint32_t> VerletList::row(std::size_t i) const {
  std::vector<std::uint32_t> out(max_row_);
  out.resize(decode_row(i, out.data()));
  return out;
}

std::size_t VerletList::bytes() const noexcept {
  return offset_.capacity() * 4 + index_.capacity() * 2 + fluid_count_.capacity() * 2;
}

} // namespace magsph
