#include "magsph/sph/sph_fluid.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "magsph/core/error.hpp"
#include "magsph/sph/cubic_harmonic.hpp"
#include "magsph/sph/fluid_pair_term.hpp"
#include "magsph/sph/neighbour_gather.hpp"
#include "magsph/sph/pair_lanes.hpp"
#include "magsph/sph/wall_pair_lanes.hpp"

namespace magsph {
namespace {

constexpr double kDimensions = 3.0;

/// Sums the helper threads' private arrays into the result and zeroes them, inside a parallel
/// region after the rows of a half-list pass cut by \p split (ThreadScratch::rows): helper t's
/// from its first row on, below which its pairs (j > i) wrote nothing. Each entry takes the
/// helpers in order.
template <class T>
void reduce_into(std::vector<std::vector<T>>& parts, T* result, std::size_t n,
                 const ThreadScratch& split) {
  const int team = omp_get_num_threads();
  for (int t = 1; t < team && t <= static_cast<int>(parts.size()); ++t) {
    T* part = parts[static_cast<std::size_t>(t - 1)].data();
#pragma omp for schedule(static)
    for (std::size_t i = split.rows(n, t, team).first; i < n; ++i) {
      result[i] += part[i];
      part[i] = T{};
    }
  }
}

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

/// sum_j W(r_ij) over row i; each W is also added to out[j]. Without Wrap the separations skip
/// the minimum image (far_from_periodic_faces).
template <bool Wrap>
double density_row(const Box box, const QuinticKernel kernel, const Vec3 xi,
                   std::span<const std::uint32_t> row, const Vec3* __restrict x,
                   double* __restrict out) {
  const std::uint32_t* idx = row.data();
  const std::size_t m = row.size();
  double di = 0.0;
  for (std::size_t k0 = 0; k0 < m; k0 += kChunk) {
    const std::size_t len = std::min(kChunk, m - k0);
    alignas(64) double dx[kChunk], dy[kChunk], dz[kChunk];
    gather_differences(xi, idx + k0, len, x, dx, dy, dz);
    double w[kChunk];
#pragma omp simd
    for (std::size_t k = 0; k < len; ++k)
      w[k] = kernel.value(std::sqrt(
          norm2(Wrap ? box.min_image({dx[k], dy[k], dz[k]}) : Vec3{dx[k], dy[k], dz[k]})));
    for (std::size_t k = 0; k < len; ++k) {
      di += w[k];
      out[idx[k0 + k]] += w[k];
    }
  }
  return di;
}

#if MAGSPH_LANE_GATHER
/// W of i and its listed neighbours idx[0..len) into w (len <= kChunk), eight pairs at a time
/// in AVX-512 registers (density_lanes, bit for bit the portable loop's W), the last block
/// padded with copies of its last pair.
template <bool Wrap>
[[gnu::always_inline]] inline void
density_chunk_lanes(const detail::PairLaneConstants& lanes, const Vec3 xi, const std::uint32_t* idx,
                    std::size_t len, const Vec3* __restrict x, double* __restrict w) {
  using namespace detail;
  for (std::size_t b = 0; b < len; b += kGatherLanes) {
    alignas(32) std::uint32_t padded[kGatherLanes];
    _mm512_store_pd(w + b,
                    density_lanes<Wrap>(lanes, xi, x, whole_block(idx + b, len - b, padded)));
  }
}

/// density_row with its W from density_chunk_lanes, summed and scattered in row order as there.
template <bool Wrap>
double density_row_lanes(const detail::PairLaneConstants& lanes, const Vec3 xi,
                         std::span<const std::uint32_t> row, const Vec3* __restrict x,
                         double* __restrict out) {
  const std::uint32_t* idx = row.data();
  const std::size_t m = row.size();
  double di = 0.0;
  for (std::size_t k0 = 0; k0 < m; k0 += kChunk) {
    const std::size_t len = std::min(kChunk, m - k0);
    alignas(64) double w[kChunk];
    density_chunk_lanes<Wrap>(lanes, xi, idx + k0, len, x, w);
    for (std::size_t k = 0; k < len; ++k) {
      di += w[k];
      out[idx[k0 + k]] += w[k];
    }
  }
  return di;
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
  using namespace detail;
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

} // namespace

void SphFluid::compute_density(const VerletList& list, ParticleStore& s,
                               ThreadScratch& scratch) const {
  const std::size_t n = s.size();
  const Vec3* x = s.x.data();
  double* d = s.d.data();
  const double w0 = kernel_.self_value();
  bool wrapped = true;

#pragma omp parallel num_threads(scratch.threads())
  {
#pragma omp for schedule(static) reduction(& : wrapped)
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = w0;
      wrapped &= wrapped_into(box_, x[i]);
    }
    const int t = omp_get_thread_num();
    double* out = scratch.scalar(t, d);
    std::vector<std::uint32_t> row(list.max_row());
#if MAGSPH_LANE_GATHER
    const detail::PairLaneConstants lanes(FluidPairConstants{box_, kernel_, 0.0, 0.0, 0.0, 0.0});
#endif
    const auto [first, last] = scratch.rows(n, t, omp_get_num_threads());
    for (std::size_t i = first; i < last; ++i) {
      const Vec3 xi = x[i];
      const std::size_t m = list.decode_row(i, row.data());
      const bool plain = far_from_periodic_faces(box_, xi, list.radius(), wrapped);
      const std::span<const std::uint32_t> r{row.data(), m};
#if MAGSPH_LANE_GATHER
      const double di = plain ? density_row_lanes<false>(lanes, xi, r, x, out)
                              : density_row_lanes<true>(lanes, xi, r, x, out);
#else
      const double di = plain ? density_row<false>(box_, kernel_, xi, r, x, out)
                              : density_row<true>(box_, kernel_, xi, r, x, out);
#endif
      out[i] += di;
    }
#pragma omp barrier
    reduce_into(scratch.scalars(), d, n, scratch);
    pressures(s);
  }
}

void SphFluid::pressures(ParticleStore& s) const {
  const double* d = s.d.data();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double inv_d2 = 1.0 / (d[i] * d[i]);
    s.factors[i] = {inv_d2, pressure(d[i]) * inv_d2};
  }
}

