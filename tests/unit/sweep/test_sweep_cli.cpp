// `magsph sweep` end to end on a tiny Couette cell: two runs, summary.csv, a second invocation
// that skips both, an interrupted run that is resumed, --dry-run, and bad input (exit code 2).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "magsph/io/directory_lock.hpp"
#include "magsph/run/job.hpp"
#include "magsph/sweep/sweep_file.hpp"
#include "support/run_cli.hpp"
#include "support/temp_dir.hpp"
#include "sweep_test_files.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;
using testing_support::read_text;
using testing_support::run_cli;
using testing_support::TempDir;
using testing_support::write_sweep;

/// Two runs of a few dozen steps each (32 and 64), sampled every 2 steps.
constexpr const char* kTwoRuns = R"(base = "base.toml"
output = "out"
jobs = 2
[set]
"time.end_time" = 0.02
[parameters]
"fluid.eta0" = [0.5, 1.0]
)";

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    rows.emplace_back();
    std::istringstream fields(line);
    std::string f;
    while (std::getline(fields, f, ','))
      rows.back().push_back(f);
    if (!line.empty() && line.back() == ',')
      rows.back().emplace_back();
  }
  return rows;
}

TEST(SweepCli, RunsEveryRunWritesTheSummaryAndSkipsFinishedRuns) {
  TempDir dir;
  const std::string sweep = write_sweep(dir.path(), kTwoRuns);
  const auto first = run_cli("sweep " + sweep);
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_NE(first.output.find("start  0000_eta0=0.5  ["), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("finish 0001_eta0=1"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("[2 done, 0 running, 0 queued]"), std::string::npos) << first.output;
  const fs::path out = dir.path() / "out";
  EXPECT_TRUE(fs::exists(out / "0001_eta0=1" / "series.csv"));
  EXPECT_TRUE(fs::exists(out / "logs" / "0001_eta0=1.log"));

  const std::string summary = read_text(out / "summary.csv");
  const auto rows = csv_rows(summary);
  ASSERT_EQ(rows.size(), 3u) << summary;
  EXPECT_EQ(rows[0], (std::vector<std::string>{
                         "index", "name", "fluid.eta0", "eta_over_eta0_mean", "eta_over_eta0_error",
                         "eta_over_eta0_min", "eta_over_eta0_max", "n_blocks", "averaged_over",
                         "field_period[T]", "broken", "wall_seconds", "status", "transient[T]",
                         "transient_strain", "period_means", "pressure_part_mean"}));
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), rows[0].size()) << summary;
    EXPECT_EQ(rows[r][0], std::to_string(r - 1));
    EXPECT_EQ(rows[r][7], "8");
    EXPECT_EQ(rows[r][8], "equal_blocks"); // no field
    EXPECT_EQ(rows[r][9], "0");
    EXPECT_EQ(rows[r][10], "0");
    EXPECT_EQ(rows[r][12], "completed");
    EXPECT_GT(std::stod(rows[r][13]), 0.0); // a quarter of the run, without a field
    EXPECT_EQ(rows[r][15], "");             // no field, no period means
    // The lattice in undisturbed shear: the pressure carries next to no shear stress.
    EXPECT_LT(std::abs(std::stod(rows[r][16])), 1e-3) << summary;
    const double mean = std::stod(rows[r][3]), lo = std::stod(rows[r][5]),
                 hi = std::stod(rows[r][6]);
    EXPECT_LE(lo, mean);
    EXPECT_LE(mean, hi);
    EXPECT_GE(std::stod(rows[r][4]), 0.0);
  }
  EXPECT_EQ(rows[1][1], "0000_eta0=0.5");
  EXPECT_EQ(rows[1][2], "0.5");
  EXPECT_EQ(rows[2][2], "1");

  const auto second = run_cli("sweep " + sweep);
  ASSERT_EQ(second.code, 0) << second.output;
  EXPECT_NE(second.output.find("2 completed before"), std::string::npos) << second.output;
  EXPECT_EQ(second.output.find("start  "), std::string::npos) << second.output;
  // The status view gives each finished run's mean as the summary does.
  const auto dry = run_cli("sweep --dry-run " + sweep);
  ASSERT_EQ(dry.code, 0) << dry.output;
  EXPECT_NE(dry.output.find(fmt::format("  [eta/eta0 {:.4g} +- ", std::stod(rows[1][3]))),
            std::string::npos)
      << dry.output << summary;
  EXPECT_NE(dry.output.find(" (8 equal_blocks)]\n"), std::string::npos) << dry.output;
  EXPECT_EQ(dry.output.find("so far"), std::string::npos) << dry.output;
  EXPECT_EQ(read_text(out / "summary.csv"), summary);
  // --summary writes the same summary and runs nothing.
  fs::remove(out / "summary.csv");
  const auto only = run_cli("sweep --summary " + sweep);
  ASSERT_EQ(only.code, 0) << only.output;
  EXPECT_NE(only.output.find("2 of 2 run(s) completed; summary in"), std::string::npos)
      << only.output;
  EXPECT_EQ(read_text(out / "summary.csv"), summary);
  EXPECT_EQ(run_cli("sweep --summary --dry-run " + sweep).code, 2); // one or the other
}

