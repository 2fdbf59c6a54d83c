#include "magsph/config/config_loader.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "magsph/config/beads_config.hpp"
#include "magsph/config/config_reader.hpp"
#include "magsph/config/interactions_config.hpp"
#include "magsph/core/error.hpp"

namespace magsph {
namespace {

using detail::at_least;
using detail::ConfigReader;
using detail::finite;
using detail::format_number;
using detail::in_range;
using detail::kOverrideSource;
using detail::non_negative;
using detail::positive;
using detail::Section;
using detail::toml_float;

/// A box length L is a multiple of dx when |L - n dx| <= kMultipleTolerance * L.
constexpr double kMultipleTolerance = 1e-6;
/// Slack on "L >= 2 r_cut", so that L = 2 r_cut exactly is not lost to rounding.
constexpr double kWidthTolerance = 1e-9;
constexpr bool kOpen = true;

// ---- Command-line overrides ------------------------------------------------------------------

std::string trim(std::string_view s) {
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && space(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && space(s.back()))
    s.remove_suffix(1);
  return std::string(s);
}

/// "fluid.eta0": bare TOML keys joined by dots.
bool is_dotted_key(std::string_view key) {
  if (key.empty())
    return false;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = std::min(key.find('.', start), key.size());
    const std::string_view part = key.substr(start, dot - start);
    const bool bare = !part.empty() && std::all_of(part.begin(), part.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
    });
    if (!bare)
      return false;
    if (dot == key.size())
      return true;
    start = dot + 1;
  }
}

/// Moves every value of `from` into `into`, descending into tables both have.
void merge(toml::table& into, toml::table& from) {
  for (auto&& [key, node] : from) {
    toml::node* target = into.get(key.str());
    if (target != nullptr && target->is_table() && node.is_table()) {
      merge(*target->as_table(), *node.as_table());
    } else {
      into.insert_or_assign(key, std::move(node));
    }
  }
}

/// The document of one override; nullopt with `error` set when it is not valid TOML.
std::optional<toml::table> parse_override(const std::string& doc, std::string& error) {
  try {
    return toml::parse(doc, kOverrideSource);
  } catch (const toml::parse_error& e) {
    error = e.description();
    return std::nullopt;
  }
}

/// Applies one "dotted.key=value" to `root`; problems go to `issues` with source "--set".
void apply_override(toml::table& root, std::string_view text, std::vector<ConfigIssue>& issues) {
  const auto fail = [&](std::string key, std::string message) {
    issues.push_back({std::string(kOverrideSource), 0, 0, std::move(key), std::move(message)});
  };
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos) {
    fail("",
         fmt::format("malformed override \"{}\": expected key=value, e.g. fluid.eta0=0.7", text));
    return;
  }
  const std::string key = trim(text.substr(0, eq));
  const std::string value = trim(text.substr(eq + 1));
  if (!is_dotted_key(key)) {
    fail("", fmt::format("malformed override \"{}\": \"{}\" is not a dotted key such as "
                         "fluid.eta0",
                         text, key));
    return;
  }
  if (value.empty() || value.find_first_of("\r\n") != std::string::npos) {
    fail(key, fmt::format("malformed override \"{}\": expected one value after '='", text));
    return;
  }
  std::string error;
  auto parsed = parse_override(key + " = " + value, error);
  if (!parsed && value.find_first_of("\"'[{") != 0) {
    std::ostringstream quoted; // a bare word such as `periodic`: take it as a string
    quoted << toml::value<std::string>(value);
    parsed = parse_override(key + " = " + quoted.str(), error);
  }
  if (!parsed) {
    fail(key, fmt::format("value {} is not valid TOML: {}", value, error));
    return;
  }
  merge(root, *parsed);
}

// ---- Reading and checking ------------------------------------------------------------------

