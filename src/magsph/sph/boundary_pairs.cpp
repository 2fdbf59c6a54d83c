#include "magsph/sph/boundary_pairs.hpp"

#include <algorithm>
#include <cmath>

#include "magsph/sph/cubic_harmonic.hpp"
#include "magsph/sph/fluid_rows.hpp"

namespace magsph {

MorrisDepths morris_depths(const Box& box, const BodyGeometry& b, const ParticleStore& s,
                           std::size_t fluid, std::size_t boundary) noexcept {
  const Vec3 sep_f = box.separation(s.x[fluid], b.origin);
  const double d_b = b.shape == BodyGeometry::Shape::Plane
                         ? s.depth[boundary]
                         : b.depth_behind_tangent(sep_f, box.separation(s.x[boundary], b.origin),
                                                  s.depth[boundary]);
  return {sep_f, b.outside_distance(sep_f), d_b};
}

namespace detail {

BoundaryPairs::BoundaryPairs(const FluidPairConstants& c, std::span<const BodyGeometry> surfaces,
                             const ParticleStore& s, const VerletList& list,
                             const BoundaryPairOptions& options) noexcept
    : c_(c), surfaces_(surfaces), s_(s), list_(list), options_(options),
      rc2_(c.kernel.cutoff() * c.kernel.cutoff())
#if MAGSPH_LANE_GATHER
      ,
      wall_(c, options.max_ratio, options.rigid)
#endif
{
}

// Velocity difference v_i - v_j, with the Morris artificial velocity on the boundary side: d_j
// is measured behind the tangent plane at the surface point nearest the fluid particle.
[[gnu::always_inline]] inline Vec3 BoundaryPairs::relative_velocity(std::size_t i,
                                                                    std::size_t j) const noexcept {
  const Vec3* v = s_.v.data();
  const auto morris = [&](std::size_t fluid, std::size_t boundary) {
    const BodyGeometry& b = surfaces_[static_cast<std::size_t>(s_.surface[boundary])];
    const auto [sep_f, d_f, d_b] = morris_depths(c_.box, b, s_, fluid, boundary);
    if (options_.rigid) { // v_j* = v_j - (d_j/d_i)(v_i - u_rigid(x_i)), v_j its rigid velocity
      const Vec3 u_rigid = b.rigid_velocity(sep_f);
      return v[boundary] + no_slip_velocity(v[fluid], u_rigid, d_f, d_b, options_.max_ratio) -
             u_rigid;
    }
    return no_slip_velocity(v[fluid], b.surface_velocity(sep_f), d_f, d_b, options_.max_ratio);
  };
  return s_.kind[j] == Kind::Boundary ? v[i] - morris(i, j) : morris(j, i) - v[j];
}

[[gnu::always_inline]] inline void BoundaryPairs::pair(const std::size_t i, const Vec3 xi,
                                                       const bool fluid_i, const double inv_di2,
                                                       const std::uint32_t j,
                                                       const BoundaryPairOutputs& o, Vec3& fsum,
                                                       double& rsum, Vec3& gsum) const {
  const Vec3* x = s_.x.data();
  const Vec3* v = s_.v.data();
  const PairFactors* factors = s_.factors.data();
  const bool fluid_j = s_.kind[j] == Kind::Fluid;
  if (!fluid_i && !fluid_j && s_.surface[i] == s_.surface[j])
    return;
  const Vec3 rij = c_.box.separation(xi, x[j]);
  const double r2 = norm2(rij);
  if (r2 >= rc2_ || r2 == 0.0)
    return;
  if (o.gradient && fluid_j) { // a boundary particle's row: grad C_j's pair, as a fluid row's
    const ConcentrationPair q = concentration_pair_term(c_, xi - x[j], o.inv_d[j], o.inv_d[i]);
    o.gradient[j] -= q.to_j;
  }
  if (!fluid_i && !fluid_j) {
    const double r = std::sqrt(r2);
    const Vec3 f = rij * (-options_.p_background * (inv_di2 + factors[j].inv_d2) *
                          c_.kernel.derivative(r) / r * c_.inv_m);
    fsum += f;
    o.out[j] -= f;
    return;
  }
  const Vec3 vij = relative_velocity(i, j);
  const double r = std::sqrt(r2);
  const double inv_r = 1.0 / r;
  const double wp = c_.kernel.derivative(r);
  if (o.rate) { // with each particle's own velocity: the summed density's derivative
    const double term = dot(rij, v[i] - v[j]) * wp * inv_r;
    if (fluid_i)
      rsum += term;
    else
      o.rate[j] += term;
  }
  const double inv_dj2 = factors[j].inv_d2;
  const double weight = c_.isotropy != 0.0
                            ? 1.0 + c_.isotropy * cubic_harmonic(rij.x, rij.y, rij.z, inv_r * inv_r)
                            : 1.0;
  double visc_term = c_.visc * weight * (inv_di2 + inv_dj2) * dot(rij, vij) * inv_r * inv_r;
  if (o.bounded)
    visc_term *= o.bounded[fluid_i ? i : j]; // 1 but where no_slip_bound bounds it
  const double scale =
      (-(factors[i].p_over_d2 + factors[j].p_over_d2) + visc_term) * wp * inv_r * c_.inv_m;
  const Vec3 f = rij * scale;
  fsum += f;
  o.out[j] -= f;
  if (o.gradient && fluid_i) // j a boundary particle: grad C_i's pair only
    gsum += rij * (wp / r * o.inv_d[j]);
}

void BoundaryPairs::row(const std::size_t i, const std::span<const std::uint32_t> row,
                        const std::size_t m_fluid, const std::size_t m_end,
                        const BoundaryPairOutputs& o, Vec3& fi, double& ri, Vec3& gi) const {
  const Vec3 xi = s_.x[i];
  const bool fluid_i = s_.kind[i] == Kind::Fluid;
  const double inv_di2 = s_.factors[i].inv_d2;
  std::size_t k = m_fluid;
#if MAGSPH_LANE_GATHER
  const Vec3* x = s_.x.data();
  const Vec3* v = s_.v.data();
  const PairFactors* factors = s_.factors.data();
  const std::int32_t* surface = s_.surface.data();
  const double* depth = s_.depth.data();
  // A plane wall's pairs in AVX-512 lanes (wall_pair_lanes.hpp): a fluid row's with the wall of
  // its first boundary neighbour, a wall particle's row's with its fluid neighbours. Each lane's
  // force and rate are the scalar pair's to the bit, and are summed and scattered in row order;
  // the other pairs of the row take pair() in their place in that order.
  if (options_.wall_lanes && k < m_end) {
    const std::size_t lane_end = fluid_i ? row.size() : list_.fluid_count(i);
    const BodyGeometry* plane = nullptr;
    std::int32_t plane_id = -1;
    double d_f = 0.0;
    Vec3 u{};
    if (fluid_i) {
      const std::int32_t id = surface[row[k]];
      const BodyGeometry& b = surfaces_[static_cast<std::size_t>(id)];
      if (b.shape == BodyGeometry::Shape::Plane) {
        const auto [sep_f, depth_f, depth_b] = morris_depths(c_.box, b, s_, i, row[k]);
        plane = &b, plane_id = id, d_f = depth_f;
        u = options_.rigid ? b.rigid_velocity(sep_f) : b.surface_velocity(sep_f);
      }
    } else if (const BodyGeometry& own = surfaces_[static_cast<std::size_t>(surface[i])];
               own.shape == BodyGeometry::Shape::Plane) {
      plane = &own;
    }
    for (; plane && k < lane_end; k += kChunk) {
      const std::size_t len = std::min(kChunk, lane_end - k);
      alignas(64) double tx[kChunk], ty[kChunk], tz[kChunk], tr[kChunk];
      std::uint64_t taken = 0; // the entries whose lanes are the pair's result
      for (std::size_t b = 0; b < len; b += kGatherLanes) {
        alignas(32) std::uint32_t padded[kGatherLanes];
        const std::uint32_t* block = whole_block(row.data() + k + b, len - b, padded);
        auto live = static_cast<__mmask8>(len - b >= kGatherLanes ? 0xffu : (1u << (len - b)) - 1u);
        WallPairLanes w;
        if (fluid_i) {
          const __m256i ids = _mm256_i32gather_epi32(surface, load_indices(block), 4);
          live = _kand_mask8(live, _mm256_cmpeq_epi32_mask(ids, _mm256_set1_epi32(plane_id)));
          w = fluid_row_wall_lanes(wall_, xi, v[i], factors[i], d_f, u,
                                   o.bounded ? o.bounded[i] : 1.0, x, v, factors, depth, block,
                                   live);
        } else {
          w = boundary_row_wall_lanes(wall_, *plane, xi, v[i], factors[i], depth[i], o.bounded, x,
                                      v, factors, block, live);
        }
        _mm512_store_pd(tx + b, w.force.x), _mm512_store_pd(ty + b, w.force.y);
        _mm512_store_pd(tz + b, w.force.z), _mm512_store_pd(tr + b, w.rate);
        taken |= std::uint64_t{live} << b;
      }
      for (std::size_t q = 0; q < len; ++q) {
        const std::uint32_t j = row[k + q];
        if ((taken >> q & 1u) == 0) {
          pair(i, xi, fluid_i, inv_di2, j, o, fi, ri, gi);
          continue;
        }
        const Vec3 f{tx[q], ty[q], tz[q]};
        fi += f;
        o.out[j] -= f;
        if (o.rate) {
          if (fluid_i)
            ri += tr[q];
          else
            o.rate[j] += tr[q];
        }
      }
    }
    if (plane) // the chunks step past lane_end
      k = lane_end;
  }
  // A boundary row's boundary neighbours count only where they belong to another body: eight at
  // a time, their surfaces compared with its own in one gather.
  if (!fluid_i && m_end > list_.fluid_count(i)) {
    for (; k < list_.fluid_count(i); ++k) // its fluid neighbours, where no lane took them
      pair(i, xi, fluid_i, inv_di2, row[k], o, fi, ri, gi);
    const __m256i own = _mm256_set1_epi32(surface[i]);
    for (; k + kGatherLanes <= m_end; k += kGatherLanes) {
      const __m256i ids = _mm256_i32gather_epi32(surface, load_indices(row.data() + k), 4);
      for (unsigned other = _mm256_cmpneq_epi32_mask(ids, own); other != 0; other &= other - 1)
        pair(i, xi, fluid_i, inv_di2, row[k + static_cast<std::size_t>(__builtin_ctz(other))], o,
             fi, ri, gi);
    }
  }
#endif
  for (; k < m_end; ++k)
    pair(i, xi, fluid_i, inv_di2, row[k], o, fi, ri, gi);
}

} // namespace detail
} // namespace magsph
