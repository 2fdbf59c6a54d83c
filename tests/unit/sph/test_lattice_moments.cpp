// The cubic harmonic K4 and the fourth kernel moments of the simple cubic lattice that set the
// anisotropy of the viscous term of eq. (1) (docs/MODEL.md, "Lattice anisotropy").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "magsph/setup/derived.hpp"
#include "magsph/sph/cubic_harmonic.hpp"

namespace magsph {
namespace {

TEST(CubicHarmonic, ValuesAlongTheLatticeSymmetryAxes) {
  EXPECT_NEAR(cubic_harmonic(2.0, 0.0, 0.0, 0.25), 0.4, 1e-15);
  EXPECT_NEAR(cubic_harmonic(0.0, -3.0, 0.0, 1.0 / 9.0), 0.4, 1e-15);
  EXPECT_NEAR(cubic_harmonic(1.0, 1.0, 0.0, 0.5), 0.5 - 0.6, 1e-15);
  EXPECT_NEAR(cubic_harmonic(1.0, -1.0, 1.0, 1.0 / 3.0), 1.0 / 3.0 - 0.6, 1e-15);
}

TEST(CubicHarmonic, AveragesToZeroOverDirections) {
  // Midpoint rule in (cos theta, phi), which integrates smooth functions on the sphere fast.
  const int n = 400;
  double sum = 0.0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double c = -1.0 + (a + 0.5) * 2.0 / n, s = std::sqrt(1.0 - c * c);
      const double phi = (b + 0.5) * 2.0 * std::numbers::pi / n;
      sum += cubic_harmonic(s * std::cos(phi), s * std::sin(phi), c, 1.0);
    }
  EXPECT_NEAR(sum / (n * n), 0.0, 1e-5);
}

TEST(LatticeMoments, TheLiteralViscousTermIsAnisotropicAtHEqualsDx) {
  // Sum K x^4 = 1.224 * 3 sum K x^2 z^2 at h = dx (isotropy needs 1): a shear wave along a face
  // diagonal decays 1.337 times as fast as one along an axis. Wider kernels average it out.
  EXPECT_NEAR(lattice_shear_anisotropy(1.0), 1.33671, 1e-4);
  EXPECT_NEAR(lattice_shear_anisotropy(1.5), 1.04, 1e-2);
  EXPECT_NEAR(lattice_shear_anisotropy(2.0), 1.0094, 1e-3);
}

TEST(LatticeMoments, TheIsotropyWeightMakesTheFourthMomentIsotropic) {
  for (const double h : {1.0, 1.2, 1.5}) {
    const double w = lattice_isotropy_weight(h);
    EXPECT_NEAR(lattice_shear_anisotropy(h, w), 1.0, 1e-12) << "h/dx = " << h;
  }
  EXPECT_NEAR(lattice_isotropy_weight(1.0), -0.709073, 1e-5);
  // The weight changes the axis shear moment of the lattice at rest by sum K w x^2 z^2 / sum
  // K x^2 z^2 = 1.0965 (a uniform factor, which the lattice viscosity correction absorbs).
  const double w = lattice_isotropy_weight(1.0);
  EXPECT_NEAR(lattice_shear_moment(1.0, false, w) / lattice_shear_moment(1.0, false), 1.096483,
              1e-5);
  EXPECT_NEAR(lattice_shear_moment(1.0, false, 0.0), 0.8822, 1e-4);
}

} // namespace
} // namespace magsph
