// The Morton ordering: the bit interleaving, a permutation that keeps the order inside a
// cell, and the locality it buys a shuffled lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "magsph/core/particle_store.hpp"
#include "magsph/neighbour/spatial_order.hpp"
#include "magsph/neighbour/verlet_list.hpp"

namespace magsph {
namespace {

TEST(SpatialOrder, MortonKeyInterleavesXThenYThenZ) {
  EXPECT_EQ(morton_key(1, 0, 0), 1u);
  EXPECT_EQ(morton_key(0, 1, 0), 2u);
  EXPECT_EQ(morton_key(0, 0, 1), 4u);
  EXPECT_EQ(morton_key(1, 1, 1), 7u);
  EXPECT_EQ(morton_key(2, 0, 0), 8u);
  // (3, 5, 6) = (011, 101, 110): bit b of x, y, z lands at 3b, 3b+1, 3b+2.
  EXPECT_EQ(morton_key(3, 5, 6), 0b110'101'011u);
  EXPECT_EQ(morton_key((1u << 21) - 1, 0, 0), 0x1249249249249249ULL);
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
    const auto c = [&](int d) { return static_cast<std::uint32_t>(x[i][d] / cell); };
    return morton_key(c(0), c(1), c(2));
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

/// Fraction of the half-list pairs whose two particles sit fewer than 256 slots apart (6 KB of
/// positions): how many neighbours a pass finds near in memory.
double fraction_near(const Box& box, const std::vector<Vec3>& x) {
  VerletList list(box, 0.9, 0.0);
  list.build(x, 1);
  std::size_t near = 0;
  for (std::size_t i = 0; i < list.size(); ++i)
    for (const std::uint32_t j : list.row(i))
      near += j - i < 256;
  return static_cast<double>(near) / static_cast<double>(list.pair_count());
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
  // Shuffled: 2 x 256 / 8000 = 6% by chance (measured 0.063); ordered: measured 0.606.
  EXPECT_LT(before, 0.1);
  EXPECT_GT(after, 0.5);
}

} // namespace
} // namespace magsph
