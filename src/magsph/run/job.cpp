#include "magsph/run/job.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>

#include "magsph/config/config_loader.hpp"
#include "magsph/core/error.hpp"
#include "magsph/diagnostics/snapshot_sampler.hpp"
#include "magsph/io/checkpoint.hpp"
#include "magsph/io/directory_lock.hpp"
#include "magsph/run/report.hpp"
#include "magsph/run/run_record.hpp"
#include "magsph/version.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  return gethostname(buf, sizeof buf - 1) == 0 ? buf : "unknown";
}

/// The lock a run holds on its directory from before it reads or writes anything in it to its
/// end (directory_lock.hpp).
std::unique_ptr<DirectoryLock> lock_run_directory(const fs::path& dir) {
  return std::make_unique<DirectoryLock>(
      dir, kRunLockFile,
      fmt::format("run directory {} is in use by another magsph process (a run, a resume or a "
                  "sweep's run); wait for it to end or stop it first",
                  dir.string()));
}

void write_text(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out)
      throw IoError(fmt::format("cannot write {}", tmp.string()));
  }
  fs::rename(tmp, path);
}

/// The run record: what produced the results in this directory.
struct Record {
  std::string config, start, end, status, resumed;
  int threads = 0;
  const RunSummary* summary = nullptr;
  // The wall time of the earlier invocations in this directory and their number with this one.
  double earlier_wall_seconds = 0.0;
  int invocations = 1;
  std::chrono::steady_clock::time_point began = std::chrono::steady_clock::now();

  std::string text() const {
    std::string r = fmt::format(
        "# magsph run record\nversion = \"{}\"\ngit_commit = \"{}\"\nbuild_type = \"{}\"\n"
        "compiler_flags = \"{}\"\nconfig = \"{}\"\nthreads = {}\nhost = \"{}\"\nstart = \"{}\"\n",
        kVersion, kGitCommit, kBuildType, kCompilerFlags, config, threads, host_name(), start);
    if (!resumed.empty())
      r += resumed;
    if (!end.empty())
      r += fmt::format("end = \"{}\"\n", end);
    r += fmt::format("status = \"{}\"\n", status);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    r += fmt::format("invocations = {}\nwall_seconds_total = {:.3f}\n", invocations,
                     earlier_wall_seconds + elapsed);
    if (summary)
      r += fmt::format("steps = {}\nwall_seconds = {:.3f}\nparticle_steps_per_second = {:.4g}\n",
                       summary->steps, summary->wall_seconds, summary->particle_steps_per_second);
    return r;
  }
};

} // namespace

bool run_directory_holds_output(const std::filesystem::path& dir) {
  std::error_code ec; // what cannot be read counts as nothing: writing there will say why
  if (!fs::exists(dir, ec))
    return false;
  if (!fs::is_directory(dir, ec))
    return true;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != kRunLockFile)
      return true;
  return false;
}