void SphFluid::compute_boundary_density(const VerletList& list, ParticleStore& s,
                                        ThreadScratch& scratch) const {
  const std::size_t n = s.size();
  const Vec3* x = s.x.data();
  const Kind* kind = s.kind.data();
  double* d = s.d.data();
  const double w0 = kernel_.self_value();
  if (list.split_by_kind() && !list.has_boundary()) { // a fluid alone: only the pressures
#pragma omp parallel num_threads(scratch.threads())
    pressures(s);
    return;
  }

#pragma omp parallel num_threads(scratch.threads())
  {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (kind[i] == Kind::Boundary)
        d[i] = w0;
    const int t = omp_get_thread_num();
    double* out = scratch.scalar(t, d);
    std::vector<std::uint32_t> row(list.max_row());
#if MAGSPH_LANE_GATHER
    const detail::PairLaneConstants lanes(FluidPairConstants{box_, kernel_, 0.0, 0.0, 0.0, 0.0});
#endif
    const auto [first, last] = scratch.rows(n, t, omp_get_num_threads());
    for (std::size_t i = first; i < last; ++i) {
      // A fluid row's pairs count only for its boundary neighbours, after its fluid ones.
      const bool fluid_i = kind[i] == Kind::Fluid;
      const std::size_t begin = fluid_i ? list.fluid_count(i) : 0;
      if (fluid_i && !list.may_list_boundary(i))
        continue;
      const std::size_t m = list.decode_row(i, row.data());
      double di = 0.0;
      std::size_t k = begin;
#if MAGSPH_LANE_GATHER
      // The W of eight pairs at a time in registers (density_lanes, bit for bit the loop's
      // below), summed and scattered in row order.
      for (; wall_lanes_ && k < m; k += kChunk) {
        const std::size_t len = std::min(kChunk, m - k);
        alignas(64) double w[kChunk];
        density_chunk_lanes<true>(lanes, x[i], row.data() + k, len, x, w);
        for (std::size_t q = 0; q < len; ++q) {
          const std::uint32_t j = row[k + q];
          if (!fluid_i)
            di += w[q];
          if (kind[j] == Kind::Boundary)
            out[j] += w[q];
        }
      }
#endif
      for (; k < m; ++k) {
        const std::uint32_t j = row[k];
        const double w = kernel_.value(std::sqrt(norm2(box_.min_image(x[i] - x[j]))));
        if (!fluid_i)
          di += w;
        if (kind[j] == Kind::Boundary)
          out[j] += w;
      }
      out[i] += di;
    }
#pragma omp barrier
    reduce_into(scratch.scalars(), d, n, scratch);
    pressures(s);
  }
}

