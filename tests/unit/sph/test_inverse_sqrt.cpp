// The pair terms' 1/sqrt(r^2) (inverse_sqrt): with AVX-512 an estimate of 14 bits and two Newton
// steps in double. It must agree with 1.0 / std::sqrt (itself two roundings) to within four ulp
// over every r^2 a pair can have, from the floor for coincident pairs to far beyond the cut-off, in
// any units (SI ones included), and the AVX-512 lanes must give the same bits as the scalar form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "magsph/sph/fluid_pair_term.hpp"
#include "magsph/sph/pair_lanes.hpp"

namespace magsph {
namespace {

// (r/h)^2 from the pair terms' floor (9e-30) to 1e6, evenly in log, with the lattice's exact
// squares n dx^2 among them, for h = 0.3 (the presets), 3e-7 (a micrometre bead in metres) and
// 300: r^2 from 1e-42 to 1e11.
std::vector<double> squares() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> e(std::log10(9e-30), 6.0);
  std::vector<double> out;
  for (const double h : {0.3, 3e-7, 300.0}) {
    for (int k = 0; k < 10000; ++k)
      out.push_back(std::pow(10.0, e(rng)) * h * h);
    for (int n = 1; n <= 12; ++n)
      out.push_back(n * h * h);
  }
  return out;
}

// Distance in units in the last place of \p want.
double ulps(double got, double want) {
  return std::abs(got - want) / (std::nextafter(want, 2.0 * want) - want);
}

TEST(InverseSqrt, IsWithinFourUlpOfOneOverTheSquareRoot) {
  double worst = 0.0;
  for (const double r2 : squares())
    worst = std::max(worst, ulps(inverse_sqrt(r2), 1.0 / std::sqrt(r2)));
  // Measured: 3 ulp at worst with AVX-512 (the Newton steps' roundings and the reference's
  // own two), 0 without. One step from 14 bits leaves about 2^-27, some 4e7 ulp, so this fails
  // without the second.
  EXPECT_LE(worst, 4.0);
}

#if MAGSPH_LANE_GATHER
TEST(InverseSqrt, TheLanesGiveTheScalarBits) {
  const std::vector<double> r2 = squares();
  for (std::size_t k = 0; k + 8 <= r2.size(); k += 8) {
    alignas(64) double got[8];
    _mm512_store_pd(got, detail::inverse_sqrt_lanes(_mm512_loadu_pd(r2.data() + k)));
    for (std::size_t l = 0; l < 8; ++l)
      ASSERT_EQ(got[l], inverse_sqrt(r2[k + l])) << "r2 " << r2[k + l];
  }
}
#endif

} // namespace
} // namespace magsph
