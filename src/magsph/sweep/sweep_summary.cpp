#include "magsph/sweep/sweep_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>

#include "magsph/config/config_loader.hpp"
#include "magsph/config/config_reader.hpp"
#include "magsph/core/error.hpp"
#include "magsph/io/csv_table.hpp"
#include "magsph/run/run_record.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;

/// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos)
    return text;
  std::string out = "\"";
  for (const char c : text)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v) {
  return fmt::format("{:.10g}", v);
}

bool has_breakup(const fs::path& breakups) {
  if (!fs::exists(breakups))
    return false;
  const CsvTable table = read_csv_table(breakups.string());
  const auto event = table.find("event");
  if (!event)
    throw IoError(fmt::format("{}: no column event", breakups.string()));
  for (const double e : table.column(*event))
    if (e == 1.0)
      return true;
  return false;
}

/// The mean of stress_planes.csv's pressure_part over the samples with t in (start, end]; none
/// when some sample there is NaN (every plane near a bead): the defined ones would be those of
/// some chain orientations only, a biased mean.
std::optional<double> mean_pressure_part(const fs::path& file, double start, double end) {
  if (!fs::exists(file))
    return std::nullopt;
  const CsvTable table = read_csv_table(file.string());
  const auto time = table.find("time"), part = table.find("pressure_part");
  if (!time || !part)
    throw IoError(fmt::format("{}: no column time[T] or pressure_part", file.string()));
  const std::vector<double> t = table.column(*time), y = table.column(*part);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] > start && t[k] <= end) {
      if (!std::isfinite(y[k]))
        return std::nullopt;
      sum += y[k], ++count;
    }
  return count ? std::optional<double>(sum / static_cast<double>(count)) : std::nullopt;
}

} // namespace

SweepRow summarise_run(const std::string& dir, const SummaryOptions& options) {
  SweepRow row;
  const fs::path d(dir);
  const RunRecord record = read_run_record(dir);
  row.status = !record.status.empty() ? record.status : fs::exists(d) ? "unknown" : "pending";
  row.wall_seconds = record.wall_seconds;
  try {
    row.broken = has_breakup(d / "breakups.csv");
    if (row.status == "pending")
      return row;
    const std::string series_csv = (d / "series.csv").string();
    const CsvTable series = read_csv_table(series_csv);
    if (const auto time = series.find("time"); time && !series.rows.empty())
      row.last_time = series.rows.back()[*time];
    const SimulationParams p = load_config((d / "config.resolved.toml").string());
    row.period = field_period(p.magnetics);
    row.shear_rate = p.flow.shear_rate;
    const ViscositySeries s = viscosity_series(series, series_csv);
    std::optional<double> transient = options.transient;
    if (options.transient_strain && row.shear_rate != 0.0 && !s.t.empty()) {
      const double default_transient =
          row.period > 0.0 ? row.period : 0.25 * (s.t.back() - s.t.front());
      transient = std::max(transient.value_or(default_transient),
                           *options.transient_strain / std::abs(row.shear_rate));
    }
    row.average = average_viscosity(
        s.t, s.eta,
        {.period = row.period, .transient = transient, .last_periods = options.last_periods});
    row.pressure_part = mean_pressure_part(d / "stress_planes.csv", row.average->window_start,
                                           row.average->window_end);
    if (row.period > 0.0) {
      const ViscosityAverage all = average_viscosity(
          s.t, s.eta, {.period = row.period, .transient = 0.0, .last_periods = {}});
      if (all.kind == AverageBlocks::Periods)
        row.period_means = all.block_means;
    }
  } catch (const Error& e) {
    row.note = e.what();
  }
  return row;
}

std::string summary_csv(const SweepPlan& plan, const std::vector<SweepRow>& rows) {
  std::string out = "index,name";
  for (const SweepParameter& p : plan.sweep.parameters)
    out += "," + field(p.key);
  out += ",eta_over_eta0_mean,eta_over_eta0_error,eta_over_eta0_min,eta_over_eta0_max,n_blocks,"
         "averaged_over,field_period[T],broken,wall_seconds,status,transient[T],transient_strain,"
         "period_means,pressure_part_mean\n";
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    const SweepRun& run = plan.runs[k].run;
    const SweepRow& row = rows.at(k);
    out += fmt::format("{},{}", run.index, field(run.name));
    for (std::size_t j = 0; j < plan.sweep.parameters.size(); ++j) {
      const SweepValue& v = plan.sweep.parameters[j].values[run.choice[j]];
      out += "," + field(v.number ? detail::format_number(*v.number) : v.label);
    }
    if (const auto& a = row.average)
      out += fmt::format(",{},{},{},{},{},{}", number(a->mean), number(a->error), number(a->min),
                         number(a->max), a->blocks, to_string(a->kind));
    else
      out += ",,,,,,";
    out += fmt::format(",{},{},{},{}", number(row.period), row.broken ? 1 : 0,
                       row.wall_seconds ? number(*row.wall_seconds) : "", field(row.status));
    if (const auto& a = row.average)
      out += fmt::format(",{},{}", number(a->transient),
                         number(a->transient * std::abs(row.shear_rate)));
    else
      out += ",,";
    std::string means;
    for (const double m : row.period_means)
      means += (means.empty() ? "" : ";") + fmt::format("{:.6g}", m);
    out += "," + means;
    out += "," + (row.pressure_part ? number(*row.pressure_part) : std::string()) + "\n";
  }
  return out;
}

std::string write_summary(const SweepPlan& plan, const std::vector<std::string>& status,
                          std::ostream* log) {
  std::vector<SweepRow> rows;
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    rows.push_back(summarise_run(plan.runs[k].dir, plan.sweep.summary));
    if (k < status.size() && !status[k].empty())
      rows.back().status = status[k];
    if (log && !rows.back().average && rows.back().status == "completed")
      *log << fmt::format("sweep: run {}: no average of eta/eta0: {}\n", plan.runs[k].run.name,
                          rows.back().note);
  }
  const fs::path path = fs::path(plan.sweep.output) / "summary.csv";
  const fs::path tmp = path.string() + ".tmp";
  fs::create_directories(plan.sweep.output);
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << summary_csv(plan, rows);
    if (!out)
      throw IoError(fmt::format("cannot write {}", tmp.string()));
  }
  fs::rename(tmp, path);
  return path.string();
}

} // namespace magsph
