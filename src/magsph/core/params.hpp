#pragma once
/// \file params.hpp
/// Every input parameter of a simulation, in simulation units, with the defaults of
/// DESIGN.md. The config loader fills this struct; the builders derive everything else.
/// Units: any consistent set (the paper's: bead radius a = 1, rho0 = 1); [L] length,
/// [M] mass, [T] time.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "magsph/core/vec3.hpp"

namespace magsph {

/// Geometry of the computational box (DESIGN.md §1, "Flow and field").
struct BoxParams {
  enum class Kind { Walls, Periodic };
  Kind kind = Kind::Walls; ///< walls at z = 0 and z = Lz, or periodic in all three directions
  double lx = 3.0;         ///< [L] box length along x (flow), an integer multiple of dx
  double ly = 3.0;         ///< [L] box length along y (vorticity)
  double lz = 6.0;         ///< [L] gap between the wall surfaces along z (velocity gradient)
};

/// The weakly compressible SPH fluid (paper §II A, eqs. 1-2).
struct FluidParams {
  double dx = 0.3;        ///< [L] lattice spacing Delta r
  double h_over_dx = 1.0; ///< smoothing length h in units of dx; r_cut = 3h
  double rho0 = 1.0;      ///< [M L^-3] reference density
  double eta0 = 0.5;      ///< [M L^-1 T^-1] dynamic viscosity
  /// [L T^-1] c_s; default: the larger of reference velocity / max_mach and 2 eta0/(rho0 h),
  /// the stiffest EOS that does not shorten the viscous time step (docs/MODEL.md)
  std::optional<double> sound_speed;
  double gamma = 7.0;           ///< EOS exponent
  double rho_ref_factor = 0.99; ///< rho_ref = rho_ref_factor * rho0
  double max_mach = 0.1;        ///< c_s default: reference velocity / max_mach
  /// Divide the viscous coefficient by the shear moment of the initial simple cubic lattice
  /// (0.882 at h = dx), so that the SPH shear viscosity of the lattice equals eta0
  /// (docs/MODEL.md, "Lattice viscosity"). false: the literal eq. (1).
  bool lattice_viscosity_correction = true;
  /// Weight the viscous pair term by 1 + w K4(e_ij), the cubic harmonic, with w chosen so that
  /// the lattice at rest has the same shear viscosity along its axes and its diagonals (the
  /// literal eq. (1) at h = dx: 34% apart); docs/MODEL.md, "Lattice anisotropy".
  bool isotropic_viscosity = false;
  /// Cap of d_j/d_i in the Morris no-slip velocity. DESIGN.md §1 proposes 0.5; with it the
  /// walls slip by O(dx) (1.6% of U at Lz/dx = 20), with 1.0 by 0.05% (docs/MODEL.md).
  double no_slip_max_ratio = 1.0;
  /// Morris no-slip for moving bodies: true extrapolates the fluid velocity's deviation from
  /// the body's rigid motion V + Omega x r (so a rigidly co-rotating fluid feels no stress);
  /// false, the literal rule, its velocity relative to the nearest surface point.
  bool no_slip_rigid = true;
  /// Bound each fluid particle's viscous coupling to the bodies where a step could not resolve
  /// it, a particle caught in a gap narrower than dx (docs/MODEL.md, "The no-slip coupling's
  /// bound").
  bool no_slip_bound = true;
  /// Boundary particles of different bodies (bead-bead, bead-wall) push each other with the
  /// fluid's rest pressure p(rho_rest), the push of the fluid they keep out of the gap;
  /// without it a uniform pressure presses touching beads together (docs/MODEL.md, "Background
  /// pressure between bodies").
  bool body_background_pressure = true;
  /// Particle shifting coefficient A in [0, 1]: after each step every fluid particle moves by
  /// -A h^2 grad C_i, down the gradient of the particle concentration, which keeps the
  /// arrangement uniform under stirring (docs/MODEL.md, "Particle shifting").
  /// 0: off, the paper's fluid.
  double shifting = 0.0;
  /// How a fluid particle's number density is found: summed over its neighbours at every
  /// step (eq. (1)'s d_i = sum_j W_ij, the paper's), or integrated by the continuity equation
  /// dd_i/dt = sum_j (v_i - v_j) . grad_i W_ij from the force pass, one pair pass a step
  /// instead of two (docs/MODEL.md, "Density by continuity"). Boundary particles' densities
  /// are summed in either case.
  enum class Density { Summation, Continuity };
  Density density = Density::Summation;
};

/// Driving of the flow.
struct FlowParams {
  enum class Initial { Rest, Shear };
  /// Initial fluid velocity: at rest, or the undisturbed shear u_x = gamma_dot (z - Lz/2)
  /// (free beads then start with the local velocity and spin gamma_dot/2 about +y).
  Initial initial = Initial::Rest;
  double shear_rate = 0.0;         ///< [T^-1] gamma_dot; walls move at -+U, U = gamma_dot Lz / 2
  Vec3 body_force{};               ///< [L T^-2] uniform acceleration on the fluid (Poiseuille)
  double reference_velocity = 0.0; ///< [L T^-1] extra velocity scale for the c_s default
  /// Fluid particles start displaced from their lattice sites by up to jitter * dx per
  /// component (uniform, from jitter_seed): a disordered fluid, as a sheared suspension's
  /// becomes.
  double jitter = 0.0;
  /// Seed of the jitter's generator (std::mt19937_64): another seed, another initial state of
  /// the same disorder (realisations of one case).
  std::uint64_t jitter_seed = 1;
};

/// How a rigid body moves (DESIGN.md §1, "Solids").
enum class Motion { Free, Fixed, Driven };

/// One spherical bead (paper §II B): the lattice sites with |r - center| < radius become its
/// boundary particles.
struct BeadSpec {
  Vec3 center{};       ///< [L]
  double radius = 1.0; ///< a [L]
  Motion motion = Motion::Free;
  Vec3 velocity{};         ///< [L T^-1] initial (free) or prescribed (driven)
  Vec3 angular_velocity{}; ///< [T^-1] initial (free) or prescribed (driven)
  Vec3 force{};            ///< [M L T^-2] constant applied force (free beads), at the centre
  /// Beads with the same non-negative group form one rigid body (a dumbbell, a rigid chain);
  /// -1: the bead is a body of its own.
  int rigid_group = -1;
  /// Beads with the same non-negative chain id, in the order listed, form one magnetic chain
  /// for the chain diagnostics (orientation, lag, gaps, break-up); -1: not in a chain.
  int chain = -1;
};

/// A straight chain of beads: count beads of one radius, centre-to-centre spacing along
/// direction, centred on center. Expanded into BeadSpecs by the config loader.
struct ChainSpec {
  int count = 7;
  Vec3 center{};
  Vec3 direction{1.0, 0.0, 0.0};
  double spacing = 2.0; ///< [L] centre-to-centre distance
  double radius = 1.0;  ///< [L]
  Motion motion = Motion::Free;
  bool rigid = false; ///< one rigid body instead of free beads
};

struct BeadsParams {
  double density = 1.0; ///< rho_s [M L^-3]; rho0 (neutrally buoyant) unless given
  bool density_given = false;
  std::vector<BeadSpec> beads; ///< every bead, chains expanded
};

/// Lubrication between beads and between a bead and a wall (paper §II C, eqs. 4-5).
/// Gaps are in units of the smaller radius of the pair (the sphere's radius for a wall).
struct LubricationParams {
  bool enabled = true;
  bool walls = true;        ///< also bead-wall pairs (the sphere-plane limit)
  double cutoff_gap = 0.5;  ///< s_c / a: no lubrication at larger gaps
  double min_gap = 1e-3;    ///< s_min / a: the gap is floored here
  bool shifted = true;      ///< subtract the value at s_c so the force vanishes there
  bool implicit = true;     ///< semi-implicit pair splitting; false: explicit (comparison)
  double tolerance = 1e-10; ///< sweeps stop when the largest change is below this (relative)
  int max_sweeps = 50;      ///< at most this many sweeps over the pairs per half step
};

/// Short-range repulsion between beads and between a bead and a wall (paper eq. 6).
struct RepulsionParams {
  bool enabled = true;
  bool walls = true;
  double strength = 0.02115; ///< F_rep [M L T^-2]
  double range = 1e-3;       ///< tau^-1 / a
  double min_gap = 1e-4;     ///< the gap is floored here (/ a), so the force stays finite
};

/// Induced dipoles in a homogeneous field (paper §III, eqs. 7-10; DESIGN.md §1).
struct MagneticParams {
  enum class Field { None, Static, Rotating, Oscillating };
  Field field = Field::None;
  double f0 = 0.0;               ///< F0 of eq. (10) [M L T^-2]
  double omega = 0.0;            ///< omega_H [T^-1] (rotating, oscillating)
  double phase = 0.0;            ///< [rad] at t = 0
  std::string plane = "xz";      ///< plane of a rotating field: "xy", "xz" or "yz"
  int sense = +1;                ///< +1: co-rotating with the shear vorticity (+y), -1: counter
  Vec3 direction{1.0, 0.0, 0.0}; ///< static field direction, oscillating field axis
  double cutoff = 0.0;           ///< [L] pair cut-off radius; 0: all pairs
  double break_gap = 0.5;        ///< a chain is broken where a neighbour gap exceeds this / a
};

/// The config name of a field protocol ("none", "static", "rotating", "oscillating").
inline const char* field_name(MagneticParams::Field f) noexcept {
  switch (f) {
  case MagneticParams::Field::Static:
    return "static";
  case MagneticParams::Field::Rotating:
    return "rotating";
  case MagneticParams::Field::Oscillating:
    return "oscillating";
  case MagneticParams::Field::None:
    break;
  }
  return "none";
}

/// Time integration and its length.
struct TimeParams {
  std::optional<double> dt; ///< [T] time step; default: the stability bound of DESIGN.md §2
  double end_time = 1.0;    ///< [T] simulated time of the run
  double dt_safety = 1.0;   ///< factor (0, 1] applied to the automatic time step
};

/// Neighbour search.
struct NeighbourParams {
  double skin_over_dx = 0.15; ///< Verlet skin in units of dx (0 rebuilds every step)
  /// Steps between reorderings of the particles along a space-filling curve (0: never). At
  /// fixed step numbers, so that a resumed run reorders where the uninterrupted one did.
  std::int64_t reorder_every = 1000;
};

/// Diagnostics and output schedule.
struct OutputParams {
  std::int64_t every = 100; ///< steps between samples of the time series
  int profile_bins = 20;    ///< bins of the v_x(z) velocity profile across the gap
  /// Planes of constant z across which stress_planes.csv splits the fluid's shear stress into
  /// its pressure and viscous parts (walls with shear only; 0: the file is not written).
  int stress_planes = 16;
  /// Also write stress_profile.csv: the split at each of those planes (NaN where a plane is
  /// near a wall or a bead particle), to see how the structure stress varies across the gap.
  bool stress_profile = false;
  double progress_seconds = 5.0;         ///< wall seconds between progress lines on stderr
  std::int64_t checkpoint_every = 10000; ///< steps between checkpoints (0: only at the end)
  /// Wall-clock minutes after which a checkpoint is written whatever the step (0: none on the
  /// clock): what a run killed without warning loses, whatever its rate.
  double checkpoint_minutes = 15.0;
  std::int64_t snapshot_every = 0; ///< steps between HDF5 snapshots (0: none)
  /// Particle fields in each snapshot (position is always written): any of "velocity",
  /// "density", "pressure", "kind", "surface".
  std::vector<std::string> snapshot_fields{"velocity", "density", "pressure", "kind", "surface"};
  int snapshot_compression = 0; ///< gzip level 0..9 of the snapshot datasets
};

/// The whole input of one simulation.
struct SimulationParams {
  BoxParams box;
  FluidParams fluid;
  FlowParams flow;
  TimeParams time;
  NeighbourParams neighbour;
  OutputParams output;
  BeadsParams beads;
  LubricationParams lubrication;
  RepulsionParams repulsion;
  MagneticParams magnetics;
  int threads = 0; ///< OpenMP threads; 0 = the OpenMP default
};

/// Whether a run writes stress_planes.csv: the split is of a wall-sheared fluid's stress, over
/// at least one plane (stress_profile.csv needs it too).
inline bool writes_stress_planes(const SimulationParams& p) noexcept {
  return p.box.kind == BoxParams::Kind::Walls && p.flow.shear_rate != 0.0 &&
         p.output.stress_planes > 0;
}

} // namespace magsph
