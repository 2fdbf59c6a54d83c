// The wall viscosity of the paper's experiment (§IV B, Fig. 2) at CI size: a 3-bead chain in a
// field rotating in the shear plane, in the quick preset's Couette cell (examples/paper/
// chain3_quick.toml: 10 x 5 x 10, a/dx = 2, eta0 = 0.5, the field at 0.4 of the free-draining
// omega_c) at gamma_dot / omega_H = 0.16. docs/REPRODUCTION.md has the full sweeps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "chain_setup.hpp"
#include "magsph/diagnostics/fluid_measures.hpp"
#include "magsph/magnetics/magnetic_groups.hpp"
#include "magsph/run/simulation.hpp"
#include "measured.hpp"

namespace magsph {
namespace {

using testing_support::chain_in_quick_cell;
using testing_support::measured;

constexpr double kRatio = 0.16;    // gamma_dot / omega_H
constexpr double kFraction = 0.4;  // omega_H / omega_c (free-draining), the paper's
constexpr double kReynolds = 0.16; // of the chain, l = 6a (the preset's: 0.044)

/// The quick preset's cell and chain with the field rotating with (sense +1) or against (-1)
/// the shear's vorticity.
SimulationParams sheared_chain(int sense) {
  constexpr double kEta0 = 0.5, kRho0 = 1.0;
  const MagneticScales s = scales_from_groups(kRatio, kFraction, kReynolds, 3, kRho0, kEta0, 1.0);
  SimulationParams p = chain_in_quick_cell(kEta0, s.shear_rate, 2.004);
  p.magnetics.field = MagneticParams::Field::Rotating;
  p.magnetics.f0 = s.f0;
  p.magnetics.omega = s.omega_h;
  p.magnetics.plane = "xz";
  p.magnetics.sense = sense;
  return p;
}

/// eta / eta0 from the wall force, averaged over t in [T/4, 3T/4] of the field's period T:
/// one whole turn of the chain (it looks the same after half a field period) after a quarter
/// period in which the flow around it sets in.
double mean_wall_viscosity(const SimulationParams& p) {
  Simulation sim(p);
  const double period = 2.0 * std::numbers::pi / p.magnetics.omega;
  sim.advance(static_cast<std::int64_t>(std::llround(0.25 * period / sim.dt())));
  const auto window = static_cast<std::int64_t>(std::llround(0.5 * period / sim.dt()));
  constexpr std::int64_t kEvery = 8;
  double sum = 0.0;
  std::int64_t samples = 0;
  for (std::int64_t k = 0; k < window; k += kEvery, ++samples) {
    sim.advance(kEvery);
    sum += wall_shear(sim).eta_over_eta0;
  }
  return sum / static_cast<double>(samples);
}

TEST(ChainRheology, AFieldTurningTheChainWithTheShearThinsTheSuspensionAndAgainstItThickens) {
  // A chain held in step with a field that turns six times faster than the vorticity (gamma_dot
  // / 2) drags the fluid by the walls along with the shear, and the walls need less force than
  // for the solvent alone: eta < eta0 (the paper's 0.888 at phi = 0.19%, far lower at this
  // cell's 2.5%). Turned against the shear, the chain opposes it: eta > eta0.
  const double co = mean_wall_viscosity(sheared_chain(+1));
  const double counter = mean_wall_viscosity(sheared_chain(-1));
  measured("chain_rheology_co_eta_over_eta0", co);
  measured("chain_rheology_counter_eta_over_eta0", counter);
  EXPECT_LT(co, 0.5);
  EXPECT_GT(counter, 2.0);

  // While the chain stays rigid and turns with the field, Stokes flow is linear in the two
  // rates that drive it, and the time-averaged viscosity is the rigid-chain law
  // eta / eta0 = A - s B omega_H / gamma_dot, s = +1 co- and -1 counter-rotating
  // (docs/REPRODUCTION.md, "The law of a rigid chain"). So the mean of the two runs is A and
  // half their difference is B omega_H / gamma_dot. The law fitted to three co-rotating runs of
  // the quick sweep (ratios 0.16, 0.5 and 1, three periods each, Re = ratio / 3.6) has
  // A = 1.360 and B = 0.260, and there it predicted the counter-rotating run at 0.16 to 0.11
  // (3.6%), at 0.5 to 0.03. So each of A and B omega_H / gamma_dot must come out within 0.1 of
  // the sweep's: 0.1 in B omega_H / gamma_dot is 0.016 in B. A field that turned the chain
  // without stirring the fluid would give B = 0; a sign error in the field's sense or the
  // wall force, B < 0.
  const double a = 0.5 * (co + counter);
  const double b = 0.5 * (counter - co) * kRatio;
  measured("chain_rheology_law_A", a);
  measured("chain_rheology_law_B", b);
  EXPECT_NEAR(a, 1.360, 0.1);
  EXPECT_NEAR(b, 0.260, 0.016);
}

} // namespace
} // namespace magsph
