// Particle shifting (docs/MODEL.md, "Particle shifting"): the concentration gradient is the
// derivative of C(x) = sum_j W(|x - x_j|)/d_j, vanishes on the complete lattice, walls included,
// and sends a displaced particle straight back to its site; a run with shifting keeps a
// sheared disordered fluid more uniform than one without.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "magsph/neighbour/thread_scratch.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "magsph/run/simulation.hpp"
#include "magsph/setup/derived.hpp"
#include "magsph/setup/lattice_builder.hpp"
#include "support/sheared_box.hpp"

namespace magsph {
namespace {

SimulationParams box_of(BoxParams::Kind kind, double jitter) {
  SimulationParams p;
  p.box.kind = kind;
  p.box.lx = p.box.ly = 2.0;
  p.box.lz = 2.5;
  p.fluid.dx = 0.25;
  p.flow.jitter = jitter;
  p.threads = 1;
  return p;
}

/// The force pass on a copy of \p sim's particles from a fresh list, with \p threads
/// threads: the accelerations, and grad C of every particle when \p with_gradient.
struct ForcePass {
  std::vector<Vec3> a, gradient;
};
ForcePass force_pass(const Simulation& sim, int threads, bool with_gradient) {
  ParticleStore s = sim.particles();
  const VerletList list = testing_support::fresh_list(sim, s, threads);
  ThreadScratch scratch, gradient_scratch;
  scratch.resize(threads, s.size());
  gradient_scratch.resize(threads, s.size());
  ForcePass out;
  out.gradient.assign(s.size(), Vec3{1.0, 1.0, 1.0}); // overwritten, boundary entries too
  const SphFluid::ConcentrationOutput g{out.gradient, &gradient_scratch};
  sim.fluid().compute_forces(list, sim.surfaces(), s, scratch, with_gradient ? &g : nullptr);
  out.a = s.a;
  return out;
}

/// grad C of every particle of \p sim from a fresh list, with \p threads threads.
std::vector<Vec3> gradient(const Simulation& sim, int threads) {
  return force_pass(sim, threads, true).gradient;
}

/// C_i(y) = sum_{j != i} W(|y - x_j|) / d_j over every particle, brute force.
double concentration(const Simulation& sim, std::size_t i, const Vec3& y) {
  const ParticleStore& s = sim.particles();
  const QuinticKernel& w = sim.fluid().kernel();
  double c = 0.0;
  for (std::size_t j = 0; j < s.size(); ++j)
    if (j != i)
      c += w.value(std::sqrt(norm2(sim.box().separation(y, s.x[j])))) / s.d[j];
  return c;
}

double largest(const std::vector<Vec3>& g) {
  double m = 0.0;
  for (const Vec3& v : g)
    m = std::max(m, std::sqrt(norm2(v)));
  return m;
}

TEST(ConcentrationGradient, IsTheDerivativeOfTheConcentration) {
  // A disordered fluid between walls: the pass against central differences of the brute-force
  // C_i at fluid particles across the gap (next to the walls too), on 1 and 2 threads.
  const Simulation sim(box_of(BoxParams::Kind::Walls, 0.2));
  const ParticleStore& s = sim.particles();
  for (const int threads : {1, 2}) {
    const std::vector<Vec3> g = gradient(sim, threads);
    const double scale = largest(g);
    ASSERT_GT(scale, 0.0);
    const double eps = 1e-5 * sim.params().fluid.dx;
    int checked = 0;
    for (std::size_t i = 0; i < s.size(); i += 17) {
      if (s.kind[i] != Kind::Fluid) {
        EXPECT_EQ(norm2(g[i]), 0.0) << "boundary entries stay zero";
        continue;
      }
      const Vec3 fd{(concentration(sim, i, s.x[i] + Vec3{eps, 0, 0}) -
                     concentration(sim, i, s.x[i] - Vec3{eps, 0, 0})) /
                        (2 * eps),
                    (concentration(sim, i, s.x[i] + Vec3{0, eps, 0}) -
                     concentration(sim, i, s.x[i] - Vec3{0, eps, 0})) /
                        (2 * eps),
                    (concentration(sim, i, s.x[i] + Vec3{0, 0, eps}) -
                     concentration(sim, i, s.x[i] - Vec3{0, 0, eps})) /
                        (2 * eps)};
      EXPECT_LT(std::sqrt(norm2(g[i] - fd)), 1e-6 * scale) << "particle " << i;
      ++checked;
    }
    EXPECT_GT(checked, 20);
  }
}

TEST(ConcentrationGradient, LeavesTheForcePassAsItIs) {
  // The gradient comes out of the force pass; asking for it changes no acceleration by a bit,
  // between walls (fluid-boundary pairs) and in a periodic box, on 1 and 2 threads.
  for (const auto kind : {BoxParams::Kind::Periodic, BoxParams::Kind::Walls})
    for (const int threads : {1, 2}) {
      const Simulation sim(box_of(kind, 0.2));
      const ForcePass with = force_pass(sim, threads, true);
      const ForcePass without = force_pass(sim, threads, false);
      ASSERT_EQ(with.a.size(), without.a.size());
      for (std::size_t i = 0; i < with.a.size(); ++i) {
        ASSERT_EQ(with.a[i].x, without.a[i].x) << "particle " << i;
        ASSERT_EQ(with.a[i].y, without.a[i].y) << "particle " << i;
        ASSERT_EQ(with.a[i].z, without.a[i].z) << "particle " << i;
      }
    }
}

TEST(ConcentrationGradient, VanishesOnTheCompleteLattice) {
  // Periodic, and between walls whose layers continue the lattice: no shift at the start.
  for (const auto kind : {BoxParams::Kind::Periodic, BoxParams::Kind::Walls}) {
    const Simulation lattice(box_of(kind, 0.0));
    const Simulation disordered(box_of(kind, 0.2));
    const double scale = largest(gradient(disordered, 1));
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(largest(gradient(lattice, 1)), 1e-12 * scale);
  }
}

TEST(ConcentrationGradient, SendsADisplacedParticleStraightBack) {
  // One particle off its site by a small offset: by the lattice's cubic symmetry the shift
  // -grad C is antiparallel to the offset up to O(offset^2).
  const SimulationParams p = box_of(BoxParams::Kind::Periodic, 0.0);
  InitialState st = build_lattice(p, derive(p));
  const std::size_t i = st.particles.size() / 2;
  const Vec3 offset = Vec3{0.02, 0.01, -0.015} * p.fluid.dx;
  st.particles.x[i] += offset;
  const Simulation sim(p, std::move(st));
  const Vec3 shift = gradient(sim, 1)[i] * -1.0;
  const double cosine = dot(shift, offset) / std::sqrt(norm2(shift) * norm2(offset));
  EXPECT_LT(cosine, -0.9999);
}

/// Relative spread of the fluid's number density after \p steps of a run of \p p.
double density_spread(const SimulationParams& p, int steps) {
  Simulation sim(p);
  sim.advance(steps);
  const ParticleStore& s = sim.particles();
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == Kind::Fluid)
      sum += s.d[i], sum2 += s.d[i] * s.d[i], ++n;
  const double mean = sum / n;
  return std::sqrt(std::max(sum2 / n - mean * mean, 0.0)) / mean;
}

TEST(ParticleShifting, KeepsADisorderedShearedFluidMoreUniform) {
  // Couette flow from a disordered start: after 400 steps with shifting (A = 0.1) the density
  // spread is 5.7 times smaller than without (0.00099 against 0.0057; required: 3 times).
  SimulationParams p = box_of(BoxParams::Kind::Walls, 0.2);
  p.flow.shear_rate = 0.1;
  p.flow.initial = FlowParams::Initial::Shear;
  const double without = density_spread(p, 400);
  p.fluid.shifting = 0.1;
  const double with = density_spread(p, 400);
  EXPECT_LT(with, without / 3.0) << "without " << without << ", with " << with;
}

} // namespace
} // namespace magsph
