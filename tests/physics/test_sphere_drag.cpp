// Drag on a fixed sphere in a simple cubic array (a periodic cube), the flow driven by a body
// force g on the fluid. K = F / (6 pi eta0 a U) with F = rho0 g L^3, the force per cell of the
// mean pressure gradient that the body force stands for, and U the superficial velocity;
// compared with Sangani & Acrivos' series (which reproduces Zick & Homsy's table). Issue
// tolerance 10% at a/dx = 3.33; measured 3.5% and 5.5% low there, 0.4% at a/dx = 5
// (docs/VALIDATION.md, convergence table). Particle shifting moves it by 0.5%.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "magsph/diagnostics/fluid_measures.hpp"
#include "magsph/run/simulation.hpp"
#include "measured.hpp"

namespace magsph {
namespace {

using testing_support::measured;

/// Sangani & Acrivos (1982), simple cubic array, their eq. for K(phi) to O(phi^(10/3)).
double sangani_acrivos(double phi) {
  const double c = std::cbrt(phi);
  return 1.0 / (1.0 - 1.7601 * c + phi - 1.5593 * phi * phi + 3.9799 * std::pow(phi, 8.0 / 3.0) -
                3.0734 * std::pow(phi, 10.0 / 3.0));
}

struct Drag {
  double k, phi, balance;
};

Drag drag(int cells, double shifting = 0.0,
          FluidParams::Density density = FluidParams::Density::Summation) {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Periodic;
  p.fluid.dx = 0.3;
  p.box.lx = p.box.ly = p.box.lz = cells * p.fluid.dx;
  p.fluid.eta0 = 1.0;
  p.flow.body_force = {0.01, 0.0, 0.0};
  p.fluid.shifting = shifting;
  p.fluid.density = density;
  const double l = p.box.lx;
  BeadSpec b;
  b.center = {l / 2, l / 2, l / 2};
  b.radius = 1.0;
  b.motion = Motion::Fixed;
  p.beads.beads = {b};
  Simulation sim(p);
  sim.advance(static_cast<std::int64_t>(std::ceil(1.2 * l * l / sim.dt()))); // 1.2 L^2/nu
  double fluid_mass = 0.0;
  for (const Kind k : sim.particles().kind)
    fluid_mass += k == Kind::Fluid ? sim.derived().mass : 0.0;
  const double u = superficial_velocity(sim).x;
  return {0.01 * l * l * l / (6.0 * std::numbers::pi * u),
          4.0 * std::numbers::pi / 3.0 / (l * l * l), sim.body_force(0).x / (0.01 * fluid_mass)};
}

TEST(SphereDrag, FixedSphereInACubicArrayMatchesZickHomsy) {
  for (const int cells : {11, 14}) { // phi = 0.117, 0.057
    const Drag d = drag(cells);
    const double ratio = d.k / sangani_acrivos(d.phi);
    measured("sphere_array_K_over_ZH_phi" + std::to_string(d.phi).substr(0, 5), ratio);
    EXPECT_NEAR(d.balance, 1.0, 0.01) << "not steady"; // F_bead = rho0 g V_fluid
    EXPECT_NEAR(ratio, 1.0, 0.10);
  }
}

TEST(SphereDrag, ParticleShiftingMovesTheDragByLessThanTheResolutionError) {
  // Shifting (A = 0.1) rearranges the fluid at fixed momentum and pushes it off the bead's
  // over-dense surface spots: the drag rises by 0.49% (K/K_SA 0.968 -> 0.973; 1.1% at A = 0.3),
  // towards the reference. Required: within 1% of the unshifted drag, a third of the 3.2% that
  // this resolution costs, and the 10% of K_SA.
  const Drag plain = drag(11), shifted = drag(11, 0.1);
  measured("sphere_array_K_shifted_over_plain", shifted.k / plain.k);
  EXPECT_NEAR(shifted.balance, 1.0, 0.01) << "not steady";
  EXPECT_NEAR(shifted.k / plain.k, 1.0, 0.01);
  EXPECT_NEAR(shifted.k / sangani_acrivos(shifted.phi), 1.0, 0.10);
}

TEST(SphereDrag, DensityByContinuityGivesTheSummedDensitysDrag) {
  // The integrated density parts from the summed one only by the time integration, at first
  // order in dt and in proportion to how much the density changes (docs/MODEL.md, "Density by
  // continuity"); in this flow past a fixed bead, steady after its start, with the bead's
  // boundary particles in the continuity sums, the drag moves by 6.5e-7 of itself (K 3.93172
  // either way). Required: within 1e-4, far below the 3.2% resolution error and the 1% the
  // shifted drag is held to, with a margin of 150 over the measured difference.
  const Drag summed = drag(11), integrated = drag(11, 0.0, FluidParams::Density::Continuity);
  measured("sphere_array_K_continuity_over_summed_minus_1", integrated.k / summed.k - 1.0);
  EXPECT_NEAR(integrated.balance, 1.0, 0.01) << "not steady";
  EXPECT_NEAR(integrated.k / summed.k, 1.0, 1e-4);
  EXPECT_NE(integrated.k, summed.k) << "the two densities are different computations";
}

} // namespace
} // namespace magsph
