#include "magsph/sweep/sweep_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "magsph/config/config_reader.hpp"
#include "magsph/core/error.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;
using detail::ConfigReader;
using detail::in_range;
using detail::non_negative;
using detail::Section;

/// More runs than this is a typo in a range, not a sweep.
constexpr std::size_t kMaxRuns = 100000;
/// Not part of run names: a run taken on to a later end time is the same run (the index keeps
/// names unique), so raising it in the sweep file extends the runs instead of starting new ones.
constexpr std::string_view kUnnamedKey = "time.end_time";

/// Longest label of one value in a run name.
constexpr std::size_t kMaxLabel = 40;

std::string short_number(double v) {
  return fmt::format("{:.6g}", v);
}

/// A value located at \p where in the sweep file.
SweepValue located(const toml::node& where) {
  SweepValue v;
  v.line = static_cast<int>(where.source().begin.line);
  v.column = static_cast<int>(where.source().begin.column);
  return v;
}

/// The number \p x, written \p toml on the command line.
SweepValue number_value(double x, std::string toml, const toml::node& where) {
  SweepValue v = located(where);
  v.toml = std::move(toml);
  v.label = short_number(x);
  v.number = x;
  return v;
}

SweepValue value_of(const toml::node& node) {
  if (const auto* i = node.as_integer())
    return number_value(static_cast<double>(i->get()), fmt::format("{}", i->get()), node);
  if (const auto* f = node.as_floating_point())
    return number_value(f->get(), detail::toml_float(f->get()), node);
  SweepValue v = located(node);
  std::ostringstream text; // strings quoted, arrays and inline tables as TOML
  node.visit([&text](const auto& x) { text << x; });
  v.toml = text.str();
  const auto* s = node.as_string();
  v.label = s != nullptr ? s->get() : v.toml;
  return v;
}

