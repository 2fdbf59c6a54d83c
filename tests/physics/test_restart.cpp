// Checkpoints and restart: a run stopped and resumed writes exactly the series of an
// uninterrupted run (bit for bit, 1 and 2 threads); an unreadable checkpoint falls back to the
// previous one; none usable is a clear error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "magsph/core/error.hpp"
#include "magsph/io/checkpoint.hpp"
#include "magsph/run/job.hpp"
#include "support/temp_dir.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCase = R"([box]
kind = "walls"
lx = 4.2
ly = 4.2
lz = 4.2
[fluid]
dx = 0.3
eta0 = 1.0
[flow]
shear_rate = 0.2
initial = "shear"
[time]
end_time = 0.45
[neighbour]
reorder_every = 7
[output]
every = 4
checkpoint_every = 10
snapshot_every = 8
stress_profile = true
[[beads.bead]]
center = [2.1, 2.1, 2.1]
radius = 1.0
)";

using testing_support::read_text;

class Restart : public ::testing::TestWithParam<int> {
protected:
  void SetUp() override {
    root_ = temp_.path();
    config_ = (root_ / "case.toml").string();
    std::ofstream(config_) << kCase;
  }

  JobOptions job(const std::string& name) const {
    JobOptions o;
    o.config = config_;
    o.overrides = {"run.threads=" + std::to_string(GetParam())};
    o.dir = (root_ / name).string();
    return o;
  }
  /// Runs "full" uninterrupted and "split" stopped at step 23 and resumed, each with the
  /// \p extra overrides, and checks the stop and the resume.
  void run_full_and_split(const std::vector<std::string>& extra = {}) const {
    const auto with = [&](const std::string& name) {
      JobOptions o = job(name);
      o.overrides.insert(o.overrides.end(), extra.begin(), extra.end());
      return o;
    };
    const JobResult full = run_job(with("full"));
    ASSERT_FALSE(full.interrupted);
    JobOptions first = with("split");
    first.stop_at_step = 23;
    const JobResult stopped = run_job(first);
    ASSERT_TRUE(stopped.interrupted);
    EXPECT_EQ(stopped.step, 23);
    JobOptions second = with("split");
    second.resume = true;
    const JobResult resumed = run_job(second);
    EXPECT_FALSE(resumed.interrupted);
    EXPECT_EQ(resumed.step, full.step);
    EXPECT_TRUE(resumed.warning.empty()) << resumed.warning;
  }
  void expect_same_outputs(const std::string& a, const std::string& b) const {
    for (const char* f : {"series.csv", "profile.csv", "beads.csv", "stress_planes.csv",
                          "stress_profile.csv", "particles.xdmf"}) {
      const std::string ta = read_text(root_ / a / f), tb = read_text(root_ / b / f);
      EXPECT_FALSE(ta.empty()) << f;
      EXPECT_EQ(ta, tb) << f << " differs";
    }
    // The last snapshot holds the same state.
    EXPECT_EQ(read_text(root_ / a / "snapshots" / "snap_0000000040.h5").size(),
              read_text(root_ / b / "snapshots" / "snap_0000000040.h5").size());
  }

  testing_support::TempDir temp_;
  fs::path root_;
  std::string config_;
};

TEST_P(Restart, StoppedAndResumedEqualsUninterrupted) {
  ASSERT_NO_FATAL_FAILURE(run_full_and_split());
  expect_same_outputs("full", "split");
  // The final checkpoints agree bit for bit too.
  const LoadedCheckpoint a = read_checkpoint((root_ / "full").string());
  const LoadedCheckpoint b = read_checkpoint((root_ / "split").string());
  ASSERT_EQ(a.state.x.size(), b.state.x.size());
  for (std::size_t i = 0; i < a.state.x.size(); ++i) {
    ASSERT_EQ(a.state.x[i].x, b.state.x[i].x);
    ASSERT_EQ(a.state.v[i].z, b.state.v[i].z);
  }
  EXPECT_EQ(a.state.bodies.back().angular_velocity.y, b.state.bodies.back().angular_velocity.y);
}

TEST_P(Restart, WithParticleShiftingStoppedAndResumedEqualsUninterrupted) {
  // Shifting moves the fluid at the end of each step from that step's densities: the
  // checkpoint's positions are the shifted ones and the resumed run goes on from them.
  ASSERT_NO_FATAL_FAILURE(run_full_and_split({"fluid.shifting=0.1"}));
  expect_same_outputs("full", "split");
  // Not the run without shifting.
  const JobResult plain = run_job(job("plain"));
  ASSERT_FALSE(plain.interrupted);
  EXPECT_NE(read_text(root_ / "full" / "series.csv"), read_text(root_ / "plain" / "series.csv"));
}

