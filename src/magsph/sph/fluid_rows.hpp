#pragma once
/// \file fluid_rows.hpp
/// The fluid rows of the two pair passes (sph_fluid.cpp): for one particle i and the fluid
/// neighbours of its half-list row, the density pass's sum_j W(r_ij) and the force pass's
/// eq. (1) pair terms (with the concentration gradient's or the continuity equation's when
/// asked for), each pair's value added to i and scattered into j. Each has a portable loop
/// over unit-stride blocks (neighbour_gather.hpp) and, where built, AVX-512 lanes
/// (pair_lanes.hpp) that give its bits. Internal to the passes.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <type_traits>

#include "magsph/core/box.hpp"
#include "magsph/sph/fluid_pair_term.hpp"
#include "magsph/sph/neighbour_gather.hpp"
#include "magsph/sph/pair_lanes.hpp"
#include "magsph/sph/quintic_kernel.hpp"

namespace magsph::detail {

/// Pairs per vector block of a row: rows are ~60 entries at the default resolution.
constexpr std::size_t kChunk = 64;

// The two row kernels below are branch-free so that their inner loops vectorise: W and dW/dr
// vanish beyond the cut-off, so listed pairs in the skin add zero. Values are computed in a
// vector loop over a block of the row, then summed and scattered into out[j] by a scalar loop
// in row order: hardware scatters are slower than scalar stores on the machines measured
// (docs/PERFORMANCE.md), and a sum in row order does not depend on which skin pairs the list
// holds (adding 0.0 changes nothing), so a run resumed with a freshly built list repeats the
// uninterrupted one bit for bit. The j of one row are distinct. Box and kernel are taken by
// value so that the vectoriser sees their fields as loop invariants.

/// sum_j W(r_ij) over row i, each W also added to out[j], in row order, the W of each chunk
/// of up to kChunk entries from fill(first entry, length, W out).
template <class Fill>
[[gnu::always_inline]] inline double density_row_sum(std::span<const std::uint32_t> row,
                                                     double* __restrict out, Fill fill) {
  const std::uint32_t* idx = row.data();
  const std::size_t m = row.size();
  double di = 0.0;
  for (std::size_t k0 = 0; k0 < m; k0 += kChunk) {
    const std::size_t len = std::min(kChunk, m - k0);
    alignas(64) double w[kChunk];
    fill(idx + k0, len, w);
    for (std::size_t k = 0; k < len; ++k) {
      di += w[k];
      out[idx[k0 + k]] += w[k];
    }
  }
  return di;
}

/// sum_j W(r_ij) over row i; each W is also added to out[j]. Without Wrap the separations skip
/// the minimum image (far_from_periodic_faces).
template <bool Wrap>
[[gnu::always_inline]] inline double density_row(const Box box, const QuinticKernel kernel,
                                                 const Vec3 xi, std::span<const std::uint32_t> row,
                                                 const Vec3* __restrict x, double* __restrict out) {
  return density_row_sum(row, out, [&](const std::uint32_t* idx, std::size_t len, double* w) {
    alignas(64) double dx[kChunk], dy[kChunk], dz[kChunk];
    gather_differences(xi, idx, len, x, dx, dy, dz);
#pragma omp simd
    for (std::size_t k = 0; k < len; ++k)
      w[k] = kernel.value(std::sqrt(
          norm2(Wrap ? box.min_image({dx[k], dy[k], dz[k]}) : Vec3{dx[k], dy[k], dz[k]})));
  });
}

#if MAGSPH_LANE_GATHER
/// W of i and its listed neighbours idx[0..len) into w (len <= kChunk), eight pairs at a time
/// in AVX-512 registers (density_lanes, bit for bit the portable loop's W), the last block
/// padded with copies of its last pair.
template <bool Wrap>
[[gnu::always_inline]] inline void
density_chunk_lanes(const PairLaneConstants& lanes, const Vec3 xi, const std::uint32_t* idx,
                    std::size_t len, const Vec3* __restrict x, double* __restrict w) {
  for (std::size_t b = 0; b < len; b += kGatherLanes) {
    alignas(32) std::uint32_t padded[kGatherLanes];
    _mm512_store_pd(w + b,
                    density_lanes<Wrap>(lanes, xi, x, whole_block(idx + b, len - b, padded)));
  }
}

/// density_row with its W from density_chunk_lanes.
template <bool Wrap>
[[gnu::always_inline]] inline double
density_row_lanes(const PairLaneConstants& lanes, const Vec3 xi, std::span<const std::uint32_t> row,
                  const Vec3* __restrict x, double* __restrict out) {
  return density_row_sum(row, out, [&](const std::uint32_t* idx, std::size_t len, double* w) {
    density_chunk_lanes<Wrap>(lanes, xi, idx, len, x, w);
  });
}
#endif

/// The sums a fluid row returns: the acceleration of i from its fluid neighbours and, when
/// asked for, their part of grad C_i or of dd_i/dt.
struct RowSums {
  Vec3 force, gradient;
  double rate = 0.0;
};

/// Where a row puts the concentration gradient's opposite pairs, -to_j into out[j] (the
/// Gradient row kernels only): 1/d of every particle, 1/d_i and the output.
struct GradientRow {
  const double* inv_d = nullptr;
  double inv_di = 0.0;
  Vec3* out = nullptr;
};

/// One chunk of a fluid row's pair terms, the force's (and the gradient's or the rate's when
/// asked for), as the row kernels compute them, and their sum and scatter.
template <bool Gradient, bool Rate> struct RowTerms {
  static constexpr std::size_t kGradient = Gradient ? kChunk : 1; // unused without Gradient
  static constexpr std::size_t kRate = Rate ? kChunk : 1;         // unused without Rate
  alignas(64) double gx[kChunk], gy[kChunk], gz[kChunk];
  // The concentration gradient's pair terms, to i and to j.
  alignas(64) double ix[kGradient], iy[kGradient], iz[kGradient];
  alignas(64) double jx[kGradient], jy[kGradient], jz[kGradient];
  alignas(64) double rt[kRate]; // the continuity pair terms

  /// Adds terms 0..len-1 to the row's sums and each one's opposite to out[idx[k]] (and to
  /// grad.out, or the term itself to rate_out), in row order.
  void sum_and_scatter(std::size_t len, const std::uint32_t* __restrict idx, RowSums& sums,
                       Vec3* __restrict out, const GradientRow& grad,
                       double* __restrict rate_out) const {
    double fx = sums.force.x, fy = sums.force.y, fz = sums.force.z;
    double cx = sums.gradient.x, cy = sums.gradient.y, cz = sums.gradient.z, ri = sums.rate;
    for (std::size_t k = 0; k < len; ++k) {
      const std::uint32_t j = idx[k];
      fx += gx[k], fy += gy[k], fz += gz[k];
      Vec3& o = out[j];
      o.x -= gx[k], o.y -= gy[k], o.z -= gz[k];
      if constexpr (Gradient) {
        cx += ix[k], cy += iy[k], cz += iz[k];
        Vec3& q = grad.out[j];
        q.x -= jx[k], q.y -= jy[k], q.z -= jz[k];
      }
      if constexpr (Rate) {
        ri += rt[k];
        rate_out[j] += rt[k];
      }
    }
    sums = {{fx, fy, fz}, {cx, cy, cz}, ri};
  }
};

/// The eq. (1) acceleration of fluid particle i from the fluid particles of its row; each
/// pair's opposite is subtracted from out[j]. Isotropic: the viscous term weighted by
/// 1 + w K4(e_ij). Gradient: also sum_j W'(r_ij) e_ij / d_j over the row, each pair's
/// opposite -W'(r_ij) e_ij / d_i going to grad.out[j], from the same pair geometry. Rate:
/// also the continuity equation's sum_j (r_ij . v_ij) W'(r_ij) / r_ij, each pair's term added
/// to rate_out[j] too. The portable loop, for builds without AVX-512 and for the isotropic
/// term (fluid_row_lanes below takes the others); it always takes the minimum image, which
/// gives the plain difference's bits in the rows that may skip it (far_from_periodic_faces).
template <bool Isotropic, bool Gradient, bool Rate>
RowSums fluid_row(const FluidPairConstants c, std::size_t i, std::span<const std::uint32_t> row,
                  const Vec3* __restrict x, const Vec3* __restrict v,
                  const PairFactors* __restrict f, Vec3* __restrict out, const GradientRow grad,
                  double* __restrict rate_out) {
  static_assert(!(Gradient && Rate), "shifting and continuity exclude each other");
  const Vec3 xi = x[i], vi = v[i];
  const double inv_di2 = f[i].inv_d2;
  const double pi = f[i].p_over_d2;
  const std::uint32_t* idx = row.data();
  const std::size_t m = row.size();
  RowSums sums;
  for (std::size_t k0 = 0; k0 < m; k0 += kChunk) {
    const std::size_t len = std::min(kChunk, m - k0);
    const std::uint32_t* block = idx + k0;
    RowTerms<Gradient, Rate> t;
    // The neighbours' data in unit-stride blocks (neighbour_gather.hpp).
    alignas(64) double dx[kChunk], dy[kChunk], dz[kChunk], ux[kChunk], uy[kChunk], uz[kChunk],
        sum_inv[kChunk], sum_p[kChunk], inv_dj[RowTerms<Gradient, Rate>::kGradient];
    gather_differences(xi, block, len, x, dx, dy, dz);
    gather_differences(vi, block, len, v, ux, uy, uz);
    gather_pair_sums(inv_di2, pi, block, len, f, sum_inv, sum_p);
    if constexpr (Gradient)
      gather_values(block, len, grad.inv_d, inv_dj);
#pragma omp simd
    for (std::size_t k = 0; k < len; ++k) {
      // (The separation is built in each call: a named Vec3 here stops GCC vectorising.)
      const Vec3 g = fluid_pair_term<Isotropic>(c, {dx[k], dy[k], dz[k]}, {ux[k], uy[k], uz[k]},
                                                sum_inv[k], sum_p[k]);
      t.gx[k] = g.x, t.gy[k] = g.y, t.gz[k] = g.z;
      if constexpr (Gradient) {
        const ConcentrationPair q =
            concentration_pair_term<Isotropic>(c, {dx[k], dy[k], dz[k]}, inv_dj[k], grad.inv_di);
        t.ix[k] = q.to_i.x, t.iy[k] = q.to_i.y, t.iz[k] = q.to_i.z;
        t.jx[k] = q.to_j.x, t.jy[k] = q.to_j.y, t.jz[k] = q.to_j.z;
      }
      if constexpr (Rate)
        t.rt[k] = continuity_pair_term<Isotropic>(c, {dx[k], dy[k], dz[k]}, {ux[k], uy[k], uz[k]});
    }
    t.sum_and_scatter(len, block, sums, out, grad, rate_out);
  }
  return sums;
}

#if MAGSPH_LANE_GATHER
/// fluid_row<false, Gradient, Rate> with every pair in AVX-512 registers: a block of
/// fewer than eight pairs at the end of the row runs on a copy of its indices padded with its
/// last one, and its extra lanes are dropped. The lanes' results are the portable loop's to the
/// bit (PairLanes.*) and are summed and scattered in row order, so the row's sums are the
/// portable ones too.
template <bool Gradient, bool Rate, bool Wrap>
[[gnu::always_inline]] inline RowSums
fluid_row_lanes(const FluidPairConstants c, std::size_t i, std::span<const std::uint32_t> row,
                const Vec3* __restrict x, const Vec3* __restrict v, const PairFactors* __restrict f,
                Vec3* __restrict out, const GradientRow grad, double* __restrict rate_out) {
  static_assert(!(Gradient && Rate), "shifting and continuity exclude each other");
  const Vec3 xi = x[i], vi = v[i];
  const double inv_di2 = f[i].inv_d2;
  const double pi = f[i].p_over_d2;
  const std::uint32_t* idx = row.data();
  const std::size_t m = row.size();
  const PairLaneConstants lanes(c);
  RowSums sums;
  for (std::size_t k0 = 0; k0 < m; k0 += kChunk) {
    const std::size_t len = std::min(kChunk, m - k0);
    RowTerms<Gradient, Rate> t;
    for (std::size_t b = 0; b < len; b += kGatherLanes) {
      alignas(32) std::uint32_t padded[kGatherLanes];
      const std::uint32_t* block = whole_block(idx + k0 + b, len - b, padded);
      Lanes3 g;
      if constexpr (Gradient) {
        const auto [force, q] = force_and_concentration_lanes<Wrap>(
            lanes, xi, vi, inv_di2, pi, grad.inv_di, x, v, f, grad.inv_d, block);
        g = force;
        _mm512_store_pd(t.ix + b, q.to_i.x), _mm512_store_pd(t.iy + b, q.to_i.y);
        _mm512_store_pd(t.iz + b, q.to_i.z), _mm512_store_pd(t.jx + b, q.to_j.x);
        _mm512_store_pd(t.jy + b, q.to_j.y), _mm512_store_pd(t.jz + b, q.to_j.z);
      } else if constexpr (Rate) {
        const auto [force, rate] =
            force_and_rate_lanes<Wrap>(lanes, xi, vi, inv_di2, pi, x, v, f, block);
        g = force;
        _mm512_store_pd(t.rt + b, rate);
      } else {
        g = force_lanes<Wrap>(lanes, xi, vi, inv_di2, pi, x, v, f, block);
      }
      _mm512_store_pd(t.gx + b, g.x), _mm512_store_pd(t.gy + b, g.y);
      _mm512_store_pd(t.gz + b, g.z);
    }
    t.sum_and_scatter(len, idx + k0, sums, out, grad, rate_out);
  }
  return sums;
}
#endif

/// A force pass's fluid-row kernel as a type, \p Plain for the rows that may skip the minimum
/// image (far_from_periodic_faces) and \p Wrapped for the others: the pass is instantiated
/// for it, and both are called directly.
template <auto Plain, auto Wrapped> struct RowKernels {
  [[gnu::always_inline]] static RowSums row(bool plain, const FluidPairConstants& c, std::size_t i,
                                            std::span<const std::uint32_t> row, const Vec3* x,
                                            const Vec3* v, const PairFactors* f, Vec3* out,
                                            const GradientRow& grad, double* rate_out) {
    return plain ? Plain(c, i, row, x, v, f, out, grad, rate_out)
                 : Wrapped(c, i, row, x, v, f, out, grad, rate_out);
  }
};

/// The row kernels of a pass with these options: the isotropic term takes the portable loop,
/// the others the AVX-512 lanes where built.
#if MAGSPH_LANE_GATHER
template <bool Isotropic, bool Gradient, bool Rate>
using PassKernels = std::conditional_t<
    Isotropic, RowKernels<fluid_row<true, Gradient, Rate>, fluid_row<true, Gradient, Rate>>,
    RowKernels<fluid_row_lanes<Gradient, Rate, false>, fluid_row_lanes<Gradient, Rate, true>>>;
#else
template <bool Isotropic, bool Gradient, bool Rate>
using PassKernels =
    RowKernels<fluid_row<Isotropic, Gradient, Rate>, fluid_row<Isotropic, Gradient, Rate>>;
#endif

} // namespace magsph::detail
