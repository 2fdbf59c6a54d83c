#pragma once
/// \file run_record.hpp
/// What a run directory's run.toml (written by run_job, job.hpp) says about the runs made in it:
/// read back by a resumed run, to carry the wall time on, and by a sweep, for its summary.

#include <optional>
#include <string>

namespace magsph {

struct RunRecord {
  std::string status; ///< "running", "completed", "interrupted"; "" without a readable run.toml
  /// The wall time the directory's results cost [s]: wall_seconds_total, summed over the
  /// invocations (each counted to its end, or to its last checkpoint if it was killed); for a
  /// record written before that key existed, end - start of its last invocation. One-second
  /// resolution in the fallback.
  std::optional<double> wall_seconds;
  int invocations = 0; ///< how many invocations ran in the directory (0 when not recorded)
};

/// The record of the run in \p dir.
RunRecord read_run_record(const std::string& dir);

} // namespace magsph
