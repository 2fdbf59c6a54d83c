#pragma once
/// \file neighbour_gather.hpp
/// Copies what a block of a neighbour row needs of each listed neighbour j into unit-stride
/// arrays, so that the pair arithmetic of the density and force passes runs as plain vector
/// loops. Values are moved and combined by the same IEEE operations, in the same order, as if
/// the pair loop read them itself: the passes' results do not depend on this code.
///
/// With AVX-512 each block of eight neighbours takes one masked 256-bit load per 3-vector (the
/// fourth double is masked off, so the last element of an array is read safely) and a register
/// transpose, 8 loads and 11 shuffles for 24 doubles, the PairFactors records one 128-bit load
/// a neighbour (pair_sum_lanes), and a hardware gather per scalar array;
/// the rest of an isotropic force row (the other force rows and the density rows run their
/// last block in the lanes of pair_lanes.hpp), and every row without AVX-512, takes
/// scalar loads, kept out of GCC's vectoriser, whose emulated gathers they replace
/// (docs/PERFORMANCE.md, "Where the time goes").

#include <cstddef>
#include <cstdint>

#include "magsph/core/particle_store.hpp"
#include "magsph/core/vec3.hpp"

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include "magsph/sph/intrinsics.hpp"
#define MAGSPH_LANE_GATHER 1
#else
#define MAGSPH_LANE_GATHER 0
#endif

#if defined(__GNUC__) && !defined(__clang__)
#define MAGSPH_SCALAR_LOOPS __attribute__((optimize("no-tree-vectorize")))
#else
#define MAGSPH_SCALAR_LOOPS
#endif

namespace magsph {
namespace detail {

#if MAGSPH_LANE_GATHER
/// Neighbours per vector block.
constexpr std::size_t kGatherLanes = 8;

struct Lanes3 {
  __m512d x, y, z;
};

/// {base[idx[k]].x}, {.y}, {.z} for k = 0..7.
[[gnu::always_inline]] inline Lanes3 gather_lanes(const Vec3* base,
                                                  const std::uint32_t* idx) noexcept {
  constexpr __mmask8 kXyz = 0x7;
  const auto load = [&](int k) { return _mm256_maskz_loadu_pd(kXyz, &base[idx[k]].x); };
  const auto pair = [&](int lo, int hi) {
    return _mm512_insertf64x4(_mm512_castpd256_pd512(load(lo)), load(hi), 1);
  };
  // a_k = [x_k y_k z_k 0 | x_k+4 y_k+4 z_k+4 0]
  const __m512d a0 = pair(0, 4), a1 = pair(1, 5), a2 = pair(2, 6), a3 = pair(3, 7);
  // t0 = [x0 x1 z0 z1 | x4 x5 z4 z5], t1 = [y0 y1 0 0 | y4 y5 0 0]; t2, t3 the same for 2, 3
  const __m512d t0 = _mm512_unpacklo_pd(a0, a1), t1 = _mm512_unpackhi_pd(a0, a1);
  const __m512d t2 = _mm512_unpacklo_pd(a2, a3), t3 = _mm512_unpackhi_pd(a2, a3);
  const __m512i first = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i second = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  return {_mm512_permutex2var_pd(t0, first, t2), _mm512_permutex2var_pd(t1, first, t3),
          _mm512_permutex2var_pd(t0, second, t2)};
}

[[gnu::always_inline]] inline __m256i load_indices(const std::uint32_t* idx) noexcept {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx));
}

/// {a - base[idx[k]]} componentwise for k = 0..7 (a block of gather_differences).
[[gnu::always_inline]] inline Lanes3 difference_lanes(const Vec3 a, const Vec3* base,
                                                      const std::uint32_t* idx) noexcept {
  const Lanes3 b = gather_lanes(base, idx);
  return {_mm512_sub_pd(_mm512_set1_pd(a.x), b.x), _mm512_sub_pd(_mm512_set1_pd(a.y), b.y),
          _mm512_sub_pd(_mm512_set1_pd(a.z), b.z)};
}

/// Eight indices from \p block, or, when only \p left < 8 remain there, their copy in
/// \p padded with the last one repeated (lanes whose results are dropped).
[[gnu::always_inline]] inline const std::uint32_t*
whole_block(const std::uint32_t* block, std::size_t left, std::uint32_t* padded) noexcept {
  if (left >= kGatherLanes)
    return block;
  for (std::size_t k = 0; k < kGatherLanes; ++k)
    padded[k] = block[k < left ? k : left - 1];
  return padded;
}

/// The neighbours' 1/d_j^2 and P_j/d_j^2 for k = 0..7: each j's PairFactors record in one
/// 128-bit load, two 256-bit and one 512-bit insert a quarter, and the even and odd doubles
/// apart by one two-source permute each.
struct PairSumLanes {
  __m512d sum_inv, sum_p;
};
static_assert(sizeof(PairFactors) == 2 * sizeof(double) && offsetof(PairFactors, p_over_d2) == 8,
              "a PairFactors record is loaded as two packed doubles");
