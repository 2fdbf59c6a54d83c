#include "magsph/sph/sph_fluid.hpp"

#include <omp.h>

namespace magsph {
namespace {

constexpr double kDimensions = 3.0;

/// Sums the helper threads' private arrays into the result (inside a parallel region).
template <class T> void reduce_into(std::vector<std::vector<T>>& parts, T* result, std::size_t n) {
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    for (auto& part : parts) {
      result[i] += part[i];
      part[i] = T{};
    }
}

} // namespace

void SphFluid::compute_density(const VerletList& list, ParticleStore& s,
                               ThreadScratch& scratch) const {
  const std::size_t n = s.size();
  const Vec3* x = s.x.data();
  double* d = s.d.data();
  const double w0 = kernel_.self_value();
  const double rc2 = kernel_.cutoff() * kernel_.cutoff();
  for (std::size_t i = 0; i < n; ++i)
    d[i] = w0;

#pragma omp parallel num_threads(scratch.threads())
  {
    double* out = scratch.scalar(omp_get_thread_num(), d);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 xi = x[i];
      double di = 0.0;
      for (const std::uint32_t j : list.neighbours(i)) {
        const double r2 = norm2(box_.separation(xi, x[j]));
        if (r2 >= rc2)
          continue;
        const double w = kernel_.value(std::sqrt(r2));
        di += w;
        out[j] += w;
      }
      out[i] += di;
    }
    reduce_into(scratch.scalars(), d, n);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      s.p[i] = eos_.pressure(params_.mass * d[i]);
      s.inv_d2[i] = 1.0 / (d[i] * d[i]);
    }
  }
}

void SphFluid::compute_forces(const VerletList& list, std::span<const BodyGeometry> surfaces,
                              ParticleStore& s, ThreadScratch& scratch) const {
  const std::size_t n = s.size();
  const Vec3* x = s.x.data();
  const Vec3* v = s.v.data();
  const double* p = s.p.data();
  const double* inv_d2 = s.inv_d2.data();
  const Kind* kind = s.kind.data();
  const std::int32_t* surface = s.surface.data();
  const double* depth = s.depth.data();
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
  for (std::size_t i = 0; i < n; ++i)
    a[i] = Vec3{};

  // Velocity difference v_i - v_j, with the Morris artificial velocity on the boundary side:
  // d_j is measured behind the tangent plane at the surface point nearest the fluid particle.
  auto morris = [&](std::size_t fluid, std::size_t boundary) {
    const BodyGeometry& b = surfaces[surface[boundary]];
    const Vec3 sep_f = box_.separation(x[fluid], b.origin);
    const double d_b = b.shape == BodyGeometry::Shape::Plane
                           ? depth[boundary]
                           : b.depth_behind_tangent(sep_f, box_.separation(x[boundary], b.origin),
                                                    depth[boundary]);
    const double d_f = b.outside_distance(sep_f);
    if (rigid) { // v_j* = v_j - (d_j/d_i)(v_i - u_rigid(x_i)), v_j the particle's rigid velocity
      const Vec3 u_rigid = b.rigid_velocity(sep_f);
      return v[boundary] + no_slip_velocity(v[fluid], u_rigid, d_f, d_b, max_ratio) - u_rigid;
    }
    return no_slip_velocity(v[fluid], b.surface_velocity(sep_f), d_f, d_b, max_ratio);
  };
  auto relative_velocity = [&](std::size_t i, std::size_t j) {
    return kind[j] == Kind::Boundary ? v[i] - morris(i, j) : morris(j, i) - v[j];
  };

#pragma omp parallel num_threads(scratch.threads())
  {
    Vec3* out = scratch.vector(omp_get_thread_num(), a);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 xi = x[i], vi = v[i];
      const bool fluid_i = kind[i] == Kind::Fluid;
      const double inv_di2 = inv_d2[i];
      const double pi = p[i] * inv_di2;
      Vec3 fi{};
      for (const std::uint32_t j : list.neighbours(i)) {
        const Vec3 rij = box_.separation(xi, x[j]);
        const double r2 = norm2(rij);
        if (r2 >= rc2 || r2 == 0.0)
          continue;
        const bool fluid_j = kind[j] == Kind::Fluid;
        if (!fluid_i && !fluid_j) {
          if (!between_bodies || surface[i] == surface[j])
            continue;
          const double r = std::sqrt(r2);
          const Vec3 f =
              rij * (-p_background * (inv_di2 + inv_d2[j]) * kernel_.derivative(r) / r * inv_m);
          fi += f;
          out[j] -= f;
          continue;
        }
        const Vec3 vij = fluid_i && fluid_j ? vi - v[j] : relative_velocity(i, j);
        const double r = std::sqrt(r2);
        const double inv_r = 1.0 / r;
        const double wp = kernel_.derivative(r);
        const double inv_dj2 = inv_d2[j];
        const double scale =
            (-(pi + p[j] * inv_dj2) + visc * (inv_di2 + inv_dj2) * dot(rij, vij) * inv_r * inv_r) *
            wp * inv_r * inv_m;
        const Vec3 f = rij * scale;
        fi += f;
        out[j] -= f;
      }
      out[i] += fi;
    }
    reduce_into(scratch.vectors(), a, n);
  }
}

} // namespace magsph
