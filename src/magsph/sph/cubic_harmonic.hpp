#pragma once
/// \file cubic_harmonic.hpp
/// The cubic harmonic of degree four, K4(e) = e_x^4 + e_y^4 + e_z^4 - 3/5 for e = r/|r|: the
/// lowest angular function with the symmetry of the simple cubic lattice, zero on average over
/// directions. Weighting the viscous pair term of eq. (1) by 1 + w K4(e_ij) removes the cubic
/// anisotropy of the lattice's fourth kernel moment (docs/MODEL.md, "Lattice anisotropy").

namespace magsph {

/// K4 of the direction of (x, y, z), given 1/r^2 = 1/(x^2 + y^2 + z^2).
[[nodiscard]] constexpr double cubic_harmonic(double x, double y, double z,
                                              double inv_r2) noexcept {
  const double x2 = x * x * inv_r2, y2 = y * y * inv_r2, z2 = z * z * inv_r2;
  return x2 * x2 + y2 * y2 + z2 * z2 - 0.6;
}

} // namespace magsph
