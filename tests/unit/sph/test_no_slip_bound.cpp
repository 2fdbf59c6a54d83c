// The no-slip coupling's bound (no_slip_bound.hpp, docs/MODEL.md): the largest eigenvalue of a
// symmetric 3x3 matrix; the factor is exactly 1 until the step would overshoot the bodies'
// velocity and 1/(dt lambda_max) beyond; a disordered sheared fluid between walls around a
// bead has no particle to bound, and the force pass with every factor 1 is the pass without the
// bound to the bit; a fluid particle pushed into the bead is bounded, on one thread and two
// alike, and the bounded pass keeps the total momentum; a particle caught between a bead and a
// wall is bounded through the wall's pairs and the bead's together.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "magsph/neighbour/thread_scratch.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "magsph/run/simulation.hpp"
#include "magsph/sph/no_slip_bound.hpp"
#include "support/sheared_box.hpp"

namespace magsph {
namespace {

TEST(NoSlipBound, LargestEigenvalueOfASymmetricMatrix) {
  EXPECT_EQ(largest_eigenvalue({1.0, 3.0, 2.0, 0.0, 0.0, 0.0}), 3.0);
  // c e e^T with e = (1, 2, 2)/3: c, once.
  const double c = 2.5, e[3] = {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0};
  EXPECT_NEAR(largest_eigenvalue({c * e[0] * e[0], c * e[1] * e[1], c * e[2] * e[2],
                                  c * e[0] * e[1], c * e[0] * e[2], c * e[1] * e[2]}),
              c, 1e-12);
  // R diag(3, 1, 0.5) R^T, R a rotation by 0.7 rad about (1, 1, 1)/sqrt(3).
  const double th = 0.7, ct = std::cos(th), st = std::sin(th), u = 1.0 / std::sqrt(3.0);
  double r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = (i == j ? ct : 0.0) + u * u * (1.0 - ct);
  r[0][1] -= u * st, r[0][2] += u * st, r[1][0] += u * st;
  r[1][2] -= u * st, r[2][0] -= u * st, r[2][1] += u * st;
  const double w[3] = {3.0, 1.0, 0.5};
  double m[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        m[i][j] += r[i][k] * w[k] * r[j][k];
  EXPECT_NEAR(largest_eigenvalue({m[0][0], m[1][1], m[2][2], m[0][1], m[0][2], m[1][2]}), 3.0,
              1e-12);
}

TEST(NoSlipBound, TheFactorIsOneUntilTheStepOvershootsTheBodies) {
  const double dt = 0.1;
  EXPECT_EQ(no_slip_factor({9.9, 0.0, 0.0, 0.0, 0.0, 0.0}, dt), 1.0); // dt lambda = 0.99
  EXPECT_EQ(no_slip_factor({4.0, 4.0, 4.0, 0.0, 0.0, 0.0}, dt), 1.0); // trace 1.2, lambda 0.4
  EXPECT_DOUBLE_EQ(no_slip_factor({40.0, 1.0, 0.0, 0.0, 0.0, 0.0}, dt), 0.25);
}

/// The density and force passes of \p s on one thread, with the bound's factors when given.
std::vector<Vec3> accelerations(const Simulation& sim, ParticleStore s,
                                std::span<const double> factors) {
  const VerletList list = testing_support::fresh_list(sim, s, 1);
  ThreadScratch scratch;
  scratch.resize(1, s.size());
  sim.fluid().compute_density(list, s, scratch);
  sim.fluid().compute_forces(list, sim.surfaces(), s, scratch, nullptr, {}, factors);
  return s.a;
}

/// The bound's factors of \p s with \p threads threads, and how many were below 1.
std::pair<std::vector<double>, std::size_t> factors(const Simulation& sim, ParticleStore s,
                                                    int threads) {
  const VerletList list = testing_support::fresh_list(sim, s, threads);
  ThreadScratch scratch;
  scratch.resize(threads, s.size());
  sim.fluid().compute_density(list, s, scratch);
  NoSlipScratch bound;
  bound.resize(threads, s.size());
  const std::size_t n = sim.fluid().no_slip_bound(list, sim.surfaces(), s, sim.dt(), bound);
  return {std::vector<double>(bound.factors().begin(), bound.factors().end()), n};
}

/// Every pair's force is scaled on both sides: the accelerations \p a (one mass) sum to zero.
void expect_momentum_kept(const std::vector<Vec3>& a) {
  Vec3 total{}, scale{};
  for (const Vec3& ai : a)
    total += ai, scale += Vec3{std::abs(ai.x), std::abs(ai.y), std::abs(ai.z)};
  EXPECT_LT(std::abs(total.x), 1e-12 * scale.x);
  EXPECT_LT(std::abs(total.y), 1e-12 * scale.y);
  EXPECT_LT(std::abs(total.z), 1e-12 * scale.z);
}

/// A disordered sheared fluid between walls, with a bead of radius 0.6 (2.4 dx) at the centre.
SimulationParams walls_and_a_bead() {
  return testing_support::walls_and_a_bead(1.25);
}

TEST(NoSlipBound, BoundsNoParticleOfADisorderedFluidBetweenWallsAroundABead) {
  const Simulation sim(walls_and_a_bead());
  const auto [f, bounded] = factors(sim, sim.particles(), 1);
  EXPECT_EQ(bounded, 0u);
  EXPECT_TRUE(std::all_of(f.begin(), f.end(), [](double x) { return x == 1.0; }));
  const std::vector<Vec3> plain = accelerations(sim, sim.particles(), {});
  const std::vector<Vec3> with = accelerations(sim, sim.particles(), f);
  for (std::size_t i = 0; i < plain.size(); ++i)
    ASSERT_TRUE(plain[i].x == with[i].x && plain[i].y == with[i].y && plain[i].z == with[i].z)
        << "particle " << i;
}

/// The fluid particle of \p s nearest \p at, moved to \p to.
std::size_t move_nearest_fluid(ParticleStore& s, Vec3 at, Vec3 to) {
  std::size_t best = s.size();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == Kind::Fluid &&
        (best == s.size() || norm2(s.x[i] - at) < norm2(s.x[best] - at)))
      best = i;
  s.x[best] = to;
  return best;
}

TEST(NoSlipBound, BoundsAFluidParticlePushedIntoABeadAndKeepsTheMomentum) {
  const Simulation sim(walls_and_a_bead());
  ParticleStore s = sim.particles();
  const double dx = sim.params().fluid.dx;
  const Vec3 centre{1.0, 1.0, 1.25};
  // A boundary particle of the bead's outer layer (depth below dx) and the fluid particle
  // nearest it, moved to a fifth of dx from it, radially outward: inside the bead's surface.
  std::size_t wall_side = s.size();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == Kind::Boundary && norm(s.x[i] - centre) > 0.6 - dx &&
        norm(s.x[i] - centre) < 0.6)
      wall_side = i;
  ASSERT_LT(wall_side, s.size());
  const Vec3 out = s.x[wall_side] - centre;
  const std::size_t caught =
      move_nearest_fluid(s, s.x[wall_side], s.x[wall_side] + out * (0.2 * dx / norm(out)));
  ASSERT_LT(norm(s.x[caught] - centre), 0.6);
  const auto [f, bounded] = factors(sim, s, 1);
  EXPECT_GE(bounded, 1u);
  EXPECT_LT(f[caught], 1.0);
  EXPECT_GT(f[caught], 0.0);
  const auto [f2, bounded2] = factors(sim, s, 2); // the same bound on two threads
  EXPECT_EQ(bounded2, bounded);
  EXPECT_NEAR(f2[caught], f[caught], 1e-12 * f[caught]);
  // Each pair's force is scaled on both sides: the accelerations still sum to zero.
  const std::vector<Vec3> a = accelerations(sim, s, f);
  expect_momentum_kept(a);
  // And the caught particle is pulled less hard than without the bound.
  const std::vector<Vec3> plain = accelerations(sim, s, {});
  EXPECT_NE(norm(a[caught] - plain[caught]), 0.0);
}

TEST(NoSlipBound, CountsTheWallsPairsOfAParticleCaughtBetweenABeadAndAWall) {
  // A bead of radius 0.6 with its pole 0.2 (0.8 dx) above the bottom wall (z = 0), and a
  // fluid particle under the pole in the middle of the gap, z = 0.1, which the bead and the
  // wall hold about evenly: dt lambda_max = 1.06 for both together, about half for either
  // alone, so it is bounded only because the wall's pairs are counted (the test fails with
  // them left out).
  SimulationParams p = testing_support::disordered_box(BoxParams::Kind::Walls, 2.0, 2.0, 2.5);
  BeadSpec b;
  b.center = {1.0, 1.0, 0.8};
  b.radius = 0.6;
  p.beads.beads.push_back(b);
  const Simulation sim(p);
  ParticleStore s = sim.particles();
  const std::size_t beside = move_nearest_fluid(s, {1.0, 1.0, 0.125}, {1.0, 1.0, 0.1});
  const auto [f, bounded] = factors(sim, s, 1);
  EXPECT_LT(f[beside], 1.0);
  EXPECT_GT(f[beside], 0.0);
  const auto [f2, bounded2] = factors(sim, s, 2);
  EXPECT_EQ(bounded2, bounded);
  EXPECT_NEAR(f2[beside], f[beside], 1e-12 * f[beside]);
  // Momentum is kept with the walls' pairs scaled too.
  const std::vector<Vec3> a = accelerations(sim, s, f);
  expect_momentum_kept(a);
}

} // namespace
} // namespace magsph
