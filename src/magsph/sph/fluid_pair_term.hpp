#pragma once
/// \file fluid_pair_term.hpp
/// The eq. (1) acceleration of a fluid particle i from one fluid neighbour j (DESIGN.md §1):
///   a_ij = [ (D + 2) eta0 (1/d_i^2 + 1/d_j^2) (r_ij . v_ij) / r^2
///            - (P_i/d_i^2 + P_j/d_j^2) ] W'(r) r_ij / (r m),
/// with the viscous part weighted by 1 + w K4(e_ij) when the isotropic term is on. One
/// function for the force pass's portable loop and its AVX-512 lanes' tests
/// (pair_lanes.hpp), so that both are held to the same operations in the same order; the same
/// for the pair term of the concentration gradient that particle shifting moves the fluid down,
/// and for the continuity equation's.

#include <algorithm>
#include <cmath>

#include "magsph/core/box.hpp"
#include "magsph/core/vec3.hpp"
#include "magsph/sph/cubic_harmonic.hpp"
#include "magsph/sph/quintic_kernel.hpp"

#if defined(__AVX512F__)
#include "magsph/sph/intrinsics.hpp"
#define MAGSPH_RSQRT14 1
#else
#define MAGSPH_RSQRT14 0
#endif

namespace magsph {

struct FluidPairConstants {
  Box box;
  QuinticKernel kernel;
  double visc;     ///< (D + 2) eta0
  double inv_m;    ///< 1 / m
  double r2_floor; ///< r^2 floor: a coincident pair (r_ij = 0) adds zero rather than NaN
  double isotropy; ///< w of the viscous weight 1 + w K4(e_ij)
};

/// Whether \p p lies in [0, L) in the periodic directions, as Simulation keeps every position;
/// the passes check it for all in the loop that zeroes their output (the `wrapped` of
/// far_from_periodic_faces).
inline bool wrapped_into(const Box& box, const Vec3& p) noexcept {
  const Vec3& l = box.length();
  return (!box.periodic(0) || (p.x >= 0.0 && p.x < l.x)) &&
         (!box.periodic(1) || (p.y >= 0.0 && p.y < l.y)) &&
         (!box.periodic(2) || (p.z >= 0.0 && p.z < l.z));
}

/// Whether no pair of a particle at \p xi within the cut-off crosses a periodic face of the box:
/// xi lies farther than the list radius (\p margin) from each, and every position is wrapped
/// into [0, L) (\p wrapped). Then for every listed j the plain difference x_i - x_j is its
/// minimum image to the bit, or both lie beyond the cut-off (where W and W' are exactly zero),
/// so such a row may skip the minimum image without changing a bit of the pass (the force
/// pass's lanes, pair_lanes.hpp, and the density rows in fluid_rows.hpp).
inline bool far_from_periodic_faces(const Box& box, const Vec3 xi, double margin,
                                    bool wrapped) noexcept {
  if (!wrapped)
    return false;
  for (int k = 0; k < 3; ++k)
    if (box.periodic(k) && !(xi[k] > margin && xi[k] < box.length()[k] - margin))
      return false;
  return true;
}

/// 1/sqrt(r2) as the pair terms take it. With AVX-512: the 14-bit estimate of VRSQRT14 taken
/// to double precision by two Newton steps y (3/2 - (r2/2) y^2), each of which doubles the bits,
/// to within 4 ulp of 1.0 / std::sqrt(r2) (3 measured, InverseSqrt.*). It replaces a square root
/// and a division, whose 512-bit forms are slow on some CPUs (docs/PERFORMANCE.md, "On an Intel
/// Skylake-SP machine"), and inverse_sqrt_lanes (pair_lanes.hpp) runs the same instructions in
/// the same order, so the AVX-512 lanes and the portable pair terms give the same bits. Without
/// AVX-512: the correctly rounded 1.0 / std::sqrt(r2).
inline double inverse_sqrt(const double r2) noexcept {
#if MAGSPH_RSQRT14
  double y = _mm_cvtsd_f64(_mm_rsqrt14_sd(_mm_setzero_pd(), _mm_set_sd(r2)));
  const double half_r2 = 0.5 * r2;
  y = y * (1.5 - half_r2 * (y * y));
  y = y * (1.5 - half_r2 * (y * y));
  return y;
#else
  return 1.0 / std::sqrt(r2);
#endif
}

/// 1/r for a pair term: inverse_sqrt, or with \p Exact the correctly rounded 1.0 / std::sqrt(r2).
/// The isotropic term's rows take Exact: they have no AVX-512 lanes to agree with, and the
/// scalar VRSQRT14 in inverse_sqrt would keep GCC from vectorising their portable loop (the
/// isotropic step ran at half its speed with it).
template <bool Exact> inline double pair_inverse_r(const double r2) noexcept {
  if constexpr (Exact)
    return 1.0 / std::sqrt(r2);
  else
    return inverse_sqrt(r2);
}

/// a_ij for d = x_i - x_j (before the minimum image), u = v_i - v_j,
/// sum_inv = 1/d_i^2 + 1/d_j^2 and sum_p = P_i/d_i^2 + P_j/d_j^2. Zero beyond the cut-off.
template <bool Isotropic>
inline Vec3 fluid_pair_term(const FluidPairConstants& c, const Vec3 d, const Vec3 u,
                            const double sum_inv, const double sum_p) noexcept {
  const Vec3 rij = c.box.min_image(d);
  const double r2 = std::max(norm2(rij), c.r2_floor);
  const double inv_r = pair_inverse_r<Isotropic>(r2);
  const double wp = c.kernel.derivative(r2 * inv_r);
  double visc_term = c.visc * sum_inv * dot(rij, u) * inv_r * inv_r;
  if constexpr (Isotropic)
    visc_term *= 1.0 + c.isotropy * cubic_harmonic(rij.x, rij.y, rij.z, inv_r * inv_r);
  const double scale = (visc_term - sum_p) * wp * inv_r * c.inv_m;
  return rij * scale;
}

/// The concentration gradient's pair term (docs/MODEL.md, "Particle shifting") for
/// d = x_i - x_j before the minimum image: to_i = W'(r) r_ij / (r d_j), what j adds to
/// grad C_i, and to_j = W'(r) r_ij / (r d_i), what i takes from grad C_j. Zero beyond the
/// cut-off and for a coincident pair. Exact: 1/r as pair_inverse_r<Exact> takes it.
struct ConcentrationPair {
  Vec3 to_i, to_j;
};
template <bool Exact = false>
[[gnu::always_inline]] inline ConcentrationPair
concentration_pair_term(const FluidPairConstants& c, const Vec3 d, const double inv_dj,
                        const double inv_di) noexcept {
  const Vec3 rij = c.box.min_image(d);
  const double r2 = std::max(norm2(rij), c.r2_floor);
  const double inv_r = pair_inverse_r<Exact>(r2);
  const double scale = c.kernel.derivative(r2 * inv_r) * inv_r;
  return {rij * (scale * inv_dj), rij * (scale * inv_di)};
}

/// The continuity equation's pair term (docs/MODEL.md, "Density by continuity") for
/// d = x_i - x_j before the minimum image and u = v_i - v_j: (r_ij . u) W'(r) / r, what the pair
/// adds to dd_i/dt and, the same, to dd_j/dt. Zero beyond the cut-off and for a coincident pair.
/// Exact: 1/r as pair_inverse_r<Exact> takes it.
template <bool Exact = false>
inline double continuity_pair_term(const FluidPairConstants& c, const Vec3 d,
                                   const Vec3 u) noexcept {
  const Vec3 rij = c.box.min_image(d);
  const double r2 = std::max(norm2(rij), c.r2_floor);
  const double inv_r = pair_inverse_r<Exact>(r2);
  return dot(rij, u) * c.kernel.derivative(r2 * inv_r) * inv_r;
}

} // namespace magsph