[[gnu::always_inline]] inline PairSumLanes factor_lanes(const std::uint32_t* idx,
                                                        const PairFactors* f) noexcept {
  const auto two = [&](int a, int b) {
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(&f[idx[a]].inv_d2)),
                                _mm_loadu_pd(&f[idx[b]].inv_d2), 1);
  };
  // lo = [1/d0^2 P0/d0^2 ... 1/d3^2 P3/d3^2], hi the same for 4..7
  const __m512d lo = _mm512_insertf64x4(_mm512_castpd256_pd512(two(0, 1)), two(2, 3), 1);
  const __m512d hi = _mm512_insertf64x4(_mm512_castpd256_pd512(two(4, 5)), two(6, 7), 1);
  const __m512i even = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14);
  const __m512i odd = _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15);
  return {_mm512_permutex2var_pd(lo, even, hi), _mm512_permutex2var_pd(lo, odd, hi)};
}

/// The force pass's two pair sums for k = 0..7 (a block of gather_pair_sums):
/// 1/d_i^2 + 1/d_j^2 and P_i/d_i^2 + P_j/d_j^2.
[[gnu::always_inline]] inline PairSumLanes pair_sum_lanes(const double inv_di2,
                                                          const double p_over_di2,
                                                          const std::uint32_t* idx,
                                                          const PairFactors* f) noexcept {
  const PairSumLanes j = factor_lanes(idx, f);
  return {_mm512_add_pd(_mm512_set1_pd(inv_di2), j.sum_inv),
          _mm512_add_pd(_mm512_set1_pd(p_over_di2), j.sum_p)};
}
#endif

} // namespace detail

/// o_k = a - base[idx[k]] componentwise into ox, oy, oz, for k < len.
MAGSPH_SCALAR_LOOPS inline void
gather_differences(const Vec3 a, const std::uint32_t* __restrict idx, const std::size_t len,
                   const Vec3* __restrict base, double* __restrict ox, double* __restrict oy,
                   double* __restrict oz) noexcept {
  std::size_t k = 0;
#if MAGSPH_LANE_GATHER
  for (; k + detail::kGatherLanes <= len; k += detail::kGatherLanes) {
    const detail::Lanes3 o = detail::difference_lanes(a, base, idx + k);
    _mm512_storeu_pd(ox + k, o.x), _mm512_storeu_pd(oy + k, o.y), _mm512_storeu_pd(oz + k, o.z);
  }
#endif
  for (; k < len; ++k) {
    const Vec3 b = base[idx[k]];
    ox[k] = a.x - b.x, oy[k] = a.y - b.y, oz[k] = a.z - b.z;
  }
}

/// o_k = base[idx[k]] for k < len.
MAGSPH_SCALAR_LOOPS inline void gather_values(const std::uint32_t* __restrict idx,
                                              const std::size_t len, const double* __restrict base,
                                              double* __restrict out) noexcept {
  std::size_t k = 0;
#if MAGSPH_LANE_GATHER
  for (; k + detail::kGatherLanes <= len; k += detail::kGatherLanes)
    _mm512_storeu_pd(out + k, _mm512_i32gather_pd(detail::load_indices(idx + k), base, 8));
#endif
  for (; k < len; ++k)
    out[k] = base[idx[k]];
}

/// The force pass's two pair sums for k < len, j = idx[k]:
///   sum_inv_k = inv_di2 + f[j].inv_d2        (1/d_i^2 + 1/d_j^2)
///   sum_p_k   = p_over_di2 + f[j].p_over_d2  (P_i/d_i^2 + P_j/d_j^2)
MAGSPH_SCALAR_LOOPS inline void
gather_pair_sums(const double inv_di2, const double p_over_di2, const std::uint32_t* __restrict idx,
                 const std::size_t len, const PairFactors* __restrict f, double* __restrict sum_inv,
                 double* __restrict sum_p) noexcept {
  std::size_t k = 0;
#if MAGSPH_LANE_GATHER
  for (; k + detail::kGatherLanes <= len; k += detail::kGatherLanes) {
    const detail::PairSumLanes o = detail::pair_sum_lanes(inv_di2, p_over_di2, idx + k, f);
    _mm512_storeu_pd(sum_inv + k, o.sum_inv), _mm512_storeu_pd(sum_p + k, o.sum_p);
  }
#endif
  for (; k < len; ++k) {
    const PairFactors& fj = f[idx[k]];
    sum_inv[k] = inv_di2 + fj.inv_d2;
    sum_p[k] = p_over_di2 + fj.p_over_d2;
  }
}

} // namespace magsph
