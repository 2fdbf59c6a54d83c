#pragma once
/// \file box.hpp
/// The computational box: [0, L) in each direction, periodic in x and y always and in z for a
/// fully periodic box. With walls, z runs over the fluid gap [0, Lz] plus the wall layers
/// beyond it; z is then not periodic. Axes (DESIGN.md §1): x flow, y vorticity, z gradient.

#include <array>
#include <cmath>

#include "magsph/core/vec3.hpp"

namespace magsph {

class Box {
public:
  Box() = default;
  /// \param length box lengths [L]; \param periodic which directions wrap
  Box(const Vec3& length, std::array<bool, 3> periodic) noexcept
      : length_(length), periodic_(periodic) {
    for (int k = 0; k < 3; ++k)
      inv_length_[k] = periodic_[k] ? 1.0 / length_[k] : 0.0;
  }

  const Vec3& length() const noexcept { return length_; }
  /// 1/L in the periodic directions, 0 in the others (the factors of min_image).
  const Vec3& inverse_length() const noexcept { return inv_length_; }
  bool periodic(int k) const noexcept { return periodic_[k]; }

  /// The minimum-image separation a - b. Exact for |a - b| < 1.5 L in periodic directions,
  /// which holds for wrapped positions.
  Vec3 separation(const Vec3& a, const Vec3& b) const noexcept {
    Vec3 d = a - b;
    for (int k = 0; k < 3; ++k) {
      if (!periodic_[k])
        continue;
      const double l = length_[k];
      if (d[k] > 0.5 * l)
        d[k] -= l;
      else if (d[k] < -0.5 * l)
        d[k] += l;
    }
    return d;
  }

  /// The same minimum image without a branch (one rounding per component), for vectorised
  /// pair loops: d - L nearbyint(d / L) in the periodic directions, d in the others.
  Vec3 min_image(Vec3 d) const noexcept {
    d.x -= length_.x * std::nearbyint(d.x * inv_length_.x);
    d.y -= length_.y * std::nearbyint(d.y * inv_length_.y);
    d.z -= length_.z * std::nearbyint(d.z * inv_length_.z);
    return d;
  }
  /// Maps a position back into [0, L) in the periodic directions.
  Vec3 wrap(Vec3 x) const noexcept {
    for (int k = 0; k < 3; ++k) {
      if (!periodic_[k])
        continue;
      const double l = length_[k];
      if (x[k] >= l)
        x[k] -= l * std::floor(x[k] / l);
      else if (x[k] < 0.0)
        x[k] -= l * std::floor(x[k] / l);
      if (x[k] >= l)
        x[k] = 0.0; // round-off of -tiny + l
    }
    return x;
  }

  double volume() const noexcept { return length_.x * length_.y * length_.z; }

private:
  Vec3 length_{1.0, 1.0, 1.0};
  Vec3 inv_length_{1.0, 1.0, 1.0};
  std::array<bool, 3> periodic_{true, true, true};
};

} // namespace magsph
