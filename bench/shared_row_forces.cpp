#include "shared_row_forces.hpp"

#include <algorithm>
#include <iterator>

#include "magsph/core/error.hpp"
#include "magsph/sph/pair_lanes.hpp"

namespace magsph::bench {
namespace {

/// Pair (i, j) by the portable pair terms (the lanes' bits), added to row i's sums and taken
/// from j's, as the list's pass does.
void portable_pair(const FluidPairConstants& c, std::size_t i, std::uint32_t j, const Vec3* x,
                   const Vec3* v, const PairFactors* f, Vec3* a, double* rate, Vec3& fi,
                   double& ri) {
  const Vec3 d = x[i] - x[j], u = v[i] - v[j];
  const Vec3 g =
      fluid_pair_term<false>(c, d, u, f[i].inv_d2 + f[j].inv_d2, f[i].p_over_d2 + f[j].p_over_d2);
  const double r = continuity_pair_term(c, d, u);
  fi += g, a[j] -= g, ri += r, rate[j] += r;
}

/// Row i alone by the portable pair terms, as the list's pass gives it.
void single_row(const FluidPairConstants& c, std::size_t i, std::span<const std::uint32_t> row,
                const Vec3* x, const Vec3* v, const PairFactors* f, Vec3* a, double* rate) {
  Vec3 fi{};
  double ri = 0.0;
  for (const std::uint32_t j : row)
    portable_pair(c, i, j, x, v, f, a, rate, fi, ri);
  a[i] += fi, rate[i] += ri;
}

#if MAGSPH_LANE_GATHER
using namespace detail;

/// One group's shared pairs, eight j at a time: the j's positions, velocities and factors
/// gathered once, the pair terms of each of the G rows from them, then the rows' sums and each
/// j's G pairs in row order.
template <int G, bool Wrap>
void shared_row(const PairLaneConstants& lanes, std::size_t i0, const std::uint32_t* idx,
                std::size_t m, const Vec3* x, const Vec3* v, const PairFactors* f, Vec3* a,
                double* rate, Vec3* row_sums, double* row_rates) {
  constexpr std::size_t kChunk = 64;
  // The rows' sums in locals, which no store into a or rate can alias.
  Vec3 fs[G];
  double rs[G];
  for (int s = 0; s < G; ++s)
    fs[s] = row_sums[s], rs[s] = row_rates[s];
  for (std::size_t k0 = 0; k0 < m; k0 += kChunk) {
    const std::size_t len = std::min(kChunk, m - k0);
    alignas(64) double gx[G][kChunk], gy[G][kChunk], gz[G][kChunk], rt[G][kChunk];
    for (std::size_t b = 0; b < len; b += kGatherLanes) {
      alignas(32) std::uint32_t padded[kGatherLanes];
      const std::uint32_t* block = whole_block(idx + k0 + b, len - b, padded);
      const Lanes3 xj = gather_lanes(x, block), vj = gather_lanes(v, block);
      const PairSumLanes fj = factor_lanes(block, f);
      for (int s = 0; s < G; ++s) {
        const std::size_t i = i0 + static_cast<std::size_t>(s);
        const Vec3 xi = x[i], vi = v[i];
        const Lanes3 r = minimum_image_lanes<Wrap>(
            lanes,
            {sub(broadcast(xi.x), xj.x), sub(broadcast(xi.y), xj.y), sub(broadcast(xi.z), xj.z)});
        const Lanes3 u{sub(broadcast(vi.x), vj.x), sub(broadcast(vi.y), vj.y),
                       sub(broadcast(vi.z), vj.z)};
        const PairSumLanes sums{add(broadcast(f[i].inv_d2), fj.sum_inv),
                                add(broadcast(f[i].p_over_d2), fj.sum_p)};
        const PairGeometryLanes g = pair_geometry(lanes, r);
        const __m512d ru = dot(r, u);
        const Lanes3 force = force_terms(lanes, r, g, ru, sums);
        _mm512_store_pd(gx[s] + b, force.x), _mm512_store_pd(gy[s] + b, force.y);
        _mm512_store_pd(gz[s] + b, force.z);
        _mm512_store_pd(rt[s] + b, rate_terms(g, ru));
      }
    }
    for (std::size_t k = 0; k < len; ++k) {
      const std::uint32_t j = idx[k0 + k];
      Vec3 o = a[j];
      double q = rate[j];
      for (int s = 0; s < G; ++s) {
        fs[s].x += gx[s][k], fs[s].y += gy[s][k], fs[s].z += gz[s][k], rs[s] += rt[s][k];
        o.x -= gx[s][k], o.y -= gy[s][k], o.z -= gz[s][k], q += rt[s][k];
      }
      a[j] = o, rate[j] = q;
    }
  }
  for (int s = 0; s < G; ++s)
    row_sums[s] = fs[s], row_rates[s] = rs[s];
}
#endif

} // namespace

SharedRowForces::SharedRowForces(const FluidPairConstants& c, int group) : c_(c), group_(group) {
  if (group < 0 || group > kMaxGroup)
    throw SetupError("SharedRowForces: the group must be 0 (the list's rows, decoded) or 1 to 4");
#if !MAGSPH_LANE_GATHER
  throw SetupError("SharedRowForces: AVX-512 builds only");
#endif
  for (int k = 0; k < 3; ++k)
    if (!c_.box.periodic(k))
      throw SetupError("SharedRowForces: periodic boxes only");
}

void SharedRowForces::build(const VerletList& list, std::span<const Vec3> x) {
  list_ = &list;
  const auto g = static_cast<std::size_t>(std::max(group_, 1));
  n_ = x.size();
  groups_ = n_ / g;
  radius_ = list.radius();
  start_.assign(1, 0), inner_start_.assign(1, 0);
  entry_.clear(), inner_.clear(), tail_.clear();
  for (std::size_t k = 0; k < groups_; ++k) {
    const std::size_t i0 = g * k, above = i0 + g;
    std::vector<std::uint32_t> shared;
    for (std::size_t s = 0; s < g; ++s) {
      std::vector<std::uint32_t> row = list.row(i0 + s), merged;
      const auto outside =
          std::find_if(row.begin(), row.end(), [&](std::uint32_t j) { return j >= above; });
      for (auto it = row.begin(); it != outside; ++it)
        inner_.push_back(static_cast<std::uint32_t>(s)), inner_.push_back(*it);
      std::set_union(shared.begin(), shared.end(), outside, row.end(), std::back_inserter(merged));
      shared.swap(merged);
    }
    entry_.insert(entry_.end(), shared.begin(), shared.end());
    start_.push_back(static_cast<std::uint32_t>(entry_.size()));
    inner_start_.push_back(static_cast<std::uint32_t>(inner_.size()));
  }
  for (std::size_t i = groups_ * g; i < n_; ++i)
    tail_.push_back(list.row(i));
}

double SharedRowForces::entries_per_particle() const noexcept {
  std::size_t tail = 0;
  for (const auto& row : tail_)
    tail += row.size();
  return n_ ? static_cast<double>(entry_.size() + tail) / static_cast<double>(n_) : 0.0;
}

template <int G, bool Decode>
void SharedRowForces::compute_groups(const Vec3* x, const Vec3* v, const PairFactors* f, Vec3* a,
                                     double* rate, bool wrapped) const {
#if MAGSPH_LANE_GATHER
  const PairLaneConstants lanes(c_);
  std::vector<std::uint32_t> row(Decode ? list_->max_row() : 0);
  for (std::size_t k = 0; k < groups_; ++k) {
    const std::size_t i0 = G * k;
    Vec3 fs[G]{};
    double rs[G]{};
    // The pairs inside the group, each row's in its order, in the portable terms (the lanes'
    // bits): they head their rows.
    for (std::uint32_t p = inner_start_[k]; p < inner_start_[k + 1]; p += 2) {
      const std::uint32_t s = inner_[p];
      portable_pair(c_, i0 + s, inner_[p + 1], x, v, f, a, rate, fs[s], rs[s]);
    }
    const std::uint32_t* idx = entry_.data() + start_[k];
    std::size_t m = start_[k + 1] - start_[k];
    if constexpr (Decode) {
      m = list_->decode_row(i0, row.data());
      idx = row.data();
    }
    bool plain = true;
    for (int s = 0; s < G; ++s)
      plain = plain && far_from_periodic_faces(c_.box, x[i0 + s], radius_, wrapped);
    if (plain)
      shared_row<G, false>(lanes, i0, idx, m, x, v, f, a, rate, fs, rs);
    else
      shared_row<G, true>(lanes, i0, idx, m, x, v, f, a, rate, fs, rs);
    for (int s = 0; s < G; ++s)
      a[i0 + s] += fs[s], rate[i0 + s] += rs[s];
  }
#else
  (void)x, (void)v, (void)f, (void)a, (void)rate, (void)wrapped;
#endif
}

void SharedRowForces::compute(std::span<const Vec3> xs, std::span<const Vec3> vs,
                              std::span<const PairFactors> fs, std::span<Vec3> as,
                              std::span<double> rates) const {
  std::fill(as.begin(), as.end(), Vec3{});
  std::fill(rates.begin(), rates.end(), 0.0);
  // As the list's pass: a row may skip the minimum image only while every position is wrapped.
  const bool wrapped =
      std::all_of(xs.begin(), xs.end(), [&](const Vec3& p) { return wrapped_into(c_.box, p); });
  switch (group_) {
  case 0:
    compute_groups<1, true>(xs.data(), vs.data(), fs.data(), as.data(), rates.data(), wrapped);
    break;
  case 1:
    compute_groups<1, false>(xs.data(), vs.data(), fs.data(), as.data(), rates.data(), wrapped);
    break;
  case 2:
    compute_groups<2, false>(xs.data(), vs.data(), fs.data(), as.data(), rates.data(), wrapped);
    break;
  case 3:
    compute_groups<3, false>(xs.data(), vs.data(), fs.data(), as.data(), rates.data(), wrapped);
    break;
  default:
    compute_groups<4, false>(xs.data(), vs.data(), fs.data(), as.data(), rates.data(), wrapped);
    break;
  }
  for (std::size_t r = 0; r < tail_.size(); ++r)
    single_row(c_, groups_ * static_cast<std::size_t>(std::max(group_, 1)) + r, tail_[r], xs.data(),
               vs.data(), fs.data(), as.data(), rates.data());
}

} // namespace magsph::bench