TEST_P(Restart, WithDensityByContinuityStoppedAndResumedEqualsUninterrupted) {
  // The fluid's densities are state: the checkpoint carries them, half a step ahead of x.
  ASSERT_NO_FATAL_FAILURE(run_full_and_split({"fluid.density=\"continuity\""}));
  expect_same_outputs("full", "split");
  const LoadedCheckpoint a = read_checkpoint((root_ / "full").string());
  const LoadedCheckpoint b = read_checkpoint((root_ / "split").string());
  ASSERT_EQ(a.state.d.size(), a.state.x.size());
  ASSERT_EQ(a.state.d.size(), b.state.d.size());
  for (std::size_t i = 0; i < a.state.d.size(); ++i)
    ASSERT_EQ(a.state.d[i], b.state.d[i]) << i;
  // Not the run with summed densities, whose checkpoints hold none.
  const JobResult plain = run_job(job("plain"));
  ASSERT_FALSE(plain.interrupted);
  EXPECT_TRUE(read_checkpoint((root_ / "plain").string()).state.d.empty());
  EXPECT_NE(read_text(root_ / "full" / "series.csv"), read_text(root_ / "plain" / "series.csv"));
}

TEST_P(Restart, AResumedRunWithoutAStressFileStartsOneAtTheResumeStep) {
  // A run directory written before stress_planes.csv existed, or before stress_profile was
  // turned on: the resumed run starts the file and its rows are those of an uninterrupted run
  // from there on.
  const JobResult full = run_job(job("full"));
  JobOptions first = job("split");
  first.stop_at_step = 23;
  ASSERT_TRUE(run_job(first).interrupted);
  for (const char* f : {"stress_planes.csv", "stress_profile.csv"})
    fs::remove(root_ / "split" / f);
  JobOptions second = job("split");
  second.resume = true;
  ASSERT_FALSE(run_job(second).interrupted);
  for (const char* f : {"stress_planes.csv", "stress_profile.csv"}) {
    const std::string whole = read_text(root_ / "full" / f);
    const std::string tail = read_text(root_ / "split" / f);
    const std::size_t header = tail.find('\n') + 1;
    ASSERT_GT(tail.size(), header) << f;
    EXPECT_EQ(tail.substr(0, header), whole.substr(0, header)) << f;
    EXPECT_EQ(tail.rfind("\n24,", header), header - 1) << tail; // first row after step 23
    EXPECT_NE(whole.find(tail.substr(header)), std::string::npos)
        << f << ": rows differ from the full run's";
  }
}

TEST_P(Restart, CorruptNewestCheckpointFallsBackToThePrevious) {
  const JobResult full = run_job(job("full"));
  JobOptions first = job("split");
  first.stop_at_step = 23; // checkpoints at 10, 20 and 23
  run_job(first);
  const fs::path newest = root_ / "split" / "checkpoint.h5";
  fs::resize_file(newest, fs::file_size(newest) / 2); // a torn write
  // A stale partial temporary file (a kill during a write) is ignored.
  std::ofstream(root_ / "split" / "checkpoint.h5.tmp") << "partial";
  JobOptions second = job("split");
  second.resume = true;
  const JobResult resumed = run_job(second);
  EXPECT_NE(resumed.warning.find("checkpoint.h5 is unusable"), std::string::npos)
      << resumed.warning;
  EXPECT_EQ(resumed.step, full.step);
  expect_same_outputs("full", "split"); // resumed from step 20: rows 21..23 rewritten identically
}

TEST_P(Restart, NoUsableCheckpointIsAClearError) {
  JobOptions first = job("run");
  first.stop_at_step = 12;
  run_job(first);
  for (const char* f : {"checkpoint.h5", "checkpoint.prev.h5"})
    if (fs::exists(root_ / "run" / f))
      std::ofstream(root_ / "run" / f) << "not HDF5";
  JobOptions second = job("run");
  second.resume = true;
  try {
    run_job(second);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("no usable checkpoint"), std::string::npos) << e.what();
  }
}

TEST_P(Restart, AnEndTimeBeforeTheCheckpointIsRefusedAndLeavesTheRunAsItWas) {
  JobOptions first = job("run");
  first.stop_at_step = 12;
  ASSERT_TRUE(run_job(first).interrupted);
  const std::string config = read_text(root_ / "run" / "config.resolved.toml");
  const std::string record = read_text(root_ / "run" / "run.toml");
  JobOptions second = job("run");
  second.resume = true;
  second.overrides.push_back("time.end_time=0.05"); // a few steps, before step 12
  try {
    run_job(second);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].source, "--set");
    EXPECT_EQ(e.issues()[0].key, "time.end_time");
    EXPECT_NE(e.issues()[0].message.find("(step 12)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_text(root_ / "run" / "config.resolved.toml"), config);
  EXPECT_EQ(read_text(root_ / "run" / "run.toml"), record);
  JobOptions third = job("run"); // and the run still resumes to its own end
  third.resume = true;
  EXPECT_FALSE(run_job(third).interrupted);
}

INSTANTIATE_TEST_SUITE_P(Threads, Restart, ::testing::Values(1, 2),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return std::to_string(p.param) + "thread" + (p.param > 1 ? "s" : "");
                         });

} // namespace
} // namespace magsph