/// Each box length a multiple of dx, larger than dx, and at least 2 r_cut wide.
void check_geometry(const SimulationParams& p, Section& box, Section& fluid) {
  if (fluid.failed("dx"))
    return;
  const double dx = p.fluid.dx;
  const bool r_cut_known = !fluid.failed("h_over_dx");
  const double r_cut = 3.0 * p.fluid.h_over_dx * dx;
  const std::array<std::pair<const char*, double>, 3> lengths{
      {{"lx", p.box.lx}, {"ly", p.box.ly}, {"lz", p.box.lz}}};
  for (const auto& [key, length] : lengths) {
    if (box.failed(key))
      continue;
    const std::string unset = box.has(key) ? "" : " [default value]";
    if (dx >= length) {
      fluid.issue("dx",
                  fmt::format("must be smaller than every box length (got {} >= {} = {}{})",
                              format_number(dx), box.key_path(key), format_number(length), unset));
      continue;
    }
    const double cells = length / dx;
    const double n = std::max(1.0, std::round(cells));
    if (std::abs(length - n * dx) > kMultipleTolerance * length) {
      box.issue(key,
                fmt::format("must be an integer multiple of fluid.dx = {} (got {} = {:.6g} "
                            "dx{}; nearest multiple {:.6g} = {:.0f} dx)",
                            format_number(dx), format_number(length), cells, unset, n * dx, n));
    }
    if (r_cut_known && length < 2.0 * r_cut * (1.0 - kWidthTolerance)) {
      box.issue(key, fmt::format("box narrower than 2 r_cut: must be >= 2 r_cut = {:.6g}, with "
                                 "r_cut = 3 h_over_dx dx = {:.6g} (got {}{})",
                                 2.0 * r_cut, r_cut, format_number(length), unset));
    }
  }
}

/// Shear needs the moving walls: a periodic box takes body forces only.
void check_flow(const SimulationParams& p, Section& box, Section& flow) {
  if (box.failed("kind") || flow.failed("shear_rate"))
    return;
  if (p.box.kind == BoxParams::Kind::Periodic && p.flow.shear_rate != 0.0) {
    flow.issue("shear_rate", "must be 0 with box.kind = \"periodic\" (shear is driven by the "
                             "walls) (got " +
                                 format_number(p.flow.shear_rate) + ")");
  }
}

