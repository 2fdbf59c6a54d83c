#include "magsph/setup/lattice_builder.hpp"

#include <cstdint>
#include <random>

#include "magsph/setup/bead_builder.hpp"

namespace magsph {
namespace {

/// A wall as a driven rigid body with one plane surface.
void add_wall(InitialState& s, int index, double z0, double normal_z, double speed) {
  BodyGeometry plane;
  plane.origin = {0.0, 0.0, z0};
  plane.normal = {0.0, 0.0, normal_z};
  plane.velocity = {speed, 0.0, 0.0};
  s.surfaces.push_back(plane);
  RigidBody wall;
  wall.motion = Motion::Driven;
  wall.position = plane.origin;
  wall.velocity = plane.velocity;
  wall.surfaces = {index};
  wall.surface_offsets = {Vec3{}};
  const int b = s.bodies.add(wall);
  s.bodies.own_surface(b, index);
}

/// Moves each fluid particle off its site by a uniform random amount in [-jitter dx, jitter dx]
/// per component, unless that would bring it within dx/4 of a surface (a wall or a bead).
void jitter_fluid(double jitter, std::uint64_t seed, double dx, InitialState& s) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> shift(-jitter * dx, jitter * dx);
  ParticleStore& q = s.particles;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Vec3 moved = s.box.wrap(q.x[i] + Vec3{shift(rng), shift(rng), shift(rng)});
    if (q.kind[i] != Kind::Fluid)
      continue;
    bool clear = true;
    for (const BodyGeometry& b : s.surfaces)
      clear = clear && b.outside_distance(s.box.separation(moved, b.origin)) >= 0.25 * dx;
    if (clear)
      q.x[i] = moved;
  }
}

} // namespace

InitialState build_lattice(const SimulationParams& p, const DerivedQuantities& q) {
  InitialState s;
  const bool walls = p.box.kind == BoxParams::Kind::Walls;
  const double dx = p.fluid.dx;
  s.box = Box({p.box.lx, p.box.ly, p.box.lz}, {true, true, !walls});
  s.particles.reserve(static_cast<std::size_t>(q.fluid_particles + q.boundary_particles));

  const double u = 0.5 * p.flow.shear_rate * p.box.lz;
  if (walls) {
    add_wall(s, kBottomWall, 0.0, 1.0, -u);
    add_wall(s, kTopWall, p.box.lz, -1.0, u);
  }
  const bool shear_start = p.flow.initial == FlowParams::Initial::Shear;

  // Layer k of the whole column: negative k below the bottom wall, k >= nz above the top one.
  const int k_lo = walls ? -q.wall_layers : 0;
  const int k_hi = walls ? q.nz + q.wall_layers : q.nz;
  for (int k = k_lo; k < k_hi; ++k) {
    const double z = (k + 0.5) * dx;
    const bool below = k < 0, above = k >= q.nz;
    for (int j = 0; j < q.ny; ++j)
      for (int i = 0; i < q.nx; ++i) {
        const Vec3 x{(i + 0.5) * dx, (j + 0.5) * dx, z};
        if (below || above) {
          const int wall = below ? kBottomWall : kTopWall;
          const double depth = below ? -z : z - p.box.lz;
          const std::size_t slot =
              s.particles.add(x, s.surfaces[wall].velocity, Kind::Boundary, wall, depth);
          s.bodies.attach(wall, slot, x, s.box);
        } else {
          const Vec3 v =
              shear_start ? Vec3{p.flow.shear_rate * (z - 0.5 * p.box.lz), 0, 0} : Vec3{};
          s.particles.add(x, v, Kind::Fluid, kNoSurface, 0.0);
        }
      }
  }
  add_beads(p, s);
  if (p.flow.jitter > 0.0)
    jitter_fluid(p.flow.jitter, p.flow.jitter_seed, dx, s);
  return s;
}

} // namespace magsph
