// The [beads] section: single beads, chains, rigid groups, and the geometric checks.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>

#include "magsph/config/config_loader.hpp"
#include "magsph/core/error.hpp"
#include "support/config_issues.hpp"

namespace magsph {
namespace {

/// A walled box's tables, with a shear so that beads have a flow to sit in.
std::string walls_box(double lx, double ly, double lz, double dx) {
  return fmt::format("[box]\nkind = \"walls\"\nlx = {}\nly = {}\nlz = {}\n[fluid]\ndx = {}\n"
                     "[flow]\nshear_rate = 0.1\n",
                     lx, ly, lz, dx);
}

const std::string kBox = walls_box(6.0, 6.0, 6.0, 0.3);
const std::string kWideBox = walls_box(20.0, 20.0, 10.0, 0.5); // 10a between the walls

std::string first_issue(const std::string& text, const std::string& box = kBox) {
  try {
    (void)parse_config(box + text, "beads.toml");
  } catch (const ConfigError& e) {
    return e.issues().front().to_string();
  }
  ADD_FAILURE() << "no ConfigError";
  return {};
}

TEST(BeadsConfig, ChainIsExpandedAlongItsDirection) {
  const SimulationParams p = parse_config(kBox + R"(
[[beads.chain]]
count = 3
center = [3.0, 3.0, 3.0]
direction = [0.0, 0.0, 2.0]
spacing = 2.0
radius = 0.9
rigid = true
)",
                                          "beads.toml");
  ASSERT_EQ(p.beads.beads.size(), 3u);
  EXPECT_DOUBLE_EQ(p.beads.beads[0].center.z, 1.0);
  EXPECT_DOUBLE_EQ(p.beads.beads[2].center.z, 5.0);
  EXPECT_DOUBLE_EQ(p.beads.beads[1].radius, 0.9);
  EXPECT_GE(p.beads.beads[0].rigid_group, 0);
  EXPECT_EQ(p.beads.beads[0].rigid_group, p.beads.beads[2].rigid_group);
}

TEST(BeadsConfig, RoundTripWithBeads) {
  const SimulationParams p = parse_config(kBox + R"(
[beads]
density = 2.0
[[beads.bead]]
center = [1.5, 3.0, 3.0]
motion = "driven"
velocity = [0.1, 0.0, 0.0]
angular_velocity = [0.0, 0.2, 0.0]
[[beads.chain]]
count = 2
center = [4.5, 3.0, 3.0]
rigid = true
)",
                                          "beads.toml");
  const SimulationParams q = parse_config(to_toml(p), "resolved.toml");
  ASSERT_EQ(q.beads.beads.size(), 3u);
  EXPECT_TRUE(q.beads.density_given);
  EXPECT_EQ(q.beads.density, 2.0);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(q.beads.beads[i].center.x, p.beads.beads[i].center.x);
    EXPECT_EQ(q.beads.beads[i].motion, p.beads.beads[i].motion);
    EXPECT_EQ(q.beads.beads[i].rigid_group, p.beads.beads[i].rigid_group);
    EXPECT_EQ(q.beads.beads[i].angular_velocity.y, p.beads.beads[i].angular_velocity.y);
  }
}

TEST(BeadsConfig, OverlappingBeadsAreAnError) {
  const std::string issue = first_issue(R"(
[[beads.bead]]
center = [3.0, 3.0, 3.0]
[[beads.bead]]
center = [4.5, 3.0, 3.0]
)");
  EXPECT_NE(issue.find("beads.toml:14:10: beads.bead[1].center: beads.bead[1] overlaps "
                       "beads.bead[0] (centres 1.5 apart, radii sum 2)"),
            std::string::npos)
      << issue;
}

TEST(BeadsConfig, OverlapAcrossThePeriodicBoundaryIsFound) {
  const std::string issue = first_issue(R"(
[[beads.bead]]
center = [0.5, 3.0, 3.0]
[[beads.bead]]
center = [5.0, 3.0, 3.0]
)");
  EXPECT_NE(issue.find("overlaps"), std::string::npos) << issue;
}

TEST(BeadsConfig, BeadThroughAWallIsAnError) {
  const std::string issue = first_issue(R"(
[[beads.bead]]
center = [3.0, 3.0, 0.5]
)");
  EXPECT_NE(issue.find("beads.bead[0].center: beads.bead[0]: the bead (z = 0.5, radius 1) "
                       "overlaps a wall"),
            std::string::npos)
      << issue;
}

TEST(BeadsConfig, ChainBeadsThatLeaveTheGapAreNamed) {
  const std::string issue = first_issue(R"(
[[beads.chain]]
count = 7
center = [3.0, 3.0, 3.0]
direction = [0.0, 0.0, 1.0]
)");
  EXPECT_NE(issue.find("beads.chain[0] bead 0"), std::string::npos) << issue;
}

