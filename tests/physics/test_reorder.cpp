// Reordering the particles along the Morton curve changes the order of the pair sums only: a
// sheared walled cell with a free bead, run with a reordering every 3 steps and without any,
// agrees particle by particle (by id) to round-off, and the bead's motion with it.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "magsph/run/simulation.hpp"

namespace magsph {
namespace {

SimulationParams sheared_cell_with_bead(std::int64_t reorder_every) {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Walls;
  p.fluid.dx = 0.3;
  p.box.lx = p.box.ly = p.box.lz = 3.6;
  p.fluid.eta0 = 1.0;
  p.flow.shear_rate = 0.5;
  p.flow.initial = FlowParams::Initial::Shear;
  BeadSpec b;
  b.center = {1.7, 1.9, 1.8};
  b.radius = 0.8;
  b.motion = Motion::Free;
  p.beads.beads = {b};
  p.neighbour.reorder_every = reorder_every;
  p.threads = 2;
  return p;
}

/// Velocities indexed by particle id.
std::vector<Vec3> by_id(const ParticleStore& s) {
  std::vector<Vec3> out(s.size());
  for (std::size_t k = 0; k < s.size(); ++k)
    out[static_cast<std::size_t>(s.id[k])] = s.v[k];
  return out;
}

TEST(Reorder, ChangesTheResultsByRoundOffOnly) {
  Simulation plain(sheared_cell_with_bead(0)), sorted(sheared_cell_with_bead(3));
  plain.advance(40);
  sorted.advance(40);
  // The order did change: ids are no longer in slot order.
  const auto& ids = sorted.particles().id;
  std::int64_t moved = 0;
  for (std::size_t k = 0; k < ids.size(); ++k)
    moved += ids[k] != static_cast<std::int64_t>(k);
  EXPECT_GT(moved, static_cast<std::int64_t>(ids.size() / 2));
  const auto a = by_id(plain.particles()), b = by_id(sorted.particles());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, norm(a[i] - b[i]));
  const double u_wall = 0.5 * 3.6 * 0.5; // wall speed, the velocity scale
  EXPECT_LT(worst, 1e-9 * u_wall);
  const RigidBody &pa = plain.bodies().bodies().back(), &pb = sorted.bodies().bodies().back();
  EXPECT_LT(norm(pa.position - pb.position), 1e-12);
  EXPECT_LT(norm(pa.angular_velocity - pb.angular_velocity), 1e-9 * 0.5);
  EXPECT_GT(norm(pa.angular_velocity), 1e-3); // the sheared bead does turn
}

} // namespace
} // namespace magsph
