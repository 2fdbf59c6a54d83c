#pragma once
// Set-up shared by the physics tests of magnetic chains (test_magnetic_chains.cpp,
// test_chain_rheology.cpp).
#include <vector>

#include "magsph/core/params.hpp"
#include "magsph/core/vec3.hpp"

namespace magsph::testing_support {

/// n beads of radius 1 centred on \p centre along the unit vector \p axis, \p spacing apart,
/// all in chain 0.
inline std::vector<BeadSpec> straight_chain(int n, Vec3 centre, Vec3 axis, double spacing) {
  std::vector<BeadSpec> beads;
  for (int k = 0; k < n; ++k) {
    BeadSpec b;
    b.center = centre + axis * (spacing * (k - 0.5 * (n - 1)));
    b.chain = 0;
    beads.push_back(b);
  }
  return beads;
}

/// The sound speed 2 eta0 / (rho0 h) at which the sound bound of the time step equals the
/// viscous one: the stiffest EOS that costs nothing (docs/MODEL.md, "Sound speed"). A Mach
/// number of 0.1 is not enough at these Reynolds numbers (a sphere array's drag is 10% low at
/// c_s = 0.5, the rotational drag of a chain 2%).
/// Set explicitly (h = dx), so the tests do not depend on the default.
inline void stiff_free_sound_speed(SimulationParams& p) {
  p.fluid.sound_speed = 2.0 * p.fluid.eta0 / (p.fluid.rho0 * p.fluid.h_over_dx * p.fluid.dx);
}

/// The quick preset's Couette cell (examples/paper/chain3_quick.toml): walls at z = 0 and 10,
/// 10 x 5 periodic in x and y, a/dx = 2, rho0 = 1, the given eta0 and shear rate, the flow
/// started as the undisturbed shear, stiff_free_sound_speed, one thread; a chain of 3 beads
/// along x through the centre, \p spacing apart.
inline SimulationParams chain_in_quick_cell(double eta0, double shear_rate, double spacing) {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Walls;
  p.box.lx = 10.0;
  p.box.ly = 5.0;
  p.box.lz = 10.0;
  p.fluid.dx = 0.5;
  p.fluid.eta0 = eta0;
  p.flow.shear_rate = shear_rate;
  p.flow.initial = FlowParams::Initial::Shear;
  stiff_free_sound_speed(p);
  p.threads = 1;
  p.beads.beads = straight_chain(3, {5.0, 2.5, 5.0}, {1.0, 0.0, 0.0}, spacing);
  return p;
}

} // namespace magsph::testing_support
