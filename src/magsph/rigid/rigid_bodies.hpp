#pragma once
/// \file rigid_bodies.hpp
/// Rigid bodies made of boundary particles (paper §II B): the walls and the beads. A body owns
/// one or more surfaces (planes, spheres) and the boundary particles inside them, stored by
/// their offsets in the body frame so that they follow the rigid motion exactly. Mass and
/// inertia are analytic (spheres: M = rho_s 4 pi a^3 / 3, I = 2/5 M a^2, with the parallel
/// axis theorem for clusters), never summed from particles. Force and torque are the sums of
/// eq. (3). Free bodies are advanced by velocity Verlet with the orientation a unit quaternion.

#include <Eigen/Geometry>

#include <cstdint>
#include <span>
#include <vector>

#include "magsph/core/body.hpp"
#include "magsph/core/box.hpp"
#include "magsph/core/params.hpp"
#include "magsph/core/particle_store.hpp"
#include "magsph/core/reference_shear.hpp"

namespace magsph {

struct RigidBody {
  Motion motion = Motion::Driven;
  Vec3 position{}; ///< centre of mass R [L] (wrapped in periodic directions)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity(); ///< body -> space
  Vec3 velocity{};                                                 ///< V [L T^-1]
  Vec3 angular_velocity{};                                         ///< Omega [T^-1] (space frame)
  Vec3 angular_momentum{}; ///< L = I Omega [M L^2 T^-1] (space frame; free bodies)
  double mass = 0.0;       ///< [M]; 0 for walls (they are always driven)
  Eigen::Matrix3d inertia_body = Eigen::Matrix3d::Zero(); ///< about R, body frame [M L^2]
  Vec3 force{};                      ///< from the fluid at the last force evaluation [M L T^-2]
  Vec3 torque{};                     ///< about R [M L^2 T^-2]
  Vec3 external_force{};             ///< e.g. the body-force (pressure-gradient) share [M L T^-2]
  std::vector<int> surfaces;         ///< indices into the surface list
  std::vector<Vec3> surface_offsets; ///< sphere centres in the body frame [L]
  double extent = 0.0;               ///< largest |offset| of its particles [L]
};

class RigidBodies {
public:
  /// Adds a body; returns its index.
  int add(RigidBody body);
  /// Attaches boundary particle \p i (already in the store, surface set) to body \p b.
  void attach(int b, std::size_t i, const Vec3& position, const Box& box);

  std::span<RigidBody> bodies() noexcept { return bodies_; }
  std::span<const RigidBody> bodies() const noexcept { return bodies_; }
  int body_of_surface(int s) const { return surface_body_.at(s); }
  /// Particle indices of body b.
  std::span<const std::uint32_t> particles(int b) const { return members_.at(b); }
  /// Follows a reordering of the store: a particle in slot i moves to slot new_slot[i].
  void renumber(std::span<const std::uint32_t> new_slot);
  /// Registers surface s as belonging to body b.
  void own_surface(int b, int s);

  /// Sums the pair forces on each body's particles into force and torque (eq. 3).
  void gather(const ParticleStore& s, double particle_mass);
  /// V += dt/2 (F + F_ext)/M and L += dt/2 T for free bodies (Omega from L).
  void kick(double half_dt);
  /// R += dt V and q <- rotation(Omega dt) q for free and driven bodies.
  void drift(double dt, const Box& box);
  /// Puts every boundary particle at R + q offset with the rigid velocity, and updates the
  /// surfaces (sphere centres, velocities, centre of rotation) that the no-slip rule reads.
  void place(ParticleStore& s, std::span<BodyGeometry> surfaces, const Box& box) const;
  /// Sets a free body's velocity and angular momentum (Omega follows from L); the pair
  /// splitting of the lubrication writes its result back this way.
  void set_momenta(int b, const Vec3& velocity, const Vec3& angular_momentum);
  /// Upper bound of the distance any boundary particle moves in one step of dt beyond the
  /// reference motion \p u (none by default: the whole distance), over the bodies from
  /// \p first on (the ones before it move with u exactly: the walls that define it).
  double max_displacement(double dt, const ReferenceShear& u = {},
                          std::size_t first = 0) const noexcept;

  std::size_t size() const noexcept { return bodies_.size(); }

private:
  void update_angular_velocity(RigidBody& b) const;

  std::vector<RigidBody> bodies_;
  std::vector<std::vector<std::uint32_t>> members_; ///< particles per body
  std::vector<std::vector<Vec3>> offsets_;          ///< body-frame offsets per body
  std::vector<int> surface_body_;
};

/// Eigen <-> Vec3.
inline Eigen::Vector3d to_eigen(const Vec3& v) {
  return {v.x, v.y, v.z};
}
inline Vec3 to_vec3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

} // namespace magsph
