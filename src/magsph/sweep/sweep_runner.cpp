#include "magsph/sweep/sweep_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <thread>
#include <vector>

#include "magsph/config/config_reader.hpp"
#include "magsph/core/error.hpp"
#include "magsph/io/directory_lock.hpp"
#include "magsph/run/job.hpp"
#include "magsph/run/runner.hpp"
#include "magsph/sweep/sweep_plan.hpp"
#include "magsph/sweep/sweep_summary.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;

/// The file in a sweep's output directory that the sweep holds locked while it runs.
constexpr const char* kSweepLockFile = ".sweep.lock";
using Clock = std::chrono::steady_clock;

/// How often the children are polled.
constexpr std::chrono::milliseconds kPoll{50};

/// The command line of one run.
std::vector<std::string> command(const std::string& exe, const SweepFile& sweep,
                                 const PlannedRun& p) {
  if (p.action == RunAction::Resume || p.action == RunAction::Extend) {
    std::vector<std::string> argv{exe, "run", "--resume", p.dir};
    if (p.end_time) {
      argv.emplace_back("--set");
      argv.push_back("time.end_time=" + detail::toml_float(*p.end_time));
    }
    return argv;
  }
  std::vector<std::string> argv{exe, "run", sweep.base, "-o", p.dir};
  if (p.action == RunAction::StartForce)
    argv.emplace_back("--force");
  for (const std::string& o : p.run.overrides) {
    argv.emplace_back("--set");
    argv.push_back(o);
  }
  return argv;
}

/// Starts \p argv with stdout and stderr appended to \p log; -1 with \p error set on failure.
pid_t spawn(const std::vector<std::string>& argv, const std::string& log, std::string& error) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &files, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) {
    error = fmt::format("cannot start {}: {}", argv[0], std::strerror(rc));
    return -1;
  }
  return pid;
}

/// The last non-empty line of \p path ("" if none): a failed run's error message.
std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      last = line;
  return last;
}

std::string joined(const std::vector<std::string>& overrides, std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t k = from; k < to; ++k)
    out += (out.empty() ? "--set " : " --set ") + overrides[k];
  return out;
}

/// Where a run stands: for an unfinished one "at t = T [T]" from the last whole row of its
/// series and ", running" while a process holds its directory, and for any run with enough of
/// a series its mean eta/eta0 as summary.csv would give it ("so far" while unfinished); "" for
/// a run not begun.
std::string progress(const PlannedRun& p, const SummaryOptions& options) {
  if (p.action == RunAction::Start)
    return "";
  const SweepRow row = summarise_run(p.dir, options);
  std::string at;
  if (p.action != RunAction::Skip && row.last_time)
    at = fmt::format("at t = {:.6g} [T]", *row.last_time);
  if (row.average)
    at += fmt::format("{}eta/eta0 {}{:.4g} +- {:.2g} ({} {})", at.empty() ? "" : ", ",
                      p.action == RunAction::Skip ? "" : "so far ", row.average->mean,
                      row.average->error, row.average->blocks, to_string(row.average->kind));
  if (lock_is_held(p.dir, kRunLockFile))
    at += at.empty() ? "running" : ", running";
  return at.empty() ? "" : "  [" + at + "]";
}

void list(const SweepPlan& plan, std::ostream& out) {
  const SweepFile& s = plan.sweep;
  out << fmt::format("{}: {} run(s), {} at a time, {} thread(s) each\n  base   {}\n  output {}\n",
                     s.path, plan.runs.size(), plan.jobs, s.threads_per_run, s.base, s.output);
  if (lock_is_held(s.output, kSweepLockFile))
    out << "  a magsph sweep is running in this output directory now\n";
  const std::size_t fixed = s.set.size();
  if (!plan.runs.empty()) {
    const auto& o = plan.runs.front().run.overrides;
    out << "  every run: " << joined(o, 0, fixed) << (fixed ? " " : "")
        << joined(o, o.size() - 1, o.size()) << '\n';
  }
  std::size_t width = 0;
  for (const PlannedRun& p : plan.runs)
    width = std::max(width, p.run.name.size());
  for (const PlannedRun& p : plan.runs)
    out << fmt::format("  {:<16}  {:<{}}  {}{}{}\n", action_name(p.action), p.run.name, width,
                       joined(p.run.overrides, fixed, p.run.overrides.size() - 1),
                       p.end_time ? fmt::format("  (to t = {:.6g} [T])", *p.end_time) : "",
                       progress(p, s.summary));
}

struct Child {
  std::size_t run;
  pid_t pid;
  Clock::time_point start;
};

} // namespace

