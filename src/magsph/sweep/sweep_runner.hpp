#pragma once
/// \file sweep_runner.hpp
/// Runs a sweep: every run as a child process `magsph run ...` (or `magsph run --resume DIR`),
/// at most `jobs` at a time, with one progress line per start and finish; a stop request
/// (SIGINT/SIGTERM, caught by the caller) is passed on to the children as SIGTERM, so that
/// they write a checkpoint, and waited for. summary.csv is written at the end, interrupted or
/// not. The library installs no signal handler and never exits.

#include <atomic>
#include <iosfwd>
#include <optional>
#include <string>

#include "magsph/sweep/sweep_file.hpp"

namespace magsph {

struct SweepOptions {
  std::string executable;                  ///< the magsph program (e.g. /proc/self/exe)
  std::optional<int> jobs;                 ///< overrides the sweep file's jobs
  bool dry_run = false;                    ///< list and validate the runs, run nothing
  bool summary_only = false;               ///< write summary.csv as the runs stand, run nothing
  std::ostream* out = nullptr;             ///< the dry-run listing
  std::ostream* log = nullptr;             ///< progress; nullptr: silent
  const std::atomic<bool>* stop = nullptr; ///< stop request
};

struct SweepResult {
  int runs = 0;
  int completed = 0; ///< completed now or before
  int failed = 0;    ///< exited with an error (see the run's log)
  bool interrupted = false;
  std::string summary; ///< path of summary.csv ("" in a dry run)
};

/// Plans (plan_sweep: throws ConfigError before anything starts), then runs the sweep.
/// Throws IoError when the sweep directory or summary cannot be written.
SweepResult run_sweep(const SweepFile& sweep, const SweepOptions& options);

} // namespace magsph
