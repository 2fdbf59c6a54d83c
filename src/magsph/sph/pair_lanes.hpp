#pragma once
/// \file pair_lanes.hpp
/// The force pass's eq. (1) pair term, and the concentration gradient's pair term that particle
/// shifting adds to it or the continuity equation's, for one block of eight listed fluid
/// neighbours, from the gather to the result in AVX-512 registers, without the unit-stride buffers
/// the portable loop goes through (docs/PERFORMANCE.md, "Where the time goes"); and the density
/// pass's W the same way. Every lane runs the operations of fluid_pair_term,
/// concentration_pair_term and continuity_pair_term (fluid_pair_term.hpp; 1/r by inverse_sqrt's
/// VRSQRT14 and Newton steps in both), or of the density pass's QuinticKernel::value, in the same
/// order, without fused multiply-adds (the project is compiled with -ffp-contract=off), so a
/// block gives bit for bit what the portable loop gives and the pass's result does not depend on
/// which path a pair takes (PairLanes.* compare every lane).
/// The literal viscous term only: the isotropic one takes the portable loop.

#include "magsph/sph/fluid_pair_term.hpp"
#include "magsph/sph/neighbour_gather.hpp"

#if MAGSPH_LANE_GATHER
namespace magsph::detail {

/// The pass's constants broadcast to eight lanes.
struct PairLaneConstants {
  __m512d length_x, length_y, length_z;             ///< box lengths
  __m512d inv_length_x, inv_length_y, inv_length_z; ///< 1/L periodic, 0 otherwise
  __m512d inv_h, derivative_factor, sigma;          ///< 1/h, -5 sigma / h, sigma
  __m512d visc, inv_m, r2_floor;                    ///< (D + 2) eta0, 1/m, r^2 floor

  explicit PairLaneConstants(const FluidPairConstants& c) noexcept
      : length_x(_mm512_set1_pd(c.box.length().x)), length_y(_mm512_set1_pd(c.box.length().y)),
        length_z(_mm512_set1_pd(c.box.length().z)),
        inv_length_x(_mm512_set1_pd(c.box.inverse_length().x)),
        inv_length_y(_mm512_set1_pd(c.box.inverse_length().y)),
        inv_length_z(_mm512_set1_pd(c.box.inverse_length().z)),
        inv_h(_mm512_set1_pd(1.0 / c.kernel.h())),
        derivative_factor(_mm512_set1_pd(-5.0 * c.kernel.sigma() * (1.0 / c.kernel.h()))),
        sigma(_mm512_set1_pd(c.kernel.sigma())), visc(_mm512_set1_pd(c.visc)),
        inv_m(_mm512_set1_pd(c.inv_m)), r2_floor(_mm512_set1_pd(c.r2_floor)) {}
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

/// The minimum image of eight differences; without Wrap the differences themselves, which are
/// the same to the bit for a row that no pair within the cut-off crosses a periodic face of
/// (far_from_periodic_faces, fluid_pair_term.hpp).
template <bool Wrap = true>
inline Lanes3 minimum_image_lanes(const PairLaneConstants& c, const Lanes3& d) noexcept {
  if constexpr (!Wrap)
    return d;
  return {min_image(d.x, c.length_x, c.inv_length_x), min_image(d.y, c.length_y, c.inv_length_y),
          min_image(d.z, c.length_z, c.inv_length_z)};
}

/// x_i - x_j for the eight j, minimum image (minimum_image_lanes).
template <bool Wrap = true>
inline Lanes3 separations(const PairLaneConstants& c, const Vec3 xi, const Vec3* x,
                          const std::uint32_t* idx) noexcept {
  return minimum_image_lanes<Wrap>(c, difference_lanes(xi, x, idx));
}

/// (a.x b.x + a.y b.y) + a.z b.z (dot in vec3.hpp).
inline __m512d dot(const Lanes3& a, const Lanes3& b) noexcept {
  return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z));
}

