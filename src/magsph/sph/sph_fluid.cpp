#include "magsph/sph/sph_fluid.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "magsph/core/error.hpp"
#include "magsph/sph/boundary_pairs.hpp"
#include "magsph/sph/cubic_harmonic.hpp"
#include "magsph/sph/fluid_rows.hpp"

namespace magsph {
namespace {

using detail::GradientRow;
using detail::kChunk;
using detail::PassKernels;
using detail::RowSums;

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
      const double di = plain ? detail::density_row_lanes<false>(lanes, xi, r, x, out)
                              : detail::density_row_lanes<true>(lanes, xi, r, x, out);
#else
      const double di = plain ? detail::density_row<false>(box_, kernel_, xi, r, x, out)
                              : detail::density_row<true>(box_, kernel_, xi, r, x, out);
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
        detail::density_chunk_lanes<true>(lanes, x[i], row.data() + k, len, x, w);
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
  Vec3* a = s.a.data();
  const double rc2 = kernel_.cutoff() * kernel_.cutoff();
  const double visc = (kDimensions + 2.0) * params_.eta0;
  const double inv_m = 1.0 / params_.mass;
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
  // The pairs with a boundary particle on either side: Morris no-slip, or the background
  // pressure between two bodies (boundary_pairs.hpp). The plane walls' pairs take AVX-512
  // lanes with the literal viscous term and without grad C.
  const detail::BoundaryPairs boundary_pairs(c, surfaces, s, list,
                                             {params_.no_slip_max_ratio, params_.no_slip_rigid,
                                              p_background,
                                              wall_lanes_ && isotropy == 0.0 && !grad_c});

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
      const detail::BoundaryPairOutputs boundary_out{out, gout, rout, inv_d, bounded};
      std::vector<std::uint32_t> row(list.max_row());
      const auto [first, last] = scratch.rows(n, t, omp_get_num_threads());
      for (std::size_t i = first; i < last; ++i) {
        const Vec3 xi = x[i];
        const bool fluid_i = kind[i] == Kind::Fluid;
        const std::size_t m = list.decode_row(i, row.data());
        const std::size_t m_fluid = fluid_i ? list.fluid_count(i) : 0;
        const GradientRow grad{inv_d, grad_c ? inv_d[i] : 0.0, gout};
        const RowSums sums =
            fluid_i ? Kernels::row(far_from_periodic_faces(box_, xi, list.radius(), wrapped), c, i,
                                   {row.data(), m_fluid}, x, v, factors, out, grad, rout)
                    : RowSums{};
        Vec3 fi = sums.force, gi = sums.gradient;
        double ri = sums.rate;
        // Pairs with a boundary particle on either side; a boundary row's boundary neighbours
        // only with the background pressure.
        const std::size_t m_end = fluid_i || between_bodies ? m : list.fluid_count(i);
        if (m_fluid < m_end)
          boundary_pairs.row(i, {row.data(), m}, m_fluid, m_end, boundary_out, fi, ri, gi);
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
