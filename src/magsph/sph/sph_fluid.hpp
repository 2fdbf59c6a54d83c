#pragma once
/// \file sph_fluid.hpp
/// The two pair passes of the SPH fluid (paper §II A):
///   density   d_i = sum_j W(r_ij), self included, rho_i = m d_i; then P_i by eq. (2);
///   forces    m dv_i/dt = - sum_j (P_i/d_i^2 + P_j/d_j^2) W'(r_ij) e_ij
///                         + sum_j (D+2) eta0 (1/d_i^2 + 1/d_j^2) W'(r_ij)/r_ij (e_ij.v_ij) e_ij,
/// eq. (1), with Morris no-slip velocities for fluid-boundary pairs. Boundary particles take
/// part in the density sum and get their pressure from the same EOS; boundary-boundary pairs
/// exert no force. The force pass also gives, when asked, the concentration gradient that
/// particle shifting needs, from the same pair geometry.

#include <span>

#include "magsph/core/body.hpp"
#include "magsph/core/box.hpp"
#include "magsph/core/particle_store.hpp"
#include "magsph/neighbour/thread_scratch.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "magsph/sph/equation_of_state.hpp"
#include "magsph/sph/no_slip_bound.hpp"
#include "magsph/sph/quintic_kernel.hpp"

namespace magsph {

struct SphFluidParams {
  double mass = 1.0;              ///< particle mass m = rho0 dx^3 [M]
  double eta0 = 1.0;              ///< viscous coefficient of eq. (1) [M L^-1 T^-1]
  double no_slip_max_ratio = 1.0; ///< cap of d_j/d_i in the Morris velocity
  /// Extrapolate the fluid's deviation from the body's rigid motion (exact for rotation), not
  /// its velocity relative to the nearest surface point (docs/MODEL.md, "Rotating bodies").
  bool no_slip_rigid = true;
  /// Pressure [M L^-1 T^-2] with which boundary particles of different surfaces push each
  /// other: the fluid's pressure at rest, which they keep out of the gap between two bodies;
  /// 0 switches it off (docs/MODEL.md, "Background pressure between bodies").
  double body_background_pressure = 0.0;
  /// w of the viscous pair weight 1 + w K4(e_ij) (cubic_harmonic.hpp); 0: the literal eq. (1).
  double isotropy_weight = 0.0;
};

/// The force of eq. (1) on a fluid particle from one fluid neighbour, in its two terms [M L T^-2].
struct PairForce {
  Vec3 pressure; ///< -(P_i/d_i^2 + P_j/d_j^2) W'(r_ij) e_ij
  Vec3 viscous;  ///< (D+2) eta0 (1/d_i^2 + 1/d_j^2) W'(r_ij)/r_ij (e_ij.v_ij) e_ij, weighted
};

class SphFluid {
public:
  SphFluid(const Box& box, const QuinticKernel& kernel, const EquationOfState& eos,
           const SphFluidParams& params) noexcept
      : box_(box), kernel_(kernel), eos_(eos), params_(params) {}

  /// Number density d and pressure p of every particle.
  void compute_density(const VerletList& list, ParticleStore& s, ThreadScratch& scratch) const;

  /// With the fluid's densities integrated by continuity: the number density of every
  /// boundary particle, summed over its neighbours as compute_density does, and the pressure
  /// of every particle from its density; the fluid's d is left as it is. Visits only the pairs
  /// with a boundary particle, none in a periodic box of fluid.
  void compute_boundary_density(const VerletList& list, ParticleStore& s,
                                ThreadScratch& scratch) const;

  /// Where compute_forces also writes the gradient of the particle concentration
  /// C(x) = sum_j W(|x - x_j|)/d_j at every fluid particle, grad C_i = sum_j W'(r_ij) e_ij / d_j
  /// over its fluid and boundary neighbours (e_ij = (x_i - x_j)/r_ij), from the number
  /// densities of the last density pass [L^-1]: what particle shifting moves the fluid down
  /// (docs/MODEL.md, "Particle shifting"). Zero on a complete lattice. \p out (size n) is
  /// overwritten, its boundary entries left zero; \p scratch holds the helper threads' arrays,
  /// for as many threads as the force pass's scratch.
  struct ConcentrationOutput {
    std::span<Vec3> out;
    ThreadScratch* scratch = nullptr;
  };

  /// Accelerations a = F/m from eq. (1) for every particle (boundary particles receive the
  /// reaction forces, from which body forces are gathered). Overwrites s.a. With \p gradient,
  /// also the concentration gradient, from the same pairs in the same pass.
  /// With a non-empty \p density_rate (size n), also the continuity equation's rate
  /// dd_i/dt = sum_j (v_i - v_j) . W'(r_ij) e_ij of every fluid particle [L^-3 T^-1], over its
  /// fluid and boundary neighbours with each particle's own velocity (a boundary particle's
  /// rigid one): the time derivative of the summed density. Boundary entries are left zero. Not
  /// with \p gradient (particle shifting and continuity exclude each other).
  /// With a non-empty \p no_slip (size n, no_slip_bound's factors), the viscous term of each
  /// pair of a fluid particle with a boundary particle is scaled by the fluid particle's factor.
  void compute_forces(const VerletList& list, std::span<const BodyGeometry> surfaces,
                      ParticleStore& s, ThreadScratch& scratch,
                      const ConcentrationOutput* gradient = nullptr,
                      std::span<double> density_rate = {},
                      std::span<const double> no_slip = {}) const;

  /// The force on fluid particle i from fluid particle j, split into eq. (1)'s pressure and
  /// viscous terms, from the pressures and densities of the last density pass: the scalar
  /// form of what compute_forces adds for a fluid-fluid pair (zero beyond the cut-off), for
  /// diagnostics that need the two terms apart (diagnostics/stress_planes.hpp).
  PairForce fluid_pair_force(const ParticleStore& s, std::size_t i, std::size_t j) const noexcept;

  /// The equation of state's pressure at number density \p d [M L^-1 T^-2], as the passes
  /// take it.
  double pressure(double d) const noexcept { return eos_.pressure(params_.mass * d); }

  /// Whether the boundary pairs take AVX-512 lanes where built (the default): in compute_forces
  /// the pairs of fluid particles with plane walls (wall_pair_lanes.hpp), in
  /// compute_boundary_density every pair's W (density_lanes); or the scalar loops. The two give
  /// the same bits, which tests compare.
  void set_wall_lanes(bool on) noexcept { wall_lanes_ = on; }

  const QuinticKernel& kernel() const noexcept { return kernel_; }
  const EquationOfState& eos() const noexcept { return eos_; }
  const SphFluidParams& params() const noexcept { return params_; }

  /// The factor on the viscous term of each fluid particle's pairs with boundary particles
  /// that keeps its coupling to the bodies within what a step of \p dt resolves
  /// (no_slip_bound.hpp), from the densities and pressures of the last density pass; written
  /// to scratch.factors() (1 for boundary particles and for every fluid particle that needs no
  /// bound). Returns the number of fluid particles bounded. Visits only the fluid particles
  /// with a bead neighbour, all their boundary pairs (the walls' too: no_slip_bound.hpp).
  std::size_t no_slip_bound(const VerletList& list, std::span<const BodyGeometry> surfaces,
                            const ParticleStore& s, double dt, NoSlipScratch& scratch) const;

private:
  /// 1/d^2 and P/d^2 of every particle from its d (inside a parallel region).
  void pressures(ParticleStore& s) const;

  Box box_;
  QuinticKernel kernel_;
  EquationOfState eos_;
  SphFluidParams params_;
  bool wall_lanes_ = true;
};

} // namespace magsph
