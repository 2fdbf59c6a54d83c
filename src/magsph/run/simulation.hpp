#pragma once
/// \file simulation.hpp
/// One simulation: its state and the time step, an explicit pipeline that reads like the
/// method (DESIGN.md §3):
///   kick (fluid, rigid bodies) -> lubrication split (dt/2) -> drift -> place boundary
///   particles -> neighbours -> density and pressure -> forces -> rigid-body gather ->
///   repulsion and magnetic forces -> kick -> lubrication split (dt/2).
/// The lubrication is split symmetrically, each half after a half kick, so the state at a
/// step boundary is complete and a restart continues bit for bit.
/// No globals: several simulations can live in one process.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "magsph/core/body.hpp"
#include "magsph/core/box.hpp"
#include "magsph/core/params.hpp"
#include "magsph/core/particle_store.hpp"
#include "magsph/core/reference_shear.hpp"
#include "magsph/interactions/bead_interactions.hpp"
#include "magsph/neighbour/thread_scratch.hpp"
#include "magsph/neighbour/verlet_list.hpp"
#include "magsph/rigid/force_alternation.hpp"
#include "magsph/rigid/rigid_bodies.hpp"
#include "magsph/setup/derived.hpp"
#include "magsph/setup/lattice_builder.hpp"
#include "magsph/sph/sph_fluid.hpp"

namespace magsph {

/// Everything that changes during a run: with the parameters it determines the rest of the
/// run bit for bit (neighbour lists, densities and pressures are recomputed from it).
struct DynamicState {
  double time = 0.0;
  std::int64_t step = 0;
  std::vector<Vec3> x, v, a;    ///< every particle, in slot order
  std::vector<std::int64_t> id; ///< the particle id in each slot (empty: ids in slot order)
  /// Number densities, with fluid.density = "continuity" only (where they are integrated, half
  /// a step ahead of x, docs/MODEL.md "Density by continuity"); empty with summed densities.
  std::vector<double> d;
  struct Body {
    Vec3 position, velocity, angular_velocity, angular_momentum, force, torque;
    std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0}; ///< unit quaternion (w, x, y, z)
  };
  std::vector<Body> bodies;
  /// The bounds of the pair passes' rows for each thread (ThreadScratch::split), set when the
  /// list is built at the start and at each reorder: a resumed run cuts the rows where the
  /// uninterrupted one did, and so sums the threads' parts alike. Empty: the resumed run sets
  /// them from its own list.
  std::vector<std::int64_t> row_split;
};

class Simulation {
public:
  /// Builds the lattice of \p params and evaluates the initial forces.
  explicit Simulation(const SimulationParams& params);
  /// Starts from a given state (tests use this for random velocities, custom layouts).
  Simulation(const SimulationParams& params, InitialState state);

  /// Advances the state by one time step dt.
  void step();
  /// Advances by \p n steps.
  void advance(std::int64_t n);
  /// Sorts the particles by rows of cells r_cut/2 wide (spatial_order) and rebuilds the list;
  /// step() does this every neighbour.reorder_every steps. Results change by round-off only.
  void reorder();

  const SimulationParams& params() const noexcept { return params_; }
  const DerivedQuantities& derived() const noexcept { return derived_; }
  const Box& box() const noexcept { return box_; }
  const ParticleStore& particles() const noexcept { return store_; }
  /// Planes and spheres that the no-slip condition uses (walls first, then beads).
  std::span<const BodyGeometry> surfaces() const noexcept { return surfaces_; }
  /// Rigid bodies: the walls, then the beads and rigid groups.
  const RigidBodies& bodies() const noexcept { return bodies_; }
  const VerletList& neighbours() const noexcept { return list_; }
  /// Fluid particle-steps whose coupling to the bodies the no-slip bound has bounded, since this
  /// object was made (no_slip_bound.hpp).
  std::int64_t no_slip_bounded() const noexcept { return no_slip_bounded_; }
  /// The watch on the fluid's force on the beads for a step that alternates (an unstable
  /// explicit step near a contact), since this object was made (force_alternation.hpp).
  const ForceAlternation& force_alternation() const noexcept { return alternation_; }
  /// The SPH fluid's pair passes (kernel, equation of state, eq. (1)'s coefficients).
  const SphFluid& fluid() const noexcept { return fluid_; }
  /// Close-range bead interactions and the magnetic field.
  const BeadInteractions& interactions() const noexcept { return interactions_; }
  double time() const noexcept { return time_; }
  std::int64_t step_index() const noexcept { return step_; }
  double dt() const noexcept { return dt_; }
  int threads() const noexcept { return scratch_.threads(); }

  /// Force the fluid exerts on body \p b: sum of m a_j over its boundary particles, from the
  /// last force evaluation (eq. 3) [M L T^-2].
  Vec3 body_force(int b) const { return bodies_.bodies()[b].force; }
  /// Index of the first bead body (after the walls).
  int first_bead_body() const noexcept { return first_bead_body_; }

  /// The state a checkpoint holds.
  DynamicState dynamic_state() const;
  /// Continues from \p state (taken from a Simulation with the same parameters). Throws
  /// SetupError when the particle or body counts differ.
  void restore(const DynamicState& state);

  /// Bytes held by particle data, neighbour list and scratch arrays.
  std::size_t bytes() const noexcept;

private:
  /// Every force at time t: SPH, body force, gather, repulsion and magnetics.
  void compute_forces(double t);
  /// Lubrication over dt on the bodies' velocities (the caller places their particles).
  void lubricate(double dt);
  /// Particle shifting (fluid.shifting > 0): every fluid particle moves by -A h^2 grad C_i,
  /// grad C from this step's force pass.
  void shift_fluid();
  /// fluid.density = "continuity": whether the fluid's densities are integrated.
  bool continuity() const noexcept;
  /// The first half step of the fluid's densities by continuity, from the first force pass's
  /// rate (step() takes the whole steps in its final kick).
  void advance_density();
  /// Builds the list and sets the pair passes' row split from it.
  void build_list_and_split();
  /// Moves the particle in slot order[s] to slot s, in the store and the bodies.
  void apply_order(std::span<const std::uint32_t> order);
  /// The walls' shear that the neighbour list's skin is measured against (none without walls).
  ReferenceShear reference_shear() const noexcept;

  SimulationParams params_;
  DerivedQuantities derived_;
  Box box_;
  ParticleStore store_;
  std::vector<BodyGeometry> surfaces_;
  RigidBodies bodies_;
  int first_bead_body_ = 0;
  BeadInteractions interactions_;
  SphFluid fluid_;
  VerletList list_;
  ThreadScratch scratch_;
  std::vector<double> rate_;         ///< dd/dt of the force pass (sized only with continuity)
  bool density_integrated_ = false;  ///< the fluid's d has been advanced by continuity
  std::vector<Vec3> shift_;          ///< grad C of the force pass (sized only with shifting on)
  ThreadScratch shift_scratch_;      ///< its helper-thread arrays (sized only with shifting on)
  NoSlipScratch no_slip_;            ///< the no-slip bound's arrays (sized only with beads)
  std::int64_t no_slip_bounded_ = 0; ///< fluid particle-steps bounded so far (this process)
  ForceAlternation alternation_;
  std::vector<Vec3> bead_forces_; ///< the fluid's force on each body after the walls
  double dt_ = 0.0;
  double time_ = 0.0;
  std::int64_t step_ = 0;
};

} // namespace magsph
