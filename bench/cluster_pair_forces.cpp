#include "cluster_pair_forces.hpp"

#include <algorithm>
#include <cmath>

#include "magsph/core/error.hpp"

namespace magsph::bench {

ClusterPairForces::ClusterPairForces(const Box& box, const QuinticKernel& kernel, double visc,
                                     double inv_m, double cell, double skin)
    : box_(box), kernel_(kernel), visc_(visc), inv_m_(inv_m), cell_(cell), skin_(skin) {
  for (int k = 0; k < 3; ++k)
    if (!box.periodic(k))
      throw SetupError("ClusterPairForces: periodic boxes only");
}

void ClusterPairForces::build(std::span<const Vec3> x) {
  const double reach = kernel_.cutoff() + skin_;
  int n[3];
  double w[3];
  int span = 0;
  for (int k = 0; k < 3; ++k) {
    n[k] = static_cast<int>(std::floor(box_.length()[k] / cell_));
    w[k] = box_.length()[k] / n[k];
    span = std::max(span, static_cast<int>(std::ceil(reach / w[k])));
  }
  for (int k = 0; k < 3; ++k)
    if (n[k] < 2 * span + 1)
      throw SetupError("ClusterPairForces: the box is too small for its cell stencil");
  const std::size_t cells = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  particles_ = x.size();
  std::vector<std::uint32_t> cell_of(particles_), count(cells, 0);
  for (std::size_t i = 0; i < particles_; ++i) {
    std::size_t c = 0;
    for (int k = 2; k >= 0; --k)
      c = c * n[k] + std::clamp(static_cast<int>(std::floor(x[i][k] / w[k])), 0, n[k] - 1);
    cell_of[i] = static_cast<std::uint32_t>(c);
    ++count[c];
  }
  // Clusters cell by cell: cell c owns clusters [first[c], first[c + 1]).
  std::vector<std::uint32_t> first(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c)
    first[c + 1] = first[c] + (count[c] + kWidth - 1) / kWidth;
  clusters_ = first[cells];
  const std::size_t slots = clusters_ * kWidth;
  slot_of_.assign(particles_, -1);
  real_.assign(slots, 0.0);
  std::vector<std::uint32_t> filled(cells, 0);
  for (std::size_t i = 0; i < particles_; ++i) {
    const std::uint32_t c = cell_of[i];
    const std::int64_t s = static_cast<std::int64_t>(first[c]) * kWidth + filled[c]++;
    slot_of_[i] = s;
    real_[static_cast<std::size_t>(s)] = 1.0;
  }
  // Bounding boxes (centre, half extent) of the clusters' real particles.
  std::vector<Vec3> lo(clusters_, Vec3{1e300, 1e300, 1e300}),
      hi(clusters_, Vec3{-1e300, -1e300, -1e300});
  for (std::size_t i = 0; i < particles_; ++i) {
    const std::size_t c = static_cast<std::size_t>(slot_of_[i]) / kWidth;
    for (int k = 0; k < 3; ++k) {
      lo[c][k] = std::min(lo[c][k], x[i][k]);
      hi[c][k] = std::max(hi[c][k], x[i][k]);
    }
  }
  pair_start_.assign(clusters_ + 1, 0);
  pair_j_.clear();
  for (std::size_t cz = 0; cz < static_cast<std::size_t>(n[2]); ++cz)
    for (std::size_t cy = 0; cy < static_cast<std::size_t>(n[1]); ++cy)
      for (std::size_t cx = 0; cx < static_cast<std::size_t>(n[0]); ++cx) {
        const std::size_t c = (cz * n[1] + cy) * n[0] + cx;
        for (std::uint32_t ci = first[c]; ci < first[c + 1]; ++ci) {
          std::vector<std::uint32_t> js;
          for (int dz = -span; dz <= span; ++dz)
            for (int dy = -span; dy <= span; ++dy)
              for (int dx = -span; dx <= span; ++dx) {
                const std::size_t ox =
                    static_cast<std::size_t>((static_cast<int>(cx) + dx + n[0]) % n[0]);
                const std::size_t oy =
                    static_cast<std::size_t>((static_cast<int>(cy) + dy + n[1]) % n[1]);
                const std::size_t oz =
                    static_cast<std::size_t>((static_cast<int>(cz) + dz + n[2]) % n[2]);
                const std::size_t o = (oz * n[1] + oy) * n[0] + ox;
                for (std::uint32_t cj = first[o]; cj < first[o + 1]; ++cj) {
                  if (cj < ci)
                    continue;
                  const Vec3 d = box_.separation((lo[ci] + hi[ci]) * 0.5, (lo[cj] + hi[cj]) * 0.5);
                  const Vec3 half = (hi[ci] - lo[ci] + hi[cj] - lo[cj]) * 0.5;
                  double gap2 = 0.0;
                  for (int k = 0; k < 3; ++k) {
                    const double g = std::max(0.0, std::abs(d[k]) - half[k]);
                    gap2 += g * g;
                  }
                  if (gap2 < reach * reach)
                    js.push_back(cj);
                }
              }
          std::sort(js.begin(), js.end());
          pair_j_.insert(pair_j_.end(), js.begin(), js.end());
          pair_start_[ci + 1] = static_cast<std::uint32_t>(pair_j_.size());
        }
      }
  for (auto* a : {&sx_, &sy_, &sz_, &svx_, &svy_, &svz_, &sp_, &sd_, &sax_, &say_, &saz_})
    a->assign(slots, 0.0);
}

void ClusterPairForces::compute(std::span<const Vec3> x, std::span<const Vec3> v,
                                std::span<const PairFactors> f, std::span<Vec3> a) {
  for (std::size_t i = 0; i < particles_; ++i) {
    const auto s = static_cast<std::size_t>(slot_of_[i]);
    sx_[s] = x[i].x, sy_[s] = x[i].y, sz_[s] = x[i].z;
    svx_[s] = v[i].x, svy_[s] = v[i].y, svz_[s] = v[i].z;
    sp_[s] = f[i].p_over_d2, sd_[s] = f[i].inv_d2;
  }
  // Padding takes its cluster's first particle's position (a finite r_ij; masked anyway).
  for (std::size_t c = 0; c < clusters_; ++c)
    for (int l = 1; l < kWidth; ++l)
      if (real_[c * kWidth + l] == 0.0)
        sx_[c * kWidth + l] = sx_[c * kWidth], sy_[c * kWidth + l] = sy_[c * kWidth],
                         sz_[c * kWidth + l] = sz_[c * kWidth];
  std::fill(sax_.begin(), sax_.end(), 0.0);
  std::fill(say_.begin(), say_.end(), 0.0);
  std::fill(saz_.begin(), saz_.end(), 0.0);
  const double lx = box_.length().x, ly = box_.length().y, lz = box_.length().z;
  const double ilx = 1.0 / lx, ily = 1.0 / ly, ilz = 1.0 / lz;
  const QuinticKernel kernel = kernel_;
  const double visc = visc_, inv_m = inv_m_;
  const double floor2 = 1e-30 * kernel.cutoff() * kernel.cutoff();
  const double* __restrict sx = sx_.data();
  const double* __restrict sy = sy_.data();
  const double* __restrict sz = sz_.data();
  const double* __restrict svx = svx_.data();
  const double* __restrict svy = svy_.data();
  const double* __restrict svz = svz_.data();
  const double* __restrict sp = sp_.data();
  const double* __restrict sd = sd_.data();
  const double* __restrict real = real_.data();
  double* __restrict sax = sax_.data();
  double* __restrict say = say_.data();
  double* __restrict saz = saz_.data();
  for (std::size_t ci = 0; ci < clusters_; ++ci) {
    for (std::uint32_t q = pair_start_[ci]; q < pair_start_[ci + 1]; ++q) {
      const std::size_t cj = pair_j_[q];
      const std::size_t jb = cj * kWidth;
      alignas(64) double fjx[kWidth] = {}, fjy[kWidth] = {}, fjz[kWidth] = {};
      for (int l = 0; l < kWidth; ++l) {
        const std::size_t si = ci * kWidth + static_cast<std::size_t>(l);
        if (real_[si] == 0.0)
          continue;
        const double xi = sx[si], yi = sy[si], zi = sz[si];
        const double vxi = svx[si], vyi = svy[si], vzi = svz[si];
        const double pi = sp[si], di = sd[si];
        const int from = cj == ci ? l + 1 : 0; // within a cluster, each pair once
        double fx = 0.0, fy = 0.0, fz = 0.0;
#pragma omp simd reduction(+ : fx, fy, fz)
        for (int b = 0; b < kWidth; ++b) {
          double dx = xi - sx[jb + b], dy = yi - sy[jb + b], dz = zi - sz[jb + b];
          dx -= lx * std::nearbyint(dx * ilx);
          dy -= ly * std::nearbyint(dy * ily);
          dz -= lz * std::nearbyint(dz * ilz);
          const double r2 = std::max(dx * dx + dy * dy + dz * dz, floor2);
          const double inv_r = 1.0 / std::sqrt(r2);
          const double wp = kernel.derivative(r2 * inv_r);
          const double dot_rv =
              dx * (vxi - svx[jb + b]) + dy * (vyi - svy[jb + b]) + dz * (vzi - svz[jb + b]);
          const double visc_term = visc * (di + sd[jb + b]) * dot_rv * inv_r * inv_r;
          const double m = b >= from ? real[jb + b] : 0.0;
          const double scale = (visc_term - (pi + sp[jb + b])) * wp * inv_r * inv_m * m;
          const double gx = dx * scale, gy = dy * scale, gz = dz * scale;
          fx += gx, fy += gy, fz += gz;
          fjx[b] -= gx, fjy[b] -= gy, fjz[b] -= gz;
        }
        sax[si] += fx, say[si] += fy, saz[si] += fz;
      }
      for (int b = 0; b < kWidth; ++b)
        sax[jb + b] += fjx[b], say[jb + b] += fjy[b], saz[jb + b] += fjz[b];
    }
  }
  for (std::size_t i = 0; i < particles_; ++i) {
    const auto s = static_cast<std::size_t>(slot_of_[i]);
    a[i] = {sax[s], say[s], saz[s]};
  }
}

double ClusterPairForces::candidates_per_particle() const noexcept {
  return 2.0 * kWidth * kWidth * static_cast<double>(pair_j_.size()) /
         static_cast<double>(particles_);
}

} // namespace magsph::bench
