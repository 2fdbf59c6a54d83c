// The split of the fluid's shear stress across planes (diagnostics/stress_planes.hpp): the
// pair forces it sums are those of the force pass; a sheared lattice carries the lattice
// moment of the viscous term and no pressure stress; over a steady Couette flow of a
// disordered fluid the two parts add up to the viscosity read from the walls.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "magsph/core/error.hpp"
#include "magsph/diagnostics/fluid_measures.hpp"
#include "magsph/diagnostics/stress_planes.hpp"
#include "magsph/setup/derived.hpp"

namespace magsph {
namespace {

SimulationParams couette(double jitter) {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Walls;
  p.box.lx = p.box.ly = 2.5;
  p.box.lz = 6.0;
  p.fluid.dx = 0.25;
  p.fluid.eta0 = 0.5;
  p.flow.shear_rate = 0.05;
  p.flow.initial = FlowParams::Initial::Shear;
  p.flow.jitter = jitter;
  p.threads = 1;
  return p;
}

TEST(PairForce, TheSplitTermsAddUpToTheForcePass) {
  // A disordered periodic fluid with random velocities, with and without the isotropy weight:
  // the sum over every other particle of fluid_pair_force is m a_i from compute_forces.
  for (const bool isotropic : {false, true}) {
    SimulationParams p;
    p.box.kind = BoxParams::Kind::Periodic;
    p.box.lx = p.box.ly = p.box.lz = 2.0;
    p.fluid.dx = 0.25;
    p.fluid.isotropic_viscosity = isotropic;
    p.flow.jitter = 0.2;
    p.threads = 1;
    InitialState s = build_lattice(p, derive(p));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    for (Vec3& v : s.particles.v)
      v = {u(rng), u(rng), u(rng)};
    const Simulation sim(p, std::move(s));
    const ParticleStore& st = sim.particles();
    double largest = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < st.size(); ++i) {
      Vec3 pressure{}, viscous{};
      for (std::size_t j = 0; j < st.size(); ++j)
        if (j != i) {
          const PairForce f = sim.fluid().fluid_pair_force(st, i, j);
          pressure += f.pressure, viscous += f.viscous;
        }
      const Vec3 force = st.a[i] * sim.derived().mass;
      largest = std::max(largest, std::sqrt(norm2(force)));
      worst = std::max(worst, std::sqrt(norm2(pressure + viscous - force)));
    }
    ASSERT_GT(largest, 0.0);
    EXPECT_LT(worst, 1e-12 * largest) << "isotropic " << isotropic;
  }
}

TEST(PlaneStress, AShearedLatticeCarriesTheLatticeMomentAndNoPressureStress) {
  // The undisturbed shear on the initial lattice: the viscous term gives the moment of the
  // lattice at rest over that of the sliding lattice, which the coefficient is scaled by
  // (docs/MODEL.md, "Lattice viscosity"): 0.882186 / 0.926914 = 0.9517. By the lattice's
  // mirror symmetry in x the pressure term adds nothing.
  const Simulation sim(couette(0.0));
  const PlaneStress s = plane_stress(sim, 8);
  EXPECT_EQ(s.planes, 8);
  const double expected = lattice_shear_moment(1.0, false) / lattice_shear_moment(1.0, true);
  EXPECT_NEAR(expected, 0.9517, 1e-4);
  EXPECT_NEAR(s.viscous, expected, 1e-9);
  EXPECT_NEAR(s.pressure, 0.0, 1e-9);
  // Plane by plane too: the undisturbed shear is the same across every plane.
  ASSERT_EQ(s.viscous_at.size(), 8u);
  ASSERT_EQ(s.pressure_at.size(), 8u);
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(s.viscous_at[k], expected, 1e-9) << "plane " << k;
    EXPECT_NEAR(s.pressure_at[k], 0.0, 1e-9) << "plane " << k;
  }
  // The planes at plane_height(), evenly from r_cut to Lz - r_cut.
  EXPECT_NEAR(plane_height(sim, 0, 8), sim.derived().r_cut, 1e-12);
  EXPECT_NEAR(plane_height(sim, 7, 8), 6.0 - sim.derived().r_cut, 1e-12);
  for (int k = 1; k < 8; ++k)
    EXPECT_NEAR(plane_height(sim, k, 8) - plane_height(sim, k - 1, 8),
                (6.0 - 2.0 * sim.derived().r_cut) / 7.0, 1e-12)
        << "plane " << k;
}

