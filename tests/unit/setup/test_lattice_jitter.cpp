// flow.jitter: the fluid particles start off their lattice sites by at most jitter * dx per
// component, and a move never ends within dx/4 of a wall or bead surface; walls and beads
// are not moved; flow.jitter_seed chooses the state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "magsph/setup/derived.hpp"
#include "magsph/setup/lattice_builder.hpp"

namespace magsph {
namespace {

SimulationParams walls_and_a_bead(double jitter) {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Walls;
  p.box.lx = p.box.ly = 4.0;
  p.box.lz = 5.0;
  p.fluid.dx = 0.25;
  p.fluid.sound_speed = 1.0;
  p.flow.jitter = jitter;
  BeadSpec b;
  b.center = {2.0, 2.0, 2.5};
  b.radius = 1.0;
  p.beads.beads = {b};
  return p;
}

TEST(LatticeJitter, MovesFluidParticlesWithinTheBoundAndLeavesBodiesAlone) {
  const SimulationParams on = walls_and_a_bead(0.3), off = walls_and_a_bead(0.0);
  const InitialState s = build_lattice(on, derive(on));
  const InitialState ref = build_lattice(off, derive(off));
  ASSERT_EQ(s.particles.size(), ref.particles.size());
  const double dx = on.fluid.dx;
  std::size_t fluid = 0, moved = 0;
  double largest = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    ASSERT_EQ(s.particles.kind[i], ref.particles.kind[i]);
    const Vec3 shift = s.box.separation(s.particles.x[i], ref.particles.x[i]);
    if (s.particles.kind[i] != Kind::Fluid) {
      EXPECT_EQ(norm(shift), 0.0) << "boundary particle " << i << " moved";
      continue;
    }
    ++fluid;
    if (norm(shift) == 0.0)
      continue; // kept its site: the move would have come too near a surface
    ++moved;
    largest = std::max({largest, std::abs(shift.x), std::abs(shift.y), std::abs(shift.z)});
    for (const BodyGeometry& b : s.surfaces)
      EXPECT_GE(b.outside_distance(s.box.separation(s.particles.x[i], b.origin)), 0.25 * dx)
          << "fluid particle " << i << " moved too near a surface";
  }
  EXPECT_LE(largest, 0.3 * dx);
  EXPECT_GT(largest, 0.29 * dx); // the bound is reached, not a smaller one
  // Only particles within (0.25 + 0.3) dx of a surface may keep their site.
  EXPECT_GT(static_cast<double>(moved), 0.8 * static_cast<double>(fluid));
}

TEST(LatticeJitter, ZeroJitterIsTheLattice) {
  const SimulationParams p = walls_and_a_bead(0.0);
  const InitialState s = build_lattice(p, derive(p));
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const Vec3 site = s.particles.x[i] * (1.0 / p.fluid.dx) - Vec3{0.5, 0.5, 0.5};
    EXPECT_NEAR(site.x, std::round(site.x), 1e-9);
    EXPECT_NEAR(site.z, std::round(site.z), 1e-9);
  }
}

TEST(LatticeJitter, TheSeedChoosesTheStateAndTheSameSeedRepeatsIt) {
  SimulationParams p = walls_and_a_bead(0.1);
  const InitialState one = build_lattice(p, derive(p));
  const InitialState again = build_lattice(p, derive(p));
  p.flow.jitter_seed = 2;
  const InitialState two = build_lattice(p, derive(p));
  ASSERT_EQ(one.particles.size(), two.particles.size());
  std::size_t same = 0, differ = 0, fluid = 0;
  for (std::size_t i = 0; i < one.particles.size(); ++i) {
    EXPECT_EQ(norm(one.particles.x[i] - again.particles.x[i]), 0.0) << i;
    if (one.particles.kind[i] != Kind::Fluid)
      continue;
    ++fluid;
    (norm(one.particles.x[i] - two.particles.x[i]) == 0.0 ? same : differ) += 1;
  }
  // Only the particles that keep their sites near a surface under both seeds coincide.
  EXPECT_GT(static_cast<double>(differ), 0.8 * static_cast<double>(fluid));
  EXPECT_LT(static_cast<double>(same), 0.2 * static_cast<double>(fluid));
}

} // namespace
} // namespace magsph
