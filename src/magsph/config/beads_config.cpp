#include "magsph/config/beads_config.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <vector>

#include "magsph/core/error.hpp"
#include "magsph/setup/chain_placement.hpp"

namespace magsph::detail {
namespace {

/// First rigid-group id and chain id given to [[beads.chain]] chains, above any a user would
/// write.
constexpr int kChainGroupBase = 1 << 20;

Motion read_motion(Section& s) {
  return s.one_of("motion", Motion::Free,
                  {{"free", Motion::Free}, {"fixed", Motion::Fixed}, {"driven", Motion::Driven}});
}

const char* motion_name(Motion m) {
  return m == Motion::Free ? "free" : (m == Motion::Fixed ? "fixed" : "driven");
}

/// Where each expanded bead came from, for the geometric checks.
struct Origin {
  Section* section;
  std::string label; // "beads.bead[0]" or "beads.chain[1] bead 3"
  bool checkable;    // centre and radius valid: the geometric checks apply
};

double min_image(double d, double l, bool periodic) {
  return periodic ? d - l * std::nearbyint(d / l) : d;
}

/// [beads.random_chains]: chains at random places and orientations from a seed, expanded into
/// beads with chain ids after those of the [[beads.chain]] tables.
void add_random_chains(Section& s, SimulationParams& p, int first_chain,
                       std::vector<Origin>& origins) {
  RandomChainsSpec spec;
  spec.chains = s.get("count", spec.chains, in_range(1, 100000));
  spec.beads = s.get("beads", spec.beads, in_range(1, 100000));
  spec.spacing = s.get("spacing", spec.spacing, positive());
  spec.radius = s.get("radius", spec.radius, at_least(p.fluid.dx));
  spec.seed = static_cast<std::uint64_t>(s.get("seed", std::int64_t{1}, non_negative()));
  spec.clearance = s.get("clearance", spec.clearance, non_negative());
  using O = RandomChainsSpec::Orientation;
  spec.orientation = s.one_of("orientation", spec.orientation,
                              {{"xz", O::PlaneXZ},
                               {"xy", O::PlaneXY},
                               {"yz", O::PlaneYZ},
                               {"x", O::AlongX},
                               {"any", O::Any}});
  using P = RandomChainsSpec::TurningPlane;
  spec.turning_plane = s.one_of("turning_plane", spec.turning_plane,
                                {{"none", P::None}, {"xz", P::XZ}, {"xy", P::XY}, {"yz", P::YZ}});
  spec.rigid = s.get("rigid", spec.rigid);
  s.reject_unknown_keys();
  for (const char* key : {"count", "beads", "spacing", "radius", "seed", "clearance"})
    if (s.failed(key))
      return;
  std::vector<ChainSpec> chains;
  try {
    chains = place_random_chains(spec, p.box);
  } catch (const SetupError& e) {
    s.issue("count", e.what());
    return;
  }
  for (std::size_t k = 0; k < chains.size(); ++k) {
    const ChainSpec& c = chains[k];
    const int id = kChainGroupBase + first_chain + static_cast<int>(k);
    const std::vector<BeadSpec> beads = chain_beads(c, id);
    for (std::size_t i = 0; i < beads.size(); ++i) {
      p.beads.beads.push_back(beads[i]);
      origins.push_back({&s, fmt::format("{} chain {} bead {}", s.path(), k, i), true});
    }
  }
}

} // namespace

void read_beads(Section& root, SimulationParams& p) {
  Section beads = root.section("beads");
  BeadsParams& out = p.beads;
  if (beads.has("density")) {
    out.density = beads.get("density", out.density, positive());
    out.density_given = true;
  }
  std::vector<Section> singles = beads.sections("bead");
  std::vector<Section> chains = beads.sections("chain");
  std::vector<Origin> origins;
  const double dx = p.fluid.dx;

  for (std::size_t k = 0; k < singles.size(); ++k) {
    Section& s = singles[k];
    BeadSpec b;
    if (auto c = s.require<Vec3>("center", finite()))
      b.center = *c;
    b.radius = s.get("radius", b.radius, at_least(dx));
    b.motion = read_motion(s);
    b.velocity = s.get("velocity", b.velocity, finite());
    b.angular_velocity = s.get("angular_velocity", b.angular_velocity, finite());
    b.force = s.get("force", b.force, finite());
    b.rigid_group = s.get("rigid_group", b.rigid_group, in_range(0, 1 << 30));
    b.chain = s.get("chain", b.chain, in_range(0, 1 << 30));
    s.reject_unknown_keys();
    out.beads.push_back(b);
    origins.push_back({&s, s.path(), !s.failed("center") && !s.failed("radius")});
  }
  for (std::size_t k = 0; k < chains.size(); ++k) {
    Section& s = chains[k];
    ChainSpec c;
    c.count = s.get("count", c.count, in_range(1, 100000));
    if (auto v = s.require<Vec3>("center", finite()))
      c.center = *v;
    c.direction = s.get("direction", c.direction, finite());
    c.spacing = s.get("spacing", c.spacing, positive());
    c.radius = s.get("radius", c.radius, at_least(dx));
    c.motion = read_motion(s);
    c.rigid = s.get("rigid", c.rigid);
    s.reject_unknown_keys();
    const double len = norm(c.direction);
    if (!(len > 0.0)) {
      s.issue("direction", "must not be the zero vector");
      continue;
    }
    c.direction = c.direction * (1.0 / len);
    const std::vector<BeadSpec> members = chain_beads(c, kChainGroupBase + static_cast<int>(k));
    for (std::size_t i = 0; i < members.size(); ++i) {
      out.beads.push_back(members[i]);
      origins.push_back({&s, fmt::format("{} bead {}", s.path(), i),
                         !s.failed("center") && !s.failed("radius") && !s.failed("spacing")});
    }
  }
  std::optional<Section> random;
  if (beads.has("random_chains")) {
    random = beads.section("random_chains");
    add_random_chains(*random, p, static_cast<int>(chains.size()), origins);
  }
  beads.reject_unknown_keys();

  // Geometry: inside the gap with walls, no overlap between bodies.
  const bool walls = p.box.kind == BoxParams::Kind::Walls;
  const Vec3 l{p.box.lx, p.box.ly, p.box.lz};
  const std::array<bool, 3> periodic{true, true, !walls};
  for (std::size_t i = 0; i < out.beads.size(); ++i) {
    const BeadSpec& b = out.beads[i];
    if (!origins[i].checkable)
      continue;
    if (walls && (b.center.z - b.radius < 0.0 || b.center.z + b.radius > p.box.lz)) {
      origins[i].section->issue("center",
                                fmt::format("{}: the bead (z = {:.6g}, radius {:.6g}) "
                                            "overlaps a wall (z = 0 or {:.6g})",
                                            origins[i].label, b.center.z, b.radius, p.box.lz));
    }
  }
  for (std::size_t i = 0; i < out.beads.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const BeadSpec &a = out.beads[i], &b = out.beads[j];
      if (!origins[i].checkable || !origins[j].checkable)
        continue;
      if (a.rigid_group >= 0 && a.rigid_group == b.rigid_group)
        continue; // parts of one rigid body may touch
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double d = min_image(a.center[k] - b.center[k], l[k], periodic[k]);
        d2 += d * d;
      }
      const double contact = a.radius + b.radius;
      if (std::sqrt(d2) < contact * (1.0 - 1e-9)) {
        origins[i].section->issue(
            "center", fmt::format("{} overlaps {} (centres {:.6g} apart, radii sum {:.6g})",
                                  origins[i].label, origins[j].label, std::sqrt(d2), contact));
      }
    }
  // The beads of one rigid group move as one: one motion for all.
  std::set<int> reported;
  for (std::size_t i = 0; i < out.beads.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (out.beads[i].rigid_group >= 0 && out.beads[i].rigid_group == out.beads[j].rigid_group &&
          out.beads[i].motion != out.beads[j].motion &&
          reported.insert(out.beads[i].rigid_group).second)
        origins[i].section->issue("motion",
                                  fmt::format("{}: every bead of rigid_group {} needs the same "
                                              "motion",
                                              origins[i].label, out.beads[i].rigid_group));
}

std::string beads_to_toml(const BeadsParams& beads) {
  std::string s;
  auto vec = [](const Vec3& v) {
    return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v.x, v.y, v.z);
  };
  if (beads.density_given)
    s += fmt::format("\n[beads]\ndensity = {:.17g}  # [M L^-3] bead density\n", beads.density);
  for (const BeadSpec& b : beads.beads) {
    s += "\n[[beads.bead]]\n";
    s += fmt::format("center = {}  # [L]\n", vec(b.center));
    s += fmt::format("radius = {:.17g}  # [L]\n", b.radius);
    s += fmt::format("motion = \"{}\"\n", motion_name(b.motion));
    s += fmt::format("velocity = {}  # [L T^-1]\n", vec(b.velocity));
    s += fmt::format("angular_velocity = {}  # [T^-1]\n", vec(b.angular_velocity));
    if (norm2(b.force) > 0.0)
      s += fmt::format("force = {}  # [M L T^-2]\n", vec(b.force));
    if (b.rigid_group >= 0)
      s += fmt::format("rigid_group = {}\n", b.rigid_group);
    if (b.chain >= 0)
      s += fmt::format("chain = {}\n", b.chain);
  }
  return s;
}

} // namespace magsph::detail
