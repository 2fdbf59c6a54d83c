// The force pass's AVX-512 lanes: every lane equals the portable pair term bit for bit, in a
// periodic box and between walls, for pairs across the periodic boundary, beyond the cut-off
// and coincident; the same for the concentration gradient's and the continuity rate's lanes,
// and for the density pass's W.
// Without AVX-512 there are no lanes to test (the sanitizer build).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "magsph/sph/fluid_pair_term.hpp"
#include "magsph/sph/pair_lanes.hpp"

namespace magsph {
namespace {

#if MAGSPH_LANE_GATHER
struct Particles {
  std::vector<Vec3> x, v;
  std::vector<PairFactors> f;
  std::vector<double> inv_d; // the concentration lanes' 1/d (any positive values will do)
};

// n particles spread over a box 2 r_cut wide, so that about half of all pairs lie within the
// cut-off and many reach it across the periodic boundary; particle 1 sits on particle 0.
Particles make_particles(std::size_t n, const Vec3& length) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles s;
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back({length.x * u(rng), length.y * u(rng), length.z * u(rng)});
    s.v.push_back({u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5});
    const double p = 2.0 * u(rng) - 0.5, inv_d2 = 0.8 + 0.4 * u(rng);
    s.f.push_back({inv_d2, p * inv_d2});
    s.inv_d.push_back(inv_d2);
  }
  s.x[1] = s.x[0];
  return s;
}

// Every lane of force_lanes against fluid_pair_term<false> for rows i = 0..n-9, j = i+1..i+8.
void expect_lanes_equal_pair_terms(const Box& box) {
  const QuinticKernel kernel(0.3);
  const FluidPairConstants c{box, kernel, 5.0 * 0.5, 1.0 / 0.027, 1e-30 * 0.81, 0.0};
  const detail::PairLaneConstants lanes(c);
  const Particles s = make_particles(64, box.length());
  std::size_t inside = 0, across = 0, coincident = 0;
  for (std::uint32_t i = 0; i + 9 <= s.x.size(); ++i) {
    std::uint32_t idx[8];
    for (std::uint32_t k = 0; k < 8; ++k)
      idx[k] = i + 1 + k;
    const double inv_di2 = s.f[i].inv_d2, p_over_di2 = s.f[i].p_over_d2;
    const detail::Lanes3 g = detail::force_lanes(lanes, s.x[i], s.v[i], inv_di2, p_over_di2,
                                                 s.x.data(), s.v.data(), s.f.data(), idx);
    alignas(64) double gx[8], gy[8], gz[8];
    _mm512_store_pd(gx, g.x), _mm512_store_pd(gy, g.y), _mm512_store_pd(gz, g.z);
    for (std::size_t k = 0; k < 8; ++k) {
      const std::uint32_t j = idx[k];
      const Vec3 d = s.x[i] - s.x[j];
      const Vec3 want = fluid_pair_term<false>(c, d, s.v[i] - s.v[j], inv_di2 + s.f[j].inv_d2,
                                               p_over_di2 + s.f[j].p_over_d2);
      ASSERT_EQ(gx[k], want.x) << "i " << i << " j " << j;
      ASSERT_EQ(gy[k], want.y) << "i " << i << " j " << j;
      ASSERT_EQ(gz[k], want.z) << "i " << i << " j " << j;
      const double r = norm(box.min_image(d));
      inside += r < kernel.cutoff() && r > 0.0;
      across += r < kernel.cutoff() && norm(d) > kernel.cutoff();
      coincident += r == 0.0;
    }
  }
  // The rows cover what they are meant to: pairs inside the cut-off, some of them only through
  // the periodic image, and the coincident pair (whose term is zero, not NaN).
  EXPECT_GT(inside, 100U);
  EXPECT_EQ(coincident, 1U);
  if (box.periodic(0)) {
    EXPECT_GT(across, 20U);
  }
}

// Calls check(c, lanes, s, i, idx) for the rows i = 0..n-9, j = i+1..i+8, of the particles
// of make_particles over \p box.
template <class Check> void for_each_block(const Box& box, Check check) {
  const QuinticKernel kernel(0.3);
  const FluidPairConstants c{box, kernel, 5.0 * 0.5, 1.0 / 0.027, 1e-30 * 0.81, 0.0};
  const detail::PairLaneConstants lanes(c);
  const Particles s = make_particles(64, box.length());
  for (std::uint32_t i = 0; i + 9 <= s.x.size(); ++i) {
    std::uint32_t idx[8];
    for (std::uint32_t k = 0; k < 8; ++k)
      idx[k] = i + 1 + k;
    check(c, lanes, s, i, idx);
  }
}

// The force part of fused lanes for row i against force_lanes, to the bit.
void expect_force_part_equals_force_lanes(const detail::PairLaneConstants& lanes,
                                          const Particles& s, std::uint32_t i,
                                          const std::uint32_t* idx, const detail::Lanes3& force) {
  const double inv_di2 = s.f[i].inv_d2, p_over_di2 = s.f[i].p_over_d2;
  const detail::Lanes3 alone = detail::force_lanes(lanes, s.x[i], s.v[i], inv_di2, p_over_di2,
                                                   s.x.data(), s.v.data(), s.f.data(), idx);
  alignas(64) double f[2][8];
  for (const auto& [a, b] :
       {std::pair{force.x, alone.x}, std::pair{force.y, alone.y}, std::pair{force.z, alone.z}}) {
    _mm512_store_pd(f[0], a), _mm512_store_pd(f[1], b);
    for (std::size_t k = 0; k < 8; ++k)
      ASSERT_EQ(f[0][k], f[1][k]) << "force, i " << i << " lane " << k;
  }
}

