#pragma once
/// \file pair_lanes.hpp
/// The force pass's eq. (1) pair term for one block of eight listed fluid neighbours, from
/// the gather to the result in AVX-512 registers, without the unit-stride buffers the portable
/// loop goes through (docs/PERFORMANCE.md, "Where the time goes"). Every lane runs the IEEE
/// operations of fluid_pair_term (fluid_pair_term.hpp) in the same order, without fused
/// multiply-adds (the including file is compiled with -ffp-contract=off), so a block gives bit
/// for bit what the portable loop gives and the pass's result does not depend on which path a
/// pair takes (PairLanes.* compare every lane). The literal viscous term only: the isotropic
/// one takes the portable loop.

#include "magsph/sph/fluid_pair_term.hpp"
#include "magsph/sph/neighbour_gather.hpp"

#if MAGSPH_LANE_GATHER
namespace magsph::detail {

/// The pass's constants broadcast to eight lanes.
struct PairLaneConstants {
  __m512d length_x, length_y, length_z;             ///< box lengths
  __m512d inv_length_x, inv_length_y, inv_length_z; ///< 1/L periodic, 0 otherwise
  __m512d inv_h, derivative_factor;                 ///< 1/h, -5 sigma / h
  __m512d visc, inv_m, r2_floor;                    ///< (D + 2) eta0, 1/m, r^2 floor

  explicit PairLaneConstants(const FluidPairConstants& c) noexcept
      : length_x(_mm512_set1_pd(c.box.length().x)), length_y(_mm512_set1_pd(c.box.length().y)),
        length_z(_mm512_set1_pd(c.box.length().z)),
        inv_length_x(_mm512_set1_pd(c.box.inverse_length().x)),
        inv_length_y(_mm512_set1_pd(c.box.inverse_length().y)),
        inv_length_z(_mm512_set1_pd(c.box.inverse_length().z)),
        inv_h(_mm512_set1_pd(1.0 / c.kernel.h())),
        derivative_factor(_mm512_set1_pd(-5.0 * c.kernel.sigma() * (1.0 / c.kernel.h()))),
        visc(_mm512_set1_pd(c.visc)), inv_m(_mm512_set1_pd(c.inv_m)),
        r2_floor(_mm512_set1_pd(c.r2_floor)) {}
};

inline __m512d mul(__m512d a, __m512d b) noexcept {
  return _mm512_mul_pd(a, b);
}
inline __m512d add(__m512d a, __m512d b) noexcept {
  return _mm512_add_pd(a, b);
}
inline __m512d sub(__m512d a, __m512d b) noexcept {
  return _mm512_sub_pd(a, b);
}
inline __m512d broadcast(double a) noexcept {
  return _mm512_set1_pd(a);
}

/// d - L nearbyint(d / L), one component (Box::min_image).
inline __m512d min_image(__m512d d, __m512d length, __m512d inv_length) noexcept {
  constexpr int kNearby = _MM_FROUND_CUR_DIRECTION | _MM_FROUND_NO_EXC;
  return sub(d, mul(length, _mm512_roundscale_pd(mul(d, inv_length), kNearby)));
}

/// x_i - x_j for the eight j, minimum image.
inline Lanes3 separations(const PairLaneConstants& c, const Vec3 xi, const Vec3* x,
                          const std::uint32_t* idx) noexcept {
  const Lanes3 d = difference_lanes(xi, x, idx);
  return {min_image(d.x, c.length_x, c.inv_length_x), min_image(d.y, c.length_y, c.inv_length_y),
          min_image(d.z, c.length_z, c.inv_length_z)};
}

/// (a.x b.x + a.y b.y) + a.z b.z (dot in vec3.hpp).
inline __m512d dot(const Lanes3& a, const Lanes3& b) noexcept {
  return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z));
}

/// dW/dr of the eight pairs (QuinticKernel::derivative): the clamps max(t, 0) as max
/// instructions, pow4(t) = (t t)(t t).
inline __m512d kernel_derivative(const PairLaneConstants& c, __m512d r) noexcept {
  const __m512d q = mul(r, c.inv_h), zero = _mm512_setzero_pd();
  const auto pow4 = [](__m512d t) {
    const __m512d t2 = mul(t, t);
    return mul(t2, t2);
  };
  const __m512d a = _mm512_max_pd(sub(broadcast(3.0), q), zero);
  const __m512d b = _mm512_max_pd(sub(broadcast(2.0), q), zero);
  const __m512d e = _mm512_max_pd(sub(broadcast(1.0), q), zero);
  return mul(c.derivative_factor,
             add(sub(pow4(a), mul(broadcast(6.0), pow4(b))), mul(broadcast(15.0), pow4(e))));
}

/// fluid_pair_term<false> of i and each of its eight fluid neighbours idx[0..7];
/// inv_di2 = 1/d_i^2, p_over_di2 = P_i/d_i^2. The neighbour data come from the blocks of
/// neighbour_gather.hpp, kept in registers.
inline Lanes3 force_lanes(const PairLaneConstants& c, const Vec3 xi, const Vec3 vi,
                          const double inv_di2, const double p_over_di2, const Vec3* x,
                          const Vec3* v, const double* p, const double* inv_d2,
                          const std::uint32_t* idx) noexcept {
  const Lanes3 r = separations(c, xi, x, idx);
  const Lanes3 u = difference_lanes(vi, v, idx);
  const auto [sum_inv, sum_p] = pair_sum_lanes(inv_di2, p_over_di2, idx, p, inv_d2);

  const __m512d r2 = _mm512_max_pd(dot(r, r), c.r2_floor);
  const __m512d inv_r = _mm512_div_pd(broadcast(1.0), _mm512_sqrt_pd(r2));
  const __m512d wp = kernel_derivative(c, mul(r2, inv_r));
  const __m512d visc_term = mul(mul(mul(mul(c.visc, sum_inv), dot(r, u)), inv_r), inv_r);
  const __m512d scale = mul(mul(mul(sub(visc_term, sum_p), wp), inv_r), c.inv_m);
  return {mul(r.x, scale), mul(r.y, scale), mul(r.z, scale)};
}

} // namespace magsph::detail
#endif
