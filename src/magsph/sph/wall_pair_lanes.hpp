#pragma once
/// \file wall_pair_lanes.hpp
/// The force pass's pairs of a fluid particle with the boundary particles of a plane wall
/// (eq. (1) with the Morris no-slip velocity), eight listed neighbours at a time in AVX-512
/// registers. In `chain3_quick` these pairs are 7.5% of the list's entries, and the scalar loop
/// of compute_forces took several times a fluid pair's time for each (docs/PERFORMANCE.md,
/// "The wall pairs in registers"). Every lane runs
/// that loop's operations in the same order, without fused multiply-adds: Box::separation's
/// branches as masks, the square root and division of 1/r, QuinticKernel::derivative, the
/// capped ratio d_j/d_i of no_slip_ratio, the literal viscous term (no isotropic weight). A
/// lane's force and rate are therefore the scalar loop's to the bit (WallPairLanes.* compare
/// every lane), and a lane whose pair lies outside the support, or coincides, gives +0, which
/// adds nothing where the loop skips the pair.

#include <limits>

#include "magsph/core/body.hpp"
#include "magsph/sph/pair_lanes.hpp"

#if MAGSPH_LANE_GATHER
namespace magsph::detail {

/// The constants of the wall pairs' lanes.
struct WallLaneConstants {
  PairLaneConstants pair;     ///< kernel and viscosity (its box fields are not used)
  __m512d length[3], half[3]; ///< L and L/2 in the periodic directions; 0 and +inf otherwise
  __m512d neg_half[3];        ///< -L/2 (-inf)
  __m512d rc2, max_ratio;     ///< r_cut^2; the cap of d_j/d_i
  bool rigid;                 ///< no_slip_rigid: the boundary particle's rigid velocity