// Every lane of force_and_concentration_lanes against concentration_pair_term and force_lanes,
// with the inverse densities of Particles::inv_d.
void expect_concentration_lanes_equal_pair_terms(const Box& box) {
  std::size_t nonzero = 0;
  for_each_block(box, [&](const FluidPairConstants& c, const detail::PairLaneConstants& lanes,
                          const Particles& s, std::uint32_t i, const std::uint32_t* idx) {
    const double inv_di2 = s.f[i].inv_d2, p_over_di2 = s.f[i].p_over_d2;
    const auto [force, q] = detail::force_and_concentration_lanes(
        lanes, s.x[i], s.v[i], inv_di2, p_over_di2, s.inv_d[i], s.x.data(), s.v.data(), s.f.data(),
        s.inv_d.data(), idx);
    expect_force_part_equals_force_lanes(lanes, s, i, idx, force);
    alignas(64) double got[6][8];
    _mm512_store_pd(got[0], q.to_i.x), _mm512_store_pd(got[1], q.to_i.y);
    _mm512_store_pd(got[2], q.to_i.z), _mm512_store_pd(got[3], q.to_j.x);
    _mm512_store_pd(got[4], q.to_j.y), _mm512_store_pd(got[5], q.to_j.z);
    for (std::size_t k = 0; k < 8; ++k) {
      const std::uint32_t j = idx[k];
      const ConcentrationPair want =
          concentration_pair_term(c, s.x[i] - s.x[j], s.inv_d[j], s.inv_d[i]);
      const double w[6] = {want.to_i.x, want.to_i.y, want.to_i.z,
                           want.to_j.x, want.to_j.y, want.to_j.z};
      for (int e = 0; e < 6; ++e)
        ASSERT_EQ(got[e][k], w[e]) << "i " << i << " j " << j << " component " << e;
      nonzero += norm2(want.to_i) > 0.0;
    }
  });
  EXPECT_GT(nonzero, 100U);
}

// Every lane of force_and_rate_lanes against continuity_pair_term and force_lanes.
void expect_rate_lanes_equal_pair_terms(const Box& box) {
  std::size_t nonzero = 0;
  for_each_block(box, [&](const FluidPairConstants& c, const detail::PairLaneConstants& lanes,
                          const Particles& s, std::uint32_t i, const std::uint32_t* idx) {
    const double inv_di2 = s.f[i].inv_d2, p_over_di2 = s.f[i].p_over_d2;
    const auto [force, rate] = detail::force_and_rate_lanes(
        lanes, s.x[i], s.v[i], inv_di2, p_over_di2, s.x.data(), s.v.data(), s.f.data(), idx);
    expect_force_part_equals_force_lanes(lanes, s, i, idx, force);
    alignas(64) double got[8];
    _mm512_store_pd(got, rate);
    for (std::size_t k = 0; k < 8; ++k) {
      const std::uint32_t j = idx[k];
      const double want = continuity_pair_term(c, s.x[i] - s.x[j], s.v[i] - s.v[j]);
      ASSERT_EQ(got[k], want) << "i " << i << " j " << j;
      nonzero += want != 0.0;
    }
  });
  EXPECT_GT(nonzero, 100U);
}

// Every lane of density_lanes against the density pass's portable W(|r_ij|), minimum image.
void expect_density_lanes_equal_kernel_values(const Box& box) {
  std::size_t inside = 0, beyond = 0;
  for_each_block(box, [&](const FluidPairConstants& c, const detail::PairLaneConstants& lanes,
                          const Particles& s, std::uint32_t i, const std::uint32_t* idx) {
    alignas(64) double got[8];
    _mm512_store_pd(got, detail::density_lanes(lanes, s.x[i], s.x.data(), idx));
    for (std::size_t k = 0; k < 8; ++k) {
      const std::uint32_t j = idx[k];
      const double want = c.kernel.value(std::sqrt(norm2(box.min_image(s.x[i] - s.x[j]))));
      ASSERT_EQ(got[k], want) << "i " << i << " j " << j;
      inside += want > 0.0;
      beyond += want == 0.0;
    }
  });
  // Pairs on both sides of the cut-off, where W's last branch clamps to zero.
  EXPECT_GT(inside, 100U);
  EXPECT_GT(beyond, 20U);
}

TEST(PairLanes, DensityLanesEqualThePortableKernelValue) {
  expect_density_lanes_equal_kernel_values(Box({1.8, 1.8, 1.8}, {true, true, true}));
  expect_density_lanes_equal_kernel_values(Box({1.8, 1.8, 1.8}, {true, true, false}));
}

TEST(PairLanes, RateLanesEqualThePortablePairTerm) {
  expect_rate_lanes_equal_pair_terms(Box({1.8, 1.8, 1.8}, {true, true, true}));
  expect_rate_lanes_equal_pair_terms(Box({1.8, 1.8, 1.8}, {true, true, false}));
}

TEST(PairLanes, ConcentrationLanesEqualThePortablePairTerm) {
  expect_concentration_lanes_equal_pair_terms(Box({1.8, 1.8, 1.8}, {true, true, true}));
  expect_concentration_lanes_equal_pair_terms(Box({1.8, 1.8, 1.8}, {true, true, false}));
}

TEST(PairLanes, EqualThePortablePairTermInAPeriodicBox) {
  expect_lanes_equal_pair_terms(Box({1.8, 1.8, 1.8}, {true, true, true}));
}

TEST(PairLanes, EqualThePortablePairTermBetweenWalls) {
  expect_lanes_equal_pair_terms(Box({1.8, 1.8, 1.8}, {true, true, false}));
}

#else
TEST(PairLanes, NeedAvx512) {
  GTEST_SKIP() << "built without AVX-512: the force pass takes the portable loop only";
}
#endif

} // namespace
} // namespace magsph
