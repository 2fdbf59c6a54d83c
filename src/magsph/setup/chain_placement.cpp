#include "magsph/setup/chain_placement.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <random>

#include "magsph/core/box.hpp"
#include "magsph/core/error.hpp"

namespace magsph {
namespace {

/// Uniform in [0, 1) from the top 53 bits (std::uniform_real_distribution is not specified
/// bit for bit).
double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Vec3 random_direction(RandomChainsSpec::Orientation o, std::mt19937_64& rng) {
  using O = RandomChainsSpec::Orientation;
  const double psi = std::numbers::pi * uniform(rng); // a chain is headless: [0, pi) suffices
  switch (o) {
  case O::AlongX:
    return {1.0, 0.0, 0.0};
  case O::PlaneXZ:
    return {std::cos(psi), 0.0, std::sin(psi)};
  case O::PlaneXY:
    return {std::cos(psi), std::sin(psi), 0.0};
  case O::PlaneYZ:
    return {0.0, std::cos(psi), std::sin(psi)};
  case O::Any:
    break;
  }
  const double z = 2.0 * uniform(rng) - 1.0, phi = 2.0 * std::numbers::pi * uniform(rng);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

/// The box the chains go into: periodic in x and y, and in z unless there are walls.
Box placement_box(const BoxParams& box) {
  return Box({box.lx, box.ly, box.lz}, {true, true, box.kind != BoxParams::Kind::Walls});
}

double distance(const Box& box, const Vec3& a, const Vec3& b) {
  return norm(box.min_image(a - b));
}

bool fits(const std::vector<Vec3>& chain, const std::vector<Vec3>& placed, const Box& g, double a,
          double clearance) {
  const double contact = 2.0 * a + clearance;
  for (const Vec3& b : chain) {
    if (!g.periodic(2) && (b.z - a < clearance || b.z + a > g.length().z - clearance))
      return false;
    for (const Vec3& other : placed)
      if (distance(g, b, other) < contact)
        return false;
  }
  // Its own periodic images: a pair whose nearest image is nearer than the pair itself.
  for (std::size_t i = 0; i < chain.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const double image = distance(g, chain[i], chain[j]);
      if (image < norm(chain[i] - chain[j]) - 1e-9 * a && image < contact)
        return false;
    }
  return true;
}

/// The axis normal to a turning plane: 1 (y) for xz, 2 (z) for xy, 0 (x) for yz.
int normal_axis(RandomChainsSpec::TurningPlane plane) {
  using P = RandomChainsSpec::TurningPlane;
  return plane == P::XZ ? 1 : plane == P::XY ? 2 : 0;
}

/// Whether chain \p c keeps its clearance however it turns in the plane with normal \p axis and
/// however the flow carries it along that plane: its bead centres sweep the disk of radius
/// rho = (beads - 1) spacing / 2 about its centre, so it needs a bead diameter and the
/// clearance between its plane and every placed chain's (minimum image), its own images
/// across the disk in the plane's periodic directions, and the walls across the disk when the
/// plane holds z.
bool turns_clear(const ChainSpec& c, const std::vector<ChainSpec>& placed, const Box& g, int axis,
                 double a, double clearance) {
  const double rho = 0.5 * (c.count - 1) * c.spacing, contact = 2.0 * a + clearance;
  for (int d = 0; d < 3; ++d) {
    if (!g.periodic(d))
      continue;
    const double l = g.length()[d];
    if (d == axis ? l < contact : l - 2.0 * rho < contact)
      return false; // its own image, one box length away
  }
  if (!g.periodic(2) && axis != 2) { // the plane holds z: the walls
    const double z = c.center.z, reach = rho + a;
    if (z - reach < clearance || z + reach > g.length().z - clearance)
      return false;
  }
  for (const ChainSpec& other : placed)
    if (std::abs(g.min_image(c.center - other.center)[axis]) < contact)
      return false;
  return true;
}

} // namespace

std::vector<Vec3> chain_bead_centres(const ChainSpec& c) {
  std::vector<Vec3> out;
  for (int i = 0; i < c.count; ++i)
    out.push_back(c.center + c.direction * ((i - 0.5 * (c.count - 1)) * c.spacing));
  return out;
}

std::vector<BeadSpec> chain_beads(const ChainSpec& c, int id) {
  std::vector<BeadSpec> out;
  for (const Vec3& centre : chain_bead_centres(c)) {
    BeadSpec b;
    b.center = centre;
    b.radius = c.radius;
    b.motion = c.motion;
    b.rigid_group = c.rigid ? id : -1;
    b.chain = id;
    out.push_back(b);
  }
  return out;
}

std::vector<ChainSpec> place_random_chains(const RandomChainsSpec& spec, const BoxParams& box) {
  const Box g = placement_box(box);
  const double a = spec.radius, clearance = spec.clearance * spec.radius;
  std::mt19937_64 rng(spec.seed);
  std::vector<ChainSpec> chains;
  std::vector<Vec3> placed;
  for (int k = 0; k < spec.chains; ++k) {
    bool done = false;
    for (int attempt = 0; attempt < spec.max_attempts && !done; ++attempt) {
      ChainSpec c;
      c.count = spec.beads;
      c.spacing = spec.spacing;
      c.radius = spec.radius;
      c.rigid = spec.rigid;
      const Vec3& l = g.length();
      c.center = {uniform(rng) * l.x, uniform(rng) * l.y, uniform(rng) * l.z};
      c.direction = random_direction(spec.orientation, rng);
      std::vector<Vec3> beads = chain_bead_centres(c);
      if (!fits(beads, placed, g, a, clearance))
        continue;
      if (spec.turning_plane != RandomChainsSpec::TurningPlane::None &&
          !turns_clear(c, chains, g, normal_axis(spec.turning_plane), a, clearance))
        continue;
      placed.insert(placed.end(), beads.begin(), beads.end());
      chains.push_back(c);
      done = true;
    }
    if (!done)
      throw SetupError(fmt::format(
          "cannot place chain {} of {} ({} beads, spacing {:.6g}, "
          "clearance {:.6g}a{}) in the {:.6g} x {:.6g} x {:.6g} box: "
          "{} random tries failed",
          k + 1, spec.chains, spec.beads, spec.spacing, spec.clearance,
          spec.turning_plane == RandomChainsSpec::TurningPlane::None ? "" : ", clear as they turn",
          box.lx, box.ly, box.lz, spec.max_attempts));
  }
  return chains;
}

} // namespace magsph
