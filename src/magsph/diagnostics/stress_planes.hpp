#pragma once
/// \file stress_planes.hpp
/// The shear stress the SPH fluid carries across planes of constant z, split into the two terms
/// of eq. (1). In steady Couette flow the x-force per area that the fluid above a plane exerts
/// on the fluid below it is, on average, the wall stress that eta/eta0 (eq. 11) is read from.
/// Summing the fluid-fluid pair forces across planes clear of walls and beads separates
///   the pressure term, which carries no shear stress in a continuum or on a lattice but does
///     once the particles are disordered and their arrangement made anisotropic by the flow
///     (an SPH structure stress, docs/MODEL.md, "What the wall force holds"), and
///   the viscous term, the solvent's own stress.
/// The same split as scripts/stress_planes.py, done in the run at every sample.

#include <vector>

#include "magsph/run/simulation.hpp"

namespace magsph {

struct PlaneStress {
  /// Planes used: of the requested ones, those with no boundary particle within r_cut.
  int planes = 0;
  /// Mean over the planes used of the pressure and viscous parts of sigma_xz, in units of
  /// eta0 gamma_dot (so that their sum compares with eta/eta0); NaN when no plane is clear.
  double pressure = 0.0;
  double viscous = 0.0;
  /// Every requested plane's own two parts in the same units, in increasing z (the planes at
  /// plane_height(); NaN at a plane not used).
  std::vector<double> pressure_at, viscous_at;
};

/// Height of plane \p k of \p planes evenly spaced from z = r_cut to Lz - r_cut (one plane: at
/// Lz/2).
double plane_height(const Simulation& sim, int k, int planes);

/// The split over \p planes planes at plane_height(), from the current positions and velocities
/// with the densities and pressures of the last force evaluation. Requires walls and a shear rate;
/// throws SetupError otherwise.
PlaneStress plane_stress(const Simulation& sim, int planes);

} // namespace magsph
