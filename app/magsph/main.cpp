// magsph: the command-line program. Thin: parse arguments, load the config, run, and map
// errors to exit codes (0 success, 1 runtime or I/O error, 2 bad configuration or arguments,
// 130 interrupted by SIGINT/SIGTERM after writing everything sampled so far).
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "magsph/config/config_loader.hpp"
#include "magsph/core/error.hpp"
#include "magsph/run/job.hpp"
#include "magsph/run/report.hpp"
#include "magsph/run/runner.hpp"
#include "magsph/setup/reference_workload.hpp"
#include "magsph/sweep/sweep_plan.hpp"
#include "magsph/sweep/sweep_runner.hpp"
#include "magsph/version.hpp"

namespace fs = std::filesystem;
using namespace magsph;

namespace {

std::atomic<bool> g_stop{false}; // set by the signal handler only

extern "C" void on_signal(int) {
  g_stop.store(true);
}

int threads_of(const SimulationParams& p) {
  return p.threads > 0 ? p.threads : omp_get_max_threads();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out)
    throw IoError(fmt::format("cannot write {}", path));
}

/// read(), with an unreadable input file \p path reported as a configuration error (exit code 2).
template <class Read> auto read_input(const std::string& path, Read read) {
  try {
    return read();
  } catch (const IoError& e) {
    ConfigIssue issue;
    issue.source = path;
    issue.message = e.what();
    throw ConfigError({issue});
  }
}

SimulationParams load(const std::string& config, const std::vector<std::string>& sets) {
  return read_input(config, [&] { return load_config(config, sets); });
}

int cmd_run(const std::string& config, std::string out_dir, const std::vector<std::string>& sets,
            bool force, const std::string& resume) {
  JobOptions job;
  job.resume = !resume.empty();
  if (job.resume) {
    job.dir = resume;
  } else {
    (void)load(config, sets); // bad input: exit code 2 before anything is written
    job.config = config;
    job.dir = out_dir.empty() ? (fs::path("runs") / fs::path(config).stem()).string() : out_dir;
  }
  job.overrides = sets;
  job.force = force;
  job.log = &std::cerr;
  job.terminal = isatty(STDERR_FILENO) != 0;
  job.stop = &g_stop;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const JobResult r = run_job(job);
  return r.interrupted ? 130 : 0;
}

int cmd_sweep(const std::string& file, int jobs, bool dry_run, bool summary_only) {
  SweepOptions o;
  o.executable = fs::read_symlink("/proc/self/exe").string();
  o.jobs = jobs > 0 ? std::optional<int>(jobs) : std::nullopt;
  o.dry_run = dry_run;
  o.summary_only = summary_only;
  o.out = &std::cout;
  o.log = &std::cerr;
  o.stop = &g_stop;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const SweepResult r = run_sweep(read_input(file, [&] { return check_sweep_file(file); }), o);
  return r.interrupted ? 130 : r.completed == r.runs || dry_run || summary_only ? 0 : 1;
}

int cmd_check(const std::string& config, const std::vector<std::string>& sets) {
  const SimulationParams params = load(config, sets);
  const DerivedQuantities q = derive(params);
  std::cout << fmt::format("{}: configuration is valid\n", config)
            << describe(params, q, threads_of(params));
  if (q.mach > 0.1 + 1e-12)
    std::cout << fmt::format("warning: Mach number {:.3g} > 0.1: compressibility errors grow\n",
                             q.mach);
  return 0;
}