SweepResult run_sweep(const SweepFile& sweep, const SweepOptions& o) {
  const SweepPlan plan = plan_sweep(sweep, o.jobs);
  if (o.log)
    for (const std::string& w : plan.warnings)
      *o.log << "warning: " << w << '\n';
  SweepResult result;
  result.runs = static_cast<int>(plan.runs.size());
  if (o.dry_run) {
    if (o.out)
      list(plan, *o.out);
    return result;
  }
  if (o.summary_only) { // atomic, so a sweep running in the directory can write it too
    result.summary = write_summary(plan, {}, o.log);
    for (const PlannedRun& p : plan.runs) // the plan read each run's status: completed ones
      result.completed += p.action == RunAction::Skip || p.action == RunAction::Extend ? 1 : 0;
    if (o.log)
      *o.log << fmt::format("sweep: {} of {} run(s) completed; summary in {}\n", result.completed,
                            plan.runs.size(), result.summary);
    return result;
  }
  fs::create_directories(fs::path(sweep.output) / "logs");
  const DirectoryLock lock(sweep.output, kSweepLockFile,
                           fmt::format("another magsph sweep is running in {}", sweep.output));

  const auto t0 = Clock::now();
  std::deque<std::size_t> queue;
  std::vector<Child> running;
  std::vector<std::string> status(plan.runs.size());
  int done = 0;
  const auto say = [&](const std::string& what) {
    if (!o.log)
      return;
    *o.log << fmt::format("sweep {}  {}  [{} done, {} running, {} queued]\n",
                          format_duration(std::chrono::duration<double>(Clock::now() - t0).count()),
                          what, done, running.size(), queue.size());
    o.log->flush();
  };
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    if (plan.runs[k].action == RunAction::Skip) {
      ++done;
      ++result.completed;
    } else {
      queue.push_back(k);
    }
  }
  say(fmt::format("{}: {} run(s), {} completed before, {} at a time; output in {}", sweep.path,
                  plan.runs.size(), done, plan.jobs, sweep.output));

  bool stopping = false;
  while (true) {
    if (!stopping && o.stop && o.stop->load()) {
      stopping = true;
      for (const Child& c : running)
        kill(c.pid, SIGTERM);
      say("stop requested: the running runs write a checkpoint and stop");
    }
    while (!stopping && running.size() < static_cast<std::size_t>(plan.jobs) && !queue.empty()) {
      const std::size_t k = queue.front();
      queue.pop_front();
      const PlannedRun& p = plan.runs[k];
      std::string error;
      const pid_t pid = spawn(command(o.executable, sweep, p), p.log, error);
      if (pid < 0) {
        status[k] = "failed";
        ++result.failed;
        ++done;
        say(fmt::format("failed {}: {}", p.run.name, error));
        continue;
      }
      running.push_back({k, pid, Clock::now()});
      say(fmt::format("start  {}{}", p.run.name,
                      p.action == RunAction::Start ? ""
                                                   : fmt::format(" ({})", action_name(p.action))));
    }
    if (running.empty())
      break; // all done, or stopped
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int wstatus = 0;
      const pid_t r = waitpid(it->pid, &wstatus, WNOHANG);
      if (r == 0 || (r < 0 && errno == EINTR)) {
        ++it;
        continue;
      }
      reaped = true;
      const Child child = *it;
      it = running.erase(it);
      const PlannedRun& p = plan.runs[child.run];
      const std::string wall =
          format_duration(std::chrono::duration<double>(Clock::now() - child.start).count());
      const bool exited = r > 0 && WIFEXITED(wstatus);
      const int code = exited ? WEXITSTATUS(wstatus) : -1;
      if (code == 0) {
        ++done;
        ++result.completed;
        say(fmt::format("finish {} in {}", p.run.name, wall));
      } else if (code == 130 || (stopping && !exited)) {
        status[child.run] = "interrupted";
        say(fmt::format("stopped {} after {}", p.run.name, wall));
      } else {
        ++done;
        ++result.failed;
        status[child.run] = "failed";
        const std::string why = r > 0 && WIFSIGNALED(wstatus)
                                    ? fmt::format("killed by signal {}", WTERMSIG(wstatus))
                                    : fmt::format("exit code {}", code);
        say(fmt::format("failed {} after {} ({}); {}: {}", p.run.name, wall, why, p.log,
                        last_line(p.log)));
      }
    }
    if (!reaped)
      std::this_thread::sleep_for(kPoll);
  }
  result.interrupted = stopping;
  result.summary = write_summary(plan, status, o.log);
  say(fmt::format("{}{} of {} run(s) completed, {} failed; summary in {}",
                  stopping ? "stopped: " : "", result.completed, plan.runs.size(), result.failed,
                  result.summary));
  return result;
}

} // namespace magsph
