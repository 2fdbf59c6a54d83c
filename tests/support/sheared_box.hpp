#pragma once
// Test support: a small disordered fluid, periodic or between walls sliding at -+U with the
// fluid started in their shear (and between walls with a bead), for pass-level tests that need
// every kind of pair, and the neighbour list those tests run the passes on.
#include "magsph/core/params.hpp"
#include "magsph/core/particle_store.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "magsph/run/simulation.hpp"

namespace magsph::testing_support {

/// dx = 0.25, positions jittered by up to 0.2 dx, one thread; between walls gamma_dot = 0.4.
inline SimulationParams disordered_box(BoxParams::Kind kind, double lx, double ly, double lz) {
  SimulationParams p;
  p.box.kind = kind;
  p.box.lx = lx;
  p.box.ly = ly;
  p.box.lz = lz;
  p.fluid.dx = 0.25;
  p.flow.jitter = 0.2;
  if (kind == BoxParams::Kind::Walls) {
    p.flow.shear_rate = 0.4;
    p.flow.initial = FlowParams::Initial::Shear;
  }
  p.threads = 1;
  return p;
}

/// disordered_box between walls, 2 x 2 x 2.5, with a bead of radius 0.6 (2.4 dx) centred at
/// (1, 1, \p centre_z).
inline SimulationParams walls_and_a_bead(double centre_z) {
  SimulationParams p = disordered_box(BoxParams::Kind::Walls, 2.0, 2.0, 2.5);
  BeadSpec b;
  b.center = {1.0, 1.0, centre_z};
  b.radius = 0.6;
  p.beads.beads.push_back(b);
  return p;
}

/// A list of \p sim's cut-off and a skin of 0.1 dx, built from the positions of \p s with
/// \p threads threads.
inline VerletList fresh_list(const Simulation& sim, const ParticleStore& s, int threads) {
  VerletList list(sim.box(), sim.derived().r_cut, 0.1 * sim.params().fluid.dx);
  list.build(s.x, threads, s.kind);
  return list;
}

} // namespace magsph::testing_support