/// The quintic kernel's three clamped terms max(3 - q, 0), max(2 - q, 0), max(1 - q, 0) at
/// q = r/h (QuinticKernel's pos), as max instructions.
struct KernelClampLanes {
  __m512d a, b, e;
};
inline KernelClampLanes kernel_clamps(const PairLaneConstants& c, __m512d r) noexcept {
  const __m512d q = mul(r, c.inv_h), zero = _mm512_setzero_pd();
  return {_mm512_max_pd(sub(broadcast(3.0), q), zero), _mm512_max_pd(sub(broadcast(2.0), q), zero),
          _mm512_max_pd(sub(broadcast(1.0), q), zero)};
}

/// dW/dr of the eight pairs (QuinticKernel::derivative): pow4(t) = (t t)(t t).
inline __m512d kernel_derivative(const PairLaneConstants& c, __m512d r) noexcept {
  const auto pow4 = [](__m512d t) {
    const __m512d t2 = mul(t, t);
    return mul(t2, t2);
  };
  const auto [a, b, e] = kernel_clamps(c, r);
  return mul(c.derivative_factor,
             add(sub(pow4(a), mul(broadcast(6.0), pow4(b))), mul(broadcast(15.0), pow4(e))));
}

/// W(r) of the eight pairs (QuinticKernel::value): pow5(t) = ((t t)(t t)) t.
inline __m512d kernel_value(const PairLaneConstants& c, __m512d r) noexcept {
  const auto pow5 = [](__m512d t) {
    const __m512d t2 = mul(t, t);
    return mul(mul(t2, t2), t);
  };
  const auto [a, b, e] = kernel_clamps(c, r);
  return mul(c.sigma,
             add(sub(pow5(a), mul(broadcast(6.0), pow5(b))), mul(broadcast(15.0), pow5(e))));
}

/// The density pass's W(r_ij) of i and each of its eight neighbours idx[0..7], r the square
/// root of r^2 as density_row (fluid_rows.hpp) takes it: its portable loop's operations in the
/// same order, so every lane is that loop's value to the bit.
template <bool Wrap = true>
inline __m512d density_lanes(const PairLaneConstants& c, const Vec3 xi, const Vec3* x,
                             const std::uint32_t* idx) noexcept {
  const Lanes3 r = separations<Wrap>(c, xi, x, idx);
  return kernel_value(c, _mm512_sqrt_pd(dot(r, r)));
}

/// inverse_sqrt (fluid_pair_term.hpp) of eight values: VRSQRT14's estimate and two Newton
/// steps, the same operations in the same order.
inline __m512d inverse_sqrt_lanes(const __m512d r2) noexcept {
  const __m512d half_r2 = mul(broadcast(0.5), r2);
  __m512d y = _mm512_rsqrt14_pd(r2);
  y = mul(y, sub(broadcast(1.5), mul(half_r2, mul(y, y))));
  y = mul(y, sub(broadcast(1.5), mul(half_r2, mul(y, y))));
  return y;
}

/// What both pair terms need of the eight pairs of i and idx[0..7] besides r = r_ij (minimum
/// image) itself: 1/r (r^2 floored) and W'(r), as fluid_pair_term and concentration_pair_term
/// take them. (r stays out of the record: GCC copied a record holding it through the stack,
/// six 256-bit loads and stores a block.)
struct PairGeometryLanes {
  __m512d inv_r, wp;
};
inline PairGeometryLanes pair_geometry(const PairLaneConstants& c, const Lanes3& r) noexcept {
  const __m512d r2 = _mm512_max_pd(dot(r, r), c.r2_floor);
  const __m512d inv_r = inverse_sqrt_lanes(r2);
  return {inv_r, kernel_derivative(c, mul(r2, inv_r))};
}

/// fluid_pair_term<false> of the eight pairs from their geometry, ru = r_ij . u with
/// u = v_i - v_j, and the two pair sums.
inline Lanes3 force_terms(const PairLaneConstants& c, const Lanes3& r, const PairGeometryLanes& g,
                          const __m512d ru, const PairSumLanes& sums) noexcept {
  const __m512d visc_term = mul(mul(mul(mul(c.visc, sums.sum_inv), ru), g.inv_r), g.inv_r);
  const __m512d scale = mul(mul(mul(sub(visc_term, sums.sum_p), g.wp), g.inv_r), c.inv_m);
  return {mul(r.x, scale), mul(r.y, scale), mul(r.z, scale)};
}