SphFluid::MorrisDepths SphFluid::morris_depths(const BodyGeometry& b, const ParticleStore& s,
                                               std::size_t fluid,
                                               std::size_t boundary) const noexcept {
  const Vec3 sep_f = box_.separation(s.x[fluid], b.origin);
  const double d_b = b.shape == BodyGeometry::Shape::Plane
                         ? s.depth[boundary]
                         : b.depth_behind_tangent(sep_f, box_.separation(s.x[boundary], b.origin),
                                                  s.depth[boundary]);
  return {sep_f, b.outside_distance(sep_f), d_b};
}

PairForce SphFluid::fluid_pair_force(const ParticleStore& s, std::size_t i,
                                     std::size_t j) const noexcept {
  const Vec3 rij = box_.separation(s.x[i], s.x[j]);
  const double r2 = norm2(rij);
  const double rc = kernel_.cutoff();
  if (r2 >= rc * rc || r2 == 0.0)
    return {};
  const double inv_r = pair_inverse_r<true>(r2);
  const double wp_over_r = kernel_.derivative(r2 * inv_r) * inv_r;
  double visc = (kDimensions + 2.0) * params_.eta0 * (s.factors[i].inv_d2 + s.factors[j].inv_d2) *
                dot(rij, s.v[i] - s.v[j]) * inv_r * inv_r;
  if (params_.isotropy_weight != 0.0)
    visc *= 1.0 + params_.isotropy_weight * cubic_harmonic(rij.x, rij.y, rij.z, inv_r * inv_r);
  const double pressure_term = -(s.factors[i].p_over_d2 + s.factors[j].p_over_d2);
  return {rij * (pressure_term * wp_over_r), rij * (visc * wp_over_r)};
}

