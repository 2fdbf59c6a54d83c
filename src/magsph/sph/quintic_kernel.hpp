#pragma once
/// \file quintic_kernel.hpp
/// The quintic spline kernel of Morris, Fox & Zhu (J. Comput. Phys. 136, 214, 1997), with
/// compact support r_cut = 3h (DESIGN.md §1). With q = r/h:
///   W = sigma [(3-q)^5 - 6(2-q)^5 + 15(1-q)^5]   0 <= q < 1
///   W = sigma [(3-q)^5 - 6(2-q)^5]               1 <= q < 2
///   W = sigma (3-q)^5                            2 <= q < 3
/// sigma = 1/(120 pi h^3) in 3D. W has units [L^-3]; dW/dr has units [L^-4].

#include <numbers>

namespace magsph {

class QuinticKernel {
public:
  /// \param h smoothing length [L]
  explicit constexpr QuinticKernel(double h) noexcept
      : h_(h), inv_h_(1.0 / h), sigma_(1.0 / (120.0 * std::numbers::pi * h * h * h)) {}

  constexpr double h() const noexcept { return h_; }
  constexpr double cutoff() const noexcept { return 3.0 * h_; }
  /// The normalisation sigma = 1/(120 pi h^3) [L^-3].
  constexpr double sigma() const noexcept { return sigma_; }

  /// W(r) [L^-3]
  [[gnu::always_inline]] constexpr double value(double r) const noexcept {
    const double q = r * inv_h_;
    const double a = pos(3.0 - q), b = pos(2.0 - q), c = pos(1.0 - q);
    return sigma_ * (pow5(a) - 6.0 * pow5(b) + 15.0 * pow5(c));
  }

  /// dW/dr [L^-4] (negative inside the support).
  [[gnu::always_inline]] constexpr double derivative(double r) const noexcept {
    const double q = r * inv_h_;
    const double a = pos(3.0 - q), b = pos(2.0 - q), c = pos(1.0 - q);
    return -5.0 * sigma_ * inv_h_ * (pow4(a) - 6.0 * pow4(b) + 15.0 * pow4(c));
  }

  /// W(0), the self contribution to the number density.
  constexpr double self_value() const noexcept { return value(0.0); }

private:
  // max(t, 0) written so that it compiles to one branch-free instruction.
  static constexpr double pos(double t) noexcept { return t < 0.0 ? 0.0 : t; }
  static constexpr double pow4(double t) noexcept { return (t * t) * (t * t); }
  static constexpr double pow5(double t) noexcept { return pow4(t) * t; }

  double h_, inv_h_, sigma_;
};

} // namespace magsph
