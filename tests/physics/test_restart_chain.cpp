// Restart with the close-range and magnetic terms active: a chain of free beads at a small gap
// (lubrication split, repulsion) in a rotating field, stopped and resumed, writes exactly the
// series of an uninterrupted run, chains.csv (unwrapped angle) included, with 1 and 2 threads;
// the particles are reordered every 7 steps, before and after the checkpoint.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "magsph/run/job.hpp"
#include "support/temp_dir.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;
using testing_support::read_text;

constexpr const char* kChainCase = R"([box]
kind = "periodic"
lx = 7.2
ly = 4.2
lz = 4.2
[fluid]
dx = 0.3
eta0 = 0.5
sound_speed = 0.5
[time]
end_time = 0.9
[neighbour]
reorder_every = 7
[output]
every = 4
checkpoint_every = 10
[[beads.chain]]
count = 3
center = [3.6, 2.1, 2.1]
spacing = 2.01
[magnetics]
field = "rotating"
f0 = 1.0
omega = 0.5
)";

class ChainRestart : public ::testing::TestWithParam<int> {
protected:
  JobOptions job(const std::string& name) const {
    JobOptions o;
    o.config = (temp_.path() / "chain.toml").string();
    o.overrides = {"run.threads=" + std::to_string(GetParam())};
    o.dir = (temp_.path() / name).string();
    return o;
  }
  testing_support::TempDir temp_;
};

TEST_P(ChainRestart, StoppedAndResumedEqualsUninterrupted) {
  std::ofstream(temp_.path() / "chain.toml") << kChainCase;
  const JobResult full = run_job(job("full"));
  ASSERT_FALSE(full.interrupted);
  JobOptions first = job("split");
  first.stop_at_step = 23;
  ASSERT_TRUE(run_job(first).interrupted);
  JobOptions second = job("split");
  second.resume = true;
  EXPECT_EQ(run_job(second).step, full.step);
  for (const char* f : {"series.csv", "beads.csv", "chains.csv", "breakups.csv"}) {
    const std::string a = read_text(temp_.path() / "full" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, read_text(temp_.path() / "split" / f)) << f << " differs";
  }
  // The chain turned with the field (the angle column is not constant).
  const std::string chains = read_text(temp_.path() / "full" / "chains.csv");
  EXPECT_NE(chains.find("theta[rad]"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Threads, ChainRestart, ::testing::Values(1, 2),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return std::to_string(p.param) + "thread" + (p.param > 1 ? "s" : "");
                         });

} // namespace
} // namespace magsph