std::string join_key(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

/// The keys of \p table in the order they stand in the file (toml++ keeps them sorted).
std::vector<std::pair<std::string, const toml::node*>> in_file_order(const toml::table& table) {
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::string, const toml::node*>> keys;
  for (const auto& [key, node] : table)
    keys.emplace_back(key.source().begin.line, key.source().begin.column, std::string(key.str()),
                      &node);
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<std::string, const toml::node*>> out;
  for (const auto& k : keys)
    out.emplace_back(std::get<2>(k), std::get<3>(k));
  return out;
}

/// [set]: every leaf value, with nested tables ([set.time] end_time = 1) as dotted keys.
void read_set(const toml::table& table, const std::string& prefix, std::vector<SweepSetting>& out) {
  for (const auto& [key, node] : in_file_order(table)) {
    if (node->is_table())
      read_set(*node->as_table(), join_key(prefix, key), out);
    else
      out.push_back({join_key(prefix, key), value_of(*node)});
  }
}

bool is_range(const toml::table& table) {
  return table.contains("from") || table.contains("to") || table.contains("count") ||
         table.contains("log");
}

/// { from, to, count, log }: the values, or none after an issue.
std::vector<SweepValue> read_range(Section range, const toml::node& where) {
  const auto from = range.require<double>("from");
  const auto to = range.require<double>("to");
  const auto count = range.require<int>("count", in_range(2, 100000));
  const bool log = range.get("log", false);
  range.reject_unknown_keys();
  if (!from || !to || !count)
    return {};
  if (log && !(*from > 0.0 && *to > 0.0)) {
    range.issue(*from > 0.0 ? "to" : "from", "must be > 0 with log = true");
    return {};
  }
  std::vector<SweepValue> out;
  for (const double v : range_values(*from, *to, *count, log))
    out.push_back(number_value(v, detail::toml_float(v), where));
  return out;
}

/// [parameters]: lists and ranges, with nested tables as dotted keys.
void read_parameters(ConfigReader& reader, Section& section, const toml::table& table,
                     const std::string& prefix, std::vector<SweepParameter>& out) {
  for (const auto& [key, node] : in_file_order(table)) {
    const std::string dotted = join_key(prefix, key);
    if (const auto* array = node->as_array()) {
      if (array->empty())
        reader.add(node, section.key_path(key), "needs at least one value");
      SweepParameter p{dotted, {}};
      for (const toml::node& element : *array)
        p.values.push_back(value_of(element));
      out.push_back(std::move(p));
    } else if (const auto* sub = node->as_table(); sub != nullptr && is_range(*sub)) {
      out.push_back({dotted, read_range(section.section(key), *node)});
    } else if (sub != nullptr) {
      Section nested = section.section(key);
      read_parameters(reader, nested, *sub, dotted, out);
    } else {
      reader.add(node, section.key_path(key),
                 "expected a list of values [a, b, ...] or a range { from, to, count }");
    }
  }
}

/// Problems between keys: run.threads, a key both fixed and swept, zip lists of two lengths.
void check_keys(ConfigReader& reader, const SweepFile& s) {
  const auto add = [&](const SweepValue& at, std::string key, std::string message) {
    reader.add(ConfigIssue{s.path, at.line, at.column, std::move(key), std::move(message)});
  };
  for (const SweepSetting& set : s.set)
    if (set.key == "run.threads")
      add(set.value, "set.run.threads", "use threads_per_run instead");
  for (const SweepParameter& p : s.parameters) {
    if (p.values.empty())
      continue;
    const std::string path = "parameters." + p.key;
    if (p.key == "run.threads")
      add(p.values.front(), path, "set by threads_per_run: sweep that instead");
    for (const SweepSetting& set : s.set)
      if (set.key == p.key)
        add(p.values.front(), path, "also given in [set]");
    const SweepParameter& first = s.parameters.front();
    if (s.combine == SweepCombine::Zip && p.values.size() != first.values.size())
      add(p.values.front(), path,
          fmt::format("combine = \"zip\" needs lists of one length: {} values here, {} in \"{}\"",
                      p.values.size(), first.values.size(), first.key));
  }
}

/// Whether a problem of the sweep file's key \p key leaves the runs undefined: the base, how
/// the parameters combine, the fixed and swept keys (and syntax errors, which have no key).
bool shapes_the_runs(const std::string& key) {
  return key.empty() || key == "base" || key == "combine" || key_within(key, "set") ||
         key_within(key, "parameters");
}

/// The text of the sweep file \p path; IoError when it cannot be read.
std::string sweep_file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path))
    throw IoError(fmt::format("cannot read sweep file '{}'", path));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t run_count(const SweepFile& s) {
  if (s.parameters.empty())
    return 1;
  if (s.combine == SweepCombine::Zip)
    return s.parameters.front().values.size();
  std::size_t n = 1;
  for (const SweepParameter& p : s.parameters)
    n = std::min(n * p.values.size(), kMaxRuns + 1);
  return n;
}

} // namespace

std::vector<double> range_values(double from, double to, int count, bool log) {
  std::vector<double> out;
  const double a = log ? std::log(from) : from, b = log ? std::log(to) : to;
  for (int k = 0; k < count; ++k) {
    const double s = static_cast<double>(k) / (count - 1);
    const double v = (1.0 - s) * a + s * b;
    out.push_back(log ? std::exp(v) : v);
  }
  out.front() = from; // exact ends, whatever the rounding of exp(log(x))
  out.back() = to;
  return out;
}

bool key_within(std::string_view key, std::string_view table) {
  return key.substr(0, table.size()) == table &&
         (key.size() == table.size() || key[table.size()] == '.');
}

std::string sanitize_name(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' ||
                      c == '-' || c == '+' || c == '=';
    const char next = keep ? c : '_';
    if (next != '_' || out.empty() || out.back() != '_')
      out += next; // one '_' for a run of them and of other characters
  }
  return out;
}

SweepFile parse_sweep_file(std::string_view text, const std::string& path) {
  std::vector<ConfigIssue> deferred;
  SweepFile s = parse_sweep_file(text, path, deferred);
  if (!deferred.empty())
    throw ConfigError(std::move(deferred));
  return s;
}

