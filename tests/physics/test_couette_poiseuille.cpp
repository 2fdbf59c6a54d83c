// Plane Couette start-up and plane Poiseuille flow against their analytic solutions.
//
// Couette: walls at z = 0 and Lz move at -U and +U from t = 0; the fluid starts at rest.
//   u(z,t) = U (2 z/Lz - 1) + U sum_{n even} 4/(n pi) sin(n pi z/Lz) exp(-n^2 pi^2 nu t/Lz^2).
// Poiseuille: still walls, body force g along x: u(z) = g z (Lz - z) / (2 nu).
// Resolution Lz/dx = 20; Mach number 0.1. Each with the paper's fluid, with particle shifting
// (fluid.shifting = 0.1) and with the density by continuity (fluid.density = "continuity"), to
// the same tolerances.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "magsph/diagnostics/fluid_measures.hpp"
#include "measured.hpp"

namespace magsph {
namespace {

using testing_support::measured;
constexpr double kPi = std::numbers::pi;

SimulationParams channel() {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Walls;
  p.fluid.dx = 0.05;
  p.box.lz = 1.0;            // 20 layers across the gap
  p.box.lx = p.box.ly = 0.4; // 8 layers: > 2 (r_cut + skin)
  p.fluid.rho0 = 1.0;
  p.fluid.eta0 = 1.0; // nu = 1: one viscous time Lz^2/nu = 1
  return p;
}

double couette_exact(double z, double t, double u, double lz, double nu) {
  const double xi = z / lz;
  double sum = 0.0;
  for (int n = 2; n < 400; n += 2)
    sum += 4.0 / (n * kPi) * std::sin(n * kPi * xi) *
           std::exp(-n * n * kPi * kPi * nu * t / (lz * lz));
  return u * (2.0 * xi - 1.0) + u * sum;
}

/// Largest |v_x - exact| over the bins, one bin per fluid layer.
template <class Exact> double linf_error(const Simulation& sim, Exact exact) {
  const int layers = sim.derived().nz;
  const VelocityProfile prof = velocity_profile(sim, layers);
  double worst = 0.0;
  for (int b = 0; b < layers; ++b)
    worst = std::max(worst, std::abs(prof.vx[b] - exact(prof.z[b])));
  return worst;
}

/// The fluid variant a case runs with.
struct Variant {
  double shifting = 0.0;
  bool continuity = false;
};
void apply(const Variant& v, SimulationParams& p) {
  p.fluid.shifting = v.shifting;
  if (v.continuity)
    p.fluid.density = FluidParams::Density::Continuity;
}

class CouetteFlow : public ::testing::TestWithParam<Variant> {};
class PoiseuilleFlow : public ::testing::TestWithParam<Variant> {};

std::string tag(const Variant& v) {
  return v.shifting > 0.0 ? "_shifted" : (v.continuity ? "_continuity" : "");
}

TEST_P(CouetteFlow, StartUpAndSteadyStateMatchTheSeriesSolution) {
  SimulationParams p = channel();
  apply(GetParam(), p);
  const double u = 1.0;
  p.flow.shear_rate = 2.0 * u / p.box.lz;
  Simulation sim(p);
  const double nu = p.fluid.eta0 / p.fluid.rho0;
  ASSERT_EQ(sim.derived().dt.limiting, "viscous");

  for (const double tau : {0.05, 0.2}) { // nu t / Lz^2
    const auto steps = static_cast<std::int64_t>(std::llround(tau / sim.dt())) - sim.step_index();
    sim.advance(steps);
    const double err =
        linf_error(sim, [&](double z) { return couette_exact(z, sim.time(), u, p.box.lz, nu); });
    measured("couette_linf_over_U_at_nu_t_over_Lz2_" + std::to_string(tau).substr(0, 4) +
                 tag(GetParam()),
             err / u);
    EXPECT_LT(err / u, 0.03) << "nu t/Lz^2 = " << tau;
  }

  // Steady state (nu t/Lz^2 = 1, transient below 1e-16). The lattice layers slide past each
  // other, so the flow repeats with the period dx / (gamma_dot dx) = 1/gamma_dot of the layer
  // registry: average the profile and the wall stress over one such period.
  sim.advance(static_cast<std::int64_t>(std::llround(1.0 / sim.dt())) - sim.step_index());
  const int layers = sim.derived().nz;
  const auto period = static_cast<std::int64_t>(std::llround(1.0 / (p.flow.shear_rate * sim.dt())));
  const int samples = 20;
  std::vector<double> mean_vx(layers, 0.0);
  double eta = 0.0, f_bottom = 0.0, f_top = 0.0;
  for (int k = 0; k < samples; ++k) {
    sim.advance(period / samples);
    const VelocityProfile prof = velocity_profile(sim, layers);
    for (int b = 0; b < layers; ++b)
      mean_vx[b] += prof.vx[b] / samples;
    const WallShear w = wall_shear(sim);
    eta += w.eta_over_eta0 / samples;
    f_bottom += w.force_bottom.x / samples, f_top += w.force_top.x / samples;
  }
  const VelocityProfile prof = velocity_profile(sim, layers);
  double worst = 0.0;
  for (int b = 0; b < layers; ++b)
    worst = std::max(worst, std::abs(mean_vx[b] - u * (2.0 * prof.z[b] / p.box.lz - 1.0)));
  measured("couette_steady_linf_over_U" + tag(GetParam()), worst / u);
  measured("couette_steady_eta_over_eta0" + tag(GetParam()), eta);
  EXPECT_LT(worst / u, 0.01) << "steady state";
  EXPECT_NEAR(eta, 1.0, 0.01);
  // The two walls feel equal and opposite forces at steady state.
  EXPECT_NEAR(f_bottom, -f_top, 0.01 * std::abs(f_top));
}

TEST_P(PoiseuilleFlow, SteadyMaximumVelocityMatchesTheAnalyticValue) {
  SimulationParams p = channel();
  apply(GetParam(), p);
  const double nu = p.fluid.eta0 / p.fluid.rho0;
  const double u_max = 1.0;
  p.flow.body_force = {8.0 * nu * u_max / (p.box.lz * p.box.lz), 0.0, 0.0};
  Simulation sim(p);
  sim.advance(static_cast<std::int64_t>(std::ceil(1.0 / sim.dt()))); // nu t/Lz^2 = 1
  const VelocityProfile prof = velocity_profile(sim, sim.derived().nz);
  const double g = p.flow.body_force.x;
  double u_peak = 0.0, worst = 0.0;
  for (std::size_t b = 0; b < prof.z.size(); ++b) {
    u_peak = std::max(u_peak, prof.vx[b]);
    const double exact = g * prof.z[b] * (p.box.lz - prof.z[b]) / (2.0 * nu);
    worst = std::max(worst, std::abs(prof.vx[b] - exact));
  }
  // The two central layers sit dx/2 off the centre line: compare with the exact value there.
  const double z_c = 0.5 * p.box.lz - 0.5 * p.fluid.dx;
  const double exact_c = g * z_c * (p.box.lz - z_c) / (2.0 * nu);
  measured("poiseuille_umax_over_exact" + tag(GetParam()), u_peak / exact_c);
  measured("poiseuille_linf_over_umax" + tag(GetParam()), worst / u_max);
  EXPECT_NEAR(u_peak / exact_c, 1.0, 0.02);
  EXPECT_LT(worst / u_max, 0.02);
}

std::string variant_name(const ::testing::TestParamInfo<Variant>& info) {
  return info.param.shifting > 0.0 ? "Shifting" : (info.param.continuity ? "Continuity" : "Paper");
}

const auto kVariants = ::testing::Values(Variant{}, Variant{0.1, false}, Variant{0.0, true});
INSTANTIATE_TEST_SUITE_P(Fluid, CouetteFlow, kVariants, variant_name);
INSTANTIATE_TEST_SUITE_P(Fluid, PoiseuilleFlow, kVariants, variant_name);

} // namespace
} // namespace magsph
