#pragma once
/// \file body.hpp
/// The rigid bodies that boundary particles belong to, reduced to what the no-slip condition
/// needs: the distance of a fluid particle outside the surface and the rigid velocity of the
/// surface point nearest to it (DESIGN.md §1, "No-slip").

#include <algorithm>
#include <cstdint>

#include "magsph/core/vec3.hpp"

namespace magsph {

struct BodyGeometry {
  enum class Shape : std::uint8_t { Plane, Sphere };
  Shape shape = Shape::Plane;
  Vec3 origin{};           ///< plane: a point of the surface; sphere: the centre [L]
  Vec3 normal{};           ///< plane: unit normal pointing into the fluid
  double radius = 0.0;     ///< sphere radius [L]
  Vec3 velocity{};         ///< velocity of the body's centre of rotation [L T^-1]
  Vec3 angular_velocity{}; ///< [T^-1] (spheres)
  Vec3 center_offset{};    ///< sphere centre minus the body's centre of rotation [L]

  /// Distance of x outside the surface (negative inside). \p sep_to_origin is the
  /// minimum-image x - origin.
  double outside_distance(const Vec3& sep_to_origin) const noexcept {
    if (shape == Shape::Plane)
      return dot(sep_to_origin, normal);
    return norm(sep_to_origin) - radius;
  }

  /// Distance of a boundary particle behind the tangent plane at the surface point nearest to
  /// a fluid particle (Morris, Fox & Zhu 1997): for a sphere a - (x_j - c).n_i, with n_i the
  /// outward normal towards the fluid particle; for a plane the particle's stored depth.
  /// \p sep_i and \p sep_j are the minimum-image x_i - origin and x_j - origin.
  double depth_behind_tangent(const Vec3& sep_i, const Vec3& sep_j,
                              double stored_depth) const noexcept {
    if (shape == Shape::Plane)
      return stored_depth;
    const double r = norm(sep_i);
    return r > 0.0 ? radius - dot(sep_j, sep_i) / r : stored_depth;
  }

  /// Rigid velocity of the body extended to x (V + Omega x r): the motion that the fluid at x
  /// would have if it moved with the body.
  Vec3 rigid_velocity(const Vec3& sep_to_origin) const noexcept {
    if (shape == Shape::Plane)
      return velocity;
    return velocity + cross(angular_velocity, center_offset + sep_to_origin);
  }

  /// Rigid velocity of the surface point nearest to x.
  Vec3 surface_velocity(const Vec3& sep_to_origin) const noexcept {
    if (shape == Shape::Plane)
      return velocity;
    const double r = norm(sep_to_origin);
    const Vec3 arm = r > 0.0 ? sep_to_origin * (radius / r) : Vec3{};
    return velocity + cross(angular_velocity, center_offset + arm);
  }
};

/// Morris (1997) artificial velocity of boundary particle j seen by fluid particle i (and
/// no_slip_ratio the capped ratio d_j/d_i in it):
/// v_j* = u_s - (d_j/d_i)(v_i - u_s), with d_j/d_i capped at \p max_ratio (a cap of r gives
/// v_i - v_j* <= (1 + r)(v_i - u_s); the default r = 1 is discussed in docs/MODEL.md).
inline double no_slip_ratio(double d_i, double d_j, double max_ratio) noexcept {
  return d_i * max_ratio > d_j ? d_j / d_i : max_ratio;
}
inline Vec3 no_slip_velocity(const Vec3& v_i, const Vec3& u_s, double d_i, double d_j,
                             double max_ratio) noexcept {
  return u_s - no_slip_ratio(d_i, d_j, max_ratio) * (v_i - u_s);
}

} // namespace magsph
