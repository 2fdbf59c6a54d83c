#include "magsph/sweep/sweep_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include "magsph/config/config_loader.hpp"
#include "magsph/config/config_reader.hpp"
#include "magsph/core/error.hpp"
#include "magsph/run/job.hpp"
#include "magsph/run/run_record.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;

/// Where in the sweep file the override behind \p key was given, for this run: the longest
/// fixed or swept key equal to \p key or a table above it.
const SweepValue* origin(const SweepFile& sweep, const SweepRun& run, const std::string& key) {
  const SweepValue* best = nullptr;
  std::size_t best_length = 0;
  const auto consider = [&](const std::string& k, const SweepValue& v) {
    if (key_within(key, k) && k.size() >= best_length) {
      best = &v;
      best_length = k.size();
    }
  };
  for (const SweepSetting& s : sweep.set)
    consider(s.key, s.value);
  for (std::size_t k = 0; k < sweep.parameters.size(); ++k)
    consider(sweep.parameters[k].key, sweep.parameters[k].values[run.choice[k]]);
  return best;
}

/// The issues of one run's configuration; those of overrides located in the sweep file.
std::vector<ConfigIssue> run_issues(const SweepFile& sweep, const SweepRun& run,
                                    SimulationParams& resolved) {
  try {
    resolved = load_config(sweep.base, run.overrides);
    return {};
  } catch (const ConfigError& e) {
    std::vector<ConfigIssue> issues = e.issues();
    for (ConfigIssue& issue : issues) {
      if (issue.source != detail::kOverrideSource)
        continue;
      if (const SweepValue* v = origin(sweep, run, issue.key)) {
        issue.source = sweep.path;
        issue.line = v->line;
        issue.column = v->column;
      }
    }
    return issues;
  } catch (const IoError& e) {
    return {{sweep.path, 0, 0, "base", e.what()}};
  }
}

/// A line of a resolved configuration without its comment.
std::string without_comment(const std::string& line) {
  const std::string code = line.substr(0, line.find(" #"));
  return code.substr(0, code.find_last_not_of(' ') + 1);
}

/// The first setting where two resolved configurations differ, as
/// "[time] end_time = 1.0 in the run, end_time = 2.0 now"; "" when they are the same.
std::string first_difference(const std::string& here, const std::string& now) {
  std::istringstream a(here), b(now);
  std::string la, lb, table;
  while (true) {
    const bool more_a = static_cast<bool>(std::getline(a, la));
    const bool more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b)
      return {};
    la = more_a ? without_comment(la) : "(nothing)";
    lb = more_b ? without_comment(lb) : "(nothing)";
    if (la != lb)
      return fmt::format("{}{} in the run, {} now", table.empty() ? "" : table + " ", la, lb);
    if (la.rfind('[', 0) == 0)
      table = la;
  }
}

} // namespace

const char* action_name(RunAction action) {
  switch (action) {
  case RunAction::Start:
    return "start";
  case RunAction::StartForce:
    return "start (--force)";
  case RunAction::Resume:
    return "resume";
  case RunAction::Extend:
    return "extend";
  case RunAction::Skip:
    break;
  }
  return "skip (completed)";
}

RunAction run_action(const std::string& dir) {
  if (!run_directory_holds_output(dir))
    return RunAction::Start;
  if (read_run_record(dir).status == "completed")
    return RunAction::Skip;
  const fs::path d(dir);
  if (fs::exists(d / "checkpoint.h5") || fs::exists(d / "checkpoint.prev.h5"))
    return RunAction::Resume;
  return RunAction::StartForce;
}

SweepPlan plan_sweep(const SweepFile& sweep, std::optional<int> jobs) {
  SweepPlan plan;
  plan.sweep = sweep;
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  plan.jobs = jobs.value_or(sweep.jobs.value_or(std::max(1, cores / sweep.threads_per_run)));

  // Every run's issues, and for each distinct issue the runs that have it.
  std::vector<std::pair<std::string, ConfigIssue>> issues; // (run name, issue) in run order
  std::map<std::string, std::size_t> runs_with;            // issue text -> number of runs
  std::vector<SimulationParams> resolved;
  for (SweepRun& run : expand_sweep(sweep)) {
    resolved.emplace_back();
    for (ConfigIssue& issue : run_issues(sweep, run, resolved.back())) {
      ++runs_with[issue.to_string()];
      issues.emplace_back(run.name, std::move(issue));
    }
    PlannedRun p;
    p.dir = (fs::path(sweep.output) / run.name).string();
    p.log = (fs::path(sweep.output) / "logs" / (run.name + ".log")).string();
    p.run = std::move(run);
    plan.runs.push_back(std::move(p));
  }
  if (!issues.empty()) {
    std::vector<ConfigIssue> out;
    for (auto& [name, issue] : issues) {
      std::size_t& count = runs_with[issue.to_string()];
      if (count == 0)
        continue; // reported already, for every run
      const bool every = count == plan.runs.size() && plan.runs.size() > 1;
      if (every)
        count = 0;
      issue.source = (every ? "every run: " : "run " + name + ": ") + issue.source;
      out.push_back(std::move(issue));
    }
    throw ConfigError(std::move(out));
  }

  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    PlannedRun& p = plan.runs[k];
    p.action = run_action(p.dir);
    if (p.action != RunAction::Skip && p.action != RunAction::Resume)
      continue; // (run_action() never gives Extend)
    std::string difference;
    try {
      const std::string path = (fs::path(p.dir) / "config.resolved.toml").string();
      SimulationParams here = load_config(path);
      const double wanted = resolved[k].time.end_time, had = here.time.end_time;
      // A sweep takes a run further but never shortens it: a run taken past the file's end
      // time by hand (`run --resume DIR --set time.end_time=...`) keeps its own, with a warning.
      const bool later = wanted - had > 1e-12 * std::max(std::abs(wanted), std::abs(had));
      if (later) {
        p.end_time = wanted;
        if (p.action == RunAction::Skip)
          p.action = RunAction::Extend;
        here.time.end_time = wanted; // not a difference to warn about
      }
      difference = first_difference(to_toml(here), to_toml(resolved[k]));
    } catch (const Error& e) {
      difference = e.what();
    }
    if (!difference.empty())
      plan.warnings.push_back(fmt::format(
          "run {}: its configuration differs from what the sweep file gives now "
          "({}); it is {} as it is (delete {} to run it afresh)",
          p.run.name, difference, p.action == RunAction::Skip ? "kept" : "resumed", p.dir));
  }
  return plan;
}

SweepFile check_sweep_file(const std::string& path) {
  std::vector<ConfigIssue> issues;
  SweepFile sweep = read_sweep_file(path, issues);
  if (issues.empty())
    return sweep;
  try {
    (void)plan_sweep(sweep);
  } catch (const ConfigError& e) {
    issues.insert(issues.end(), e.issues().begin(), e.issues().end());
  } catch (const Error&) {
    // a run directory that cannot be read: run_sweep() plans again once the file is mended
  }
  throw ConfigError(std::move(issues));
}

} // namespace magsph
