// The spatial ordering: cells numbered row by row, a permutation that keeps the order inside a
// cell, the locality it buys a shuffled lattice, and list entries that fit 16 bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <utility>

#include "magsph/core/particle_store.hpp"
#include "magsph/neighbour/spatial_order.hpp"
#include "magsph/neighbour/verlet_list.hpp"

namespace magsph {
namespace {

TEST(SpatialOrder, CellRowKeyCountsXFastestThenYThenZ) {
  // A grid of 4 x 3 cells a plane.
  EXPECT_EQ(cell_row_key(1, 0, 0, 4, 3), 1u);
  EXPECT_EQ(cell_row_key(0, 1, 0, 4, 3), 4u);
  EXPECT_EQ(cell_row_key(0, 0, 1, 4, 3), 12u);
  EXPECT_EQ(cell_row_key(3, 2, 1, 4, 3), 23u);
  EXPECT_EQ(cell_row_key(0, 0, 2, 4, 3), 24u); // the last of plane 1 is 23
}

/// A cubic lattice of n^3 sites, spacing dx, in a shuffled order.
std::vector<Vec3> shuffled_lattice(int n, double dx, unsigned seed) {
  std::vector<Vec3> x;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        x.push_back({(i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx});
  std::mt19937_64 rng(seed);
  std::shuffle(x.begin(), x.end(), rng);
  return x;
}

TEST(SpatialOrder, IsAPermutationSortedByCellKeepingTheOrderInsideACell) {
  const Box box({3.0, 3.0, 3.0}, {true, true, true});
  const auto x = shuffled_lattice(10, 0.3, 3);
  const double cell = 0.45;
  const auto order = spatial_order(box, x, cell);
  ASSERT_EQ(order.size(), x.size());
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t s = 0; s < sorted.size(); ++s)
    ASSERT_EQ(sorted[s], s);
  const auto key = [&](std::uint32_t i) {
    const auto c = [&](int d) { return static_cast<std::uint64_t>(x[i][d] / cell); };
    return cell_row_key(c(0), c(1), c(2), 7, 7); // 3 / 0.45 = 6.7: cells 0 to 6 a side
  };
  for (std::size_t s = 1; s < order.size(); ++s) {
    ASSERT_LE(key(order[s - 1]), key(order[s]));
    if (key(order[s - 1]) == key(order[s])) {
      EXPECT_LT(order[s - 1], order[s]); // stable inside a cell
    }
  }
}

TEST(SpatialOrder, WallLayersBelowZeroSortFromTheLowestParticle) {
  const Box box({3.0, 3.0, 2.0}, {true, true, false});
  const std::vector<Vec3> x{{0.1, 0.1, 1.9}, {0.1, 0.1, -0.8}, {0.1, 0.1, 0.5}};
  const auto order = spatial_order(box, x, 0.5);
  EXPECT_EQ(order, (std::vector<std::uint32_t>{1, 2, 0}));
}

/// The half-list pairs of \p x (r_cut 0.9, skin \p skin) whose slot distance j - i satisfies
/// \p apart, and the number of all of them.
template <class Apart>
std::pair<std::size_t, std::size_t> pairs_apart(const Box& box, const std::vector<Vec3>& x,
                                                double skin, Apart apart) {
  VerletList list(box, 0.9, skin);
  list.build(x, 1);
  std::size_t count = 0;
  for (std::size_t i = 0; i < list.size(); ++i)
    for (const std::uint32_t j : list.row(i))
      count += apart(std::size_t{j} - i);
  return {count, list.pair_count()};
}

/// Fraction of the half-list pairs whose two particles sit fewer than 256 slots apart (6 KB of
/// positions): how many neighbours a pass finds near in memory.
double fraction_near(const Box& box, const std::vector<Vec3>& x) {
  const auto [near, all] = pairs_apart(box, x, 0.0, [](std::size_t d) { return d < 256; });
  return static_cast<double>(near) / static_cast<double>(all);
}

TEST(SpatialOrder, BringsTheNeighboursOfAShuffledLatticeCloseInMemory) {
  const Box box({6.0, 6.0, 6.0}, {true, true, true});
  auto x = shuffled_lattice(20, 0.3, 5);
  const double before = fraction_near(box, x);
  const auto order = spatial_order(box, x, 0.45);
  ParticleStore s;
  for (const Vec3& p : x)
    s.add(p, {}, Kind::Fluid, kNoSurface, 0.0);
  s.permute(order);
  for (std::size_t k = 0; k < order.size(); ++k)
    ASSERT_EQ(s.id[k], static_cast<std::int64_t>(order[k]));
  const double after = fraction_near(box, s.x);
  // Shuffled: 2 x 256 / 8000 = 6% by chance (measured 0.063). Ordered, measured 0.388: the
  // neighbours in the same line of cells and in the next few lines of the same plane (a Morton
  // order gave 0.606 here, but it puts some neighbours beyond 16 bits in large boxes, below).
  EXPECT_LT(before, 0.1);
  EXPECT_GT(after, 0.3);
}

/// Half-list pairs whose two particles sit 65536 or more slots apart: the entries that the
/// list's 16-bit words cannot hold without an escape (VerletList).
std::size_t far_pairs(const Box& box, const std::vector<Vec3>& x) {
  return pairs_apart(box, x, 0.045, [](std::size_t d) { return d > 65535; }).first;
}

TEST(SpatialOrder, LeavesNoPairOfAWalledBoxOfMoreThan65536ParticlesBeyondSixteenBits) {
  // 42^3 = 74088 particles, periodic in x and y, bounded in z as between walls: a shuffled
  // order puts about 1.3% of the pairs further apart than 16 bits hold (a Morton order put 6%
  // of the paper's 6.5e5-particle cell's pairs there); rows of cells put every pair within
  // about four planes of cells, 4 x 74088 / 28 = 10 600 slots, the pairs across the periodic
  // faces in x and y included. (Across a periodic face in z, the slowest direction, a pair is
  // n slots apart in this order, as in any other that runs through the box once.)
  const Box box({12.6, 12.6, 12.6}, {true, true, false});
  auto x = shuffled_lattice(42, 0.3, 7);
  ASSERT_GT(far_pairs(box, x), 10000u) << "the shuffled lattice needs escapes";
  const auto order = spatial_order(box, x, 0.45);
  std::vector<Vec3> sorted(x.size());
  for (std::size_t s = 0; s < order.size(); ++s)
    sorted[s] = x[order[s]];
  EXPECT_EQ(far_pairs(box, sorted), 0u);
}

} // namespace
} // namespace magsph
