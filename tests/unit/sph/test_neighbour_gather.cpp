// The neighbour gather: the vector blocks and the scalar rest copy exactly what the pair loops
// would read themselves, lane for lane, up to the last element of an array.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "magsph/core/vec3.hpp"
#include "magsph/sph/neighbour_gather.hpp"

namespace magsph {
namespace {

struct Data {
  std::vector<Vec3> x;
  std::vector<PairFactors> f;
  std::vector<std::uint32_t> idx;
};

// n particles with distinct random values; a row of 21 indices that starts and ends with the
// array's last element (read by the masked loads without reading past it) and repeats none
// in a block of eight, in no order.
Data make_data(std::size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  Data d;
  for (std::size_t i = 0; i < n; ++i) {
    d.x.push_back({u(rng), u(rng), u(rng)});
    d.f.push_back({u(rng) + 6.0, u(rng)});
  }
  const auto last = static_cast<std::uint32_t>(n - 1);
  d.idx = {last, 3, 0, 17, 9, 30, 12, 5, 22, 1, 36, 14, 8, 27, 2, 19, 33, 6, 11, 25, last};
  return d;
}

TEST(NeighbourGather, DifferencesMatchScalarReadsForEveryLengthAndLane) {
  const Data d = make_data(37);
  const Vec3 a{0.3, -1.7, 2.9};
  for (std::size_t len = 0; len <= d.idx.size(); ++len) {
    std::vector<double> ox(len), oy(len), oz(len);
    gather_differences(a, d.idx.data(), len, d.x.data(), ox.data(), oy.data(), oz.data());
    for (std::size_t k = 0; k < len; ++k) {
      const Vec3 b = d.x[d.idx[k]];
      ASSERT_EQ(ox[k], a.x - b.x) << "len " << len << " lane " << k;
      ASSERT_EQ(oy[k], a.y - b.y) << "len " << len << " lane " << k;
      ASSERT_EQ(oz[k], a.z - b.z) << "len " << len << " lane " << k;
    }
  }
}

TEST(NeighbourGather, PairSumsMatchScalarReadsForEveryLengthAndLane) {
  const Data d = make_data(37);
  const double inv_di2 = 0.81, p_over_di2 = -2.25;
  for (std::size_t len = 0; len <= d.idx.size(); ++len) {
    std::vector<double> sum_inv(len), sum_p(len);
    gather_pair_sums(inv_di2, p_over_di2, d.idx.data(), len, d.f.data(), sum_inv.data(),
                     sum_p.data());
    for (std::size_t k = 0; k < len; ++k) {
      const std::uint32_t j = d.idx[k];
      ASSERT_EQ(sum_inv[k], inv_di2 + d.f[j].inv_d2) << "len " << len << " lane " << k;
      ASSERT_EQ(sum_p[k], p_over_di2 + d.f[j].p_over_d2) << "len " << len << " lane " << k;
    }
  }
}

} // namespace
} // namespace magsph
