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
/// along that direction (0 where the grid is too coarse for it to matter) and the periodic
/// shift, -L, 0 or +L, that brings the particle's position next to that cell's.
struct Reach {
  int count = 0;
  std::array<int, 5> coord{};
  std::array<double, 5> gap{};
  std::array<double, 5> shift{};
};

/// The cell grid covering the particles: cells at least radius/2 wide, so that a particle's
/// neighbours lie in the 5 x 5 x 5 cells around its own, less the corners beyond the radius.
struct Grid {
  std::array<int, 3> n{1, 1, 1};
  std::array<bool, 3> periodic{};
  Vec3 lo{}, inv_size{}, size{}, length{};

  int cell_coord(const Vec3& x, int k) const noexcept {
    const int c = static_cast<int>((x[k] - lo[k]) * inv_size[k]);
    return std::clamp(c, 0, n[k] - 1);
  }
  std::uint32_t cell(const Vec3& x) const noexcept {
    return static_cast<std::uint32_t>((cell_coord(x, 2) * n[1] + cell_coord(x, 1)) * n[0] +
                                      cell_coord(x, 0));
  }
  /// Whether every reached cell faces a particle through one image: five cells or more along
  /// every periodic direction (Reach::shift then replaces the minimum image). With fewer, a
  /// coordinate may be reached both ways.
  bool one_image() const noexcept {
    for (int k = 0; k < 3; ++k)
      if (periodic[k] && n[k] < 5)
        return false;
    return true;
  }
  Reach reach(int c, int k) const noexcept {
    Reach r;
    for (int o = -2; o <= 2; ++o) {
      int q = c + o;
      double shift = 0.0;
      if (periodic[k]) {
        q = ((q % n[k]) + n[k]) % n[k];
        shift = static_cast<double>((q - (c + o)) / n[k]) * length[k];
      } else if (q < 0 || q >= n[k]) {
        continue;
      }
      if (std::find(r.coord.begin(), r.coord.begin() + r.count, q) != r.coord.begin() + r.count)
        continue;
      // With fewer than five cells a coordinate may be reached both ways: no gap then.
      r.gap[r.count] = n[k] >= 5 ? std::max(std::abs(o) - 1, 0) * size[k] : 0.0;
      r.shift[r.count] = shift;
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
    g.length[k] = box.length()[k];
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

/// Sorts [first, last) ascending: rows arrive as runs of cells whose particles are mostly in
/// ascending order already, for which this beats std::sort at row lengths of ~60.
template <class It> void insertion_sort(It first, It last) noexcept {
  for (It it = first; it != last; ++it) {
    const auto v = *it;
    It hole = it;
    for (; hole != first && *(hole - 1) > v; --hole)
      *hole = *(hole - 1);
    *hole = v;
  }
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
  // The positions in cell order, one array a coordinate, so that the candidate loop below
  // reads them contiguously; and each cell's last particle, its highest (a cell holds its
  // particles in ascending order).
  std::vector<double> cell_xyz(3 * n);
  double* const cx = cell_xyz.data();
  double* const cy = cx + n;
  double* const cz = cy + n;
  for (std::size_t s = 0; s < n; ++s) {
    const Vec3& p = x[cell_particles[s]];
    cx[s] = p.x, cy[s] = p.y, cz[s] = p.z;
  }
  std::vector<std::uint32_t> cell_last(n_cells, 0);
  for (std::size_t c = 0; c < n_cells; ++c)
    if (cell_start[c + 1] > cell_start[c])
      cell_last[c] = cell_particles[cell_start[c + 1] - 1];
  // With one image a reached cell, its Reach::shift replaces the minimum image (no rounding a
  // pair).
  const bool shifted = g.one_image();

  const double r2 = r_list * r_list;
  // visit(i, f) calls f(s0, s1, shift) for ranges [s0, s1) of the cell order that together
  // cover every cell that can hold a neighbour j > i within r_list, each cell once; shift is
  // what to add to x_i to face that range's particles (not used without `shifted`). Ranges
  // whose cells hold only particles below i are left out.
  auto visit = [&](std::size_t i, auto&& f) {
    const Vec3& xi = x[i];
    const Reach rx = g.reach(g.cell_coord(xi, 0), 0), ry = g.reach(g.cell_coord(xi, 1), 1),
                rz = g.reach(g.cell_coord(xi, 2), 2);
    const auto self = static_cast<std::uint32_t>(i);
    for (int a = 0; a < rz.count; ++a)
      for (int b = 0; b < ry.count; ++b) {
        const double gap2 = rz.gap[a] * rz.gap[a] + ry.gap[b] * ry.gap[b];
        if (gap2 >= r2)
          continue;
        // The x cells of one (y, z) row of cells that are consecutive in the grid are one
        // range of the cell order: visit each run of them at once.
        const std::size_t row_base =
            (static_cast<std::size_t>(rz.coord[a]) * g.n[1] + ry.coord[b]) * g.n[0];
        int run_first = -1, run_last = -1;
        double run_shift = 0.0;
        std::uint32_t run_top = 0;
        auto flush = [&] {
          if (run_first >= 0 && run_top > self)
            f(cell_start[row_base + run_first], cell_start[row_base + run_last + 1],
              Vec3{run_shift, ry.shift[b], rz.shift[a]});
        };
        for (int c = 0; c < rx.count; ++c) {
          if (gap2 + rx.gap[c] * rx.gap[c] >= r2)
            continue;
          const int q = rx.coord[c];
          const std::uint32_t top = cell_last[row_base + q];
          if (run_first >= 0 && q == run_last + 1) {
            run_last = q, run_top = std::max(run_top, top);
            continue;
          }
          flush();
          run_first = run_last = q, run_top = top, run_shift = rx.shift[c];
        }
        flush();
      }
  };
  // The j > i within r_list of row i into row[0, count): every candidate is written and the
  // count advanced by the test's outcome, without a branch. (Measured alone, against the
  // branching loop, this bought nothing; the ranges and the insertion sort below did.)
  auto gather_row = [&](std::size_t i, std::vector<std::uint32_t>& row) {
    const Vec3 xi = x[i];
    const auto self = static_cast<std::uint32_t>(i);
    std::size_t count = 0;
    visit(i, [&](std::uint32_t s0, std::uint32_t s1, const Vec3& shift) {
      if (row.size() < count + (s1 - s0))
        row.resize(2 * (count + (s1 - s0)));
      std::uint32_t* out = row.data();
      if (shifted) {
        const Vec3 xs = xi + shift;
        for (std::uint32_t s = s0; s < s1; ++s) {
          const std::uint32_t j = cell_particles[s];
          const double dx = xs.x - cx[s], dy = xs.y - cy[s], dz = xs.z - cz[s];
          out[count] = j;
          count += static_cast<std::size_t>((j > self) & (dx * dx + dy * dy + dz * dz < r2));
        }
      } else {
        for (std::uint32_t s = s0; s < s1; ++s) {
          const std::uint32_t j = cell_particles[s];
          const Vec3 d = box_.min_image(xi - Vec3{cx[s], cy[s], cz[s]});
          out[count] = j;
          count += static_cast<std::size_t>((j > self) & (norm2(d) < r2));
        }
      }
    });
    return count;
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
    std::vector<std::uint32_t> row(256);
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t m = gather_row(i, row);
      const auto first = row.begin(), last = row.begin() + static_cast<std::ptrdiff_t>(m);
      const auto mid = std::partition(first, last, is_fluid);
      insertion_sort(first, mid);
      insertion_sort(mid, last);
      fluid_count_[i] = static_cast<std::uint16_t>(mid - first); // checked below
      for (auto it = first; it != last; ++it) {
        const std::size_t at = w.size();
        w.resize(at + encoded_words(i, *it));
        encode_entry(w.data() + at, i, *it);
      }
      offset_[i + 1] = static_cast<std::uint32_t>(w.size()); // the total is checked below
      pairs += m;
      longest = std::max(longest, m);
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
  has_boundary_ = std::find(kind.begin(), kind.end(), Kind::Boundary) != kind.end();
  moved_ = deviated_ = sheared_ = 0.0;
  ++builds_;
}

std::vector<std::uint32_t> VerletList::row(std::size_t i) const {
  std::vector<std::uint32_t> out(max_row_);
  out.resize(decode_row(i, out.data()));
  return out;
}

std::vector<std::size_t> VerletList::balanced_split(int team) const {
  const std::size_t n = size();
  if (n == 0)
    return {};
  const auto parts = static_cast<std::size_t>(team < 1 ? 1 : team);
  // The work before row i, in half entries: its entries and its row cost, an escape (a pair
  // across a periodic face, three words) counted as one and a half entries, as measured
  // (docs/PERFORMANCE.md, "Where the two threads lose"): its j lies at the far end of the arrays.
  std::vector<std::uint64_t> before(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint16_t* u = index_.data() + offset_[i];
    const std::size_t words = offset_[i + 1] - offset_[i];
    const std::size_t entries = count_row_entries(u, u + words);
    before[i + 1] = before[i] + 2 * (kRowCost + entries) + (words - entries) / 2;
  }
  std::vector<std::size_t> bounds(parts + 1, n);
  bounds[0] = 0;
  for (std::size_t t = 1; t < parts; ++t) { // the first row at which thread t's share begins
    // Rounded down to whole entries: a list without escapes is cut where its words cut it.
    const std::uint64_t target = 2 * (before[n] * t / (2 * parts));
    std::size_t lo = bounds[t - 1], hi = n;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (before[mid] < target)
        lo = mid + 1;
      else
        hi = mid;
    }
    bounds[t] = lo;
  }
  return bounds;
}

std::size_t VerletList::bytes() const noexcept {
  return offset_.capacity() * 4 + index_.capacity() * 2 + fluid_count_.capacity() * 2;
}

} // namespace magsph