SimulationParams read_params(ConfigReader& reader) {
  SimulationParams p;
  Section& root = reader.root();

  Section box = root.section("box");
  p.box.kind =
      box.one_of("kind", p.box.kind,
                 {{"walls", BoxParams::Kind::Walls}, {"periodic", BoxParams::Kind::Periodic}});
  p.box.lx = box.get("lx", p.box.lx, positive());
  p.box.ly = box.get("ly", p.box.ly, positive());
  p.box.lz = box.get("lz", p.box.lz, positive());
  box.reject_unknown_keys();

  Section fluid = root.section("fluid");
  FluidParams& f = p.fluid;
  f.dx = fluid.get("dx", f.dx, positive());
  f.h_over_dx = fluid.get("h_over_dx", f.h_over_dx, in_range(0.5, 2.0));
  f.rho0 = fluid.get("rho0", f.rho0, positive());
  f.eta0 = fluid.get("eta0", f.eta0, positive());
  f.sound_speed = fluid.optional<double>("sound_speed", positive());
  f.gamma = fluid.get("gamma", f.gamma, at_least(1.0));
  f.rho_ref_factor = fluid.get("rho_ref_factor", f.rho_ref_factor, in_range(0.0, 1.5, kOpen));
  f.max_mach = fluid.get("max_mach", f.max_mach, in_range(0.0, 0.5, kOpen));
  f.lattice_viscosity_correction =
      fluid.get("lattice_viscosity_correction", f.lattice_viscosity_correction);
  f.isotropic_viscosity = fluid.get("isotropic_viscosity", f.isotropic_viscosity);
  f.no_slip_max_ratio =
      fluid.get("no_slip_max_ratio", f.no_slip_max_ratio, in_range(0.0, 100.0, kOpen));
  f.no_slip_rigid = fluid.get("no_slip_rigid", f.no_slip_rigid);
  f.no_slip_bound = fluid.get("no_slip_bound", f.no_slip_bound);
  f.body_background_pressure = fluid.get("body_background_pressure", f.body_background_pressure);
  f.shifting = fluid.get("shifting", f.shifting, in_range(0.0, 1.0));
  f.density = fluid.one_of("density", f.density,
                           {{"summation", FluidParams::Density::Summation},
                            {"continuity", FluidParams::Density::Continuity}});
  if (f.density == FluidParams::Density::Continuity && f.shifting > 0.0 &&
      !fluid.failed("shifting"))
    fluid.issue("density", "\"continuity\" cannot be combined with fluid.shifting > 0: a "
                           "shift moves a particle without carrying its integrated density "
                           "along (docs/MODEL.md, \"Density by continuity\")");
  fluid.reject_unknown_keys();

  Section flow = root.section("flow");
  p.flow.shear_rate = flow.get("shear_rate", p.flow.shear_rate, finite());
  p.flow.body_force = flow.get("body_force", p.flow.body_force, finite());
  p.flow.reference_velocity =
      flow.get("reference_velocity", p.flow.reference_velocity, non_negative());
  p.flow.initial =
      flow.one_of("initial", p.flow.initial,
                  {{"rest", FlowParams::Initial::Rest}, {"shear", FlowParams::Initial::Shear}});
  p.flow.jitter = flow.get("jitter", p.flow.jitter, in_range(0.0, 0.3));
  p.flow.jitter_seed = static_cast<std::uint64_t>(
      flow.get("jitter_seed", static_cast<std::int64_t>(p.flow.jitter_seed), non_negative()));
  flow.reject_unknown_keys();

  Section time = root.section("time");
  p.time.dt = time.optional<double>("dt", positive());
  p.time.end_time = time.get("end_time", p.time.end_time, positive());
  p.time.dt_safety = time.get("dt_safety", p.time.dt_safety, in_range(0.0, 1.0, kOpen));
  time.reject_unknown_keys();

  Section neighbour = root.section("neighbour");
  p.neighbour.skin_over_dx =
      neighbour.get("skin_over_dx", p.neighbour.skin_over_dx, in_range(0.0, 1.0, !kOpen, kOpen));
  p.neighbour.reorder_every =
      neighbour.get("reorder_every", p.neighbour.reorder_every, non_negative());
  neighbour.reject_unknown_keys();

  Section output = root.section("output");
  p.output.every = output.get("every", p.output.every, at_least(1.0));
  p.output.profile_bins = output.get("profile_bins", p.output.profile_bins, in_range(1, 100000));
  p.output.stress_planes = output.get("stress_planes", p.output.stress_planes, in_range(0, 1000));
  p.output.stress_profile = output.get("stress_profile", p.output.stress_profile);
  if (p.output.stress_profile && !writes_stress_planes(p))
    output.issue("stress_profile",
                 "needs output.stress_planes > 0, box.kind = \"walls\" and flow.shear_rate != 0 "
                 "(the split is of the sheared fluid's stress across the planes)");
  p.output.progress_seconds = output.get("progress_seconds", p.output.progress_seconds, positive());
  p.output.checkpoint_every =
      output.get("checkpoint_every", p.output.checkpoint_every, non_negative());
  p.output.checkpoint_minutes =
      output.get("checkpoint_minutes", p.output.checkpoint_minutes, non_negative());
  p.output.snapshot_every = output.get("snapshot_every", p.output.snapshot_every, non_negative());
  p.output.snapshot_compression =
      output.get("snapshot_compression", p.output.snapshot_compression, in_range(0, 9));
  if (output.has("snapshot_fields")) {
    p.output.snapshot_fields = output.get("snapshot_fields", p.output.snapshot_fields);
    for (const std::string& field : p.output.snapshot_fields)
      if (field != "velocity" && field != "density" && field != "pressure" && field != "kind" &&
          field != "surface")
        output.issue("snapshot_fields",
                     fmt::format("unknown field \"{}\"; allowed: velocity, density, pressure, "
                                 "kind, surface",
                                 field));
  }
  output.reject_unknown_keys();

  Section run = root.section("run");
  p.threads = run.get("threads", p.threads, non_negative());
  run.reject_unknown_keys();

  check_geometry(p, box, fluid);
  check_flow(p, box, flow);
  detail::read_beads(root, p);
  detail::read_interactions(root, p);
  detail::read_magnetics(root, p);
  root.reject_unknown_keys();
  return p;
}

// ---- Writing ---------------------------------------------------------------------------------

