// A sphere held in place and rotated at Omega in a periodic box: the torque the fluid exerts
// resists the rotation with 8 pi eta0 a^3 Omega in an unbounded fluid. The periodic images
// change it by O((a/L)^3), so the torque is measured in three box sizes and extrapolated
// linearly in (a/L)^3 to L -> infinity (issue: within 10% at a/dx = 3.33; the 10% covers the
// resolution of a sphere 3.3 particles in radius, see docs/VALIDATION.md).
// A torque-free sphere at the centre of the Couette cell should turn at gamma_dot/2 (issue:
// within 3%). With fluid.isotropic_viscosity it does (0.981 over twelve registry periods;
// 0.986 +- 0.006 over eighteen); the literal eq. (1) turns it about 5% slower, 2-3 points of
// that from the lattice's shear viscosity being 34% higher along its diagonals than along its
// axes (docs/VALIDATION.md, "Rotation of a single sphere").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "magsph/run/simulation.hpp"
#include "measured.hpp"

namespace magsph {
namespace {

using testing_support::measured;

/// Mean torque about y over the last third of the run, in units of -8 pi eta0 a^3 Omega.
double torque_ratio(double box) {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Periodic;
  p.fluid.dx = 0.3;
  p.box.lx = p.box.ly = p.box.lz = box;
  p.fluid.eta0 = 1.0;
  BeadSpec b;
  b.center = {box / 2, box / 2, box / 2};
  b.radius = 1.0;
  b.motion = Motion::Driven;
  b.angular_velocity = {0.0, 0.1, 0.0};
  p.beads.beads = {b};
  Simulation sim(p);
  const auto steps = static_cast<std::int64_t>(std::ceil(8.0 / sim.dt())); // 8 a^2/nu
  sim.advance(2 * steps / 3);
  double sum = 0.0;
  const std::int64_t n = steps - 2 * steps / 3;
  for (std::int64_t k = 0; k < n; ++k) {
    sim.step();
    sum += sim.bodies().bodies()[0].torque.y;
  }
  return (sum / static_cast<double>(n)) / (-8.0 * std::numbers::pi * 1.0 * 0.1);
}

struct FreeSphere {
  double early; ///< mean Omega_y over t = 10..50, in units of gamma_dot/2
  double rate;  ///< mean Omega_y over t = 10..end, in units of gamma_dot/2
  double drift; ///< largest distance of the centre from where it started [L]
};

/// examples/validation/free_sphere_couette.toml: a = 1, dx = 0.3, cell 6a, gamma_dot = 0.1,
/// Re = gamma_dot a^2/nu = 0.1, the default sound speed; registry periods 1/gamma_dot = 10
/// averaged after the first (the means of single periods scatter by 2%, and the first five
/// are slower than the later ones, so the 3% needs about ten).
FreeSphere free_sphere_in_couette(bool isotropic, double end_time) {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Walls;
  p.fluid.dx = 0.3;
  p.box.lx = p.box.ly = p.box.lz = 6.0;
  p.fluid.eta0 = 1.0;
  p.fluid.isotropic_viscosity = isotropic;
  p.flow.shear_rate = 0.1;
  p.flow.initial = FlowParams::Initial::Shear;
  BeadSpec b;
  b.center = {3.0, 3.0, 3.0};
  b.radius = 1.0;
  p.beads.beads = {b};
  Simulation sim(p);
  const RigidBody& bead = sim.bodies().bodies()[static_cast<std::size_t>(sim.first_bead_body())];
  sim.advance(static_cast<std::int64_t>(std::llround(10.0 / sim.dt())));
  const auto n_early = static_cast<std::int64_t>(std::llround(40.0 / sim.dt()));
  const auto n = static_cast<std::int64_t>(std::llround((end_time - 10.0) / sim.dt()));
  double sum = 0.0, early = 0.0, drift = 0.0;
  for (std::int64_t k = 0; k < n; ++k) {
    sim.step();
    sum += bead.angular_velocity.y;
    if (k + 1 == n_early)
      early = sum / static_cast<double>(n_early);
    drift = std::max(drift, norm(bead.position - b.center));
  }
  const double half_rate = 0.5 * p.flow.shear_rate;
  return {early / half_rate, sum / static_cast<double>(n) / half_rate, drift};
}

TEST(SphereRotation, TorqueFreeSphereInShearTurnsAtHalfTheShearRate) {
  const FreeSphere literal = free_sphere_in_couette(false, 50.0);
  const FreeSphere isotropic = free_sphere_in_couette(true, 130.0);
  measured("free_sphere_rate_literal_t10_50", literal.early);
  measured("free_sphere_rate_isotropic_t10_50", isotropic.early);
  measured("free_sphere_rate_isotropic_t10_130", isotropic.rate);
  // The 3%, with the isotropic viscous term over twelve periods: measured 0.981.
  EXPECT_NEAR(isotropic.rate, 1.0, 0.03);
  // The literal term turns slower over the same four periods (0.942 against 0.967), the sign
  // of its lattice anisotropy; it does so in every single period.
  EXPECT_LT(literal.early, isotropic.early - 0.01);
  // By symmetry the centre stays put (mid-gap, the flow zero there).
  EXPECT_LT(isotropic.drift, 1e-9);
  EXPECT_LT(literal.drift, 1e-9);
}

TEST(SphereRotation, TorqueOnADrivenSphereExtrapolatesTo8PiEtaA3Omega) {
  const double boxes[] = {4.8, 6.0, 7.2};
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const double l : boxes) {
    const double r = torque_ratio(l);
    const double x = std::pow(1.0 / l, 3);
    measured("rotating_sphere_torque_ratio_L" + std::to_string(static_cast<int>(l * 10)), r);
    sx += x, sy += r, sxx += x * x, sxy += x * r;
  }
  const double n = 3.0;
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double infinite = (sy - slope * sx) / n;
  measured("rotating_sphere_torque_ratio_infinite_box", infinite);
  EXPECT_NEAR(infinite, 1.0, 0.10);
}

} // namespace
} // namespace magsph
