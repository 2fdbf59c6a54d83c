#include "magsph/sph/no_slip_bound.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "magsph/sph/boundary_pairs.hpp"
#include "magsph/sph/cubic_harmonic.hpp"
#include "magsph/sph/sph_fluid.hpp"

namespace magsph {

double largest_eigenvalue(const Symmetric3& m) noexcept {
  const double off = m[3] * m[3] + m[4] * m[4] + m[5] * m[5];
  if (off == 0.0)
    return std::max({m[0], m[1], m[2]});
  const double q = (m[0] + m[1] + m[2]) / 3.0;
  const double a = m[0] - q, b = m[1] - q, c = m[2] - q;
  const double p = std::sqrt((a * a + b * b + c * c + 2.0 * off) / 6.0);
  // det((m - q I) / p) / 2, in [-1, 1] up to round-off
  const double det =
      a * (b * c - m[5] * m[5]) - m[3] * (m[3] * c - m[5] * m[4]) + m[4] * (m[3] * m[5] - b * m[4]);
  const double r = std::clamp(det / (2.0 * p * p * p), -1.0, 1.0);
  return q + 2.0 * p * std::cos(std::acos(r) / 3.0);
}

double no_slip_factor(const Symmetric3& b, double dt) noexcept {
  // The trace bounds lambda_max from above: most particles need no eigenvalue.
  if (dt * (b[0] + b[1] + b[2]) <= 1.0)
    return 1.0;
  const double stiffness = dt * largest_eigenvalue(b);
  return stiffness > 1.0 ? 1.0 / stiffness : 1.0;
}

void NoSlipScratch::resize(int threads, std::size_t n) {
  const auto team = static_cast<std::size_t>(std::max(threads, 1));
  parts_.assign(team, std::vector<Symmetric3>(n));
  touched_.assign(team, {});
  bounded_.clear();
  rows_.clear();
  near_.assign(n, 0);
  list_ = nullptr;
  builds_ = -1;
  factors_.assign(n, 1.0);
}

std::size_t NoSlipScratch::bytes() const noexcept {
  std::size_t b = factors_.capacity() * sizeof(double) +
                  (bounded_.capacity() + rows_.capacity()) * sizeof(std::size_t) + near_.capacity();
  for (const auto& p : parts_)
    b += p.capacity() * sizeof(Symmetric3);
  for (const auto& t : touched_)
    b += t.capacity() * sizeof(std::size_t);
  return b;
}

std::size_t SphFluid::no_slip_bound(const VerletList& list, std::span<const BodyGeometry> surfaces,
                                    const ParticleStore& s, double dt,
                                    NoSlipScratch& scratch) const {
  const std::size_t n = s.size();
  const Kind* kind = s.kind.data();
  const PairFactors* factors = s.factors.data();
  const std::int32_t* surface = s.surface.data();
  const double rc2 = kernel_.cutoff() * kernel_.cutoff();
  const double visc = 5.0 * params_.eta0 / params_.mass; // (D + 2) eta0 / m
  const double max_ratio = params_.no_slip_max_ratio;
  const double isotropy = params_.isotropy_weight;
  const auto on_bead = [&](std::size_t j) {
    return surfaces[static_cast<std::size_t>(surface[j])].shape == BodyGeometry::Shape::Sphere;
  };
  std::vector<double>& out = scratch.factors();
  for (const std::size_t i : scratch.bounded())
    out[i] = 1.0;
  scratch.bounded().clear();
  const int team = scratch.threads();
  std::vector<std::uint8_t>& near = scratch.near_bead();
  if (!scratch.rows_of(&list, list.builds())) {
    // Once a build: the fluid particles with a bead neighbour, then the rows that list one of
    // them beside a boundary particle (its own row, the bead's, a wall's).
    std::vector<std::vector<std::size_t>> found(static_cast<std::size_t>(team));
    std::fill(near.begin(), near.end(), std::uint8_t{0});
#pragma omp parallel num_threads(team)
    {
      const int t = omp_get_thread_num();
      std::vector<std::size_t>& marks = found[static_cast<std::size_t>(t)];
      std::vector<std::uint32_t> row(list.max_row());
      const auto [first, last] = thread_rows(n, t, omp_get_num_threads());
      for (std::size_t i = first; i < last; ++i) {
        if (kind[i] == Kind::Fluid) {
          if (!list.may_list_boundary(i))
            continue;
          const std::size_t m = list.decode_row(i, row.data());
          for (std::size_t k = list.fluid_count(i); k < m; ++k)
            if (kind[row[k]] == Kind::Boundary && on_bead(row[k])) {
              marks.push_back(i);
              break;
            }
        } else if (on_bead(i)) {
          const std::size_t m = list.decode_row(i, row.data());
          for (std::size_t k = 0; k < list.fluid_count(i) && k < m; ++k)
            marks.push_back(row[k]);
        }
      }
    }
    for (const auto& marks : found)
      for (const std::size_t i : marks)
        near[i] = 1;
#pragma omp parallel num_threads(team)
    {
      const int t = omp_get_thread_num();
      std::vector<std::size_t>& listed = found[static_cast<std::size_t>(t)];
      listed.clear();
      std::vector<std::uint32_t> row(list.max_row());
      const auto [first, last] = thread_rows(n, t, omp_get_num_threads());
      for (std::size_t i = first; i < last; ++i) {
        bool keep = false;
        if (kind[i] == Kind::Fluid) {
          if (near[i] != 0 && list.may_list_boundary(i)) {
            const std::size_t m = list.decode_row(i, row.data());
            for (std::size_t k = list.fluid_count(i); k < m && !keep; ++k)
              keep = kind[row[k]] == Kind::Boundary;
          }
        } else if (list.fluid_count(i) > 0) {
          keep = on_bead(i);
          if (!keep) { // a wall's row: does it list a fluid particle beside a bead?
            const std::size_t m = list.decode_row(i, row.data());
            for (std::size_t k = 0; k < list.fluid_count(i) && k < m && !keep; ++k)
              keep = near[row[k]] != 0;
          }
        }
        if (keep)
          listed.push_back(i);
      }
    }
    scratch.rows().clear();
    for (const auto& f : found)
      scratch.rows().insert(scratch.rows().end(), f.begin(), f.end());
    scratch.set_rows_of(&list, list.builds());
  }
#pragma omp parallel num_threads(team)
  {
    const int t = omp_get_thread_num();
    Symmetric3* b = scratch.part(t);
    std::vector<std::size_t>& touched = scratch.touched(t);
    touched.clear();
    std::vector<std::uint32_t> row(list.max_row());
    const auto add = [&](std::size_t fluid, std::size_t boundary) {
      const Vec3 rij = box_.separation(s.x[fluid], s.x[boundary]);
      const double r2 = norm2(rij);
      if (r2 >= rc2 || r2 == 0.0)
        return;
      const auto [sep_f, d_f, d_b] = morris_depths(
          box_, surfaces[static_cast<std::size_t>(surface[boundary])], s, fluid, boundary);
      const double r = std::sqrt(r2);
      const double weight =
          isotropy != 0.0 ? 1.0 + isotropy * cubic_harmonic(rij.x, rij.y, rij.z, 1.0 / r2) : 1.0;
      const double c = visc * weight * (factors[fluid].inv_d2 + factors[boundary].inv_d2) *
                       std::abs(kernel_.derivative(r)) / (r * r2) *
                       (1.0 + no_slip_ratio(d_f, d_b, max_ratio));
      Symmetric3& m = b[fluid];
      if (m == Symmetric3{})
        touched.push_back(fluid);
      m[0] += c * rij.x * rij.x, m[1] += c * rij.y * rij.y, m[2] += c * rij.z * rij.z;
      m[3] += c * rij.x * rij.y, m[4] += c * rij.x * rij.z, m[5] += c * rij.y * rij.z;
    };
    const std::vector<std::size_t>& rows = scratch.rows();
    const auto [first, last] = thread_rows(rows.size(), t, omp_get_num_threads());
    for (std::size_t r = first; r < last; ++r) {
      const std::size_t i = rows[r];
      const std::size_t m = list.decode_row(i, row.data());
      if (kind[i] == Kind::Fluid) { // a fluid particle beside a bead: all its boundary pairs
        for (std::size_t k = list.fluid_count(i); k < m; ++k)
          if (kind[row[k]] == Kind::Boundary)
            add(i, row[k]);
      } else if (on_bead(i)) {
        for (std::size_t k = 0; k < list.fluid_count(i); ++k)
          add(row[k], i);
      } else { // a wall: its pairs with the fluid particles beside a bead
        for (std::size_t k = 0; k < list.fluid_count(i); ++k)
          if (near[row[k]] != 0)
            add(row[k], i);
      }
    }
  }
  // The touched particles' sums in thread order (a thread that did not touch one adds zeros),
  // their factors, and the arrays zeroed for the next pass.
  std::vector<std::size_t>& bounded = scratch.bounded();
  for (int t = 0; t < team; ++t)
    for (const std::size_t i : scratch.touched(t)) {
      if (out[i] != 1.0)
        continue; // already done for an earlier thread's list
      Symmetric3 sum{};
      for (int k = 0; k < team; ++k)
        for (std::size_t e = 0; e < 6; ++e)
          sum[e] += scratch.part(k)[i][e];
      const double f = no_slip_factor(sum, dt);
      if (f < 1.0) {
        out[i] = f;
        bounded.push_back(i);
      }
    }
  for (int t = 0; t < team; ++t)
    for (const std::size_t i : scratch.touched(t))
      scratch.part(t)[i] = {};
  return bounded.size();
}

} // namespace magsph