void SphFluid::compute_forces(const VerletList& list, std::span<const BodyGeometry> surfaces,
                              ParticleStore& s, ThreadScratch& scratch,
                              const ConcentrationOutput* gradient, std::span<double> density_rate,
                              std::span<const double> no_slip) const {
  const std::size_t n = s.size();
  const Vec3* x = s.x.data();
  const Vec3* v = s.v.data();
  const PairFactors* factors = s.factors.data();
  const Kind* kind = s.kind.data();
  const std::int32_t* surface = s.surface.data();
  Vec3* a = s.a.data();
  const double rc2 = kernel_.cutoff() * kernel_.cutoff();
  const double visc = (kDimensions + 2.0) * params_.eta0;
  const double inv_m = 1.0 / params_.mass;
  const double max_ratio = params_.no_slip_max_ratio;
  const bool rigid = params_.no_slip_rigid;
  // Background pressure between bodies: where two bodies come within the cut-off, each one's
  // boundary particles take the place of fluid that would push the other at p(rho0).
  const double p_background = params_.body_background_pressure;
  const bool between_bodies = p_background != 0.0;
  if (!list.split_by_kind())
    throw SetupError("SphFluid::compute_forces: the neighbour list was built without kinds");
  // The concentration gradient, when asked for, from the same pairs (boundary neighbours of a
  // fluid particle included); boundary entries stay zero.
  Vec3* grad_c = nullptr;
  std::vector<double> inverse;
  if (gradient) {
    if (gradient->out.size() != n)
      throw SetupError("SphFluid::compute_forces: the gradient output has the wrong size");
    if (!gradient->scratch || gradient->scratch->threads() != scratch.threads())
      throw SetupError("SphFluid::compute_forces: the gradient's scratch is missing or sized "
                       "for another thread count");
    grad_c = gradient->out.data();
    inverse.resize(n);
  }
  double* inv_d = inverse.data();
  // The continuity equation's rate, when asked for, from the same pairs.
  double* rate = nullptr;
  if (!density_rate.empty()) {
    if (density_rate.size() != n)
      throw SetupError("SphFluid::compute_forces: the density rate output has the wrong size");
    if (grad_c)
      throw SetupError("SphFluid::compute_forces: the concentration gradient and the density "
                       "rate exclude each other");
    rate = density_rate.data();
  }
  if (!no_slip.empty() && no_slip.size() != n)
    throw SetupError("SphFluid::compute_forces: the no-slip factors have the wrong size");
  const double* bounded = no_slip.empty() ? nullptr : no_slip.data();
  const double isotropy = params_.isotropy_weight;
  const FluidPairConstants c{box_, kernel_, visc, inv_m, 1e-30 * rc2, isotropy};

  // Velocity difference v_i - v_j, with the Morris artificial velocity on the boundary side:
  // d_j is measured behind the tangent plane at the surface point nearest the fluid particle.
  auto morris = [&](std::size_t fluid, std::size_t boundary) {
    const BodyGeometry& b = surfaces[surface[boundary]];
    const auto [sep_f, d_f, d_b] = morris_depths(b, s, fluid, boundary);
    if (rigid) { // v_j* = v_j - (d_j/d_i)(v_i - u_rigid(x_i)), v_j the particle's rigid velocity
      const Vec3 u_rigid = b.rigid_velocity(sep_f);
      return v[boundary] + no_slip_velocity(v[fluid], u_rigid, d_f, d_b, max_ratio) - u_rigid;
    }
    return no_slip_velocity(v[fluid], b.surface_velocity(sep_f), d_f, d_b, max_ratio);
  };
  auto relative_velocity = [&](std::size_t i, std::size_t j) {
    return kind[j] == Kind::Boundary ? v[i] - morris(i, j) : morris(j, i) - v[j];
  };

#if MAGSPH_LANE_GATHER
  // The plane walls' pairs take AVX-512 lanes with the literal viscous term and without grad C.
  const bool wall_lanes = wall_lanes_ && isotropy == 0.0 && !grad_c;
  const detail::WallLaneConstants wall_constants(c, max_ratio, rigid);
  const double* depth = s.depth.data();
#endif

  // The rows, with the fluid pairs' kernel a type: its Plain and Wrapped row functions are
  // inlined into the loop (RowKernels).
  const auto pass = [&]<class Kernels>(Kernels) {
    bool wrapped = true;
#pragma omp parallel num_threads(scratch.threads())
    {
#pragma omp for schedule(static) reduction(& : wrapped)
      for (std::size_t i = 0; i < n; ++i) {
        a[i] = Vec3{};
        wrapped &= wrapped_into(box_, x[i]);
        if (grad_c) {
          grad_c[i] = Vec3{};
          inv_d[i] = 1.0 / s.d[i];
        }
        if (rate)
          rate[i] = 0.0;
      }
      const int t = omp_get_thread_num();
      Vec3* out = scratch.vector(t, a);
      Vec3* gout = grad_c ? gradient->scratch->vector(t, grad_c) : nullptr;
      double* rout = rate ? scratch.scalar(t, rate) : nullptr;
      std::vector<std::uint32_t> row(list.max_row());
      // A row's pairs with a boundary particle on either side: Morris no-slip, or the
      // background pressure between two bodies. A boundary row's boundary neighbours (after its
      // fluid ones) count only where they belong to another body; most are of the same wall or
      // bead, skipped before any geometry, and without the background pressure none is
      // visited. Out of line, so that the fluid rows' loop stays the compact loop it was: when
      // this code first went inline there, GCC stopped inlining the lanes' gathers into the
      // fluid rows (the periodic bench lost 8-13%), and the lane helpers are now always_inline.
      const auto boundary_pairs = [&](const std::size_t i, const Vec3 xi, const bool fluid_i,
                                      const double inv_di2, [[maybe_unused]] const std::size_t m,
                                      const std::size_t m_fluid, const std::size_t m_end, Vec3& fi,
                                      double& ri, Vec3& gi) __attribute__((noinline)) {
        const auto boundary_pair = [&](const std::uint32_t j, Vec3& fsum, double& rsum, Vec3& gsum)
            __attribute__((always_inline)) {
          const bool fluid_j = kind[j] == Kind::Fluid;
          if (!fluid_i && !fluid_j && surface[i] == surface[j])
            return;
          const Vec3 rij = box_.separation(xi, x[j]);
          const double r2 = norm2(rij);
          if (r2 >= rc2 || r2 == 0.0)
            return;
          if (grad_c && fluid_j) { // a boundary particle's row: grad C_j's pair, as a fluid row's
            const ConcentrationPair q = concentration_pair_term(c, xi - x[j], inv_d[j], inv_d[i]);
            gout[j] -= q.to_j;
          }
          if (!fluid_i && !fluid_j) {
            const double r = std::sqrt(r2);
            const Vec3 f = rij * (-p_background * (inv_di2 + factors[j].inv_d2) *
                                  kernel_.derivative(r) / r * inv_m);
            fsum += f;
            out[j] -= f;
            return;
          }
          const Vec3 vij = relative_velocity(i, j);
          const double r = std::sqrt(r2);
          const double inv_r = 1.0 / r;
          const double wp = kernel_.derivative(r);
          if (rate) { // with each particle's own velocity: the summed density's derivative
            const double term = dot(rij, v[i] - v[j]) * wp * inv_r;
            if (fluid_i)
              rsum += term;
            else
              rout[j] += term;
          }
          const double inv_dj2 = factors[j].inv_d2;
          const double weight =
              isotropy != 0.0 ? 1.0 + isotropy * cubic_harmonic(rij.x, rij.y, rij.z, inv_r * inv_r)
                              : 1.0;
          double visc_term = visc * weight * (inv_di2 + inv_dj2) * dot(rij, vij) * inv_r * inv_r;
          if (bounded)
            visc_term *= bounded[fluid_i ? i : j]; // 1 but where no_slip_bound bounds it
          const double scale =
              (-(factors[i].p_over_d2 + factors[j].p_over_d2) + visc_term) * wp * inv_r * inv_m;
          const Vec3 f = rij * scale;
          fsum += f;
          out[j] -= f;
          if (grad_c && fluid_i) // j a boundary particle: grad C_i's pair only
            gsum += rij * (wp / r * inv_d[j]);
        };
        std::size_t k = m_fluid;
#if MAGSPH_LANE_GATHER
        // A plane wall's pairs in AVX-512 lanes (wall_pair_lanes.hpp): a fluid row's with the
        // wall of its first boundary neighbour, a wall particle's row's with its fluid
        // neighbours. Each lane's force and rate are the scalar pair's to the bit, and are
        // summed and scattered in row order; the other pairs of the row take boundary_pair
        // in their place in that order.
        if (wall_lanes && k < m_end) {
          const std::size_t lane_end = fluid_i ? m : list.fluid_count(i);
          const BodyGeometry* plane = nullptr;
          std::int32_t plane_id = -1;
          double d_f = 0.0;
          Vec3 u{};
          if (fluid_i) {
            const std::int32_t id = surface[row[k]];
            const BodyGeometry& b = surfaces[static_cast<std::size_t>(id)];
            if (b.shape == BodyGeometry::Shape::Plane) {
              const auto [sep_f, depth_f, depth_b] = morris_depths(b, s, i, row[k]);
              plane = &b, plane_id = id, d_f = depth_f;
              u = rigid ? b.rigid_velocity(sep_f) : b.surface_velocity(sep_f);
            }
          } else if (surfaces[static_cast<std::size_t>(surface[i])].shape ==
                     BodyGeometry::Shape::Plane) {
            plane = &surfaces[static_cast<std::size_t>(surface[i])];
          }
          for (; plane && k < lane_end; k += kChunk) {
            const std::size_t len = std::min(kChunk, lane_end - k);
            alignas(64) double tx[kChunk], ty[kChunk], tz[kChunk], tr[kChunk];
            std::uint64_t taken = 0; // the entries whose lanes are the pair's result
            for (std::size_t b = 0; b < len; b += detail::kGatherLanes) {
              alignas(32) std::uint32_t padded[detail::kGatherLanes];
              const std::uint32_t* block = detail::whole_block(row.data() + k + b, len - b, padded);
              auto live = static_cast<__mmask8>(
                  len - b >= detail::kGatherLanes ? 0xffu : (1u << (len - b)) - 1u);
              detail::WallPairLanes w;
              if (fluid_i) {
                const __m256i ids = _mm256_i32gather_epi32(surface, detail::load_indices(block), 4);
                live = _kand_mask8(live, _mm256_cmpeq_epi32_mask(ids, _mm256_set1_epi32(plane_id)));
                w = detail::fluid_row_wall_lanes(wall_constants, xi, v[i], factors[i], d_f, u,
                                                 bounded ? bounded[i] : 1.0, x, v, factors, depth,
                                                 block, live);
              } else {
                w = detail::boundary_row_wall_lanes(wall_constants, *plane, xi, v[i], factors[i],
                                                    depth[i], bounded, x, v, factors, block, live);
              }
              _mm512_store_pd(tx + b, w.force.x), _mm512_store_pd(ty + b, w.force.y);
              _mm512_store_pd(tz + b, w.force.z), _mm512_store_pd(tr + b, w.rate);
              taken |= std::uint64_t{live} << b;
            }
            for (std::size_t q = 0; q < len; ++q) {
              const std::uint32_t j = row[k + q];
              if ((taken >> q & 1u) == 0) {
                boundary_pair(j, fi, ri, gi);
                continue;
              }
              const Vec3 f{tx[q], ty[q], tz[q]};
              fi += f;
              out[j] -= f;
              if (rate) {
                if (fluid_i)
                  ri += tr[q];
                else
                  rout[j] += tr[q];
              }
            }
          }
          if (plane) // the chunks step past lane_end
            k = lane_end;
        }
        // A boundary row's boundary neighbours count only where they belong to another body:
        // eight at a time, their surfaces compared with its own in one gather.
        if (!fluid_i && m_end > list.fluid_count(i)) {
          for (; k < list.fluid_count(i); ++k) // its fluid neighbours, where no lane took them
            boundary_pair(row[k], fi, ri, gi);
          const __m256i own = _mm256_set1_epi32(surface[i]);
          for (; k + detail::kGatherLanes <= m_end; k += detail::kGatherLanes) {
            const __m256i ids =
                _mm256_i32gather_epi32(surface, detail::load_indices(row.data() + k), 4);
            for (unsigned other = _mm256_cmpneq_epi32_mask(ids, own); other != 0;
                 other &= other - 1)
              boundary_pair(row[k + static_cast<std::size_t>(__builtin_ctz(other))], fi, ri, gi);
          }
        }
#endif
        for (; k < m_end; ++k)
          boundary_pair(row[k], fi, ri, gi);
      };
      const auto [first, last] = scratch.rows(n, t, omp_get_num_threads());
      for (std::size_t i = first; i < last; ++i) {
        const Vec3 xi = x[i];
        const bool fluid_i = kind[i] == Kind::Fluid;
        const double inv_di2 = factors[i].inv_d2;
        const std::size_t m = list.decode_row(i, row.data());
        const std::size_t m_fluid = fluid_i ? list.fluid_count(i) : 0;
        const GradientRow grad{inv_d, grad_c ? inv_d[i] : 0.0, gout};
        const RowSums sums =
            fluid_i ? Kernels::row(far_from_periodic_faces(box_, xi, list.radius(), wrapped), c, i,
                                   {row.data(), m_fluid}, x, v, factors, out, grad, rout)
                    : RowSums{};
        Vec3 fi = sums.force, gi = sums.gradient;
        double ri = sums.rate;
        // Pairs with a boundary particle on either side (boundary_pairs).
        const std::size_t m_end = fluid_i || between_bodies ? m : list.fluid_count(i);
        if (m_fluid < m_end)
          boundary_pairs(i, xi, fluid_i, inv_di2, m, m_fluid, m_end, fi, ri, gi);
        out[i] += fi;
        if (grad_c && fluid_i)
          gout[i] += gi;
        if (rate)
          rout[i] += ri;
      }
#pragma omp barrier
      reduce_into(scratch.vectors(), a, n, scratch);
      if (rate)
        reduce_into(scratch.scalars(), rate, n, scratch);
      if (grad_c)
        reduce_into(gradient->scratch->vectors(), grad_c, n, scratch);
    }
  };
  const auto with_options = [&]<bool Isotropic>() {
    if (grad_c)
      pass(PassKernels<Isotropic, true, false>{});
    else if (rate)
      pass(PassKernels<Isotropic, false, true>{});
    else
      pass(PassKernels<Isotropic, false, false>{});
  };
  if (isotropy != 0.0)
    with_options.template operator()<true>();
  else
    with_options.template operator()<false>();
}

} // namespace magsph
