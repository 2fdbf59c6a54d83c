#pragma once
/// \file runner.hpp
/// Drives a simulation up to a step, calls the samplers on their schedule (every `every`
/// steps of the global step count, and at the last step), writes checkpoints on theirs and
/// whenever `checkpoint_seconds` of wall time have passed since the last one, and
/// shows progress (rate and ETA) on a stream: one rewritten line on a terminal, plain periodic
/// lines otherwise. A stop request (signal) ends the run after the current step without an
/// off-schedule sample, so that a resumed run continues the series exactly.

#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "magsph/diagnostics/sampler.hpp"
#include "magsph/run/simulation.hpp"

namespace magsph {

struct RunOptions {
  std::int64_t end_step = 0;         ///< run until sim.step_index() reaches this
  std::int64_t every = 100;          ///< steps between samples
  bool sample_at_start = true;       ///< false when resuming (the row exists already)
  std::int64_t checkpoint_every = 0; ///< steps between checkpoints; 0: none on a schedule
  double checkpoint_seconds = 0.0;   ///< wall seconds since the last one that force one; 0: never
  std::function<void(const Simulation&)> checkpoint; ///< writes one checkpoint
  double progress_seconds = 5.0;                     ///< wall seconds between progress reports
  std::ostream* progress = nullptr;                  ///< where progress goes; nullptr: silent
  bool terminal = false;                   ///< rewrite one line with '\r' instead of printing lines
  const std::atomic<bool>* stop = nullptr; ///< set (by a signal handler) to stop after a step
  std::int64_t stop_at_step = -1; ///< behave as if stopped on reaching this step (tests); -1: never
};

struct RunSummary {
  std::int64_t steps = 0; ///< steps taken in this call
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;
  bool interrupted = false; ///< stopped through RunOptions::stop
};

RunSummary run(Simulation& sim, std::vector<std::unique_ptr<Sampler>>& samplers,
               const RunOptions& options);

/// "1:02:03" style duration; "-" for a non-finite value.
std::string format_duration(double seconds);

} // namespace magsph
