// A run killed with SIGKILL (no chance to clean up) resumes from its last complete
// checkpoint and ends with the same series as an uninterrupted run.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

constexpr const char* kCase = R"([box]
kind = "walls"
lx = 2.4
ly = 2.4
lz = 3.0
[fluid]
dx = 0.3
eta0 = 1.0
[flow]
shear_rate = 0.5
[time]
end_time = 20.0
[output]
every = 20
checkpoint_every = 100
progress_seconds = 1000.0
[run]
threads = 1
)";

using magsph::testing_support::read_text;

int run_cli(const std::string& args) {
  const int status =
      std::system((std::string(MAGSPH_CLI_PATH) + " " + args + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Runs \p config uninterrupted, then again killed with SIGKILL once a second checkpoint exists
/// (so a previous one is kept), resumes the killed run and compares the series.
void expect_kill_and_resume_lose_nothing(const std::string& config) {
  const magsph::testing_support::TempDir temp;
  const fs::path& root = temp.path();
  const std::string cfg = (root / "case.toml").string();
  std::ofstream(cfg) << config;
  ASSERT_EQ(run_cli("run " + cfg + " -o " + (root / "full").string()), 0);

  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string out = (root / "killed").string();
    execl(MAGSPH_CLI_PATH, MAGSPH_CLI_PATH, "run", cfg.c_str(), "-o", out.c_str(), (char*)nullptr);
    _exit(127);
  }
  const fs::path prev = root / "killed" / "checkpoint.prev.h5";
  for (int k = 0; k < 3000 && !fs::exists(prev); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  ASSERT_EQ(run_cli("run --resume " + (root / "killed").string()), 0);
  for (const char* f : {"series.csv", "profile.csv", "stress_planes.csv"})
    EXPECT_EQ(read_text(root / "full" / f), read_text(root / "killed" / f)) << f;
}

TEST(KillResume, SigkillDuringARunLosesNothingWritten) {
  expect_kill_and_resume_lose_nothing(kCase);
}

TEST(KillResume, CheckpointsOnTheClockAloneResumeToTheSameSeries) {
  // No checkpoint on the step schedule: the two the kill waits for can only come from the
  // clock (every 12 ms of wall time), at whatever steps the run had reached.
  std::string config = kCase;
  const std::string every = "checkpoint_every = 100\n";
  config.replace(config.find(every), every.size(),
                 "checkpoint_every = 0\ncheckpoint_minutes = 0.0002\n");
  expect_kill_and_resume_lose_nothing(config);
}

} // namespace
