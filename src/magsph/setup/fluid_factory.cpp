#include "magsph/setup/fluid_factory.hpp"

namespace magsph {

SphFluid make_sph_fluid(const Box& box, const SimulationParams& p, const DerivedQuantities& q) {
  const FluidParams& f = p.fluid;
  const EquationOfState eos(f.rho0, q.sound_speed, f.gamma, f.rho_ref_factor);
  return SphFluid(box, QuinticKernel(q.h), eos,
                  SphFluidParams{.mass = q.mass,
                                 .eta0 = f.eta0 * q.viscosity_factor,
                                 .no_slip_max_ratio = f.no_slip_max_ratio,
                                 .no_slip_rigid = f.no_slip_rigid,
                                 .body_background_pressure = f.body_background_pressure
                                                                 ? eos.pressure(q.rest_density)
                                                                 : 0.0,
                                 .isotropy_weight = q.isotropy_weight});
}

} // namespace magsph
