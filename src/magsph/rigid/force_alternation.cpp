#include "magsph/rigid/force_alternation.hpp"

#include <algorithm>
#include <cmath>

namespace magsph {

bool ForceAlternation::observe(std::span<const Vec3> forces, double t) {
  if (beads_.size() != forces.size())
    beads_.assign(forces.size(), Watch{});
  const bool watching = seen_ >= kWarmUp;
  // The level is the beads' mean: a bead whose force vanishes by symmetry (the middle of a
  // chain) has only round-off to change, which is no episode however it flips.
  double level = 0.0;
  for (const Watch& w : beads_)
    level += w.mean_square;
  level /= static_cast<double>(std::max<std::size_t>(beads_.size(), 1));
  bool begins = false;
  for (std::size_t b = 0; b < forces.size(); ++b) {
    Watch& w = beads_[b];
    const Vec3 change = forces[b] - w.last;
    const double swing = norm(change);
    // Against the last change, and larger than twice the level the forces have kept so far.
    const bool alternates = watching && dot(change, w.change) < 0.0 && swing * swing > 4.0 * level;
    w.run = alternates ? w.run + 1 : 0;
    if (w.run == kRun) {
      ++episodes_;
      if (episodes_ == 1)
        first_time_ = t;
      begins = true;
    }
    if (w.run >= kRun)
      largest_swing_ = std::max(largest_swing_, swing);
    const double weight = seen_ == 0 ? 1.0 : 1.0 / 256.0;
    w.mean_square += weight * (norm2(forces[b]) - w.mean_square);
    w.change = change;
    w.last = forces[b];
  }
  ++seen_;
  return begins;
}

} // namespace magsph
