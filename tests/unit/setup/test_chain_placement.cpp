// Random chain placement (paper §IV E): no chain within the clearance of another, of its own
// images or of a wall; reproducible from the seed; a clear error when they cannot fit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "magsph/core/error.hpp"
#include "magsph/setup/chain_placement.hpp"

namespace magsph {
namespace {

BoxParams walls_box(double lx, double ly, double lz) {
  BoxParams b;
  b.kind = BoxParams::Kind::Walls;
  b.lx = lx, b.ly = ly, b.lz = lz;
  return b;
}

double periodic_distance(Vec3 a, Vec3 b, const BoxParams& box) {
  Vec3 d = a - b;
  d.x -= box.lx * std::nearbyint(d.x / box.lx);
  d.y -= box.ly * std::nearbyint(d.y / box.ly);
  return norm(d);
}

TEST(ChainPlacement, SixteenChainsKeepTheirClearanceFromEachOtherAndTheWalls) {
  // The paper's Table II set-up at its largest, 16 seven-bead chains in 100 x 100 x 25.
  const BoxParams box = walls_box(100.0, 100.0, 25.0);
  RandomChainsSpec spec;
  spec.chains = 16;
  spec.seed = 7;
  spec.clearance = 1.0;
  const std::vector<ChainSpec> chains = place_random_chains(spec, box);
  ASSERT_EQ(chains.size(), 16u);
  double closest = 1e300, lowest = 1e300, highest = -1e300;
  for (std::size_t i = 0; i < chains.size(); ++i) {
    EXPECT_NEAR(norm(chains[i].direction), 1.0, 1e-12);
    EXPECT_EQ(chains[i].direction.y, 0.0); // in the xz plane by default
    for (const Vec3& b : chain_bead_centres(chains[i])) {
      lowest = std::min(lowest, b.z - 1.0);
      highest = std::max(highest, b.z + 1.0);
      for (std::size_t j = 0; j < i; ++j)
        for (const Vec3& c : chain_bead_centres(chains[j]))
          closest = std::min(closest, periodic_distance(b, c, box));
    }
  }
  EXPECT_GE(closest, 2.0 + 1.0);
  EXPECT_GE(lowest, 1.0);
  EXPECT_LE(highest, 25.0 - 1.0);
}

/// The beads of \p c turned to angle \p theta about its centre in the xz plane.
std::vector<Vec3> turned_xz(const ChainSpec& c, double theta) {
  ChainSpec t = c;
  t.direction = {std::cos(theta), 0.0, std::sin(theta)};
  return chain_bead_centres(t);
}

/// The smallest bead-to-bead centre distance of two chains over a grid of angles of each and
/// of shifts of the second along x (as the shear carries chains at other heights past each
/// other), and the lowest and highest bead surfaces of any chain at any of the angles.
struct TurningGaps {
  double closest = 1e300, lowest = 1e300, highest = -1e300;
};
TurningGaps gaps_as_they_turn(const std::vector<ChainSpec>& chains, const BoxParams& box) {
  constexpr int kAngles = 36, kShifts = 20;
  const auto angle = [](int k) { return std::numbers::pi * k / kAngles; };
  TurningGaps g;
  for (std::size_t i = 0; i < chains.size(); ++i)
    for (int ki = 0; ki < kAngles; ++ki)
      for (const Vec3& b : turned_xz(chains[i], angle(ki))) {
        g.lowest = std::min(g.lowest, b.z - 1.0);
        g.highest = std::max(g.highest, b.z + 1.0);
        for (std::size_t j = 0; j < i; ++j)
          for (int kj = 0; kj < kAngles; ++kj)
            for (const Vec3& c : turned_xz(chains[j], angle(kj)))
              for (int s = 0; s < kShifts; ++s) {
                const Vec3 shifted{c.x + box.lx * s / kShifts, c.y, c.z};
                g.closest = std::min(g.closest, periodic_distance(b, shifted, box));
              }
      }
  return g;
}

/// gaps_as_they_turn of 2 chains of 3 beads placed in the Table II realisations' box,
/// 10 x 10 x 10 with walls (phi = 2.5%), for seeds 1 to 20.
std::vector<TurningGaps> two_chains_for_twenty_seeds(RandomChainsSpec::TurningPlane plane) {
  const BoxParams box = walls_box(10.0, 10.0, 10.0);
  RandomChainsSpec spec;
  spec.chains = 2;
  spec.beads = 3;
  spec.turning_plane = plane;
  std::vector<TurningGaps> out;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    spec.seed = seed;
    out.push_back(gaps_as_they_turn(place_random_chains(spec, box), box));
  }
  return out;
}

TEST(ChainPlacement, ChainsPlacedClearOfTheirTurningNeverMeetAsTheyTurn) {
  const auto seeds = two_chains_for_twenty_seeds(RandomChainsSpec::TurningPlane::XZ);
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    EXPECT_GE(seeds[k].closest, 2.0 + 1.0 - 1e-9) << "seed " << k + 1;
    EXPECT_GE(seeds[k].lowest, 1.0 - 1e-9) << "seed " << k + 1;
    EXPECT_LE(seeds[k].highest, 10.0 - 1.0 + 1e-9) << "seed " << k + 1;
  }
}

