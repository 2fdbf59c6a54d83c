#pragma once
/// \file sweep_summary.hpp
/// summary.csv of a sweep: one row per run with its swept values, the average of eta/eta0
/// over whole field periods after the transient with its error bar (viscosity_average.hpp),
/// whether a chain broke, the wall time and the status. Columns: docs/SWEEPS.md.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "magsph/analysis/viscosity_average.hpp"
#include "magsph/sweep/sweep_plan.hpp"

namespace magsph {

struct SweepRow {
  std::string status; ///< run.toml's status; "failed" or "pending" as the runner saw it
  /// Runs with an eta series only; for a run not completed, over what it has written so far
  std::optional<ViscosityAverage> average;
  double period = 0.0;     ///< [T] field period used; 0: none
  double shear_rate = 0.0; ///< [T^-1] gamma_dot of the run's walls
  /// eta/eta0 over each whole field period counted back from the last sample, from the
  /// first sample on (transient included), earliest first: how the run settled
  std::vector<double> period_means;
  /// The mean pressure part of the fluid's shear stress (stress_planes.csv, units eta0
  /// gamma_dot) over the samples of the averaging window; none without the file, or when a
  /// sample in the window has every plane near a bead (NaN)
  std::optional<double> pressure_part;
  bool broken = false;                ///< breakups.csv has a row with event = +1
  std::optional<double> wall_seconds; ///< from run.toml
  std::string note;                   ///< why there is no average, if there is none
  /// [T] time of the series' last whole row; none before the run has written one
  std::optional<double> last_time;
};

/// The row of the run in \p dir, averaged as \p options (the [summary] table) says.
SweepRow summarise_run(const std::string& dir, const SummaryOptions& options);

/// The text of summary.csv: a header, then one line per run of \p plan.
std::string summary_csv(const SweepPlan& plan, const std::vector<SweepRow>& rows);

/// Writes output/summary.csv (atomically) for every run of \p plan, with \p status replacing
/// the recorded status where it is not empty. Notes (no average for a run) go to \p log.
/// Returns the path. Throws IoError.
std::string write_summary(const SweepPlan& plan, const std::vector<std::string>& status,
                          std::ostream* log);

} // namespace magsph
