// Density by continuity (docs/MODEL.md, "Density by continuity"): the force pass's rate
// dd_i/dt = sum_j (v_i - v_j) . W'(r_ij) e_ij is the time derivative of the summed density when
// every particle moves with its velocity, next to moving walls too; asking for it changes no
// acceleration; the boundary pass sums the boundary particles' densities as the full pass does
// and leaves the fluid's alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "magsph/core/error.hpp"
#include "magsph/neighbour/thread_scratch.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "magsph/run/simulation.hpp"
#include "support/sheared_box.hpp"

namespace magsph {
namespace {

/// A disordered fluid between walls sliding at -+U, with random velocities on top of the
/// shear (stirred): every kind of pair the rate sums, fluid rows listing wall particles and wall
/// rows listing fluid ones.
SimulationParams sheared_box(BoxParams::Kind kind) {
  return testing_support::disordered_box(kind, 2.0, 2.0, 2.5);
}

ParticleStore stirred(const Simulation& sim) {
  ParticleStore s = sim.particles();
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 0.05);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == Kind::Fluid)
      s.v[i] += Vec3{n(rng), n(rng), n(rng)};
  return s;
}

using testing_support::fresh_list;

/// The summed number densities of \p s (positions only).
std::vector<double> summed(const Simulation& sim, ParticleStore s) {
  const VerletList list = fresh_list(sim, s, 1);
  ThreadScratch scratch;
  scratch.resize(1, s.size());
  sim.fluid().compute_density(list, s, scratch);
  return s.d;
}

struct Pass {
  std::vector<Vec3> a;
  std::vector<double> rate;
};
/// The density and force passes on \p s with \p threads threads, with or without the rate.
Pass force_pass(const Simulation& sim, ParticleStore s, int threads, bool with_rate) {
  const VerletList list = fresh_list(sim, s, threads);
  ThreadScratch scratch;
  scratch.resize(threads, s.size());
  sim.fluid().compute_density(list, s, scratch);
  Pass out;
  out.rate.assign(s.size(), 1.0); // overwritten, boundary entries too
  sim.fluid().compute_forces(list, sim.surfaces(), s, scratch, nullptr,
                             with_rate ? std::span<double>(out.rate) : std::span<double>());
  out.a = s.a;
  return out;
}

TEST(DensityRate, IsTheTimeDerivativeOfTheSummedDensity) {
  // Central differences of the summed density along the particles' own motion,
  // d(x + eps v) - d(x - eps v) over 2 eps, walls moving with their velocity: O(eps^2) apart.
  for (const auto kind : {BoxParams::Kind::Walls, BoxParams::Kind::Periodic}) {
    const Simulation sim(sheared_box(kind));
    const ParticleStore s = stirred(sim);
    const double eps = 1e-4 * sim.params().fluid.dx / 0.1; // moves ~1e-4 dx
    ParticleStore ahead = s, behind = s;
    for (std::size_t i = 0; i < s.size(); ++i) {
      ahead.x[i] = sim.box().wrap(s.x[i] + s.v[i] * eps);
      behind.x[i] = sim.box().wrap(s.x[i] - s.v[i] * eps);
    }
    const std::vector<double> d_ahead = summed(sim, ahead), d_behind = summed(sim, behind);
    for (const int threads : {1, 2}) {
      const Pass pass = force_pass(sim, s, threads, true);
      double scale = 0.0;
      for (const double r : pass.rate)
        scale = std::max(scale, std::abs(r));
      ASSERT_GT(scale, 0.0);
      int fluid = 0, near_wall = 0;
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.kind[i] != Kind::Fluid) {
          EXPECT_EQ(pass.rate[i], 0.0) << "boundary entries stay zero";
          continue;
        }
        const double fd = (d_ahead[i] - d_behind[i]) / (2.0 * eps);
        ASSERT_NEAR(pass.rate[i], fd, 1e-6 * scale) << "particle " << i << ", " << threads;
        ++fluid;
        near_wall += s.x[i].z < sim.derived().r_cut;
      }
      EXPECT_GT(fluid, 300);
      if (kind == BoxParams::Kind::Walls) {
        EXPECT_GT(near_wall, 50);
      }
    }
  }
}