JobResult run_job(const JobOptions& o) {
  const fs::path dir = o.dir;
  const std::string resolved_path = (dir / "config.resolved.toml").string();
  std::optional<LoadedCheckpoint> checkpoint;
  SimulationParams params;
  std::unique_ptr<DirectoryLock> lock; // taken as soon as the directory exists
  if (o.resume) {
    if (!fs::exists(resolved_path))
      throw IoError(fmt::format("cannot resume {}: no config.resolved.toml", dir.string()));
    lock = lock_run_directory(dir);
    params = load_config(resolved_path, o.overrides);
    checkpoint = read_checkpoint(dir.string());
  } else {
    params = load_config(o.config, o.overrides);
    if (run_directory_holds_output(dir) && !o.force)
      throw IoError(fmt::format("run directory {} exists and is not empty (use --force to reuse "
                                "it, --resume to continue)",
                                dir.string()));
    if (fs::is_directory(dir))
      lock = lock_run_directory(dir);
  }
  const DerivedQuantities q = derive(params);
  // A resumed run goes on from its checkpoint: an end time before it would leave the directory
  // saying the run ended earlier than its series do.
  if (checkpoint && checkpoint->state.step > q.steps) {
    const bool from_set = std::any_of(o.overrides.begin(), o.overrides.end(), [](const auto& s) {
      return s.starts_with("time.end_time=");
    });
    throw ConfigError({{from_set ? "--set" : resolved_path, 0, 0, "time.end_time",
                        fmt::format("{:.6g} [T] (step {}) lies before the checkpoint at t = {:.6g} "
                                    "(step {}): a resumed run cannot be shortened; give an end "
                                    "time after it, or leave time.end_time as it is",
                                    params.time.end_time, q.steps, checkpoint->state.time,
                                    checkpoint->state.step)}});
  }
  const int threads = params.threads > 0 ? params.threads : omp_get_max_threads();
  const std::string config_text = to_toml(params);
  if (o.log)
    *o.log << describe(params, q, threads, checkpoint ? checkpoint->state.step : 0);

  Simulation sim(params);
  JobResult result;
  Record record;
  record.config = o.resume ? resolved_path : o.config;
  record.threads = threads;
  record.start = now_iso();
  record.status = "running";
  std::optional<std::int64_t> resume_step;
  if (checkpoint) {
    sim.restore(checkpoint->state);
    resume_step = checkpoint->state.step;
    result.warning = checkpoint->warning;
    if (!result.warning.empty() && o.log)
      *o.log << "warning: " << result.warning << '\n';
    record.resumed = fmt::format("resumed_from_step = {}\nresumed_from = \"{}\"\n", *resume_step,
                                 checkpoint->path);
    // The wall time goes on from the last record: its total to its end, or to the last
    // checkpoint of an invocation that was killed (what came after it is repeated now).
    const RunRecord before = read_run_record(dir.string());
    record.earlier_wall_seconds = before.wall_seconds.value_or(0.0);
    record.invocations = std::max(before.invocations, 1) + 1;
    if (o.log)
      *o.log << fmt::format("resuming at step {} (t = {:.6g}) from {}\n", *resume_step,
                            checkpoint->state.time, checkpoint->path);
    // Overrides given on resume (a later time.end_time, say) become the run's configuration:
    // the directory then says what its last part was run with, and a later resume goes on
    // from there.
    if (!o.overrides.empty()) {
      write_text(dir / "config.resolved.toml", config_text);
      std::string list;
      for (const std::string& s : o.overrides) {
        std::string quoted = "\"";
        for (const char c : s)
          quoted += c == '"' || c == '\\' ? std::string{'\\', c} : std::string(1, c);
        list += (list.empty() ? "" : ", ") + quoted + "\"";
      }
      record.resumed += fmt::format("resumed_with = [{}]\n", list);
    }
  } else {
    fs::create_directories(dir);
    if (!lock)
      lock = lock_run_directory(dir);
    write_text(dir / "config.resolved.toml", config_text);
  }
  write_text(dir / "run.toml", record.text());

  auto samplers = default_samplers(sim, dir.string(), resume_step);
  if (params.output.snapshot_every > 0)
    samplers.push_back(std::make_unique<SnapshotSampler>(sim, dir.string(), resume_step));
  RunOptions opts;
  opts.end_step = q.steps;
  opts.every = params.output.every;
  opts.sample_at_start = !resume_step.has_value();
  opts.checkpoint_every = params.output.checkpoint_every;
  opts.checkpoint_seconds = 60.0 * params.output.checkpoint_minutes;
  opts.checkpoint = [&](const Simulation& s) {
    write_checkpoint(s, dir.string(), config_text);
    write_text(dir / "run.toml", record.text()); // the wall time so far, should the run be killed
  };
  opts.progress_seconds = params.output.progress_seconds;
  opts.progress = o.log;
  opts.terminal = o.terminal;
  opts.stop = o.stop;
  opts.stop_at_step = o.stop_at_step;
  const std::int64_t builds0 = sim.neighbours().builds();
  result.summary = run(sim, samplers, opts);
  const std::int64_t builds = sim.neighbours().builds() - builds0;
  result.step = sim.step_index();
  result.interrupted = result.summary.interrupted;
  write_checkpoint(sim, dir.string(), config_text); // resumable, or extensible with --set

  record.end = now_iso();
  record.status = result.interrupted ? "interrupted" : "completed";
  record.summary = &result.summary;
  write_text(dir / "run.toml", record.text());
  if (o.log) {
    // Fluid caught in a gap narrower than dx between bodies (no_slip_bound.hpp): how often.
    const std::int64_t bounded = sim.no_slip_bounded();
    std::string caught =
        bounded > 0 ? fmt::format(", no-slip coupling bounded at {} particle-steps", bounded) : "";
    const ForceAlternation& alternation = sim.force_alternation();
    if (alternation.episodes() > 0)
      caught += fmt::format(", the force on a bead alternated step to step in {} episode(s) from "
                            "t = {:.6g} [T] (largest swing {:.3g} [M L T^-2])",
                            alternation.episodes(), alternation.first_time(),
                            alternation.largest_swing());
    *o.log << fmt::format("{} at step {} after {} steps in {} ({:.3g} particle-steps/s, "
                          "neighbour list rebuilt {} times{}); output in {}\n",
                          record.status, result.step, result.summary.steps,
                          format_duration(result.summary.wall_seconds),
                          result.summary.particle_steps_per_second, builds, caught, dir.string());
  }
  return result;
}

} // namespace magsph