TEST(ChainPlacement, WithoutTheTurningPlaneSomeChainsWouldMeetAsTheyTurn) {
  // What the turning plane is for: placed at one angle only, the chains of the same box and
  // seeds meet or reach the walls at other angles or shifts for most seeds (17 of the 20 when
  // this was written), so the test above is not idle.
  const auto seeds = two_chains_for_twenty_seeds(RandomChainsSpec::TurningPlane::None);
  const auto meets = [](const TurningGaps& g) {
    return g.closest < 3.0 || g.lowest < 1.0 || g.highest > 9.0;
  };
  EXPECT_GE(std::count_if(seeds.begin(), seeds.end(), meets), 5);
}

TEST(ChainPlacement, AChainTooLongToTurnBetweenTheWallsIsAClearError) {
  RandomChainsSpec spec; // 7 beads: they reach 7a from the centre, and the walls are 12a apart
  spec.turning_plane = RandomChainsSpec::TurningPlane::XZ;
  spec.max_attempts = 200;
  try {
    (void)place_random_chains(spec, walls_box(30.0, 30.0, 12.0));
    ADD_FAILURE() << "no SetupError";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("clearance 1a, clear as they turn) in the 30 x 30 x 12"),
              std::string::npos)
        << e.what();
  }
  spec.turning_plane = RandomChainsSpec::TurningPlane::XY; // turning between them: it fits
  EXPECT_EQ(place_random_chains(spec, walls_box(30.0, 30.0, 12.0)).size(), 1u);
}

TEST(ChainPlacement, TheSameSeedGivesTheSameChainsAndAnotherSeedOthers) {
  const BoxParams box = walls_box(50.0, 50.0, 25.0);
  RandomChainsSpec spec;
  spec.chains = 4;
  spec.seed = 3;
  const auto a = place_random_chains(spec, box), b = place_random_chains(spec, box);
  spec.seed = 4;
  const auto c = place_random_chains(spec, box);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].center.x, b[k].center.x);
    EXPECT_EQ(a[k].direction.z, b[k].direction.z);
  }
  EXPECT_NE(a[0].center.x, c[0].center.x);
}

TEST(ChainPlacement, AChainLongerThanThePeriodicBoxIsRefused) {
  // 7 beads along x span 14a: in a box 12a long in x a chain touches its own images.
  RandomChainsSpec spec;
  spec.orientation = RandomChainsSpec::Orientation::AlongX;
  spec.max_attempts = 200;
  try {
    (void)place_random_chains(spec, walls_box(12.0, 12.0, 8.0));
    ADD_FAILURE() << "no SetupError";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot place chain 1 of 1"), std::string::npos)
        << e.what();
  }
}

TEST(ChainPlacement, TooManyChainsForTheBoxIsAClearError) {
  RandomChainsSpec spec;
  spec.chains = 40;
  spec.max_attempts = 2000;
  try {
    (void)place_random_chains(spec, walls_box(25.0, 25.0, 25.0));
    ADD_FAILURE() << "no SetupError";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("of 40 (7 beads, spacing 2.004, clearance 1a) in the "
                                         "25 x 25 x 25 box"),
              std::string::npos)
        << e.what();
  }
}

TEST(ChainPlacement, OrientationsFollowTheRequestedPlane) {
  const BoxParams box = walls_box(60.0, 60.0, 25.0);
  RandomChainsSpec spec;
  spec.chains = 6;
  spec.beads = 3;
  spec.orientation = RandomChainsSpec::Orientation::PlaneXY;
  for (const ChainSpec& c : place_random_chains(spec, box))
    EXPECT_EQ(c.direction.z, 0.0);
  spec.orientation = RandomChainsSpec::Orientation::Any;
  bool off_plane = false;
  for (const ChainSpec& c : place_random_chains(spec, box)) {
    EXPECT_NEAR(norm(c.direction), 1.0, 1e-12);
    off_plane = off_plane || (std::abs(c.direction.y) > 1e-3 && std::abs(c.direction.z) > 1e-3);
  }
  EXPECT_TRUE(off_plane);
}

TEST(ChainPlacement, ChainBeadsCarryTheChainsRadiusMotionAndIds) {
  ChainSpec c;
  c.count = 3;
  c.center = {5.0, 2.0, 4.0};
  c.direction = {0.0, 0.0, 1.0};
  c.spacing = 2.5;
  c.radius = 1.2;
  c.motion = Motion::Fixed;
  const std::vector<BeadSpec> loose = chain_beads(c, 7);
  ASSERT_EQ(loose.size(), 3u);
  for (std::size_t i = 0; i < loose.size(); ++i) {
    EXPECT_EQ(loose[i].center.z, 4.0 + 2.5 * (static_cast<double>(i) - 1.0));
    EXPECT_EQ(loose[i].radius, 1.2);
    EXPECT_EQ(loose[i].motion, Motion::Fixed);
    EXPECT_EQ(loose[i].chain, 7);
    EXPECT_EQ(loose[i].rigid_group, -1);
  }
  c.rigid = true;
  for (const BeadSpec& b : chain_beads(c, 9))
    EXPECT_EQ(b.rigid_group, 9);
}

} // namespace
} // namespace magsph