  WallLaneConstants(const FluidPairConstants& c, double max_ratio_, bool rigid_) noexcept
      : pair(c), rc2(_mm512_set1_pd(c.kernel.cutoff() * c.kernel.cutoff())),
        max_ratio(_mm512_set1_pd(max_ratio_)), rigid(rigid_) {
    for (int k = 0; k < 3; ++k) {
      const bool p = c.box.periodic(k);
      const double l = c.box.length()[k];
      const double inf = std::numeric_limits<double>::infinity();
      length[k] = _mm512_set1_pd(p ? l : 0.0);
      half[k] = _mm512_set1_pd(p ? 0.5 * l : inf);
      neg_half[k] = _mm512_set1_pd(p ? -0.5 * l : -inf);
    }
  }
};

/// Box::separation of eight differences d: d - L where d > L/2, d + L where d < -L/2.
[[gnu::always_inline]] inline __m512d branch_image(__m512d d, __m512d l, __m512d half,
                                                   __m512d neg_half) noexcept {
  const __mmask8 above = _mm512_cmp_pd_mask(d, half, _CMP_GT_OQ);
  const __mmask8 below = _mm512_cmp_pd_mask(d, neg_half, _CMP_LT_OQ);
  d = _mm512_mask_sub_pd(d, above, d, l);
  return _mm512_mask_add_pd(d, below, d, l);
}
[[gnu::always_inline]] inline Lanes3 branch_image(const WallLaneConstants& c,
                                                  const Lanes3& d) noexcept {
  return {branch_image(d.x, c.length[0], c.half[0], c.neg_half[0]),
          branch_image(d.y, c.length[1], c.half[1], c.neg_half[1]),
          branch_image(d.z, c.length[2], c.half[2], c.neg_half[2])};
}

[[gnu::always_inline]] inline Lanes3 broadcast3(const Vec3 a) noexcept {
  return {_mm512_set1_pd(a.x), _mm512_set1_pd(a.y), _mm512_set1_pd(a.z)};
}
[[gnu::always_inline]] inline Lanes3 sub3(const Lanes3& a, const Lanes3& b) noexcept {
  return {sub(a.x, b.x), sub(a.y, b.y), sub(a.z, b.z)};
}
[[gnu::always_inline]] inline Lanes3 add3(const Lanes3& a, const Lanes3& b) noexcept {
  return {add(a.x, b.x), add(a.y, b.y), add(a.z, b.z)};
}

/// no_slip_ratio(d_f, d_b, cap): d_b / d_f where d_f cap > d_b, else the cap.
[[gnu::always_inline]] inline __m512d no_slip_ratio_lanes(const WallLaneConstants& c, __m512d d_f,
                                                          __m512d d_b) noexcept {
  const __mmask8 below_cap = _mm512_cmp_pd_mask(mul(d_f, c.max_ratio), d_b, _CMP_GT_OQ);
  return _mm512_mask_div_pd(c.max_ratio, below_cap, d_b, d_f);
}

/// The Morris velocity of the boundary particles as compute_forces' morris(fluid, boundary)
/// makes it for a plane, whose rigid and surface velocities are both its velocity u:
/// u - ratio (v_f - u), and with the rigid option v_b + that - u.
[[gnu::always_inline]] inline Lanes3 morris_lanes(const WallLaneConstants& c, const Lanes3& u,
                                                  const Lanes3& v_f, const Lanes3& v_b,
                                                  __m512d ratio) noexcept {
  const Lanes3 w = sub3(v_f, u);
  const Lanes3 nsv = {sub(u.x, mul(ratio, w.x)), sub(u.y, mul(ratio, w.y)),
                      sub(u.z, mul(ratio, w.z))};
  return c.rigid ? sub3(add3(v_b, nsv), u) : nsv;
}

/// What a lane gives the row: the force on i, and the rate term (the summed density's
/// derivative with each particle's own velocity).
struct WallPairLanes {
  Lanes3 force;
  __m512d rate;
};

/// The pair term of compute_forces' boundary loop from the separation r = x_i - x_j, the
/// relative velocity vij (Morris on the boundary side), u = v_i - v_j, the pressures' sum
/// p_i/d_i^2 + p_j/d_j^2, the inverse squares' sum and the bound's factor of the fluid side;
/// lanes outside \p live, beyond the cut-off or coincident give +0.
[[gnu::always_inline]] inline WallPairLanes
wall_pair_terms(const WallLaneConstants& c, const Lanes3& r, const Lanes3& vij, const Lanes3& u,
                __m512d sum_p, __m512d sum_inv, __m512d bound, __mmask8 live) noexcept {
  const __m512d r2 = dot(r, r);
  live = _kand_mask8(_kand_mask8(live, _mm512_cmp_pd_mask(r2, c.rc2, _CMP_LT_OQ)),
                     _mm512_cmp_pd_mask(r2, _mm512_setzero_pd(), _CMP_NEQ_OQ));
  const __m512d rr = _mm512_sqrt_pd(r2);
  const __m512d inv_r = _mm512_div_pd(broadcast(1.0), rr);
  const __m512d wp = kernel_derivative(c.pair, rr);
  const __m512d rate = mul(mul(dot(r, u), wp), inv_r);
  __m512d visc = mul(mul(mul(mul(c.pair.visc, sum_inv), dot(r, vij)), inv_r), inv_r);
  visc = mul(visc, bound);
  const __m512d minus_p = _mm512_castsi512_pd( // -(sum_p), the sign bit flipped as by unary minus
      _mm512_xor_si512(_mm512_castpd_si512(sum_p), _mm512_set1_epi64(INT64_MIN)));
  const __m512d scale = mul(mul(mul(add(minus_p, visc), wp), inv_r), c.pair.inv_m);
  return {{_mm512_maskz_mul_pd(live, r.x, scale), _mm512_maskz_mul_pd(live, r.y, scale),
           _mm512_maskz_mul_pd(live, r.z, scale)},
          _mm512_maskz_mov_pd(live, rate)};
}

/// A fluid row's pairs with eight boundary particles idx[0..7] of the plane whose
/// no-slip data for fluid particle i the row computed once: d_f, its distance outside the
/// plane, and the plane's velocity u. bound is the bound's factor of i (1 without it).
[[gnu::always_inline]] inline WallPairLanes
fluid_row_wall_lanes(const WallLaneConstants& c, const Vec3 xi, const Vec3 vi, const PairFactors fi,
                     double d_f, const Vec3 u, double bound, const Vec3* x, const Vec3* v,
                     const PairFactors* f, const double* depth, const std::uint32_t* idx,
                     __mmask8 live) noexcept {
  const Lanes3 vj = gather_lanes(v, idx);
  const Lanes3 vil = broadcast3(vi), ul = broadcast3(u);
  const __m512d d_b = _mm512_i32gather_pd(load_indices(idx), depth, 8);
  const Lanes3 mv = morris_lanes(c, ul, vil, vj, no_slip_ratio_lanes(c, broadcast(d_f), d_b));
  const Lanes3 r = branch_image(c, difference_lanes(xi, x, idx));
  const PairSumLanes sums = pair_sum_lanes(fi.inv_d2, fi.p_over_d2, idx, f);
  return wall_pair_terms(c, r, sub3(vil, mv), sub3(vil, vj), sums.sum_p, sums.sum_inv,
                         broadcast(bound), live);
}

/// A row of boundary particle i of plane \p plane with eight fluid particles idx[0..7]; d_b
/// is i's depth, bound the bound's factors of every particle (nullptr without the bound).
[[gnu::always_inline]] inline WallPairLanes
boundary_row_wall_lanes(const WallLaneConstants& c, const BodyGeometry& plane, const Vec3 xi,
                        const Vec3 vi, const PairFactors fi, double d_b, const double* bound,
                        const Vec3* x, const Vec3* v, const PairFactors* f,
                        const std::uint32_t* idx, __mmask8 live) noexcept {
  const Lanes3 xj = gather_lanes(x, idx), vj = gather_lanes(v, idx);
  const Lanes3 vil = broadcast3(vi), ul = broadcast3(plane.velocity);
  const Lanes3 sep_f = branch_image(c, sub3(xj, broadcast3(plane.origin)));
  const __m512d d_f = dot(sep_f, broadcast3(plane.normal));
  const Lanes3 mv = morris_lanes(c, ul, vj, vil, no_slip_ratio_lanes(c, d_f, broadcast(d_b)));
  const Lanes3 r = branch_image(c, sub3(broadcast3(xi), xj));
  const PairSumLanes sums = pair_sum_lanes(fi.inv_d2, fi.p_over_d2, idx, f);
  const __m512d b = bound ? _mm512_i32gather_pd(load_indices(idx), bound, 8) : broadcast(1.0);
  return wall_pair_terms(c, r, sub3(mv, vj), sub3(vil, vj), sums.sum_p, sums.sum_inv, b, live);
}

} // namespace magsph::detail
#endif
