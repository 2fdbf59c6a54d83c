#pragma once
/// \file sweep_plan.hpp
/// What a sweep will do: every run's directory and configuration, checked in-process before
/// any run starts, and what each run needs (start, resume from its checkpoint, or nothing).

#include <optional>
#include <string>
#include <vector>

#include "magsph/sweep/sweep_file.hpp"

namespace magsph {

enum class RunAction {
  Start,      ///< no directory, or an empty one
  StartForce, ///< a directory without a checkpoint: start afresh with --force
  Resume,     ///< a checkpoint of an unfinished run: `magsph run --resume DIR`
  Skip,       ///< run.toml says status = "completed"
  Extend,     ///< completed, but the sweep now asks for a later time.end_time: resume to it
};

const char* action_name(RunAction action);

/// What \p dir holds, as above (never Extend: that needs the sweep's end time).
RunAction run_action(const std::string& dir);

struct PlannedRun {
  SweepRun run;
  std::string dir; ///< output/name
  std::string log; ///< output/logs/name.log: the run's stdout and stderr
  RunAction action = RunAction::Start;
  /// Resume and Extend: the sweep's time.end_time when it is later than the run's own
  /// (`--resume DIR --set time.end_time=...`); a sweep never shortens a run, so an earlier one
  /// leaves this empty and the run keeps its own end time, with a warning in the plan
  std::optional<double> end_time;
};

struct SweepPlan {
  SweepFile sweep;
  std::vector<PlannedRun> runs;
  int jobs = 1;                      ///< runs in parallel
  std::vector<std::string> warnings; ///< e.g. a finished run made from another configuration
};

/// Expands \p sweep and loads every run's configuration (base + overrides) as `magsph run`
/// will. Throws ConfigError with every problem of every run, each prefixed with the run name
/// ("run 0002_eta0=-1: sweep.toml:7:22: fluid.eta0: must be > 0 (got -1)"; a problem shared
/// by all runs once, as "every run: ..."); a bad value given in the sweep file is located
/// there. \p jobs overrides the file's jobs.
SweepPlan plan_sweep(const SweepFile& sweep, std::optional<int> jobs = std::nullopt);

/// read_sweep_file(), with every problem reported at once: when the file's own problems leave
/// the runs well defined (a bad jobs, an unknown top-level key), the runs are planned too and
/// ConfigError lists the file's problems and then plan_sweep()'s. A file without problems is
/// returned unplanned (plan_sweep() reports its runs' problems).
SweepFile check_sweep_file(const std::string& path);

} // namespace magsph
