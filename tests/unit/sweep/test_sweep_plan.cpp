// Planning a sweep: every run's configuration is checked before anything starts, problems
// carry the run name and point into the sweep file; what a run directory holds decides whether
// a run is started, resumed or skipped.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "magsph/config/config_loader.hpp"
#include "magsph/core/error.hpp"
#include "magsph/sweep/sweep_plan.hpp"
#include "support/temp_dir.hpp"
#include "sweep_test_files.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;
using testing_support::TempDir;
using testing_support::write_sweep;

std::vector<std::string> plan_issues(const std::string& sweep_path) {
  return testing_support::config_issues([&] { (void)plan_sweep(read_sweep_file(sweep_path)); });
}

TEST(SweepPlan, ASweptValueTheConfigRejectsIsReportedWithTheRunName) {
  TempDir dir;
  const auto issues = plan_issues(write_sweep(dir.path(), R"(base = "base.toml"
[parameters]
"fluid.eta0" = [0.5, -1.0, 0]
)"));
  const std::string sweep = (dir.path() / "sweep.toml").string();
  EXPECT_EQ(issues, (std::vector<std::string>{
                        "run 0001_eta0=-1: " + sweep + ":3:22: fluid.eta0: must be > 0 (got -1)",
                        "run 0002_eta0=0: " + sweep + ":3:28: fluid.eta0: must be > 0 (got 0)"}));
}

TEST(SweepPlan, AProblemOfEveryRunIsReportedOnce) {
  TempDir dir;
  const auto issues = plan_issues(write_sweep(dir.path(), R"(base = "base.toml"
[set]
"fluid.viscosty" = 1.0
[parameters]
"fluid.eta0" = [0.5, 1.0]
)"));
  ASSERT_EQ(issues.size(), 1u) << ::testing::PrintToString(issues);
  EXPECT_NE(issues[0].find("every run: "), std::string::npos) << issues[0];
  EXPECT_NE(issues[0].find("sweep.toml:3:20: fluid.viscosty: unknown key"), std::string::npos)
      << issues[0];
}

TEST(SweepPlan, TheFilesOwnProblemsAndTheRunsAreReportedAtOnce) {
  TempDir dir;
  const std::string sweep = write_sweep(dir.path(), R"(base = "base.toml"
jobs = 0
[summary]
last_periods = 1
[parameters]
"fluid.eta0" = [0.5, -1.0]
)");
  const auto issues = testing_support::config_issues([&] { (void)check_sweep_file(sweep); });
  EXPECT_EQ(issues, (std::vector<std::string>{
                        sweep + ":2:8: jobs: must be in [1, 4096] (got 0)",
                        sweep + ":4:16: summary.last_periods: must be in [2, 1000000] (got 1)",
                        "run 0001_eta0=-1: " + sweep + ":6:22: fluid.eta0: must be > 0 (got -1)"}));
  // read_sweep_file() alone reports the file's problems only, as before
  EXPECT_EQ(testing_support::config_issues([&] { (void)read_sweep_file(sweep); }).size(), 2u);
}

TEST(SweepPlan, AProblemThatShapesTheRunsStopsBeforeThem) {
  TempDir dir;
  const std::string sweep = write_sweep(dir.path(), R"(base = "base.toml"
jobs = 0
combine = "zip"
[parameters]
"fluid.eta0" = [0.5, -1.0]
"fluid.rho0" = [1.0]
)");
  const auto issues = testing_support::config_issues([&] { (void)check_sweep_file(sweep); });
  ASSERT_EQ(issues.size(), 2u) << ::testing::PrintToString(issues);
  EXPECT_EQ(issues[0], sweep + ":2:8: jobs: must be in [1, 4096] (got 0)");
  EXPECT_NE(issues[1].find("parameters.fluid.rho0: combine = \"zip\" needs lists of one length"),
            std::string::npos)
      << issues[1];
}

TEST(SweepPlan, AFileWithoutProblemsIsReturnedAsRead) {
  TempDir dir;
  const std::string path = write_sweep(dir.path(), R"(base = "base.toml"
[parameters]
"fluid.eta0" = [0.5, 1.0]
)");
  EXPECT_EQ(check_sweep_file(path).parameters.size(), 1u);
}

TEST(SweepPlan, RunDirectoriesLogsAndJobs) {
  TempDir dir;
  const SweepPlan plan = plan_sweep(read_sweep_file(write_sweep(dir.path(), R"(base = "base.toml"
output = "out"
jobs = 3
[parameters]
"fluid.eta0" = [0.5, 1.0]
)")),
                                    2);
  EXPECT_EQ(plan.jobs, 2); // --jobs wins over the file
  ASSERT_EQ(plan.runs.size(), 2u);
  EXPECT_EQ(plan.runs[1].dir, (dir.path() / "out" / "0001_eta0=1").string());
  EXPECT_EQ(plan.runs[1].log, (dir.path() / "out" / "logs" / "0001_eta0=1.log").string());
  EXPECT_EQ(plan.runs[1].action, RunAction::Start);
  EXPECT_TRUE(plan.warnings.empty());
}

/// A sweep file giving time.end_time = 0.002 [T] and a run directory of its one run, of the same
/// configuration but with \p run_end_time as its own end time, whose run.toml says \p status
/// (with a checkpoint); planned.
SweepPlan plan_with_run(const TempDir& dir, const std::string& status,
                        const std::string& run_end_time) {
  const SweepFile sweep = read_sweep_file(write_sweep(dir.path(), R"(base = "base.toml"
[parameters]
"fluid.eta0" = [0.5]
)"));
  const fs::path run = dir.path() / "sweep" / "0000_eta0=0.5";
  fs::create_directories(run);
  std::ofstream(run / "run.toml") << "status = \"" << status << "\"\n";
  std::ofstream(run / "checkpoint.h5") << "x";
  std::ofstream(run / "config.resolved.toml") << to_toml(load_config(
      sweep.base, {"fluid.eta0=0.5", "time.end_time=" + run_end_time, "run.threads=1"}));
  return plan_sweep(sweep);
}

TEST(SweepPlan, AFinishedRunOfAnotherConfigurationIsKeptWithAWarning) {
  TempDir dir;
  const SweepPlan plan = plan_with_run(dir, "completed", "2.0");
  EXPECT_EQ(plan.runs[0].action, RunAction::Skip);
  ASSERT_EQ(plan.warnings.size(), 1u);
  EXPECT_NE(plan.warnings[0].find("[time] end_time = 2.0 in the run, end_time = 0.002 now"),
            std::string::npos)
      << plan.warnings[0];
}

TEST(SweepPlan, AnInterruptedRunIsResumedToTheFilesLaterEndTime) {
  TempDir dir;
  const SweepPlan plan = plan_with_run(dir, "interrupted", "0.001");
  EXPECT_EQ(plan.runs[0].action, RunAction::Resume);
  ASSERT_TRUE(plan.runs[0].end_time.has_value());
  EXPECT_DOUBLE_EQ(*plan.runs[0].end_time, 0.002);
  EXPECT_TRUE(plan.warnings.empty()) << plan.warnings[0];
}

TEST(SweepPlan, AnInterruptedRunTakenPastTheFilesEndTimeKeepsItsOwn) {
  TempDir dir;
  const SweepPlan plan = plan_with_run(dir, "interrupted", "2.0");
  EXPECT_EQ(plan.runs[0].action, RunAction::Resume);
  EXPECT_FALSE(plan.runs[0].end_time.has_value()) << *plan.runs[0].end_time;
  ASSERT_EQ(plan.warnings.size(), 1u);
  EXPECT_NE(plan.warnings[0].find("[time] end_time = 2.0 in the run, end_time = 0.002 now"),
            std::string::npos)
      << plan.warnings[0];
  EXPECT_NE(plan.warnings[0].find("it is resumed as it is"), std::string::npos) << plan.warnings[0];
}

TEST(SweepPlan, TheRunDirectoryDecidesStartResumeOrSkip) {
  TempDir dir;
  const fs::path run = dir.path() / "run";
  const auto record = [&](const std::string& status) {
    std::ofstream(run / "run.toml") << "version = \"x\"\nstatus = \"" << status << "\"\n";
  };
  EXPECT_EQ(run_action(run.string()), RunAction::Start); // absent
  fs::create_directories(run);
  EXPECT_EQ(run_action(run.string()), RunAction::Start); // empty
  std::ofstream(run / ".run.lock").put('\n');
  EXPECT_EQ(run_action(run.string()), RunAction::Start); // a failed start's left-over lock only
  record("running");                                     // killed before a checkpoint
  EXPECT_EQ(run_action(run.string()), RunAction::StartForce);
  std::ofstream(run / "checkpoint.prev.h5") << "x";
  EXPECT_EQ(run_action(run.string()), RunAction::Resume);
  record("interrupted");
  EXPECT_EQ(run_action(run.string()), RunAction::Resume);
  record("completed");
  EXPECT_EQ(run_action(run.string()), RunAction::Skip);
}

} // namespace
} // namespace magsph
