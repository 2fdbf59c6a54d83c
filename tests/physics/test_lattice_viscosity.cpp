// The shear viscosity of eq. (1) on a simple cubic lattice at h = dx is not eta0: the
// discrete second moment of the kernel gradient differs from its integral (docs/MODEL.md,
// "Lattice viscosity"). These tests check that the measured viscosity of the literal eq. (1)
// equals the predicted lattice moment, for a lattice at rest and one in steady shear, and that
// the default correction removes it for steady shear; and that the viscosity of the literal
// eq. (1) depends on the direction of the shear, which fluid.isotropic_viscosity removes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "magsph/diagnostics/fluid_measures.hpp"
#include "measured.hpp"

namespace magsph {
namespace {

using testing_support::measured;

// Decay rate of a small shear wave in a periodic box, in units of nu k^2: v_x = A sin(k z)
// (along a lattice axis) or, along the face diagonal (1, 1, 0), v = A (1, -1, 0) sin(k (x + y)
// / sqrt 2) with nearly the same k (box 1.4 wide: k = 6.35 against 6.28).
double shear_wave_rate(bool correction, bool diagonal = false, bool isotropic = false) {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Periodic;
  p.fluid.dx = 0.05;
  p.box.lx = p.box.ly = diagonal ? 1.4 : 0.4;
  p.box.lz = diagonal ? 0.5 : 1.0;
  p.fluid.eta0 = 1.0;
  p.fluid.sound_speed = 10.0;
  p.fluid.lattice_viscosity_correction = correction;
  p.fluid.isotropic_viscosity = isotropic;
  InitialState s = build_lattice(p, derive(p));
  const double q = 2.0 * std::numbers::pi / (diagonal ? p.box.lx : p.box.lz);
  const double k2 = diagonal ? 2.0 * q * q : q * q;
  auto phase = [&](const Vec3& x) { return q * (diagonal ? x.x + x.y : x.z); };
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const double u = 1e-3 * std::sin(phase(s.particles.x[i]));
    s.particles.v[i].x = u;
    if (diagonal)
      s.particles.v[i].y = -u;
  }
  Simulation sim(p, std::move(s));
  auto amplitude = [&] {
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i) {
      const double sk = std::sin(phase(sim.particles().x[i]));
      num += sim.particles().v[i].x * sk, den += sk * sk;
    }
    return num / den;
  };
  const double a0 = amplitude();
  sim.advance(diagonal ? 200 : 400); // nu k^2 t = 0.5
  return std::log(a0 / amplitude()) / (sim.time() * k2);
}

TEST(LatticeViscosity, ShearWaveOnALatticeAtRestDecaysAtTheLatticeMoment) {
  const double at_rest = lattice_shear_moment(1.0, false);
  EXPECT_NEAR(at_rest, 0.8822, 1e-3);
  // Literal eq. (1): the wave decays with nu_eff = 0.882 nu (the wave hardly moves the lattice).
  const double literal = shear_wave_rate(false), corrected = shear_wave_rate(true);
  measured("shear_wave_rate_literal_over_nu_k2", literal);
  measured("shear_wave_rate_corrected_over_nu_k2", corrected);
  EXPECT_NEAR(literal / at_rest, 1.0, 0.01);
  // With the correction the coefficient is scaled for a sliding lattice: 0.882/0.927 here.
  EXPECT_NEAR(corrected / (at_rest / lattice_shear_moment(1.0, true)), 1.0, 0.01);
}

TEST(LatticeViscosity, TheLiteralModelIsAnisotropicAndTheIsotropyWeightRemovesIt) {
  // Literal eq. (1) at h = dx: a shear wave along a face diagonal decays 1.337 times as fast as
  // one along an axis (the cubic part of the fourth kernel moment, lattice_shear_anisotropy).
  const double axis = shear_wave_rate(false), diagonal = shear_wave_rate(false, true);
  measured("shear_wave_diagonal_over_axis_literal", diagonal / axis);
  EXPECT_NEAR(diagonal / axis / lattice_shear_anisotropy(1.0), 1.0, 0.01);
  // fluid.isotropic_viscosity: both directions decay alike, at the weighted lattice moment
  // (divided by the weighted sliding moment, the default correction).
  const double iso_axis = shear_wave_rate(true, false, true);
  const double iso_diagonal = shear_wave_rate(true, true, true);
  const double w = lattice_isotropy_weight(1.0);
  measured("shear_wave_diagonal_over_axis_isotropic", iso_diagonal / iso_axis);
  EXPECT_NEAR(iso_diagonal / iso_axis, 1.0, 0.01);
  EXPECT_NEAR(iso_axis / (lattice_shear_moment(1.0, false, w) / lattice_shear_moment(1.0, true, w)),
              1.0, 0.01);
}

// Steady Couette flow along a lattice axis: eta/eta0 from the wall force, averaged over one
// registry period of the sliding lattice layers.
double couette_eta(bool correction, bool isotropic) {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Walls;
  p.fluid.dx = 0.05;
  p.box.lx = p.box.ly = 0.4;
  p.box.lz = 1.0;
  p.fluid.eta0 = 1.0;
  p.flow.shear_rate = 2.0;
  p.fluid.lattice_viscosity_correction = correction;
  p.fluid.isotropic_viscosity = isotropic;
  Simulation sim(p);
  sim.advance(static_cast<std::int64_t>(std::llround(1.0 / sim.dt())));
  const auto period = static_cast<std::int64_t>(std::llround(1.0 / (p.flow.shear_rate * sim.dt())));
  double eta = 0.0;
  const int samples = 20;
  for (int k = 0; k < samples; ++k) {
    sim.advance(period / samples);
    eta += wall_shear(sim).eta_over_eta0 / samples;
  }
  return eta;
}

TEST(LatticeViscosity, SteadyCouetteViscosityOfTheLiteralModelIsTheSlidingMoment) {
  EXPECT_NEAR(lattice_shear_moment(1.0, true), 0.9269, 1e-3);
  const double eta = couette_eta(false, false);
  measured("couette_literal_eta_over_eta0", eta);
  EXPECT_NEAR(eta / lattice_shear_moment(1.0, true), 1.0, 0.01);
}

TEST(LatticeViscosity, SteadyCouetteViscosityIsEta0WithTheIsotropyWeight) {
  // The correction divides by the weighted sliding moment (0.977 at h = dx).
  const double eta = couette_eta(true, true);
  measured("couette_isotropic_eta_over_eta0", eta);
  EXPECT_NEAR(eta, 1.0, 0.01);
}

} // namespace
} // namespace magsph
