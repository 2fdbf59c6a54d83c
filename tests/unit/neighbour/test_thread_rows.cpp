// thread_rows, ThreadScratch::rows and VerletList::balanced_split: the rows of a pair pass cut
// into contiguous ranges, one a thread, evenly or by the list's work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "magsph/core/error.hpp"
#include "magsph/neighbour/thread_scratch.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "support/sheared_box.hpp"

namespace magsph {
namespace {

TEST(ThreadRows, CoverEveryRowOnceInAscendingRangesOfNearlyEqualSize) {
  for (const std::size_t n : {0UL, 1UL, 2UL, 7UL, 97336UL, 97337UL})
    for (const int team : {1, 2, 3, 8}) {
      std::size_t next = 0, smallest = n, largest = 0;
      for (int t = 0; t < team; ++t) {
        const auto [first, last] = thread_rows(n, t, team);
        EXPECT_EQ(first, next) << "n " << n << " team " << team << " thread " << t;
        ASSERT_LE(first, last);
        smallest = std::min(smallest, last - first);
        largest = std::max(largest, last - first);
        next = last;
      }
      EXPECT_EQ(next, n) << "n " << n << " team " << team;
      EXPECT_LE(largest - smallest, 1U) << "n " << n << " team " << team;
    }
  // The earlier threads take the extra rows: 7 rows on 3 threads are 3, 2, 2.
  EXPECT_EQ(thread_rows(7, 0, 3), std::make_pair(std::size_t{0}, std::size_t{3}));
  EXPECT_EQ(thread_rows(7, 1, 3), std::make_pair(std::size_t{3}, std::size_t{5}));
  EXPECT_EQ(thread_rows(7, 2, 3), std::make_pair(std::size_t{5}, std::size_t{7}));
}

TEST(ThreadRows, AScratchCutsByItsSplitWhereTheSplitIsForTheTeamAndTheRows) {
  ThreadScratch scratch;
  scratch.resize(2, 10);
  EXPECT_EQ(scratch.rows(10, 1, 2), thread_rows(10, 1, 2)); // no split set: even
  scratch.set_split({0, 7, 10});
  EXPECT_EQ(scratch.rows(10, 0, 2), std::make_pair(std::size_t{0}, std::size_t{7}));
  EXPECT_EQ(scratch.rows(10, 1, 2), std::make_pair(std::size_t{7}, std::size_t{10}));
  EXPECT_EQ(scratch.rows(12, 1, 2), thread_rows(12, 1, 2)); // another row count
  EXPECT_EQ(scratch.rows(10, 1, 3), thread_rows(10, 1, 3)); // another team
  EXPECT_THROW(scratch.set_split({0, 7, 5}), SetupError);
  EXPECT_THROW(scratch.set_split({1, 10}), SetupError);
  scratch.set_split({});
  EXPECT_EQ(scratch.rows(10, 1, 2), thread_rows(10, 1, 2));
}

TEST(ThreadRows, TheBalancedSplitGivesEachThreadAnEqualShareOfTheListsWork) {
  // Between walls: the boundary rows are short (they list no neighbours of their own wall)
  // and the half list gives the lower rows the pairs across the middle, so rows are uneven.
  const Simulation sim(testing_support::disordered_box(BoxParams::Kind::Walls, 2.0, 2.0, 2.5));
  const VerletList list = testing_support::fresh_list(sim, sim.particles(), 1);
  const std::size_t n = list.size();
  std::vector<std::uint64_t> work(n + 1, 0); // the work before row i: entries and row costs
  std::uint64_t longest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t row = list.row(i).size() + VerletList::kRowCost;
    work[i + 1] = work[i] + row;
    longest = std::max(longest, row);
  }
  for (const int team : {1, 2, 3}) {
    const std::vector<std::size_t> bounds = list.balanced_split(team);
    ASSERT_EQ(bounds.size(), static_cast<std::size_t>(team) + 1);
    EXPECT_EQ(bounds.front(), 0U);
    EXPECT_EQ(bounds.back(), n);
    for (int t = 0; t < team; ++t) {
      const std::size_t first = bounds[static_cast<std::size_t>(t)];
      const std::size_t last = bounds[static_cast<std::size_t>(t) + 1];
      ASSERT_LE(first, last);
      const double share = static_cast<double>(work[last] - work[first]);
      EXPECT_NEAR(share, static_cast<double>(work[n]) / team, static_cast<double>(longest))
          << "team " << team << " thread " << t;
      // Without escapes, exactly the first row at or past an equal share of the entries and
      // row costs: the cut of the words, as before escapes were weighed apart.
      const std::uint64_t target = work[n] * static_cast<std::uint64_t>(t) / team;
      const auto at = std::lower_bound(work.begin(), work.end(), target);
      EXPECT_EQ(first, static_cast<std::size_t>(at - work.begin()))
          << "team " << team << " thread " << t;
    }
  }
  // The even split of the same rows is off by far more than a row.
  const std::size_t half = thread_rows(n, 1, 2).first;
  EXPECT_GT(std::abs(static_cast<double>(work[half]) - 0.5 * static_cast<double>(work[n])),
            4.0 * static_cast<double>(longest));
}

TEST(ThreadRows, TheBalancedSplitCountsAPairAcrossAPeriodicFaceAsOneAndAHalfEntries) {
  // 70 000 points ordered along z in a periodic box: the pairs across the z faces are more
  // than 65 535 slots apart, escapes of three words, all in the first rows. The split weighs
  // an escape as 1.5 entries (measured, docs/PERFORMANCE.md); counted as its three words or
  // as one entry the first thread's share would be off by more than a row.
  const Box box({40.0, 40.0, 40.0}, {true, true, true});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 40.0);
  std::vector<Vec3> x(70'000);
  for (Vec3& p : x)
    p = {u(rng), u(rng), u(rng)};
  std::sort(x.begin(), x.end(), [](const Vec3& a, const Vec3& b) { return a.z < b.z; });
  VerletList list(box, 1.0, 0.1);
  list.build(x, 2);
  const std::size_t n = list.size();
  // The work before row i in half entries, and the same with an escape as 1 and as 3 entries.
  std::vector<std::uint64_t> work(n + 1, 0), as_one(n + 1, 0), as_three(n + 1, 0);
  std::uint64_t longest = 0, escapes = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<std::uint32_t> row = list.row(i);
    std::uint64_t far = 0;
    for (const std::uint32_t j : row)
      far += encoded_words(i, j) == 3;
    const std::uint64_t base = 2 * (VerletList::kRowCost + row.size());
    work[i + 1] = work[i] + base + far;
    as_one[i + 1] = as_one[i] + base;
    as_three[i + 1] = as_three[i] + base + 4 * far;
    longest = std::max(longest, base + 4 * far);
    escapes += far;
  }
  ASSERT_GT(escapes, list.pair_count() / 200) << "the z faces' pairs are escapes";
  const std::size_t middle = list.balanced_split(2)[1];
  const auto off = [&](const std::vector<std::uint64_t>& w) {
    return std::abs(static_cast<double>(w[middle]) - 0.5 * static_cast<double>(w[n]));
  };
  EXPECT_LE(off(work), static_cast<double>(longest));
  EXPECT_GT(off(as_one), 2.0 * static_cast<double>(longest));
  EXPECT_GT(off(as_three), 2.0 * static_cast<double>(longest));
}

} // namespace
} // namespace magsph
