// The watch on the beads' force for an unstable step (force_alternation.hpp): a smooth force,
// noise below the beads' level (round-off on a bead without force) and a single jump are not
// episodes; a force flipping step to
// step by more than twice its level is one, counted once at its fourth alternating step, for
// any bead; the start-up transient is not watched.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "magsph/rigid/force_alternation.hpp"

namespace magsph {
namespace {

/// Feeds \p f(n) for n = 0 .. steps - 1 (one bead, t = n); returns the watch.
template <class F> ForceAlternation watch(int steps, F f) {
  ForceAlternation w;
  for (int n = 0; n < steps; ++n) {
    const std::vector<Vec3> forces{f(n)};
    w.observe(forces, static_cast<double>(n));
  }
  return w;
}

TEST(ForceAlternation, ASmoothForceNoiseBelowItsLevelAndOneJumpAreNoEpisodes) {
  EXPECT_EQ(watch(2000, [](int n) { return Vec3{std::sin(0.01 * n), 0.0, 4.0}; }).episodes(), 0);
  // Alternating noise of half the force's size, every step.
  EXPECT_EQ(watch(2000,
                  [](int n) {
                    return Vec3{0.0, 0.0, 4.0 + (n % 2 ? 1.0 : -1.0)};
                  })
                .episodes(),
            0);
  // One step 30 times the force, then back.
  EXPECT_EQ(watch(400, [](int n) { return Vec3{0.0, 0.0, n == 200 ? 120.0 : 4.0}; }).episodes(), 0);
}

TEST(ForceAlternation, AForceFlippingStepToStepIsOneEpisodeFromItsFourthStep) {
  // 4 along z, and from step 200 to 229 +-10 on top, flipping each step.
  const ForceAlternation w = watch(400, [](int n) {
    const double flip = n >= 200 && n < 230 ? (n % 2 ? -10.0 : 10.0) : 0.0;
    return Vec3{0.0, 0.0, 4.0 + flip};
  });
  EXPECT_EQ(w.episodes(), 1);
  // Steps 201-204 change against the change before (201 is the first, 200 came from rest).
  EXPECT_EQ(w.first_time(), 204.0);
  EXPECT_DOUBLE_EQ(w.largest_swing(), 20.0);
}

TEST(ForceAlternation, WatchesEveryBeadAndNotTheStartUp) {
  ForceAlternation w;
  for (int n = 0; n < 300; ++n) {
    const double flip = n % 2 ? -10.0 : 10.0;
    // Bead 0 flips from step 5, within the start-up (its first 16 steps are not watched), bead
    // 1 from step 100.
    const std::vector<Vec3> forces{Vec3{n >= 5 ? flip : 0.0, 0.0, 4.0},
                                   Vec3{0.0, n >= 100 ? flip : 0.0, 1.0}};
    w.observe(forces, static_cast<double>(n));
  }
  EXPECT_EQ(w.episodes(), 2);
  EXPECT_EQ(w.first_time(), ForceAlternation::kWarmUp + ForceAlternation::kRun - 1.0);
}

TEST(ForceAlternation, RoundOffOnABeadWithoutForceIsNoEpisode) {
  // The middle bead of a chain: no force by symmetry, round-off flipping each step, at 1e-14
  // and from step 300 at 5e-12 (far above its own level, far below the beads'), while the end
  // beads feel a smooth force.
  ForceAlternation w;
  for (int n = 0; n < 500; ++n) {
    const double f = 0.045 + 1e-5 * n, noise = (n % 2 ? -1.0 : 1.0) * (n < 300 ? 1e-14 : 5e-12);
    const std::vector<Vec3> forces{Vec3{0.0, 0.0, f}, Vec3{noise, 0.0, noise}, Vec3{0.0, 0.0, -f}};
    w.observe(forces, static_cast<double>(n));
  }
  EXPECT_EQ(w.episodes(), 0);
}

} // namespace
} // namespace magsph
