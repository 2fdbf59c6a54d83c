// A uniform pressure exerts no net force on a rigid body (docs/MODEL.md, "Background pressure
// between bodies"). The EOS (2) with rho_ref = 0.99 rho0 leaves the fluid at rest with the
// background pressure p(rho0) = p0 [(1/0.99)^7 - 1]. Where two bodies come within the SPH
// cut-off, the boundary particles of one stand where fluid would push the other; unless they
// push with p(rho0) themselves, a uniform pressure presses beads together and onto walls.
//
// On the initial lattice every particle within reach of the beads has the lattice's number
// density (walls are 2 r_cut thick, the periodic box holds whole lattice cells) and so the
// rest pressure p(rho_rest), and the sum of grad W over all neighbours of a particle is zero
// by the lattice's symmetry. The body-body push at p(rho_rest) then cancels the fluid's push
// on each bead exactly: no force at all, to round-off. (At p(rho0) instead it would leave
// 1e-4 p_bg a^2: rho_rest = 0.99998 rho0 and dp/drho = c_s^2.)
#include <gtest/gtest.h>

#include <cmath>

#include "magsph/run/simulation.hpp"
#include "magsph/sph/equation_of_state.hpp"
#include "measured.hpp"

namespace magsph {
namespace {

using testing_support::measured;

struct Forces {
  Vec3 bead0, bead1; ///< SPH force on each bead at t = 0 [M L T^-2]
  double p_background;
};

/// Two fixed beads 0.2a apart along x in a fluid at rest, both 0.2a above the lower wall
/// (centres at z = 1.2a); a = 1, dx = 0.5, c_s = 4. Repulsion at 0.2a is e^-200 of F_rep
/// and lubrication acts only in the step, so the gathered force is the fluid's.
Forces forces_at_rest(bool body_background_pressure) {
  SimulationParams p;
  p.box.lx = 10.0;
  p.box.ly = 5.0;
  p.box.lz = 6.0;
  p.fluid.dx = 0.5;
  p.fluid.eta0 = 1.0;
  p.fluid.sound_speed = 4.0;
  p.fluid.body_background_pressure = body_background_pressure;
  p.threads = 1;
  p.repulsion.enabled = false;
  BeadSpec bead;
  bead.motion = Motion::Fixed;
  bead.center = {4.0, 2.5, 1.2};
  p.beads.beads.push_back(bead);
  bead.center = {6.2, 2.5, 1.2};
  p.beads.beads.push_back(bead);
  const Simulation sim(p);
  const int first_bead = static_cast<int>(sim.bodies().bodies().size()) - 2;
  return {sim.body_force(first_bead), sim.body_force(first_bead + 1),
          EquationOfState(p.fluid.rho0, *p.fluid.sound_speed, p.fluid.gamma, p.fluid.rho_ref_factor)
              .pressure(p.fluid.rho0)};
}

TEST(BackgroundPressure, AUniformPressurePressesNoBeadTowardAnotherOrAWall) {
  const Forces with = forces_at_rest(true);
  const Forces without = forces_at_rest(false);
  const double unit = with.p_background; // p_bg a^2 with a = 1
  measured("background_pressure_p_bg", with.p_background);
  measured("glue_bead_bead_x_over_pbg_a2", without.bead0.x / unit);
  measured("glue_bead_wall_z_over_pbg_a2", without.bead0.z / unit);
  measured("force_with_correction_over_pbg_a2", (norm(with.bead0) + norm(with.bead1)) / unit);
  // Without the body-body push the beads are pressed together (the part of each surface that
  // sees the other bead's particles instead of fluid) and onto the wall (-z).
  EXPECT_GT(without.bead0.x, 0.05 * unit);
  EXPECT_LT(without.bead1.x, -0.05 * unit);
  EXPECT_LT(without.bead0.z, -0.05 * unit);
  EXPECT_LT(without.bead1.z, -0.05 * unit);
  // With it, a lattice identity: zero to round-off (sums of ~1e3 terms of size p_bg dx^2).
  EXPECT_LT(norm(with.bead0), 1e-11 * unit);
  EXPECT_LT(norm(with.bead1), 1e-11 * unit);
}

} // namespace
} // namespace magsph
