#pragma once
/// \file chain_analysis.hpp
/// Diagnostics of bead chains (paper §IV): the shape of one chain (centre, principal axis,
/// end-to-end length, largest gap), the angle of its axis in the field plane, unwrapped over
/// turns, and clusters of beads (Table II counts chains after break-up).
///
/// Decisions (for the integrator):
///  - Set-up style errors (empty input, bad radius) throw std::invalid_argument; these are
///    diagnostics called on a sampling schedule, not per pair.
///  - analyse_chain unwraps the chain from its first bead, which keeps the position it is
///    given: the centre is the mean of the unwrapped centres and may lie outside [0, L); apply
///    Box::wrap if a wrapped centre is wanted. The unwrapping follows consecutive
///    minimum-image separations, so consecutive beads must be less than half a box length
///    apart in each periodic direction.
///  - For a single bead: axis = x̂, end_to_end = 0, largest_gap = 0, largest_gap_after = −1.
///    largest_gap may be negative when beads overlap.
///  - The axis is headless physically; its sign is fixed from the first toward the last bead,
///    so angle_in_plane of a turning chain jumps by π when the chain's end beads swap sides of
///    the plane's projection, and by 2π at atan2's branch cut. AngleUnwrapper removes both:
///    each step is brought into [−π/2, π/2) by adding a multiple of π. It assumes the axis
///    turns by less than π/2 between two samples.

#include <span>
#include <vector>

#include "magsph/core/box.hpp"
#include "magsph/core/vec3.hpp"

namespace magsph {

/// The shape of one chain of beads.
struct ChainShape {
  Vec3 centre;              ///< mean of the (unwrapped) bead centres [L]
  Vec3 axis;                ///< unit principal axis of the bead positions (largest eigenvalue of
                            ///< the gyration tensor), pointing from the first bead toward the last
  double end_to_end = 0.0;  ///< |R_last − R_first| (unwrapped) [L]
  double largest_gap = 0.0; ///< largest surface gap |R_k+1 − R_k| − 2a of consecutive beads [L]
  int largest_gap_after = -1; ///< k of that gap (between beads k and k+1); −1 for one bead
};

/// The shape of a chain. \param centres bead centres in chain order, wrapped in the box [L];
/// they are unwrapped by following consecutive minimum-image separations.
/// \param a bead radius [L]. Throws std::invalid_argument on an empty chain or a <= 0.
ChainShape analyse_chain(std::span<const Vec3> centres, double a, const Box& box);

/// Angle of a headless axis projected on the plane (u, w): atan2(axis·w, axis·u) [rad], in
/// (−π, π]. With (u, w) = rotation_axes(plane, sense) it grows as the axis turns with the field.
double angle_in_plane(const Vec3& axis, const Vec3& u, const Vec3& w) noexcept;

/// The continuous angle of a headless axis without state: the value raw − kπ nearest to
/// \p previous [rad]. k is an integer, so a series resumed from its last written angle
/// continues exactly (chains.csv); AngleUnwrapper is the same idea for an in-memory sequence.
double unwrap_headless(double raw, double previous) noexcept;

/// Unwraps a sequence of headless-axis angles (period π) into a continuous angle over turns:
/// value = raw + offset, where offset changes by multiples of π so that each step lies in
/// [−π/2, π/2). The first update returns raw itself. The state (previous_raw, offset, started)
/// is what a checkpoint must save; restore() puts it back.

class AngleUnwrapper {
public:
  /// Takes the next raw angle [rad] and returns the unwrapped angle [rad].
  double update(double raw) noexcept;
  /// The unwrapped angle of the last update [rad]; 0 before the first.
  double value() const noexcept { return started_ ? previous_raw_ + offset_ : 0.0; }

  double previous_raw() const noexcept { return previous_raw_; }
  double offset() const noexcept { return offset_; }
  bool started() const noexcept { return started_; }
  /// Puts back a saved state (from previous_raw(), offset(), started()).
  void restore(double previous_raw, double offset, bool started) noexcept;

private:
  double previous_raw_ = 0.0;
  double offset_ = 0.0;
  bool started_ = false;
};

/// Clusters of beads: two beads are connected when their surface gap |R_i − R_j| − 2a (minimum
/// image) is below gap_threshold [L]; connected components by union-find, O(N²). Returns the
/// cluster label of each bead, labels 0..k−1 in order of first appearance, so the number of
/// clusters is max + 1 (0 clusters for no beads). Throws std::invalid_argument for a <= 0.
std::vector<int> cluster_labels(std::span<const Vec3> centres, double a, double gap_threshold,
                                const Box& box);

} // namespace magsph
