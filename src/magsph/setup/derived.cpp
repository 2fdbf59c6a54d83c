#include "magsph/setup/derived.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "magsph/core/error.hpp"
#include "magsph/sph/cubic_harmonic.hpp"
#include "magsph/sph/quintic_kernel.hpp"

namespace magsph {

int wall_layer_count(double r_cut, double dx) {
  return static_cast<int>(std::ceil(2.0 * r_cut / dx - 1e-9));
}

double lattice_shear_moment(double h_over_dx, bool sliding, double isotropy_weight) {
  const QuinticKernel w(h_over_dx); // lengths in units of dx
  const int n = static_cast<int>(std::ceil(w.cutoff())) + 1;
  const int offsets = sliding ? 32 : 1;
  double mean = 0.0;
  for (int s = 0; s < offsets; ++s) {
    // Layer k slides by k * shift along x: the lattice as a steady shear along x carries it.
    const double shift = sliding ? (s + 0.5) / offsets : 0.0;
    double moment = 0.0, density = 0.0;
    for (int i = -n - n; i <= n + n; ++i)
      for (int j = -n; j <= n; ++j)
        for (int k = -n; k <= n; ++k) {
          const double x = i + k * shift;
          const double r2 = x * x + double(j * j + k * k);
          const double r = std::sqrt(r2);
          if (r >= w.cutoff())
            continue;
          density += w.value(r);
          if (r > 0.0)
            moment += (1.0 + isotropy_weight * cubic_harmonic(x, j, k, 1.0 / r2)) *
                      w.derivative(r) * x * x * double(k * k) / (r * r * r);
        }
    mean += -5.0 * moment / (density * density);
  }
  return mean / offsets;
}

namespace {

/// Calls f(i, j, k, r) for every site (i, j, k) of the simple cubic lattice at rest (lengths in
/// units of dx) within the cut-off of \p w, the origin included.
template <class F> void for_each_lattice_site(const QuinticKernel& w, F&& f) {
  const int n = static_cast<int>(std::ceil(w.cutoff()));
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k) {
        const double r = std::sqrt(double(i * i + j * j + k * k));
        if (r < w.cutoff())
          f(i, j, k, r);
      }
}

/// Fourth kernel moments of the lattice at rest with the pair weight 1 + weight K4(e):
/// {sum K x^4, sum K x^2 z^2, sum K K4 x^4, sum K K4 x^2 z^2} with K = W'(r)/r^3.
std::array<double, 4> lattice_fourth_moments(double h_over_dx) {
  const QuinticKernel w(h_over_dx); // lengths in units of dx
  std::array<double, 4> m{};
  for_each_lattice_site(w, [&](int i, int j, int k, double r) {
    if (r == 0.0)
      return;
    const double kr = w.derivative(r) / (r * r * r);
    const double c4 = cubic_harmonic(i, j, k, 1.0 / double(i * i + j * j + k * k));
    const double x4 = double(i * i) * double(i * i), x2z2 = double(i * i) * double(k * k);
    m[0] += kr * x4, m[1] += kr * x2z2, m[2] += kr * c4 * x4, m[3] += kr * c4 * x2z2;
  });
  return m;
}

} // namespace

double lattice_isotropy_weight(double h_over_dx) {
  const auto m = lattice_fourth_moments(h_over_dx);
  // Isotropy of the weighted fourth moment: sum K w x^4 = 3 sum K w x^2 z^2.
  return -(m[0] - 3.0 * m[1]) / (m[2] - 3.0 * m[3]);
}

double lattice_shear_anisotropy(double h_over_dx, double isotropy_weight) {
  const auto m = lattice_fourth_moments(h_over_dx);
  const double x4 = m[0] + isotropy_weight * m[2], x2z2 = m[1] + isotropy_weight * m[3];
  // M_abcd = lambda (dd + dd + dd) + mu delta_abcd: lambda = x2z2, mu = x4 - 3 x2z2. A shear
  // wave along a face diagonal decays at lambda + mu/2, one along an axis at lambda.
  return 1.0 + 0.5 * (x4 - 3.0 * x2z2) / x2z2;
}