/// Wall viscosity and the two parts of the plane stress, averaged over 100 samples 10 steps
/// apart after 300 steps of a disordered Couette flow, with particle shifting \p shifting.
struct CouetteParts {
  double wall = 0.0, pressure = 0.0, viscous = 0.0;
  std::vector<double> total_at; ///< each plane's pressure + viscous part
};
CouetteParts steady_couette_parts(double shifting) {
  SimulationParams p = couette(0.2);
  p.box.lx = p.box.ly = 1.5;
  p.box.lz = 4.0;
  p.fluid.shifting = shifting;
  Simulation sim(p);
  CouetteParts m;
  const int samples = 100;
  sim.advance(300);
  for (int k = 0; k < samples; ++k) {
    sim.advance(10);
    const PlaneStress s = plane_stress(sim, 8);
    m.wall += wall_shear(sim).eta_over_eta0, m.pressure += s.pressure, m.viscous += s.viscous;
    m.total_at.resize(s.pressure_at.size());
    for (std::size_t plane = 0; plane < s.pressure_at.size(); ++plane)
      m.total_at[plane] += (s.pressure_at[plane] + s.viscous_at[plane]) / samples;
  }
  m.wall /= samples, m.pressure /= samples, m.viscous /= samples;
  return m;
}

TEST(PlaneStress, OverASteadyCouetteFlowThePartsAddUpToTheWallViscosity) {
  // A disordered fluid in steady shear: averaged over time the stress across the planes and
  // the stress on the walls are one stress (momentum balance); the instantaneous ones differ
  // by the fluid's momentum change between them, which averages out (measured: 1.0411 against
  // 1.0420 over these 1000 steps, of which 0.035 in the pressure part).
  const CouetteParts m = steady_couette_parts(0.0);
  EXPECT_NEAR(m.pressure + m.viscous, m.wall, 0.005 * m.wall);
  EXPECT_GT(std::abs(m.pressure), 1e-3) << "a disordered fluid's pressure term carries some stress";
  // Momentum balance holds plane by plane: each plane's own time-averaged stress is the wall's,
  // to the same 0.5% (measured: 1.0433 at the lowest plane to 1.0396 at the highest against
  // 1.0420, a slope in z left by the fluid's momentum change over these 1000 steps).
  ASSERT_EQ(m.total_at.size(), 8u);
  for (std::size_t k = 0; k < m.total_at.size(); ++k)
    EXPECT_NEAR(m.total_at[k], m.wall, 0.005 * m.wall) << "plane " << k;
}

TEST(PlaneStress, ParticleShiftingTakesTheStructureStressOutOfACouetteFlow) {
  // The same flow with particle shifting (A = 0.1): the pressure part, the stress of the
  // disordered arrangement, falls by a factor 35 (measured 0.0350 -> 0.0010; required: below
  // a tenth), the parts still add up to the wall viscosity, and the wall viscosity comes
  // closer to eta0 (1.0420 -> 1.0165; the viscous part 1.0062 -> 1.0139).
  const CouetteParts plain = steady_couette_parts(0.0), shifted = steady_couette_parts(0.1);
  EXPECT_LT(std::abs(shifted.pressure), plain.pressure / 10.0);
  EXPECT_NEAR(shifted.pressure + shifted.viscous, shifted.wall, 0.005 * shifted.wall);
  EXPECT_LT(std::abs(shifted.wall - 1.0), std::abs(plain.wall - 1.0));
}

TEST(PlaneStress, PlanesNearABeadAreLeftOutAndNoneLeftGivesNaN) {
  SimulationParams p = couette(0.0);
  BeadSpec b;
  b.center = {1.25, 1.25, 3.0};
  b.radius = 0.75;
  b.motion = Motion::Fixed;
  p.beads.beads = {b};
  const Simulation sim(p);
  EXPECT_TRUE(std::isnan(plane_stress(sim, 1).viscous)); // the one plane at Lz/2 cuts the bead
  const PlaneStress s = plane_stress(sim, 8);
  EXPECT_GT(s.planes, 0);
  EXPECT_LT(s.planes, 8);
  // The planes left out are NaN in the per-plane parts; the mean is that of the others.
  int finite = 0;
  double sum = 0.0;
  for (std::size_t k = 0; k < s.viscous_at.size(); ++k) {
    EXPECT_EQ(std::isnan(s.viscous_at[k]), std::isnan(s.pressure_at[k])) << "plane " << k;
    if (!std::isnan(s.viscous_at[k]))
      ++finite, sum += s.viscous_at[k];
  }
  EXPECT_EQ(finite, s.planes);
  EXPECT_NEAR(sum / finite, s.viscous, 1e-12);
}

TEST(PlaneStress, NeedsWallsAndAShearRate) {
  SimulationParams p = couette(0.0);
  p.flow.shear_rate = 0.0;
  p.flow.initial = FlowParams::Initial::Rest;
  EXPECT_THROW((void)plane_stress(Simulation(p), 4), SetupError);
  p.box.kind = BoxParams::Kind::Periodic;
  EXPECT_THROW((void)plane_stress(Simulation(p), 4), SetupError);
}

} // namespace
} // namespace magsph
