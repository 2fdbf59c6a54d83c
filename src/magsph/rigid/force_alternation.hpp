#pragma once
/// \file force_alternation.hpp
/// A watch on the fluid's force on each bead for the signature of an unstable explicit step:
/// a force that flips back and forth from one step to the next by more than its own usual
/// size, step after step (docs/MODEL.md, "The no-slip coupling's bound", its last part: a
/// sphere driven toward a wall at the default dt). A smooth force, noise far below the beads'
/// level (round-off on a bead whose force vanishes by symmetry) and a single jump are not
/// episodes. It changes nothing in the run; the run reports it.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "magsph/core/vec3.hpp"

namespace magsph {

class ForceAlternation {
public:
  /// Steps in a row that must alternate before an episode is counted.
  static constexpr int kRun = 4;
  /// Steps watched before the level is trusted (the start-up transient).
  static constexpr std::int64_t kWarmUp = 16;

  /// Takes the forces of one step (one per bead, the same beads every step) at time \p t.
  /// Returns true when an episode begins at this step.
  bool observe(std::span<const Vec3> forces, double t);

  /// Episodes so far: runs of at least kRun steps in which a bead's force changed by more
  /// than twice the beads' root-mean-square level and against the previous step's change.
  std::int64_t episodes() const noexcept { return episodes_; }
  /// Time at which the first episode was counted (NaN before one).
  double first_time() const noexcept { return first_time_; }
  /// Largest change of a bead's force from one step to the next within an episode.
  double largest_swing() const noexcept { return largest_swing_; }

private:
  struct Watch {
    Vec3 last{}, change{};
    double mean_square = 0.0; ///< exponential average of |F|^2 over about 256 steps
    int run = 0;
  };
  std::vector<Watch> beads_;
  std::int64_t seen_ = 0, episodes_ = 0;
  double first_time_ = std::numeric_limits<double>::quiet_NaN();
  double largest_swing_ = 0.0;
};

} // namespace magsph