double lattice_number_density(double h_over_dx) {
  const QuinticKernel w(h_over_dx); // lengths in units of dx
  double density = 0.0;
  for_each_lattice_site(w, [&](int, int, int, double r) { density += w.value(r); });
  return density;
}

DerivedQuantities derive(const SimulationParams& p) {
  DerivedQuantities q;
  const auto& f = p.fluid;
  const bool walls = p.box.kind == BoxParams::Kind::Walls;
  q.h = f.h_over_dx * f.dx;
  q.r_cut = 3.0 * q.h;
  q.mass = f.rho0 * f.dx * f.dx * f.dx;
  q.rest_density = f.rho0 * lattice_number_density(f.h_over_dx);
  q.nx = static_cast<int>(std::lround(p.box.lx / f.dx));
  q.ny = static_cast<int>(std::lround(p.box.ly / f.dx));
  q.nz = static_cast<int>(std::lround(p.box.lz / f.dx));
  q.wall_layers = walls ? wall_layer_count(q.r_cut, f.dx) : 0;
  q.fluid_particles = std::int64_t{q.nx} * q.ny * q.nz;
  q.boundary_particles = std::int64_t{q.nx} * q.ny * 2 * q.wall_layers;

  const double nu = f.eta0 / f.rho0;
  const double g = norm(p.flow.body_force);
  q.wall_speed = walls ? 0.5 * std::abs(p.flow.shear_rate) * p.box.lz : 0.0;
  q.poiseuille_max = walls ? g * p.box.lz * p.box.lz / (8.0 * nu) : 0.0;
  q.reference_velocity = std::max({q.wall_speed, q.poiseuille_max, p.flow.reference_velocity});
  const double viscous_bound = 0.125 * f.rho0 * q.h * q.h / f.eta0;
  // The stiffest EOS that costs nothing: the sound speed at which the sound bound equals the
  // viscous bound (docs/MODEL.md, "Sound speed").
  q.free_sound_speed = 0.25 * q.h / viscous_bound;
  q.sound_speed = f.sound_speed ? *f.sound_speed
                                : std::max(q.reference_velocity / f.max_mach, q.free_sound_speed);
  q.p0 = f.rho0 * q.sound_speed * q.sound_speed / f.gamma;
  q.mach = q.reference_velocity / q.sound_speed;
  q.viscous_compressibility =
      f.eta0 * q.reference_velocity / (f.rho0 * q.h * q.sound_speed * q.sound_speed);
  q.viscous_time = p.box.lz * p.box.lz / nu;
  q.isotropy_weight = f.isotropic_viscosity ? lattice_isotropy_weight(f.h_over_dx) : 0.0;
  q.lattice_shear_moment = lattice_shear_moment(f.h_over_dx, true, q.isotropy_weight);
  q.viscosity_factor = f.lattice_viscosity_correction ? 1.0 / q.lattice_shear_moment : 1.0;
  q.reynolds_gap = walls && p.flow.shear_rate != 0.0
                       ? std::abs(p.flow.shear_rate) * p.box.lz * p.box.lz / nu
                       : q.poiseuille_max * p.box.lz / nu;

  auto& b = q.dt;
  b.sound = 0.25 * q.h / q.sound_speed;
  b.viscous = viscous_bound;
  b.force = g > 0.0 ? 0.25 * std::sqrt(q.h / g) : std::numeric_limits<double>::infinity();
  const double bound = std::min({b.sound, b.viscous, b.force});
  // Equal bounds (the default sound speed) are reported as viscous.
  constexpr double kSame = 1e-12;
  b.limiting = bound == b.force && b.force < b.viscous * (1.0 - kSame)
                   ? "force"
                   : (b.sound < b.viscous * (1.0 - kSame) ? "sound" : "viscous");
  if (p.time.dt) {
    b.chosen = *p.time.dt;
    b.limiting = "user";
  } else {
    b.chosen = p.time.dt_safety * bound;
  }
  q.steps = static_cast<std::int64_t>(std::ceil(p.time.end_time / b.chosen - 1e-9));
  q.shifting_diffusivity = f.shifting * q.h * q.h / b.chosen;
  return q;
}

} // namespace magsph