int cmd_bench(long particles, int steps, int threads, const std::string& json, bool isotropic,
              bool continuity) {
  SimulationParams p = reference_params(particles, threads);
  p.fluid.isotropic_viscosity = isotropic;
  if (continuity)
    p.fluid.density = FluidParams::Density::Continuity;
  const DerivedQuantities q = derive(p);
  Simulation sim(p, reference_state(p, q, 0.0));
  sim.advance(3); // warm-up
  const auto builds0 = sim.neighbours().builds();
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double np = static_cast<double>(sim.particles().size());
  const double rate = np * steps / wall;
  // Neighbours within r_cut (both directions), as an SPH code counts them.
  std::size_t within = 0;
  const double rc2 = q.r_cut * q.r_cut;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    for (const auto j : sim.neighbours().row(i))
      within += norm2(sim.box().separation(sim.particles().x[i], sim.particles().x[j])) < rc2;
  const double neighbours = 2.0 * static_cast<double>(within) / np;
  const double listed = static_cast<double>(sim.neighbours().pair_count()) / np;
  const double bytes = static_cast<double>(sim.bytes()) / np;
  fmt::print("magsph bench: periodic fluid box, dx = 0.3, r_cut = 0.9, rho0 = 1, eta0 = 0.5\n");
  fmt::print("  particles               {} (a cube of {} lattice sites a side)\n",
             sim.particles().size(), std::lround(std::cbrt(np)));
  fmt::print("  time step               {:.6g}\n", sim.dt());
  fmt::print("  threads                 {}\n", sim.threads());
  if (isotropic)
    fmt::print("  viscous term            isotropic (fluid.isotropic_viscosity)\n");
  fmt::print("  density                 {}\n",
             continuity ? "by continuity, one pair pass a step (fluid.density)"
                        : "summed, two pair passes a step");
  fmt::print("  steps timed             {} (list rebuilt {} times)\n", steps,
             sim.neighbours().builds() - builds0);
  fmt::print("  neighbours per particle {:.1f} within r_cut ({:.1f} half-list entries with skin)\n",
             neighbours, listed);
  fmt::print("  wall time               {:.3f} s\n", wall);
  fmt::print("  particle-steps/s        {:.4g}\n", rate);
  fmt::print("  bytes per particle      {:.0f}\n", bytes);
  if (!json.empty())
    write_text(
        json,
        fmt::format("{{\"particles\": {}, \"side\": {}, \"dx\": {}, \"r_cut\": {}, "
                    "\"skin\": {}, \"dt\": {:.9g}, \"threads\": {}, \"steps\": {}, "
                    "\"density\": \"{}\", "
                    "\"neighbours_per_particle\": {:.2f}, \"wall_seconds\": {:.4f}, "
                    "\"particle_steps_per_second\": {:.6g}, \"bytes_per_particle\": {:.1f}}}\n",
                    sim.particles().size(), std::lround(std::cbrt(np)), p.fluid.dx, q.r_cut,
                    p.neighbour.skin_over_dx * p.fluid.dx, sim.dt(), sim.threads(), steps,
                    continuity ? "continuity" : "summation", neighbours, wall, rate, bytes));
  return 0;
}

/// Seconds per step of \p sim over \p steps steps, after a reorder and 2 warm-up steps: a run
/// is in spatial_order from its first reorder on (neighbour.reorder_every), and the steps are
/// timed in that order rather than in the lattice's, which lists the walls after the fluid.
double seconds_per_step(Simulation& sim, int steps) {
  sim.reorder();
  sim.advance(2);
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(steps);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / steps;
}

