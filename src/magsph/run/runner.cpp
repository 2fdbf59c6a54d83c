#include "magsph/run/runner.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ostream>

namespace magsph {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0)
    return "-";
  const auto s = static_cast<long long>(std::llround(seconds));
  return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}

RunSummary run(Simulation& sim, std::vector<std::unique_ptr<Sampler>>& samplers,
               const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_report = start;
  auto last_checkpoint = start;
  const double particles = static_cast<double>(sim.particles().size());
  const std::int64_t first_step = sim.step_index();
  RunSummary summary;

  auto sample_all = [&] {
    for (auto& s : samplers)
      s->sample(sim);
  };
  auto report = [&](bool final_line) {
    if (!options.progress)
      return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const auto done = static_cast<double>(summary.steps);
    const auto todo = static_cast<double>(options.end_step - first_step);
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const double eta = rate > 0 ? (todo - done) / rate : NAN;
    const auto total = static_cast<double>(options.end_step);
    const std::string line = fmt::format(
        "step {}/{} ({:.1f}%)  t = {:.6g} [T]  {:.3g} particle-steps/s  elapsed {}  ETA {}",
        sim.step_index(), options.end_step,
        total > 0 ? 100.0 * static_cast<double>(sim.step_index()) / total : 100.0, sim.time(),
        rate * particles, format_duration(elapsed), format_duration(eta));
    if (options.terminal)
      *options.progress << '\r' << line << "\x1b[K" << (final_line ? "\n" : "");
    else
      *options.progress << line << '\n';
    options.progress->flush();
  };

  if (options.sample_at_start)
    sample_all();
  bool warned = false;
  while (sim.step_index() < options.end_step) {
    if ((options.stop && options.stop->load()) || sim.step_index() == options.stop_at_step) {
      summary.interrupted = true;
      break;
    }
    sim.step();
    ++summary.steps;
    const std::int64_t step = sim.step_index();
    if (options.progress && !warned && sim.force_alternation().episodes() > 0) {
      // Once a run: its last line counts the episodes (job.cpp).
      *options.progress << (options.terminal ? "\n" : "")
                        << fmt::format("warning: at t = {:.6g} [T] the fluid's force on a bead "
                                       "flips from step to step, an unstable time step near a "
                                       "contact; time.dt_safety = 0.8 removes it (docs/MODEL.md, "
                                       "\"The no-slip coupling's bound\")\n",
                                       sim.force_alternation().first_time());
      warned = true;
    }
    if (step % options.every == 0 || step == options.end_step)
      sample_all();
    auto now = Clock::now();
    const bool scheduled = options.checkpoint_every > 0 && step % options.checkpoint_every == 0;
    const bool overdue =
        options.checkpoint_seconds > 0.0 &&
        std::chrono::duration<double>(now - last_checkpoint).count() >= options.checkpoint_seconds;
    if (options.checkpoint && (scheduled || overdue) && step != options.end_step) {
      options.checkpoint(sim);
      now = last_checkpoint = Clock::now();
    }
    if (std::chrono::duration<double>(now - last_report).count() >= options.progress_seconds) {
      report(false);
      last_report = now;
    }
  }
  report(true);
  summary.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  summary.particle_steps_per_second =
      summary.wall_seconds > 0
          ? static_cast<double>(summary.steps) * particles / summary.wall_seconds
          : 0.0;
  return summary;
}

} // namespace magsph
