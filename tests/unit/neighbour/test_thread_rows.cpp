// thread_rows: the rows of a pair pass cut into contiguous ranges, one a thread.
#include <gtest/gtest.h>

#include <cstddef>

#include "magsph/neighbour/thread_scratch.hpp"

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

} // namespace
} // namespace magsph
