#pragma once
/// \file reference_shear.hpp
/// The shear of two sliding walls, as the reference motion against which the neighbour list's
/// skin is spent (neighbour/verlet_list.hpp). Between walls at s = x.n = s_low and s_high moving
/// tangentially at u_low and u_high, the reference velocity is
///   u(x) = u_low + (u_high - u_low) clamp((x.n - s_low)/(s_high - s_low), 0, 1),
/// tangential and a function of x.n alone, with |u(x) - u(y)| <= rate |x.n - y.n|. The wall
/// particles move with it exactly, the fluid of a Couette flow nearly; what a particle moves
/// beyond it is its deviation. Neighbours drift apart under u only as fast as their distance
/// along n allows (rate r_cut for a pair within the cut-off), not at the walls' speed, so a
/// list whose skin is charged with the deviations and this relative shear (VerletList::stale)
/// is rebuilt far less often in a sheared cell, and is as safe.

#include <algorithm>
#include <cmath>

#include "magsph/core/body.hpp"
#include "magsph/core/vec3.hpp"

namespace magsph {

struct ReferenceShear {
  Vec3 normal{0.0, 0.0, 1.0}; ///< n, from the low wall into the fluid
  double s_low = 0.0, s_high = 1.0;
  Vec3 u_low{}, u_high{};
  double rate = 0.0; ///< |u_high - u_low| / (s_high - s_low) [T^-1]
  /// Whether two walls define u (between() accepted them): their particles then move with it
  /// exactly. Otherwise u = 0 and every particle's deviation is its whole motion.
  bool from_walls = false;

  /// u(x) [L T^-1]; zero everywhere when rate is 0 and the walls are at rest.
  Vec3 velocity(const Vec3& x) const noexcept {
    const double f = std::clamp((dot(x, normal) - s_low) / (s_high - s_low), 0.0, 1.0);
    return u_low + (u_high - u_low) * f;
  }

  /// A bound on |Omega x r - (u(R + r) - u(R))| / |r| for every r and R: how fast a point of a
  /// body turning at \p omega leaves the reference motion, per unit distance from the body's
  /// centre. The difference is M r with M = [Omega]x - lambda rate s n^T (s the direction of
  /// u_high - u_low, lambda in [0, 1] where the clamp of u cuts in), whose norm is convex in
  /// lambda: at most max(|Omega|, min(|Omega| + rate, |M(1)|_F)), with the Frobenius norm
  /// |M(1)|_F^2 = 2|Omega|^2 + rate^2 - 2 rate Omega.(n x s). For a body turning with the
  /// vorticity at rate/2 that is rate/sqrt(2), not the 3 rate/2 of |Omega| + rate.
  double spin_deviation_rate(const Vec3& omega) const noexcept {
    const double w = norm(omega);
    if (!(rate > 0.0))
      return w;
    const Vec3 du = u_high - u_low;
    const Vec3 s = du * (1.0 / norm(du));
    const double frobenius2 = 2.0 * w * w + rate * rate - 2.0 * rate * dot(omega, cross(normal, s));
    return std::max(w, std::min(w + rate, std::sqrt(std::max(frobenius2, 0.0))));
  }

  /// The reference of two planes: parallel, facing each other, each moving within its plane.
  /// Anything else (a wall moving along its normal, planes at an angle) gives no reference
  /// (rate 0, u = 0, from_walls false), and the list falls back to the particles' whole
  /// displacement, the walls' included.
  static ReferenceShear between(const BodyGeometry& low, const BodyGeometry& high) noexcept {
    ReferenceShear r;
    constexpr double kTolerance = 1e-12;
    const bool planes =
        low.shape == BodyGeometry::Shape::Plane && high.shape == BodyGeometry::Shape::Plane;
    const Vec3 n = low.normal;
    const double gap = dot(high.origin - low.origin, n);
    const double scale = std::max(norm(low.velocity), norm(high.velocity));
    if (!planes || norm(n + high.normal) > kTolerance || !(gap > 0.0) ||
        std::abs(dot(low.velocity, n)) > kTolerance * scale ||
        std::abs(dot(high.velocity, n)) > kTolerance * scale)
      return r;
    r.normal = n;
    r.s_low = dot(low.origin, n);
    r.s_high = dot(high.origin, n);
    r.u_low = low.velocity;
    r.u_high = high.velocity;
    r.rate = norm(high.velocity - low.velocity) / gap;
    r.from_walls = true;
    return r;
  }
};

} // namespace magsph
