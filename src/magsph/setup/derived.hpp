#pragma once
/// \file derived.hpp
/// Every quantity derived from the input parameters: resolution, particle counts, sound
/// speed, time step and the bound that limits it, dimensionless groups. `magsph check` prints
/// these; the builders use them.

#include <cstdint>
#include <string>

#include "magsph/core/params.hpp"

namespace magsph {

struct TimeStepBounds {
  double sound = 0.0;   ///< 0.25 h / c_s
  double viscous = 0.0; ///< 0.125 rho0 h^2 / eta0
  double force = 0.0;   ///< 0.25 sqrt(h m / |F|max), |F|max from the body force (inf if none)
  double chosen = 0.0;  ///< the dt used
  std::string limiting; ///< "sound", "viscous", "force" or "user"
};

struct DerivedQuantities {
  double h = 0.0;     ///< smoothing length [L]
  double r_cut = 0.0; ///< kernel support 3h [L]
  double mass = 0.0;  ///< particle mass rho0 dx^3 [M]
  /// Summed density of the simple cubic lattice, m sum_lattice W (rho0 to 2e-5 at h = dx)
  /// [M L^-3]: the fluid at rest, whose pressure is the background pressure.
  double rest_density = 0.0;
  double wall_speed = 0.0;         ///< U = gamma_dot Lz / 2 [L T^-1]
  double poiseuille_max = 0.0;     ///< |g| Lz^2 / (8 nu) for a body force between walls [L T^-1]
  double reference_velocity = 0.0; ///< the velocity scale that sets the c_s default
  double sound_speed = 0.0;        ///< c_s [L T^-1]
  double p0 = 0.0;                 ///< EOS pressure scale rho0 c_s^2 / gamma
  double mach = 0.0;               ///< reference velocity / c_s
  /// c_s at which the sound bound equals the viscous bound, 2 eta0 / (rho0 h) [L T^-1]
  double free_sound_speed = 0.0;
  /// eta0 U / (rho0 h c_s^2): the density variation that viscous stresses of the reference
  /// velocity U over one smoothing length cause; it matters at low Reynolds numbers where the
  /// Mach number alone does not bound it.
  double viscous_compressibility = 0.0;
  double reynolds_gap = 0.0; ///< rho0 gamma_dot Lz^2 / eta0 (or rho0 u_max Lz / eta0)
  double viscous_time = 0.0; ///< Lz^2 rho0 / eta0 [T]
  /// Shear viscosity of eq. (1) on a lattice in steady shear, in units of eta0 (see
  /// lattice_shear_moment), and the factor applied to the viscous coefficient
  /// (1/lattice_shear_moment with the correction, else 1).
  double lattice_shear_moment = 1.0;
  double viscosity_factor = 1.0;
  /// Weight w of the viscous pair term 1 + w K4(e_ij): lattice_isotropy_weight() with
  /// fluid.isotropic_viscosity, else 0 (the literal eq. 1).
  double isotropy_weight = 0.0;
  /// Diffusivity of particle shifting D_s = A h^2 / dt (A = fluid.shifting: a step moves a
  /// particle by -A h^2 grad C); 0 when off [L^2 T^-1].
  double shifting_diffusivity = 0.0;
  int nx = 0, ny = 0, nz = 0; ///< fluid lattice sites per direction
  int wall_layers = 0;        ///< boundary layers on each wall
  std::int64_t fluid_particles = 0;
  std::int64_t boundary_particles = 0;
  std::int64_t steps = 0; ///< ceil(end_time / dt)
  TimeStepBounds dt;
};

/// Derives everything from \p p. Throws SetupError for combinations the config validation
/// cannot see on its own (for instance no velocity scale for the sound speed).
DerivedQuantities derive(const SimulationParams& p);

/// Sum of the kernel over a simple cubic lattice with h = h_over_dx dx, in units of dx^-3.
double lattice_number_density(double h_over_dx);

/// Number of wall layers: enough that every boundary particle within r_cut of the fluid has a
/// full kernel support of boundary particles (2 r_cut thick).
int wall_layer_count(double r_cut, double dx);

/// Shear viscosity of eq. (1) on a simple cubic lattice with h = h_over_dx dx, in units of
/// eta0: the discrete moment -5 dx^3 sum_j W'(r_j) x_j^2 z_j^2 / r_j^3 / (d dx^3)^2, which is 1
/// for a continuum. \p sliding: averaged over the registry of layers that slide past each
/// other along x, as in a steady shear along a lattice axis (0.927 at h = dx); otherwise the
/// lattice at rest (0.882 at h = dx). \p isotropy_weight: the viscous pair term weighted by
/// 1 + isotropy_weight K4(e_ij) (cubic_harmonic.hpp).
double lattice_shear_moment(double h_over_dx, bool sliding = true, double isotropy_weight = 0.0);

/// The weight w of the viscous pair term 1 + w K4(e_ij) that makes the fourth kernel moment of
/// the simple cubic lattice at rest isotropic (-0.709 at h = dx): its shear viscosity is then
/// the same for shear along an axis and along a diagonal (docs/MODEL.md, "Lattice anisotropy").
double lattice_isotropy_weight(double h_over_dx);

/// Predicted decay rate of a shear wave along a face diagonal of the lattice at rest over one
/// along an axis, 1 + mu/(2 lambda) from the fourth kernel moments (1.337 at h = dx for the
/// literal eq. (1), isotropy_weight = 0; exactly 1 with lattice_isotropy_weight()).
double lattice_shear_anisotropy(double h_over_dx, double isotropy_weight = 0.0);

} // namespace magsph
