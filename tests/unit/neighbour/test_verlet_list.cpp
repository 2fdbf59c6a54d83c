// The half neighbour list against brute force, in boxes only a few cut-offs wide.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "magsph/core/reference_shear.hpp"
#include "magsph/neighbour/verlet_list.hpp"

namespace magsph {
namespace {

using Pairs = std::set<std::pair<std::uint32_t, std::uint32_t>>;

Pairs brute_force(const Box& box, const std::vector<Vec3>& x, double r) {
  Pairs out;
  for (std::uint32_t i = 0; i < x.size(); ++i)
    for (std::uint32_t j = i + 1; j < x.size(); ++j)
      if (norm(box.separation(x[i], x[j])) < r)
        out.insert({i, j});
  return out;
}

Pairs listed(const VerletList& list) {
  Pairs out;
  for (std::uint32_t i = 0; i < list.size(); ++i)
    for (std::uint32_t j : list.row(i)) {
      EXPECT_GT(j, i);
      out.insert({i, j});
    }
  return out;
}

std::vector<Vec3> random_points(const Vec3& lo, const Vec3& hi, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> x(n);
  for (auto& p : x)
    for (int k = 0; k < 3; ++k)
      p[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
  return x;
}

struct Case {
  const char* name;
  Vec3 length;
  std::array<bool, 3> periodic;
  double cutoff, skin;
};

class VerletListVsBruteForce : public ::testing::TestWithParam<Case> {};

TEST_P(VerletListVsBruteForce, SamePairs) {
  const Case c = GetParam();
  const Box box(c.length, c.periodic);
  // Non-periodic directions extend past the box, as wall layers do.
  Vec3 lo{}, hi = c.length;
  for (int k = 0; k < 3; ++k)
    if (!c.periodic[k])
      lo[k] = -0.7, hi[k] += 0.9;
  const auto x = random_points(lo, hi, 700, 42);
  VerletList list(box, c.cutoff, c.skin);
  list.build(x);
  const Pairs expected = brute_force(box, x, c.cutoff + c.skin);
  EXPECT_EQ(listed(list), expected);
  EXPECT_EQ(list.pair_count(), expected.size());
}

INSTANTIATE_TEST_SUITE_P(
    Boxes, VerletListVsBruteForce,
    ::testing::Values(Case{"ThreeCellsASide", {3.0, 3.0, 3.0}, {true, true, true}, 0.9, 0.0},
                      Case{"TwoCutoffsWide", {1.8, 1.8, 1.8}, {true, true, true}, 0.9, 0.0},
                      Case{"WallsTwoCells", {2.1, 1.9, 4.0}, {true, true, false}, 0.9, 0.1},
                      Case{"Unequal", {5.3, 2.0, 2.7}, {true, true, true}, 0.9, 0.05},
                      Case{"NotPeriodic", {4.0, 4.0, 3.0}, {false, false, false}, 0.8, 0.1}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

TEST(VerletList, RowsListFluidNeighboursFirstThenBoundaryOnesEachAscending) {
  const Box box({3.0, 3.0, 3.0}, {true, true, true});
  const auto x = random_points({0, 0, 0}, {3, 3, 3}, 500, 7);
  std::vector<Kind> kind(x.size(), Kind::Fluid);
  for (std::size_t i = 0; i < x.size(); i += 3)
    kind[i] = Kind::Boundary;
  VerletList list(box, 0.9, 0.1);
  list.build(x, 2, kind);
  ASSERT_TRUE(list.split_by_kind());
  EXPECT_EQ(listed(list), brute_force(box, x, 1.0));
  std::size_t boundary_entries = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto row = list.row(i);
    const auto split = row.begin() + static_cast<std::ptrdiff_t>(list.fluid_count(i));
    const std::vector<std::uint32_t> fluid(row.begin(), split), boundary(split, row.end());
    EXPECT_TRUE(std::is_sorted(fluid.begin(), fluid.end()));
    EXPECT_TRUE(std::is_sorted(boundary.begin(), boundary.end()));
    for (const std::uint32_t j : fluid)
      EXPECT_EQ(kind[j], Kind::Fluid);
    for (const std::uint32_t j : boundary)
      EXPECT_EQ(kind[j], Kind::Boundary);
    boundary_entries += boundary.size();
  }
  EXPECT_GT(boundary_entries, list.pair_count() / 4); // a third of the particles are boundary
  EXPECT_TRUE(list.has_boundary());
  list.build(x);
  EXPECT_FALSE(list.split_by_kind());
  EXPECT_FALSE(list.has_boundary());
}

TEST(VerletList, SaysWhetherItWasBuiltWithABoundaryParticle) {
  // The continuity pass skips its boundary rows on has_boundary() alone: one boundary
  // particle among fluid must count, and a fluid alone must not.
  const Box box({3.0, 3.0, 3.0}, {true, true, true});
  const auto x = random_points({0, 0, 0}, {3, 3, 3}, 200, 11);
  std::vector<Kind> kind(x.size(), Kind::Fluid);
  VerletList list(box, 0.9, 0.1);
  list.build(x, 1, kind);
  EXPECT_FALSE(list.has_boundary());
  kind.back() = Kind::Boundary;
  list.build(x, 1, kind);
  EXPECT_TRUE(list.has_boundary());
}

TEST(VerletList, NeighboursMoreThan65535SlotsAwayAreStoredInFull) {
  // 70,000 isolated particles 2 apart, and one more, beside particle 0 and beside the
  // periodic image of particle 1: their rows need the escaped 32-bit entries.
  const Box box({84.0, 84.0, 80.0}, {true, true, true});
  std::vector<Vec3> x;
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 42; ++j)
      for (int i = 0; i < 42; ++i)
        x.push_back({2.0 * i + 0.5, 2.0 * j + 0.5, 2.0 * k + 0.5});
  x.push_back({0.9, 0.5, 0.5});  // 0.4 from particle 0
  x.push_back({83.9, 0.5, 0.5}); // 0.6 from particle 0 across the periodic face
  VerletList list(box, 0.7, 0.0);
  list.build(x, 2);
  const auto last = static_cast<std::uint32_t>(x.size() - 1);
  EXPECT_EQ(list.row(0), (std::vector<std::uint32_t>{last - 1, last}));
  EXPECT_EQ(list.pair_count(), 2u); // the two new ones are 1.0 apart, beyond the radius
  EXPECT_EQ(list.row(last - 1), std::vector<std::uint32_t>{});
  EXPECT_LT(list.bytes(), x.size() * 9); // 4 + 2 + 2 bytes a row, and the entries
}

TEST(VerletList, StaleOnceDisplacementPassesHalfTheSkin) {
  const Box box({3.0, 3.0, 3.0}, {true, true, true});
  VerletList list(box, 0.9, 0.2);
  list.build(random_points({0, 0, 0}, {3, 3, 3}, 10, 1));
  list.note_displacement(0.06);
  EXPECT_FALSE(list.stale());
  list.note_displacement(0.06);
  EXPECT_TRUE(list.stale());
}

/// A jittered lattice between two walls (z not periodic) sheared at rate g along x with
/// random deviations, each step charged to the list as Simulation::step does: the whole
/// displacement, the deviation bound and the reference shear's rate dt. Stops at the first
/// step at which stale() holds, or at the first with an unlisted pair inside the cut-off.
/// With \p deviation_only the deviations are charged as if they were the whole displacement
/// (a rule without the shear term), and stepping goes on to \p max_steps regardless.
struct ShearedSteps {
  int stale_at = -1;    ///< first step at which stale() held (-1: never)
  int unlisted_at = -1; ///< first step with an unlisted pair within the cut-off (-1: none)
};
ShearedSteps step_sheared_lattice(bool deviation_only, int max_steps) {
  const double lz = 12.0, rc = 3.0, skin = 0.3, g = 0.01, dt = 1.0, wmax = 5e-4;
  const Box box({12.0, 6.0, lz}, {true, true, false});
  std::vector<Vec3> x;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1), unit(-1.0, 1.0);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 12; ++k)
        x.push_back({i + 0.5 + jitter(rng), j + 0.5 + jitter(rng), k + 0.5 + jitter(rng)});
  BodyGeometry low, high;
  low.normal = {0.0, 0.0, 1.0}, high.normal = {0.0, 0.0, -1.0};
  high.origin = {0.0, 0.0, lz};
  low.velocity = {-0.5 * g * lz, 0.0, 0.0}, high.velocity = {0.5 * g * lz, 0.0, 0.0};
  const ReferenceShear u = ReferenceShear::between(low, high);
  EXPECT_NEAR(u.rate, g, 1e-15);
  EXPECT_TRUE(u.from_walls);
  VerletList list(box, rc, skin);
  list.build(x);
  const Pairs in_list = listed(list);
  ShearedSteps out;
  for (int step = 1; step <= max_steps; ++step) {
    double speed = 0.0, deviation = 0.0, normal_speed = 0.0;
    for (Vec3& p : x) {
      Vec3 w{unit(rng), unit(rng), unit(rng)};
      w = w * (wmax / std::max(norm(w), 1.0));
      const Vec3 v = u.velocity(p) + w;
      p = box.wrap(p + v * dt);
      speed = std::max(speed, norm(v));
      deviation = std::max(deviation, norm(v - u.velocity(p)));
      normal_speed = std::max(normal_speed, std::abs(v.z));
    }
    const double deviated = deviation * dt + u.rate * normal_speed * dt * dt;
    if (deviation_only)
      list.note_displacement(deviated);
    else
      list.note_motion(speed * dt, deviated, u.rate * dt);
    if (list.stale() && out.stale_at < 0) {
      out.stale_at = step;
      if (!deviation_only)
        return out;
    }
    for (const auto& pair : brute_force(box, x, rc))
      if (!in_list.contains(pair)) {
        out.unlisted_at = step;
        return out;
      }
  }
  return out;
}

TEST(VerletList, UnderAWallShearTheListStaysCompleteUntilStaleAndLastsLonger) {
  // Charged with the deviations and the shear, the list holds every pair within the cut-off
  // at every step before it says it is stale.
  const ShearedSteps sheared = step_sheared_lattice(false, 200);
  ASSERT_GT(sheared.stale_at, 0);
  EXPECT_EQ(sheared.unlisted_at, -1);
  // It lasts where the bound says: 2D + (r_c + 4D) G first passes the skin 0.3 after about
  // 0.3 / (2 * 5e-4 + 3 * 0.01 + ...) = 9.6 steps, against 0.15 / 0.06 = 2.5 steps for the
  // walls' whole speed (0.06) under the rule without a reference.
  EXPECT_GE(sheared.stale_at, 9);
  EXPECT_LE(sheared.stale_at, 10);
  // Charged with the deviations alone, pairs of neighbours sheared past each other come
  // within the cut-off unlisted long before that rule calls the list stale (2D > 0.3, about
  // 300 steps): the shear term is what keeps the list safe.
  const ShearedSteps deviation_only = step_sheared_lattice(true, 60);
  EXPECT_GE(deviation_only.unlisted_at, sheared.stale_at);
  EXPECT_EQ(deviation_only.stale_at, -1);
}

TEST(ReferenceShear, SpinDeviationBoundsATurningBodysDepartureFromTheShear) {
  BodyGeometry low, high;
  low.normal = {0.0, 0.0, 1.0}, high.normal = {0.0, 0.0, -1.0};
  high.origin = {0.0, 0.0, 4.0};
  low.velocity = {-0.2, 0.0, 0.0}, high.velocity = {0.2, 0.0, 0.0};
  const ReferenceShear u = ReferenceShear::between(low, high); // rate 0.1 along x, vorticity +y
  ASSERT_NEAR(u.rate, 0.1, 1e-15);
  // Turning with the vorticity at rate/2 the body leaves the shear at the strain rate only;
  // the bound is the Frobenius norm rate/sqrt(2), against |Omega| + rate = 0.15 before.
  EXPECT_NEAR(u.spin_deviation_rate({0.0, 0.05, 0.0}), 0.1 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(u.spin_deviation_rate({0.0, -0.05, 0.0}), 0.15, 1e-15);    // against it: no gain
  EXPECT_EQ(ReferenceShear{}.spin_deviation_rate({0.3, 0.0, 0.4}), 0.5); // no walls: |Omega|
  // Sampled: centres inside the gap and beyond it (where the clamp of u cuts in), offsets in
  // every direction. The bound holds everywhere and is within sqrt(3) of the sampled largest
  // ratio (the Frobenius norm of a 3 x 3 matrix is at most sqrt(3) times its spectral norm).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), centre_z(-3.0, 7.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 omega = Vec3{unit(rng), unit(rng), unit(rng)} * 0.2;
    const double bound = u.spin_deviation_rate(omega);
    EXPECT_LE(bound, norm(omega) + u.rate + 1e-15);
    double largest = 0.0;
    for (int k = 0; k < 4000; ++k) {
      const Vec3 centre{unit(rng), unit(rng), centre_z(rng)};
      const Vec3 r{unit(rng), unit(rng), unit(rng)};
      const double ratio =
          norm(cross(omega, r) - (u.velocity(centre + r) - u.velocity(centre))) / norm(r);
      ASSERT_LE(ratio, bound * (1.0 + 1e-12)) << "trial " << trial;
      largest = std::max(largest, ratio);
    }
    EXPECT_GE(largest * std::sqrt(3.0), bound) << "trial " << trial;
  }
}

TEST(VerletList, WithoutAReferenceShearTheRuleIsHalfTheSkin) {
  // Two planes that do not slide (one moves along its normal) give no reference motion.
  BodyGeometry low, high;
  low.normal = {0.0, 0.0, 1.0}, high.normal = {0.0, 0.0, -1.0};
  high.origin = {0.0, 0.0, 10.0};
  high.velocity = {0.0, 0.0, -0.1};
  const ReferenceShear none = ReferenceShear::between(low, high);
  EXPECT_EQ(none.rate, 0.0);
  EXPECT_FALSE(none.from_walls); // so the walls' own motion is charged as deviation
  EXPECT_EQ(norm(none.velocity({1.0, 2.0, 5.0})), 0.0);
  const Box box({3.0, 3.0, 3.0}, {true, true, true});
  VerletList list(box, 0.9, 0.2);
  list.build(random_points({0, 0, 0}, {3, 3, 3}, 10, 1));
  list.note_motion(0.0999, 0.0999, none.rate * 1.0);
  EXPECT_FALSE(list.stale());
  list.note_motion(0.0002, 0.0002, none.rate * 1.0);
  EXPECT_TRUE(list.stale());
  // With a shear the list is stale only when both bounds fail: the whole displacement
  // (here 0.11 > skin/2) and the deviation with the shear (0.02 + 0.94 * 0.05 = 0.067).
  list.build(random_points({0, 0, 0}, {3, 3, 3}, 10, 1));
  list.note_motion(0.11, 0.01, 0.05);
  EXPECT_FALSE(list.stale());
  list.note_motion(0.0, 0.0, 0.1); // 0.02 + 0.94 * 0.15 = 0.161
  EXPECT_FALSE(list.stale());
  list.note_motion(0.0, 0.0, 0.05); // 0.02 + 0.94 * 0.2 = 0.208
  EXPECT_TRUE(list.stale());
}

} // namespace
} // namespace magsph