std::string toml_vec3(const Vec3& v) {
  return fmt::format("[{}, {}, {}]", toml_float(v.x), toml_float(v.y), toml_float(v.z));
}

class TomlWriter {
public:
  void table(std::string_view name) { out_ += fmt::format("\n[{}]\n", name); }
  void key(std::string_view key, const std::string& value, std::string_view comment) {
    out_ += fmt::format("{:<27} # {}\n", fmt::format("{} = {}", key, value), comment);
  }
  void key(std::string_view key, double value, std::string_view comment) {
    this->key(key, toml_float(value), comment);
  }
  void key(std::string_view key, const std::optional<double>& value, std::string_view comment) {
    if (value) {
      this->key(key, *value, comment);
    } else {
      out_ += fmt::format("{:<27} # {}\n", fmt::format("# {} = (derived)", key), comment);
    }
  }
  std::string& text() { return out_; }

private:
  std::string out_ = "# magsph configuration, fully resolved: every key, defaults filled in.\n"
                     "# Units: [L] length, [M] mass, [T] time, in simulation units.\n";
};

} // namespace

SimulationParams parse_config(std::string_view toml_text, std::string source_name,
                              const std::vector<std::string>& overrides) {
  std::vector<ConfigIssue> issues;
  toml::table root;
  bool parsed = true;
  try {
    root = toml::parse(toml_text, std::string_view(source_name));
  } catch (const toml::parse_error& error) {
    parsed = false;
    issues.push_back({source_name, static_cast<int>(error.source().begin.line),
                      static_cast<int>(error.source().begin.column), "",
                      "TOML syntax error: " + std::string(error.description())});
  }
  for (const auto& text : overrides)
    apply_override(root, text, issues);
  if (!parsed)
    throw ConfigError(std::move(issues)); // no point checking half a document

  ConfigReader reader(root, std::move(source_name));
  for (auto& issue : issues)
    reader.add(std::move(issue));
  SimulationParams params = read_params(reader);
  if (!reader.ok())
    throw ConfigError(reader.sorted_issues()); // the file's in line order first
  return params;
}