TEST(DensityRate, LeavesTheForcePassAsItIs) {
  for (const auto kind : {BoxParams::Kind::Periodic, BoxParams::Kind::Walls})
    for (const int threads : {1, 2}) {
      const Simulation sim(sheared_box(kind));
      const ParticleStore s = stirred(sim);
      const Pass with = force_pass(sim, s, threads, true);
      const Pass without = force_pass(sim, s, threads, false);
      for (std::size_t i = 0; i < s.size(); ++i) {
        ASSERT_EQ(with.a[i].x, without.a[i].x) << "particle " << i;
        ASSERT_EQ(with.a[i].y, without.a[i].y) << "particle " << i;
        ASSERT_EQ(with.a[i].z, without.a[i].z) << "particle " << i;
      }
      EXPECT_EQ(without.rate.front(), 1.0) << "no rate asked for, none written";
    }
}

TEST(DensityRate, ExcludesTheConcentrationGradient) {
  const Simulation sim(sheared_box(BoxParams::Kind::Periodic));
  ParticleStore s = sim.particles();
  const VerletList list = fresh_list(sim, s, 1);
  ThreadScratch scratch, gradient_scratch;
  scratch.resize(1, s.size());
  gradient_scratch.resize(1, s.size());
  std::vector<Vec3> g(s.size());
  std::vector<double> rate(s.size());
  const SphFluid::ConcentrationOutput out{g, &gradient_scratch};
  EXPECT_THROW(sim.fluid().compute_forces(list, sim.surfaces(), s, scratch, &out, rate),
               SetupError);
  std::vector<double> short_rate(s.size() - 1);
  EXPECT_THROW(sim.fluid().compute_forces(list, sim.surfaces(), s, scratch, nullptr, short_rate),
               SetupError);
}

TEST(BoundaryDensity, SumsTheBoundaryParticlesAndKeepsTheFluids) {
  const Simulation sim(sheared_box(BoxParams::Kind::Walls));
  for (const int threads : {1, 2}) {
    ParticleStore full = sim.particles(), part = sim.particles();
    const VerletList list = fresh_list(sim, full, threads);
    ThreadScratch scratch;
    scratch.resize(threads, full.size());
    sim.fluid().compute_density(list, full, scratch);
    for (std::size_t i = 0; i < part.size(); ++i)
      part.d[i] = part.kind[i] == Kind::Fluid ? 7.0 + 1e-3 * static_cast<double>(i % 5) : -1.0;
    sim.fluid().compute_boundary_density(list, part, scratch);
    int boundary = 0;
    for (std::size_t i = 0; i < part.size(); ++i) {
      if (part.kind[i] == Kind::Fluid) {
        ASSERT_EQ(part.d[i], 7.0 + 1e-3 * static_cast<double>(i % 5)) << "fluid " << i;
        const double inv_d2 = 1.0 / (part.d[i] * part.d[i]);
        EXPECT_EQ(part.factors[i].inv_d2, inv_d2);
        EXPECT_EQ(part.factors[i].p_over_d2,
                  sim.fluid().eos().pressure(sim.derived().mass * part.d[i]) * inv_d2);
      } else {
        ASSERT_NEAR(part.d[i], full.d[i], 1e-13 * full.d[i]) << "boundary " << i;
        EXPECT_EQ(part.factors[i].inv_d2, 1.0 / (part.d[i] * part.d[i]));
        ++boundary;
      }
    }
    EXPECT_GT(boundary, 100);
  }
}

