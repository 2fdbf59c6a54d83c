// The boundary pairs in AVX-512 lanes: the boundary density pass with density_lanes gives every
// boundary particle's density bit for bit as its scalar loop; and the plane walls' pairs
// (wall_pair_lanes.hpp): the force pass with them gives every acceleration and every continuity
// rate bit for bit as the pass that runs all boundary pairs in its scalar loop, in a disordered
// sheared fluid between walls with a bead near one (rows of fluid that list a wall and the bead,
// which take the scalar loop for the bead's pairs in row order, and rows of wall particles that
// list the bead's after their fluid ones), with the literal and the rigid Morris velocity, with the
// no-slip bound's factors and without, on one thread and two. Without AVX-512 both passes are the
// scalar loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "magsph/neighbour/thread_scratch.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "magsph/run/simulation.hpp"
#include "support/sheared_box.hpp"

namespace magsph {
namespace {

/// A disordered sheared fluid between walls 2.5 apart and a bead of radius 0.6 (2.4 dx) whose
/// surface lies 0.3 (1.2 dx) above the lower wall: fluid particles list both, and wall
/// particles list the bead's (the background pressure's pairs, after a wall row's fluid ones).
SimulationParams walls_and_a_bead(bool rigid) {
  SimulationParams p = testing_support::walls_and_a_bead(0.9);
  p.fluid.no_slip_rigid = rigid;
  return p;
}

struct Pass {
  std::vector<Vec3> a;
  std::vector<double> rate;
};

Pass force_pass(const Simulation& sim, ParticleStore s, bool lanes, int threads, bool with_rate,
                std::span<const double> factors) {
  SphFluid fluid = sim.fluid();
  fluid.set_wall_lanes(lanes);
  const VerletList list = testing_support::fresh_list(sim, s, threads);
  ThreadScratch scratch;
  scratch.resize(threads, s.size());
  fluid.compute_density(list, s, scratch);
  Pass out;
  if (with_rate)
    out.rate.resize(s.size());
  fluid.compute_forces(list, sim.surfaces(), s, scratch, nullptr, out.rate, factors);
  out.a = s.a;
  return out;
}

TEST(WallPairLanes, GiveTheBoundaryDensityOfTheScalarLoopToTheBit) {
  const Simulation sim(walls_and_a_bead(true));
  for (const int threads : {1, 2}) {
    std::vector<double> d[2];
    for (const bool lanes : {false, true}) {
      SphFluid fluid = sim.fluid();
      fluid.set_wall_lanes(lanes);
      ParticleStore s = sim.particles();
      const VerletList list = testing_support::fresh_list(sim, s, threads);
      ThreadScratch scratch;
      scratch.resize(threads, s.size());
      fluid.compute_boundary_density(list, s, scratch);
      d[lanes] = s.d;
    }
    std::size_t walls = 0, beads = 0;
    for (std::size_t i = 0; i < d[0].size(); ++i) {
      ASSERT_EQ(d[1][i], d[0][i]) << threads << " threads, particle " << i;
      if (sim.particles().kind[i] == Kind::Boundary) {
        const auto b = static_cast<std::size_t>(sim.particles().surface[i]);
        (sim.surfaces()[b].shape == BodyGeometry::Shape::Plane ? walls : beads) += 1;
      }
    }
    EXPECT_GT(walls, 500U);
    EXPECT_GT(beads, 50U);
  }
}

TEST(WallPairLanes, GiveTheScalarPairsForcesAndRatesToTheBit) {
  for (const bool rigid : {true, false}) {
    const Simulation sim(walls_and_a_bead(rigid));
    ParticleStore s = sim.particles();
    // Shuffled, so that half of the fluid-boundary pairs are listed in fluid rows and half in
    // boundary rows (the lower index lists a pair).
    std::vector<std::uint32_t> order(s.size());
    for (std::size_t i = 0; i < order.size(); ++i)
      order[i] = static_cast<std::uint32_t>(i);
    std::shuffle(order.begin(), order.end(), std::mt19937_64(3));
    s.permute(order);
    // Velocities off the shear, and the bead's particles moving as a body would not, so that
    // every term of the Morris velocity counts.
    std::mt19937_64 rng(5);
    std::normal_distribution<double> noise(0.0, 0.05);
    for (Vec3& v : s.v)
      v += Vec3{noise(rng), noise(rng), noise(rng)};
    // Factors below 1 on every third fluid particle, as the bound would set them.
    std::vector<double> factors(s.size(), 1.0);
    for (std::size_t i = 0; i < s.size(); i += 3)
      if (s.kind[i] == Kind::Fluid)
        factors[i] = 0.6;
    // The pairs the lanes take and the rows that mix a wall with the bead.
    const VerletList list = testing_support::fresh_list(sim, s, 1);
    std::vector<std::uint32_t> row(list.max_row());
    std::size_t wall_pairs = 0, mixed_rows = 0, boundary_rows = 0, wall_bead_rows = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::size_t m = list.decode_row(i, row.data());
      bool wall = false, bead = false, other_body = false;
      for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t j = row[k];
        other_body |= s.kind[i] == Kind::Boundary && s.kind[j] == Kind::Boundary &&
                      s.surface[i] != s.surface[j] && norm(s.x[i] - s.x[j]) < sim.derived().r_cut;
        if ((s.kind[i] == Kind::Fluid) == (s.kind[j] == Kind::Fluid))
          continue;
        const std::size_t b = static_cast<std::size_t>(s.surface[s.kind[i] == Kind::Fluid ? j : i]);
        const bool plane = sim.surfaces()[b].shape == BodyGeometry::Shape::Plane;
        wall_pairs += plane, wall |= plane, bead |= !plane;
      }
      mixed_rows += s.kind[i] == Kind::Fluid && wall && bead;
      boundary_rows += s.kind[i] == Kind::Boundary && wall;
      wall_bead_rows += s.kind[i] == Kind::Boundary && wall && other_body;
    }
    ASSERT_GT(boundary_rows, 100U);
    ASSERT_GT(wall_bead_rows, 5U);
    ASSERT_GT(wall_pairs, 5000U);
    ASSERT_GT(mixed_rows, 20U);
    for (const int threads : {1, 2})
      for (const bool with_rate : {false, true})
        for (const bool bounded : {false, true}) {
          SCOPED_TRACE(testing::Message()
                       << "rigid " << rigid << ", " << threads << " threads, rate " << with_rate
                       << ", bound " << bounded);
          const std::span<const double> f =
              bounded ? std::span<const double>(factors) : std::span<const double>();
          const Pass lanes = force_pass(sim, s, true, threads, with_rate, f);
          const Pass scalar = force_pass(sim, s, false, threads, with_rate, f);
          for (std::size_t i = 0; i < s.size(); ++i) {
            for (int k = 0; k < 3; ++k)
              ASSERT_EQ(lanes.a[i][k], scalar.a[i][k]) << "particle " << i;
            if (with_rate) {
              ASSERT_EQ(lanes.rate[i], scalar.rate[i]) << "particle " << i;
            }
          }
        }
  }
}

} // namespace
} // namespace magsph
