#include "magsph/analysis/viscosity_average.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "magsph/io/csv_table.hpp"

namespace magsph {
namespace {

/// Block boundaries are resolved to this fraction of the mean sample spacing, so that a
/// sample written with 10 significant digits at a period boundary falls on the right side.
constexpr double kBoundaryTolerance = 0.01;

} // namespace

ViscosityAverage average_viscosity(std::span<const double> t, std::span<const double> y,
                                   const AverageOptions& options) {
  if (t.size() != y.size())
    throw std::invalid_argument(
        fmt::format("average_viscosity: {} times for {} values", t.size(), y.size()));
  if (options.period < 0.0 || options.transient.value_or(0.0) < 0.0)
    throw std::invalid_argument("average_viscosity: period and transient must be >= 0");
  if (options.last_periods.value_or(2) < 2)
    throw std::invalid_argument("average_viscosity: last_periods must be >= 2");
  if (t.size() < 2)
    throw AnalysisError(fmt::format("a series of {} samples is too short to average", t.size()));
  const double t0 = t.front(), t_end = t.back(), span = t_end - t0;
  if (!(span > 0.0))
    throw AnalysisError("the series does not advance in time");

  ViscosityAverage r;
  const double period = options.period;
  r.transient = options.transient.value_or(period > 0.0 ? period : 0.25 * span);
  if (r.transient >= span)
    throw AnalysisError(fmt::format("the transient {:.6g} [T] is not shorter than the series "
                                    "(t = {:.6g} to {:.6g})",
                                    r.transient, t0, t_end));
  const double spacing = span / static_cast<double>(t.size() - 1);
  const double after = span - r.transient;
  // Whole blocks of length `block` that fit after the transient, a sample on a boundary
  // counted in.
  const auto fitting = [&](double block) {
    return block > 0.0
               ? static_cast<int>(std::floor(after / block + kBoundaryTolerance * spacing / block))
               : 0;
  };
  const int periods = fitting(period), halves = fitting(0.5 * period);
  double length = 0.0; // of one block
  if (periods >= 2) {
    r.blocks = std::min(periods, options.last_periods.value_or(periods));
    length = period;
    r.method = fmt::format("{} whole field periods of {:.6g} [T]{}", r.blocks, period,
                           r.blocks < periods ? fmt::format(" (the last {} of {} after the "
                                                            "transient)",
                                                            r.blocks, periods)
                                              : std::string());
  } else if (halves >= 2) {
    r.blocks = halves;
    r.kind = AverageBlocks::HalfPeriods;
    length = 0.5 * period;
    r.method = fmt::format("{} whole half periods of {:.6g} [T] (only {} whole field period(s) "
                           "of {:.6g} [T] after the transient; the forcing repeats every half "
                           "period)",
                           halves, length, periods, period);
  } else {
    r.blocks = kFallbackBlocks;
    r.kind = AverageBlocks::Equal;
    length = (t_end - t0 - r.transient) / kFallbackBlocks;
    r.method = fmt::format("{} equal blocks of {:.6g} [T] ({})", kFallbackBlocks, length,
                           period > 0.0 ? fmt::format("only {} whole half period(s) of {:.6g} "
                                                      "[T] after the transient",
                                                      halves, 0.5 * period)
                                        : std::string("no field period"));
  }
  r.window_start = t_end - r.blocks * length;
  r.window_end = t_end;

  const double tolerance = kBoundaryTolerance * spacing / length;
  std::vector<double> sums(static_cast<std::size_t>(r.blocks), 0.0);
  std::vector<std::size_t> counts(sums.size(), 0);
  double total = 0.0;
  r.min = INFINITY;
  r.max = -INFINITY;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double x = (t[i] - r.window_start) / length; // block k holds x in (k, k + 1]
    if (x <= tolerance)
      continue;
    const auto k = static_cast<std::size_t>(
        std::clamp(std::ceil(x - tolerance) - 1.0, 0.0, static_cast<double>(r.blocks - 1)));
    sums[k] += y[i];
    ++counts[k];
    total += y[i];
    ++r.samples;
    r.min = std::min(r.min, y[i]);
    r.max = std::max(r.max, y[i]);
  }
  const auto empty = std::find(counts.begin(), counts.end(), std::size_t{0});
  if (empty != counts.end())
    throw AnalysisError(fmt::format("block {} of {} ({}) holds no sample: the series is too "
                                    "short or sampled too coarsely (every {:.6g} [T])",
                                    empty - counts.begin() + 1, r.blocks, r.method, spacing));
  r.mean = total / static_cast<double>(r.samples);
  double block_mean = 0.0;
  for (std::size_t k = 0; k < sums.size(); ++k) {
    r.block_means.push_back(sums[k] / static_cast<double>(counts[k]));
    block_mean += r.block_means.back();
  }
  block_mean /= r.blocks;
  double squares = 0.0;
  for (const double b : r.block_means)
    squares += std::pow(b - block_mean, 2);
  r.error = std::sqrt(squares / (r.blocks - 1) / r.blocks);
  return r;
}

ViscositySeries read_viscosity_series(const std::string& series_csv) {
  return viscosity_series(read_csv_table(series_csv), series_csv);
}

ViscositySeries viscosity_series(const CsvTable& table, const std::string& series_csv) {
  const auto time = table.find("time");
  const auto eta = table.find("eta_over_eta0");
  if (!time)
    throw IoError(fmt::format("{}: no column time[T]", series_csv));
  if (!eta)
    throw IoError(fmt::format("{}: no column eta_over_eta0 (a periodic box has no walls, so no "
                              "wall viscosity)",
                              series_csv));
  return {table.column(*time), table.column(*eta)};
}

const char* to_string(AverageBlocks blocks) noexcept {
  switch (blocks) {
  case AverageBlocks::Periods:
    return "periods";
  case AverageBlocks::HalfPeriods:
    return "half_periods";
  case AverageBlocks::Equal:
    return "equal_blocks";
  }
  return "equal_blocks";
}

double field_period(const MagneticParams& m) {
  const bool periodic =
      m.field == MagneticParams::Field::Rotating || m.field == MagneticParams::Field::Oscillating;
  return periodic && m.omega > 0.0 ? 2.0 * std::numbers::pi / m.omega : 0.0;
}

} // namespace magsph