/// The paper's cell (25a box, dx = 0.3a, walls) with and without a 7-bead chain at its centre.
int cmd_bench_chain(int steps, int threads, bool isotropic, bool continuity) {
  SimulationParams p;
  p.box.kind = BoxParams::Kind::Walls;
  p.box.lx = p.box.ly = p.box.lz = 83 * 0.3; // 24.9 a, the nearest multiple of dx to 25 a
  p.fluid.dx = 0.3;
  p.fluid.eta0 = 0.5;
  p.fluid.sound_speed = 1.0;
  p.flow.shear_rate = 1e-3;
  p.fluid.isotropic_viscosity = isotropic;
  if (continuity)
    p.fluid.density = FluidParams::Density::Continuity;
  p.threads = threads;
  Simulation fluid(p);
  const double t_fluid = seconds_per_step(fluid, steps);
  for (int k = 0; k < 7; ++k) {
    BeadSpec b;
    b.center = {0.5 * p.box.lx + 2.0 * (k - 3), 0.5 * p.box.ly, 0.5 * p.box.lz};
    p.beads.beads.push_back(b);
  }
  Simulation chain(p);
  const double t_chain = seconds_per_step(chain, steps);
  const double np = static_cast<double>(chain.particles().size());
  fmt::print("magsph bench --case chain: 24.9a cell with walls, dx = 0.3a, 7-bead chain\n");
  fmt::print("  particles               {}\n", chain.particles().size());
  fmt::print("  threads                 {}\n", chain.threads());
  fmt::print("  steps timed             {}\n", steps);
  fmt::print("  density                 {}\n",
             continuity ? "by continuity, one pair pass a step" : "summed, two pair passes a step");
  if (isotropic)
    fmt::print("  viscous term            isotropic (fluid.isotropic_viscosity)\n");
  fmt::print("  fluid only              {:.4f} s/step ({:.4g} particle-steps/s)\n", t_fluid,
             np / t_fluid);
  fmt::print("  with the chain          {:.4f} s/step ({:.4g} particle-steps/s)\n", t_chain,
             np / t_chain);
  fmt::print("  extra cost of the beads {:+.1f}%\n", 100.0 * (t_chain / t_fluid - 1.0));
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"magsph: SPH simulation of magnetic bead suspensions under shear"};
  app.set_version_flag("--version", std::string(kVersion) + " (" + kGitCommit + ")");
  app.require_subcommand(1);

  std::string config, out_dir, json;
  std::vector<std::string> sets;
  bool force = false;
  long particles = 100000;
  int steps = 50, threads = 0;

  auto* run = app.add_subcommand("run", "run a simulation");
  std::string resume;
  run->add_option("config", config, "TOML configuration file");
  run->add_option("--resume", resume, "continue the run in this directory from its checkpoint");
  run->add_option("-o,--output", out_dir, "run directory (default runs/<config name>)");
  run->add_option("--set", sets, "override a config key: --set fluid.eta0=0.7")->take_all();
  run->add_flag("--force", force, "reuse an existing, non-empty run directory");

  auto* check = app.add_subcommand("check", "validate a config and print every derived quantity");
  check->add_option("config", config, "TOML configuration file")->required();
  check->add_option("--set", sets, "override a config key")->take_all();

  auto* bench = app.add_subcommand("bench", "time full steps of a periodic fluid box");
  bench->add_option("--particles", particles, "approximate particle count")
      ->check(CLI::Range(1000L, 100000000L));
  bench->add_option("--steps", steps, "steps to time")->check(CLI::Range(1, 1000000));
  bench->add_option("--threads", threads, "OpenMP threads (0: default)")
      ->check(CLI::Range(0, 1024));
  bench->add_option("--json", json, "also write the figures as JSON to this file");
  bool bench_isotropic = false;
  bench->add_flag("--isotropic-viscosity", bench_isotropic,
                  "time the fluid with fluid.isotropic_viscosity = true");
  bool bench_continuity = false;
  bench->add_flag("--continuity", bench_continuity,
                  "time the fluid with fluid.density = \"continuity\" (one pair pass a step)");
  std::string bench_case = "fluid";
  bench
      ->add_option("--case", bench_case,
                   "fluid: periodic fluid box; chain: the paper's cell with and without a 7-bead "
                   "chain (fixed size: no --particles or --json)")
      ->check(CLI::IsMember({"fluid", "chain"}));

  auto* sweep = app.add_subcommand("sweep", "run a parameter sweep of many runs (docs/SWEEPS.md)");
  std::string sweep_file;
  int jobs = 0;
  bool dry_run = false;
  sweep->add_option("sweep", sweep_file, "TOML sweep file")->required();
  sweep->add_option("--jobs", jobs, "runs in parallel (default: the sweep file's jobs)")
      ->check(CLI::Range(1, 4096));
  bool summary_only = false;
  auto* dry = sweep->add_flag("--dry-run", dry_run, "list and validate the runs, run nothing");
  sweep
      ->add_flag("--summary", summary_only,
                 "write summary.csv from the runs as they stand (means so far), run nothing")
      ->excludes(dry);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*run) {
      if (config.empty() == resume.empty()) {
        std::cerr << "error: give a config file or --resume DIR\n";
        return 2;
      }
      return cmd_run(config, out_dir, sets, force, resume);
    }
    if (*check)
      return cmd_check(config, sets);
    if (*sweep)
      return cmd_sweep(sweep_file, jobs, dry_run, summary_only);
    if (*bench) {
      if (bench_case == "fluid")
        return cmd_bench(particles, steps, threads, json, bench_isotropic, bench_continuity);
      // The paper's cell has its own size and prints its own two figures.
      if (bench->count("--particles") > 0 || bench->count("--json") > 0) {
        std::cerr << "error: magsph bench --case chain times the paper's fixed cell and writes "
                     "no JSON: --particles and --json apply to --case fluid only\n";
        return 2;
      }
      return cmd_bench_chain(steps, threads, bench_isotropic, bench_continuity);
    }
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const SetupError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