/// Run 0 of \p sweep as the sweep would start it, stopped at step 10 of its 32.
JobOptions interrupt_first_run(const std::string& sweep, const fs::path& dir) {
  const SweepFile file = read_sweep_file(sweep);
  JobOptions job;
  job.config = file.base;
  job.overrides = expand_sweep(file)[0].overrides;
  job.dir = (dir / "out" / "0000_eta0=0.5").string();
  job.stop_at_step = 10;
  EXPECT_TRUE(run_job(job).interrupted);
  return job;
}

TEST(SweepCli, AnInterruptedRunIsResumed) {
  TempDir dir;
  const std::string sweep = write_sweep(dir.path(), kTwoRuns);
  const JobOptions job = interrupt_first_run(sweep, dir.path());
  ASSERT_TRUE(fs::exists(fs::path(job.dir) / "checkpoint.h5"));
  // The wall time goes on from the record: make the first invocation look 1000 s long.
  const fs::path record_path = fs::path(job.dir) / "run.toml";
  std::string record = read_text(record_path);
  ASSERT_NE(record.find("invocations = 1\n"), std::string::npos) << record;
  const std::size_t total = record.find("wall_seconds_total = ");
  ASSERT_NE(total, std::string::npos) << record;
  record.replace(total, record.find('\n', total) - total, "wall_seconds_total = 1000.0");
  std::ofstream(record_path) << record;

  const auto r = run_cli("sweep " + sweep + " --jobs 1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("start  0000_eta0=0.5 (resume)"), std::string::npos) << r.output;
  EXPECT_NE(read_text(fs::path(job.dir) / "run.toml").find("resumed_from_step = 10"),
            std::string::npos);
  EXPECT_NE(read_text(dir.path() / "out" / "summary.csv").find("0000_eta0=0.5,0.5,"),
            std::string::npos);
  EXPECT_NE(read_text(record_path).find("invocations = 2\n"), std::string::npos);
  const auto rows = csv_rows(read_text(dir.path() / "out" / "summary.csv"));
  ASSERT_EQ(rows.size(), 3u);
  const auto column = std::find(rows[0].begin(), rows[0].end(), "wall_seconds") - rows[0].begin();
  ASSERT_LT(column, static_cast<std::ptrdiff_t>(rows[1].size()));
  const double wall = std::stod(rows[1][column]); // the resumed run: 1000 s and its second part
  EXPECT_GE(wall, 1000.0);
  EXPECT_LT(wall, 1100.0);
}

TEST(SweepCli, DryRunSaysWhereAnUnfinishedRunStandsAndWhatIsRunning) {
  TempDir dir;
  const std::string sweep = write_sweep(dir.path(), kTwoRuns);
  const JobOptions job = interrupt_first_run(sweep, dir.path()); // at t = 10 x 0.02/32
  ASSERT_TRUE(fs::exists(fs::path(job.dir) / "checkpoint.h5"));

  const auto idle = run_cli("sweep --dry-run " + sweep);
  ASSERT_EQ(idle.code, 0) << idle.output;
  EXPECT_NE(idle.output.find("0000_eta0=0.5  --set fluid.eta0=0.5  [at t = 0.00625 [T]]\n"),
            std::string::npos)
      << idle.output;
  EXPECT_NE(idle.output.find("0001_eta0=1    --set fluid.eta0=1.0\n"), std::string::npos)
      << idle.output;
  EXPECT_EQ(idle.output.find("running"), std::string::npos) << idle.output;
  // --summary: the summary as the runs stand, with nothing started.
  const auto only = run_cli("sweep --summary " + sweep);
  ASSERT_EQ(only.code, 0) << only.output;
  EXPECT_NE(only.output.find("0 of 2 run(s) completed"), std::string::npos) << only.output;
  const auto rows = csv_rows(read_text(dir.path() / "out" / "summary.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][12], "interrupted");
  EXPECT_EQ(rows[2][12], "pending");
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "0001_eta0=1"));

  {
    // What a run of run 0's directory and a sweep of the output hold while they run.
    const DirectoryLock run(job.dir, kRunLockFile, "busy");
    {
      const DirectoryLock other_sweep(dir.path() / "out", ".sweep.lock", "busy");
      const auto busy = run_cli("sweep --dry-run " + sweep);
      ASSERT_EQ(busy.code, 0) << busy.output;
      EXPECT_NE(busy.output.find("[at t = 0.00625 [T], running]"), std::string::npos)
          << busy.output;
      EXPECT_NE(busy.output.find("a magsph sweep is running in this output directory now"),
                std::string::npos)
          << busy.output;
    }
    // The sweep leaves the run in use alone, runs the other and says why it did not finish.
    const auto r = run_cli("sweep " + sweep + " --jobs 1");
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("is in use by another magsph process"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("1 of 2 run(s) completed, 1 failed"), std::string::npos) << r.output;
  }
  EXPECT_NE(read_text(fs::path(job.dir) / "run.toml").find("status = \"interrupted\""),
            std::string::npos);
}

TEST(SweepCli, ALaterEndTimeExtendsCompletedRunsFromTheirCheckpoints) {
  TempDir dir;
  const std::string sweep = write_sweep(dir.path(), kTwoRuns);
  ASSERT_EQ(run_cli("sweep " + sweep).code, 0);
  const fs::path run = dir.path() / "out" / "0000_eta0=0.5";
  const std::string before = read_text(run / "series.csv");

  std::string longer = kTwoRuns;
  longer.replace(longer.find("0.02"), 4, "0.03");
  write_sweep(dir.path(), longer);
  const auto dry = run_cli("sweep --dry-run " + sweep);
  ASSERT_EQ(dry.code, 0) << dry.output;
  EXPECT_NE(dry.output.find("extend            0000_eta0=0.5"), std::string::npos) << dry.output;
  EXPECT_NE(dry.output.find("(to t = 0.03 [T])"), std::string::npos) << dry.output;
  EXPECT_EQ(dry.output.find("warning"), std::string::npos) << dry.output; // not a difference

  const auto r = run_cli("sweep " + sweep);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("start  0000_eta0=0.5 (extend)"), std::string::npos) << r.output;
  const std::string after = read_text(run / "series.csv");
  EXPECT_EQ(after.rfind(before, 0), 0u); // the first part kept as it was, then more rows
  EXPECT_GT(after.size(), before.size());
  const std::string record = read_text(run / "run.toml");
  EXPECT_NE(record.find("resumed_from_step = 32"), std::string::npos) << record;
  EXPECT_NE(record.find("resumed_with = [\"time.end_time=0.03\"]"), std::string::npos) << record;
  EXPECT_NE(read_text(run / "config.resolved.toml").find("end_time = 0.03"), std::string::npos);
  EXPECT_NE(
      read_text(dir.path() / "out" / "logs" / "0000_eta0=0.5.log").find("estimated run time left"),
      std::string::npos); // of the 16 steps from 32 to 48

  // A third invocation finds both runs at the new end: nothing to do.
  const auto again = run_cli("sweep " + sweep);
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("2 completed before"), std::string::npos) << again.output;
}