/// fluid_pair_term<false> of i and each of its eight fluid neighbours idx[0..7];
/// inv_di2 = 1/d_i^2, p_over_di2 = P_i/d_i^2. The neighbour data come from the blocks of
/// neighbour_gather.hpp, kept in registers, all gathered before the arithmetic.
template <bool Wrap = true>
inline Lanes3 force_lanes(const PairLaneConstants& c, const Vec3 xi, const Vec3 vi,
                          const double inv_di2, const double p_over_di2, const Vec3* x,
                          const Vec3* v, const PairFactors* f, const std::uint32_t* idx) noexcept {
  const Lanes3 r = separations<Wrap>(c, xi, x, idx);
  const Lanes3 u = difference_lanes(vi, v, idx);
  const PairSumLanes sums = pair_sum_lanes(inv_di2, p_over_di2, idx, f);
  return force_terms(c, r, pair_geometry(c, r), dot(r, u), sums);
}

/// continuity_pair_term of the eight pairs from their geometry and ru = r_ij . u.
inline __m512d rate_terms(const PairGeometryLanes& g, const __m512d ru) noexcept {
  return mul(mul(ru, g.wp), g.inv_r);
}

/// force_lanes and continuity_pair_term of the same eight pairs, from one gather, one geometry
/// and one r_ij . u.
struct ForceAndRateLanes {
  Lanes3 force;
  __m512d rate;
};
template <bool Wrap = true>
inline ForceAndRateLanes
force_and_rate_lanes(const PairLaneConstants& c, const Vec3 xi, const Vec3 vi, const double inv_di2,
                     const double p_over_di2, const Vec3* x, const Vec3* v, const PairFactors* f,
                     const std::uint32_t* idx) noexcept {
  const Lanes3 r = separations<Wrap>(c, xi, x, idx);
  const Lanes3 u = difference_lanes(vi, v, idx);
  const PairSumLanes sums = pair_sum_lanes(inv_di2, p_over_di2, idx, f);
  const PairGeometryLanes g = pair_geometry(c, r);
  const __m512d ru = dot(r, u);
  return {force_terms(c, r, g, ru, sums), rate_terms(g, ru)};
}

/// concentration_pair_term of i and its eight neighbours idx[0..7], given their geometry;
/// inv_di = 1/d_i, inv_d the neighbours' 1/d.
struct ConcentrationLanes {
  Lanes3 to_i, to_j;
};
inline ConcentrationLanes concentration_lanes(const Lanes3& r, const PairGeometryLanes& g,
                                              const double inv_di, const __m512d inv_dj) noexcept {
  const __m512d scale = mul(g.wp, g.inv_r);
  const __m512d a = mul(scale, inv_dj), b = mul(scale, broadcast(inv_di));
  return {{mul(r.x, a), mul(r.y, a), mul(r.z, a)}, {mul(r.x, b), mul(r.y, b), mul(r.z, b)}};
}

/// force_lanes and concentration_lanes of the same eight pairs, from one gather and one
/// geometry; inv_di = 1/d_i, inv_d the neighbours' 1/d.
struct ForceAndConcentrationLanes {
  Lanes3 force;
  ConcentrationLanes concentration;
};
template <bool Wrap = true>
inline ForceAndConcentrationLanes
force_and_concentration_lanes(const PairLaneConstants& c, const Vec3 xi, const Vec3 vi,
                              const double inv_di2, const double p_over_di2, const double inv_di,
                              const Vec3* x, const Vec3* v, const PairFactors* f,
                              const double* inv_d, const std::uint32_t* idx) noexcept {
  const Lanes3 r = separations<Wrap>(c, xi, x, idx);
  const Lanes3 u = difference_lanes(vi, v, idx);
  const PairSumLanes sums = pair_sum_lanes(inv_di2, p_over_di2, idx, f);
  const __m512d inv_dj = _mm512_i32gather_pd(load_indices(idx), inv_d, 8);
  const PairGeometryLanes g = pair_geometry(c, r);
  return {force_terms(c, r, g, dot(r, u), sums), concentration_lanes(r, g, inv_di, inv_dj)};
}

} // namespace magsph::detail
#endif