TEST(BoundaryDensity, WithoutBoundaryParticlesSetsThePressuresOfTheFluidsDensities) {
  // The shortcut for a fluid alone (VerletList::has_boundary): no row is visited, and every
  // particle's factors still come from its own (integrated) density.
  const Simulation sim(sheared_box(BoxParams::Kind::Periodic));
  for (const int threads : {1, 2}) {
    ParticleStore s = sim.particles();
    const VerletList list = fresh_list(sim, s, threads);
    ASSERT_FALSE(list.has_boundary());
    ThreadScratch scratch;
    scratch.resize(threads, s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.d[i] = 7.0 + 1e-3 * static_cast<double>(i % 5);
      s.factors[i] = {-1.0, -1.0};
    }
    sim.fluid().compute_boundary_density(list, s, scratch);
    for (std::size_t i = 0; i < s.size(); ++i) {
      ASSERT_EQ(s.d[i], 7.0 + 1e-3 * static_cast<double>(i % 5)) << i;
      const double inv_d2 = 1.0 / (s.d[i] * s.d[i]);
      ASSERT_EQ(s.factors[i].inv_d2, inv_d2) << i;
      ASSERT_EQ(s.factors[i].p_over_d2,
                sim.fluid().eos().pressure(sim.derived().mass * s.d[i]) * inv_d2)
          << i;
    }
  }
}

/// How far the integrated densities of the disordered fluid between sliding walls part from
/// the summed ones over a time of 400 default steps taken at dt_safety \p f: the integrated
/// d(n + 1/2), half a step ahead of the positions, against the mean of the summed d(n) and
/// d(n + 1), relative; and how much the summed densities changed meanwhile.
struct Drift {
  double apart = 0.0, changed = 0.0;
};
Drift continuity_drift(double f) {
  SimulationParams p = sheared_box(BoxParams::Kind::Walls);
  p.fluid.density = FluidParams::Density::Continuity;
  p.neighbour.reorder_every = 0; // the slots stay, so that the densities can be compared
  p.time.dt_safety = f;
  Simulation sim(p);
  const std::vector<double> start = summed(sim, sim.particles());
  sim.advance(std::lround(400.0 / f));
  const std::vector<double> integrated = sim.particles().d;
  const std::vector<double> at_n = summed(sim, sim.particles());
  sim.advance(1);
  const std::vector<double> at_n1 = summed(sim, sim.particles());
  const ParticleStore& s = sim.particles();
  Drift out;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == Kind::Fluid) {
      const double mid = 0.5 * (at_n[i] + at_n1[i]);
      out.apart = std::max(out.apart, std::abs(integrated[i] - mid) / mid);
      out.changed = std::max(out.changed, std::abs(at_n[i] - start[i]) / at_n[i]);
    }
  return out;
}

TEST(ContinuityDensity, TracksTheSummedDensityToFirstOrderInTheTimeStep) {
  // The rate at x(n+1) is taken with v(n+1/2), as the viscous force is (docs/MODEL.md, "Time
  // integration"), so the leapfrog of d is first order: its drift from the summed density
  // halves with dt (measured 7.8e-4 and 3.7e-4, the summed densities changing by 15%).
  const Drift full = continuity_drift(1.0), half = continuity_drift(0.5);
  std::printf("[measured] continuity_density_apart = %g at dt, %g at dt/2; summed changed %g\n",
              full.apart, half.apart, full.changed);
  EXPECT_GT(full.changed, 0.1);
  EXPECT_LT(full.apart, 0.01 * full.changed);
  EXPECT_GT(half.apart, 0.0);
  EXPECT_NEAR(full.apart / half.apart, 2.0, 0.25) << "first order in dt";
}

TEST(ContinuityDensity, AStateContinuesOnlyInTheDensityModeThatWroteIt) {
  SimulationParams summed = sheared_box(BoxParams::Kind::Walls), integrated = summed;
  integrated.fluid.density = FluidParams::Density::Continuity;
  Simulation a(summed), b(integrated);
  a.advance(3), b.advance(3);
  const DynamicState from_a = a.dynamic_state(), from_b = b.dynamic_state();
  EXPECT_TRUE(from_a.d.empty());
  ASSERT_EQ(from_b.d.size(), from_b.x.size());
  EXPECT_THROW(b.restore(from_a), SetupError);
  EXPECT_THROW(a.restore(from_b), SetupError);
  Simulation c(integrated);
  c.restore(from_b); // the densities come back: the next step is b's
  b.advance(1), c.advance(1);
  for (std::size_t i = 0; i < from_b.d.size(); ++i)
    ASSERT_EQ(b.particles().d[i], c.particles().d[i]) << i;
}

} // namespace
} // namespace magsph