TEST(SweepCli, DryRunListsAndValidatesTheRunsAndRunsNothing) {
  TempDir dir;
  const auto r = run_cli("sweep --dry-run " + write_sweep(dir.path(), kTwoRuns));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2 run(s), 2 at a time, 1 thread(s) each"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("every run: --set time.end_time=0.02 --set run.threads=1"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("start             0001_eta0=1    --set fluid.eta0=1.0\n"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(SweepCli, BadInputIsExitCode2AndNothingIsWritten) {
  TempDir dir;
  const auto bad_value = run_cli("sweep " + write_sweep(dir.path(), R"(base = "base.toml"
output = "out"
[parameters]
"fluid.eta0" = [0.5, -2.0]
)"));
  EXPECT_EQ(bad_value.code, 2) << bad_value.output;
  EXPECT_NE(bad_value.output.find("run 0001_eta0=-2: "), std::string::npos) << bad_value.output;
  EXPECT_NE(bad_value.output.find("fluid.eta0: must be > 0 (got -2)"), std::string::npos)
      << bad_value.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
  const auto unknown =
      run_cli("sweep " + write_sweep(dir.path(), "base = \"base.toml\"\nbsae = 1\n"));
  EXPECT_EQ(unknown.code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("sweep.toml:2:1: bsae: unknown key"), std::string::npos)
      << unknown.output;
  EXPECT_EQ(run_cli("sweep " + dir.file("absent.toml")).code, 2);
}

} // namespace
} // namespace magsph
