#pragma once
/// \file job.hpp
/// A run as the user sees it: a run directory with the resolved configuration, the run record
/// (run.toml), the CSV series, snapshots and checkpoints; started fresh or resumed from the
/// last checkpoint so that the series continue exactly (bit for bit at the same thread count).

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "magsph/run/runner.hpp"

namespace magsph {

/// The file in a run directory that the run holds locked while it runs (directory_lock.hpp).
inline constexpr const char* kRunLockFile = ".run.lock";

/// Whether \p dir holds anything of a run: false when it does not exist, is empty, or holds
/// only a left-over kRunLockFile (a run that failed before it wrote anything leaves the lock
/// behind, unlocked); true for a path that is not a directory. A fresh run refuses such a
/// directory without --force, and a sweep starts a run afresh only where it holds nothing.
bool run_directory_holds_output(const std::filesystem::path& dir);

struct JobOptions {
  std::string config;                      ///< config file (ignored when resuming)
  std::vector<std::string> overrides;      ///< --set key=value
  std::string dir;                         ///< run directory
  bool force = false;                      ///< reuse a non-empty directory for a fresh run
  bool resume = false;                     ///< continue the run in `dir` from its checkpoint
  std::ostream* log = nullptr;             ///< the derived quantities and progress; nullptr: silent
  bool terminal = false;                   ///< progress as one rewritten line
  const std::atomic<bool>* stop = nullptr; ///< stop request (SIGINT/SIGTERM)
  std::int64_t stop_at_step = -1;          ///< tests: stop as if signalled at this step
};

struct JobResult {
  RunSummary summary;
  std::int64_t step = 0; ///< the step the run ended at
  bool interrupted = false;
  std::string warning; ///< e.g. the newest checkpoint was unusable
};

/// Runs (or resumes) a job. Throws ConfigError, SetupError or IoError before any step is
/// taken when the input is bad; a stopped run writes a checkpoint before returning.
JobResult run_job(const JobOptions& options);

} // namespace magsph