TEST(BeadsConfig, BadValuesAreReported) {
  EXPECT_NE(first_issue("[[beads.bead]]\ncenter = [3.0, 3.0, 3.0]\nradius = 0.1\n")
                .find("beads.bead[0].radius: must be >= 0.3"),
            std::string::npos);
  EXPECT_NE(first_issue("[[beads.bead]]\ncenter = [3.0, 3.0, 3.0]\nmotion = \"spinning\"\n")
                .find("beads.bead[0].motion"),
            std::string::npos);
  EXPECT_NE(first_issue("[[beads.bead]]\nradius = 1.0\n")
                .find("beads.bead[0].center: missing required key"),
            std::string::npos);
  EXPECT_NE(first_issue("[[beads.chain]]\ncenter = [3.0, 3.0, 3.0]\ndirection = [0, 0, 0]\n")
                .find("must not be the zero vector"),
            std::string::npos);
  EXPECT_NE(first_issue("[[beads.bead]]\ncenter = [3.0, 3.0, 3.0]\nradus = 1.0\n")
                .find("beads.bead[0].radus: unknown key"),
            std::string::npos);
}

TEST(BeadsConfig, RigidGroupNeedsOneMotion) {
  const std::string issue = first_issue(R"(
[[beads.bead]]
center = [2.0, 3.0, 3.0]
rigid_group = 1
[[beads.bead]]
center = [4.0, 3.0, 3.0]
rigid_group = 1
motion = "fixed"
)");
  EXPECT_NE(issue.find("every bead of rigid_group 1 needs the same motion"), std::string::npos)
      << issue;
}

TEST(BeadsConfig, RandomChainsExpandIntoChainsOfBeadsFromTheSeed) {
  const std::string box = R"([box]
kind = "walls"
lx = 30.0
ly = 30.0
lz = 10.0
[fluid]
dx = 0.5
[flow]
shear_rate = 0.1
)";
  const std::string chains = R"(
[beads.random_chains]
count = 3
beads = 3
seed = 11
orientation = "xz"
)";
  const SimulationParams p = parse_config(box + chains, "beads.toml");
  ASSERT_EQ(p.beads.beads.size(), 9u);
  EXPECT_EQ(p.beads.beads[0].chain, p.beads.beads[2].chain);
  EXPECT_NE(p.beads.beads[2].chain, p.beads.beads[3].chain);
  EXPECT_NE(p.beads.beads[3].chain, p.beads.beads[6].chain);
  // The resolved configuration lists the placed beads: the run can be repeated without it.
  const SimulationParams q = parse_config(to_toml(p), "resolved.toml");
  ASSERT_EQ(q.beads.beads.size(), 9u);
  EXPECT_EQ(q.beads.beads[4].center.x, p.beads.beads[4].center.x);
  EXPECT_EQ(q.beads.beads[4].chain, p.beads.beads[4].chain);
}

TEST(BeadsConfig, RandomChainsTakeTheirTurningPlane) {
  // Seven-bead chains lying in a box 10a high fit; turning in xz they reach 7a up and down.
  const std::string table = R"(
[beads.random_chains]
count = 1
orientation = "x"
)";
  EXPECT_EQ(parse_config(kWideBox + table, "beads.toml").beads.beads.size(), 7u);
  const std::string turning = first_issue(table + "turning_plane = \"xz\"\n", kWideBox);
  EXPECT_NE(turning.find("beads.random_chains.count: cannot place chain 1 of 1 (7 beads, "
                         "spacing 2.004, clearance 1a, clear as they turn)"),
            std::string::npos)
      << turning;
  const std::string bad = first_issue(table + "turning_plane = \"xq\"\n", kWideBox);
  EXPECT_NE(bad.find("beads.random_chains.turning_plane: must be one of"), std::string::npos)
      << bad;
}

TEST(BeadsConfig, RandomChainsThatCannotFitOrBadKeysAreReportedAtTheirTable) {
  const auto issues = testing_support::config_issues([] {
    (void)parse_config(kBox + R"(
[beads.random_chains]
count = 2
orientation = "diagonal"
colour = 3
)",
                       "beads.toml");
  });
  // All at once, in file order: 7-bead chains (14a) in a 6a cube, the bad value, the
  // unknown key.
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_NE(issues[0].find("beads.toml:12:9: beads.random_chains.count: cannot place chain 1 "
                           "of 2 (7 beads, spacing 2.004, clearance 1a) in the 6 x 6 x 6 box"),
            std::string::npos)
      << issues[0];
  EXPECT_NE(issues[1].find("beads.random_chains.orientation: must be one of"), std::string::npos)
      << issues[1];
  EXPECT_NE(issues[2].find("beads.random_chains.colour: unknown key"), std::string::npos)
      << issues[2];
  const std::string crowded = first_issue(R"(
[beads.random_chains]
count = 20
beads = 2
)");
  // Twenty 2-bead chains with 1a clearance in a 6a cube with walls: some do not fit.
  EXPECT_NE(crowded.find("beads.toml:12:9: beads.random_chains.count: cannot place chain"),
            std::string::npos)
      << crowded;
}

} // namespace
} // namespace magsph