SimulationParams load_config(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError("cannot read configuration file '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw IoError("cannot read configuration file '" + path +
                  "': " + std::generic_category().message(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw IoError("error while reading configuration file '" + path + "'");
  return parse_config(text.str(), path, overrides);
}

std::string to_toml(const SimulationParams& p) {
  TomlWriter w;
  w.table("box");
  w.key("kind", p.box.kind == BoxParams::Kind::Periodic ? "\"periodic\"" : "\"walls\"",
        "\"walls\" (at z = 0 and z = lz) or \"periodic\"");
  w.key("lx", p.box.lx, "[L] length along x (flow), a multiple of dx");
  w.key("ly", p.box.ly, "[L] length along y (vorticity), a multiple of dx");
  w.key("lz", p.box.lz, "[L] length along z (gradient), a multiple of dx");

  w.table("fluid");
  w.key("dx", p.fluid.dx, "[L] lattice spacing");
  w.key("h_over_dx", p.fluid.h_over_dx, "smoothing length h / dx, in [0.5, 2]; r_cut = 3 h");
  w.key("rho0", p.fluid.rho0, "[M L^-3] reference density");
  w.key("eta0", p.fluid.eta0, "[M L^-1 T^-1] dynamic viscosity");
  w.key("sound_speed", p.fluid.sound_speed, "[L T^-1] default: reference velocity / max_mach");
  w.key("gamma", p.fluid.gamma, "EOS exponent, >= 1");
  w.key("rho_ref_factor", p.fluid.rho_ref_factor, "rho_ref / rho0, in (0, 1.5]");
  w.key("max_mach", p.fluid.max_mach, "Mach number of the c_s default, in (0, 0.5]");
  w.key("lattice_viscosity_correction",
        std::string(p.fluid.lattice_viscosity_correction ? "true" : "false"),
        "scale the viscous term so the lattice shear viscosity is eta0");
  w.key("isotropic_viscosity", std::string(p.fluid.isotropic_viscosity ? "true" : "false"),
        "weight the viscous term so the lattice's shear viscosity is isotropic");
  w.key("no_slip_max_ratio", p.fluid.no_slip_max_ratio,
        "cap of d_j/d_i in the Morris no-slip velocity, in (0, 100]");
  w.key("no_slip_rigid", std::string(p.fluid.no_slip_rigid ? "true" : "false"),
        "no-slip extrapolates the deviation from the rigid motion");
  w.key("no_slip_bound", std::string(p.fluid.no_slip_bound ? "true" : "false"),
        "bound the coupling to the bodies of fluid caught in gaps narrower than dx");
  w.key("body_background_pressure",
        std::string(p.fluid.body_background_pressure ? "true" : "false"),
        "boundary particles of different bodies push with the fluid's rest pressure");
  w.key("shifting", p.fluid.shifting,
        "particle shifting: each step dr = -A h^2 grad C, A in [0, 1]; 0: off");
  w.key("density",
        std::string(p.fluid.density == FluidParams::Density::Continuity ? "\"continuity\""
                                                                        : "\"summation\""),
        "fluid number density: \"summation\" (summed each step) or \"continuity\"");

  w.table("flow");
  w.key("shear_rate", p.flow.shear_rate, "[T^-1] wall-driven shear rate (walls only)");
  w.key("body_force", toml_vec3(p.flow.body_force), "[L T^-2] acceleration on the fluid");
  w.key("reference_velocity", p.flow.reference_velocity, "[L T^-1] extra velocity scale, >= 0");
  w.key("initial",
        std::string(p.flow.initial == FlowParams::Initial::Shear ? "\"shear\"" : "\"rest\""),
        "initial fluid velocity: \"rest\" or \"shear\" (u_x = gamma_dot (z - Lz/2))");
  w.key("jitter", p.flow.jitter,
        "fluid particles start up to jitter * dx off their sites, in [0, 0.3]");
  w.key("jitter_seed", std::to_string(p.flow.jitter_seed), "seed of the jitter's generator, >= 0");

  w.table("time");
  w.key("dt", p.time.dt, "[T] time step; default: the stability bound");
  w.key("end_time", p.time.end_time, "[T] simulated time of the run");
  w.key("dt_safety", p.time.dt_safety, "factor on the automatic dt, in (0, 1]");

  w.table("neighbour");
  w.key("skin_over_dx", p.neighbour.skin_over_dx, "Verlet skin / dx, in [0, 1)");
  w.key("reorder_every", std::to_string(p.neighbour.reorder_every),
        "steps between space-filling reorderings, 0 = never");

  w.table("output");
  w.key("every", std::to_string(p.output.every), "steps between samples, >= 1");
  w.key("profile_bins", std::to_string(p.output.profile_bins), "bins of v_x(z), in [1, 100000]");
  w.key("stress_planes", std::to_string(p.output.stress_planes),
        "planes of the stress split (stress_planes.csv), in [0, 1000]; 0 = none");
  w.key("stress_profile", p.output.stress_profile ? "true" : "false",
        "also the split at each plane (stress_profile.csv)");
  w.key("progress_seconds", p.output.progress_seconds, "wall seconds between progress lines");
  w.key("checkpoint_every", std::to_string(p.output.checkpoint_every),
        "steps between checkpoints; 0 = only at the end");
  w.key("checkpoint_minutes", p.output.checkpoint_minutes,
        "wall minutes after which a checkpoint is written anyway; 0 = off");
  w.key("snapshot_every", std::to_string(p.output.snapshot_every),
        "steps between HDF5 snapshots; 0 = none");
  {
    std::string fields = "[";
    for (std::size_t k = 0; k < p.output.snapshot_fields.size(); ++k)
      fields += (k ? ", \"" : "\"") + p.output.snapshot_fields[k] + "\"";
    w.key("snapshot_fields", fields + "]", "particle fields besides the position");
  }
  w.key("snapshot_compression", std::to_string(p.output.snapshot_compression),
        "gzip level of the snapshot datasets, 0..9");

  w.table("run");
  w.key("threads", std::to_string(p.threads), "OpenMP threads; 0 = the OpenMP default");
  return std::move(w.text()) + detail::interactions_to_toml(p) + detail::beads_to_toml(p.beads);
}

} // namespace magsph
