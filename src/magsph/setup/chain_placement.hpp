#pragma once
/// \file chain_placement.hpp
/// Several straight chains at random positions and orientations (paper §IV E, Table II),
/// placed one after another by rejection from a seeded generator so that no bead of one chain
/// comes within a clearance of a bead of another (minimum image in the periodic directions),
/// of its own periodic images, or of a wall, and optionally none would as the chains turn in
/// the field's plane (RandomChainsSpec::turning_plane). The same seed gives the same chains on
/// every platform (std::mt19937_64 and our own conversion to [0, 1)).

#include <cstdint>
#include <vector>

#include "magsph/core/params.hpp"

namespace magsph {

struct RandomChainsSpec {
  enum class Orientation { AlongX, PlaneXZ, PlaneXY, PlaneYZ, Any };
  int chains = 1;         ///< number of chains
  int beads = 7;          ///< beads per chain
  double spacing = 2.004; ///< [L] centre-to-centre distance within a chain
  double radius = 1.0;    ///< [L] bead radius a
  std::uint64_t seed = 1;
  /// [a] smallest surface gap between beads of different chains, and between a bead and a wall
  double clearance = 1.0;
  Orientation orientation = Orientation::PlaneXZ; ///< uniform angle in the plane, or on the sphere
  /// The plane the chains will turn in (the field's), or None. With a plane, the chains' planes
  /// are also kept a bead diameter and the clearance apart, and each chain clear of its own
  /// images and of the walls at every angle it can turn to: no two chains can then meet,
  /// however they turn and however the flow carries them along their planes.
  enum class TurningPlane { None, XZ, XY, YZ };
  TurningPlane turning_plane = TurningPlane::None;
  bool rigid = false;
  int max_attempts = 100000; ///< tries per chain before giving up
};

/// Centres of a straight chain's beads: count beads spacing apart along the (unit) direction,
/// centred on center.
std::vector<Vec3> chain_bead_centres(const ChainSpec& chain);

/// The beads of a chain, in order: its centres, radius and motion, magnetic chain \p id, and
/// rigid group \p id when the chain is rigid.
std::vector<BeadSpec> chain_beads(const ChainSpec& chain, int id);

/// The chains, in placement order (chain centres uniform in the box; beads may lie across a
/// periodic boundary).
/// Throws SetupError naming the chain that did not fit.
std::vector<ChainSpec> place_random_chains(const RandomChainsSpec& spec, const BoxParams& box);

} // namespace magsph