SweepFile parse_sweep_file(std::string_view text, const std::string& path,
                           std::vector<ConfigIssue>& deferred) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(path));
  } catch (const toml::parse_error& e) {
    throw ConfigError(
        {{path, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column),
          "", "TOML syntax error: " + std::string(e.description())}});
  }
  ConfigReader reader(root, path);
  Section& r = reader.root();
  SweepFile s;
  s.path = path;
  const fs::path folder = fs::path(path).parent_path();
  if (const auto base = r.require<std::string>("base")) {
    s.base = (folder / *base).lexically_normal().string();
    if (!fs::is_regular_file(s.base))
      r.issue("base", fmt::format("no such configuration file: {}", s.base));
  }
  s.output = (folder / r.get("output", fs::path(path).stem().string())).lexically_normal().string();
  s.combine =
      r.one_of("combine", s.combine, {{"grid", SweepCombine::Grid}, {"zip", SweepCombine::Zip}});
  s.jobs = r.optional<int>("jobs", in_range(1, 4096));
  s.threads_per_run = r.get("threads_per_run", s.threads_per_run, in_range(1, 4096));
  Section set = r.section("set");
  Section parameters = r.section("parameters");
  Section summary = r.section("summary");
  s.summary.transient = summary.optional<double>("transient", non_negative());
  s.summary.transient_strain = summary.optional<double>("transient_strain", non_negative());
  s.summary.last_periods = summary.optional<int>("last_periods", in_range(2, 1000000));
  summary.reject_unknown_keys();
  r.reject_unknown_keys();
  if (const auto* t = root.get_as<toml::table>("set"))
    read_set(*t, "", s.set);
  if (const auto* t = root.get_as<toml::table>("parameters"))
    read_parameters(reader, parameters, *t, "", s.parameters);
  check_keys(reader, s);
  if (reader.ok() && run_count(s) > kMaxRuns)
    r.issue("parameters", fmt::format("more than {} runs", kMaxRuns));
  if (reader.ok())
    return s;
  std::vector<ConfigIssue> issues = reader.sorted_issues();
  const auto shapes_runs = [](const ConfigIssue& i) { return shapes_the_runs(i.key); };
  if (std::any_of(issues.begin(), issues.end(), shapes_runs))
    throw ConfigError(std::move(issues));
  deferred.insert(deferred.end(), issues.begin(), issues.end());
  return s;
}

SweepFile read_sweep_file(const std::string& path, std::vector<ConfigIssue>& deferred) {
  return parse_sweep_file(sweep_file_text(path), path, deferred);
}

SweepFile read_sweep_file(const std::string& path) {
  return parse_sweep_file(sweep_file_text(path), path);
}

std::vector<SweepRun> expand_sweep(const SweepFile& s) {
  const std::size_t n = run_count(s);
  const int width = std::max<int>(4, static_cast<int>(std::to_string(n - 1).size()));
  std::vector<SweepRun> runs;
  for (std::size_t index = 0; index < n; ++index) {
    SweepRun run;
    run.index = index;
    run.name = fmt::format("{:0{}}", index, width);
    std::size_t rest = index; // grid: mixed radix, the last key fastest
    run.choice.assign(s.parameters.size(), 0);
    for (std::size_t k = s.parameters.size(); k-- > 0;) {
      const std::size_t size = s.parameters[k].values.size();
      run.choice[k] = s.combine == SweepCombine::Zip ? index : rest % size;
      rest /= size;
    }
    for (const SweepSetting& set : s.set)
      run.overrides.push_back(set.key + "=" + set.value.toml);
    for (std::size_t k = 0; k < s.parameters.size(); ++k) {
      const SweepParameter& p = s.parameters[k];
      const SweepValue& v = p.values[run.choice[k]];
      const std::string leaf = p.key.substr(p.key.rfind('.') + 1);
      if (p.key != kUnnamedKey)
        run.name += "_" + leaf + "=" + v.label.substr(0, kMaxLabel);
      run.overrides.push_back(p.key + "=" + v.toml);
    }
    run.overrides.push_back(fmt::format("run.threads={}", s.threads_per_run));
    run.name = sanitize_name(run.name);
    runs.push_back(std::move(run));
  }
  return runs;
}

} // namespace magsph
