#pragma once
/// \file sweep_file.hpp
/// A parameter sweep described in TOML (docs/SWEEPS.md): a base configuration, fixed
/// overrides for every run, swept keys (lists or ranges) combined as a grid or zipped, and how
/// many runs go in parallel. The file is validated in full, with every problem reported at once
/// as file:line:col: key: message, as for a configuration.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "magsph/core/error.hpp"

namespace magsph {

/// One value of a swept or fixed key.
struct SweepValue {
  std::string toml;             ///< as given to `--set key=...`: 0.16, 1.0, 'co', [ 1, 2 ]
  std::string label;            ///< in run names: 0.16, 1, co
  std::optional<double> number; ///< the value of a number (integer or float)
  int line = 0;                 ///< where it stands in the sweep file (1-based)
  int column = 0;
};

/// A key set to the same value in every run ([set]).
struct SweepSetting {
  std::string key; ///< dotted config key, "time.end_time"
  SweepValue value;
};

/// A swept key ([parameters]): a list of values, or a range expanded into one.
struct SweepParameter {
  std::string key;
  std::vector<SweepValue> values;
};

enum class SweepCombine {
  Grid, ///< every combination; the first key varies slowest
  Zip,  ///< the k-th value of every key together; all lists of one length
};

/// The [summary] table: what the averages of summary.csv discard.
struct SummaryOptions {
  std::optional<double> transient; ///< [T]; default: one field period, else 25% of the run
  /// A shear strain gamma_dot t also discarded: the transient is at least this / gamma_dot.
  std::optional<double> transient_strain;
  /// Average over at most this many whole field periods, the last ones (>= 2).
  std::optional<int> last_periods;
};

struct SweepFile {
  std::string path;   ///< the sweep file, as given
  std::string base;   ///< the base configuration, resolved against the sweep file's folder
  std::string output; ///< the sweep directory (runs, logs, summary.csv), resolved likewise
  SweepCombine combine = SweepCombine::Grid;
  std::optional<int> jobs;                ///< runs in parallel; default: cores / threads_per_run
  int threads_per_run = 1;                ///< run.threads of every run
  std::vector<SweepSetting> set;          ///< in file order
  std::vector<SweepParameter> parameters; ///< in file order
  SummaryOptions summary;                 ///< for the summary's averages
};

/// One run of a sweep.
struct SweepRun {
  std::size_t index = 0;
  std::string name;                ///< directory name: "0003_ratio=1_sense=co"
  std::vector<std::size_t> choice; ///< index of the value of each parameter
  /// "key=value" for `magsph run --set`: [set] first, then the parameters, then run.threads.
  std::vector<std::string> overrides;
};

/// Reads and checks the sweep file \p path. Throws IoError when it cannot be read and
/// ConfigError listing every problem (syntax, unknown keys, types, ranges, zip lengths, a base
/// file that does not exist).
SweepFile read_sweep_file(const std::string& path);

/// As read_sweep_file(), from the text of the file; \p path names it in messages and anchors
/// the relative paths base and output.
SweepFile parse_sweep_file(std::string_view text, const std::string& path);

/// As read_sweep_file(), but the problems that leave every run well defined, those of keys
/// that no run is made from (jobs, threads_per_run, output, [summary], unknown top-level
/// keys), go into \p deferred instead of being thrown, so that the runs' own problems can be
/// reported with them (check_sweep_file() in sweep_plan.hpp). Throws ConfigError with all of
/// them, \p deferred's too, when a problem lies in base, combine, [set] or [parameters].
SweepFile read_sweep_file(const std::string& path, std::vector<ConfigIssue>& deferred);
SweepFile parse_sweep_file(std::string_view text, const std::string& path,
                           std::vector<ConfigIssue>& deferred);

/// \p count values from \p from to \p to, both ends exact: equally spaced, or equally spaced in
/// log(value) when \p log (then from, to > 0). count >= 2.
std::vector<double> range_values(double from, double to, int count, bool log);

/// Every run of the sweep, in order (grid: the last key varies fastest).
std::vector<SweepRun> expand_sweep(const SweepFile& sweep);

/// Whether the dotted key \p key is \p table or lies under it: "set", "set.fluid.dx" are under
/// "set", "settings" is not.
bool key_within(std::string_view key, std::string_view table);

/// \p text with every run of '_' and of characters other than letters, digits and . - + =
/// replaced by one '_'.
std::string sanitize_name(std::string_view text);

} // namespace magsph
