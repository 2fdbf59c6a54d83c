#pragma once
/// \file viscosity_average.hpp
/// The time average of eta(t)/eta0 (eq. 11) over whole field periods after a transient, with
/// an error bar from block averages (DESIGN.md §1 "Rheology"; docs/SWEEPS.md explains the
/// choices).
///
/// With a field period P, the window is the largest whole number n of periods that fits after
/// the transient (or AverageOptions::last_periods, if fewer), counted back from the last
/// sample: (t_last - n P, t_last]. Each period is one block. The mean is the plain mean of the
/// samples in the window: the series is sampled on a fixed step schedule (output.every), so it
/// equals the time average to within one sample spacing (only a run's last sample may be off the
/// schedule). The error is the standard error of the mean of the n block means b_k,
///   error = s_b / sqrt(n),  s_b^2 = sum_k (b_k - mean(b))^2 / (n - 1),
/// which is the same number as the population standard deviation of the b_k over sqrt(n - 1).
/// It needs n >= 2. With fewer whole periods the blocks are whole half periods, counted back
/// in the same way, when at least two fit: the dipole forces depend on the field only through
/// products of two induced moments (m = m0 h, eq. 10), and both periodic protocols have
/// h(t + P/2) = -h(t), so the model's forcing, and eta(t) once periodic, repeats every half
/// period. Without a period, or with fewer than two half periods, the post-transient window
/// (t_0 + transient, t_last] is cut into kFallbackBlocks equal blocks instead. The result says
/// which. Averaging over whole periods (or half periods) removes the periodic response
/// exactly, where equal blocks would put its oscillation into the error bar; the block means
/// of a stationary signal are nearly independent when a block is much longer than the
/// correlation time, which is what makes s_b / sqrt(n) an honest error bar. Whole periods
/// stay first when two fit: longer blocks are less correlated.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "magsph/core/error.hpp"
#include "magsph/core/params.hpp"

namespace magsph {

struct CsvTable;

/// A series too short, or sampled too coarsely, for the requested average.
class AnalysisError : public Error {
public:
  using Error::Error;
};

/// Blocks used when fewer than two whole half periods (or no period) fit after the transient.
inline constexpr int kFallbackBlocks = 8;

/// What the blocks of an average are.
enum class AverageBlocks {
  Periods,     ///< whole field periods
  HalfPeriods, ///< whole half periods (fewer than two whole periods fit)
  Equal,       ///< kFallbackBlocks equal blocks (no period, or fewer than two half periods)
};

/// The summary.csv word for \p blocks: "periods", "half_periods" or "equal_blocks".
const char* to_string(AverageBlocks blocks) noexcept;

struct AverageOptions {
  double period = 0.0; ///< [T] field period 2 pi / omega_H; 0: none
  /// [T] discarded from the start of the series; default: one period, or 25% of the run
  std::optional<double> transient;
  /// At most this many whole periods, the last ones (>= 2); default: all that fit. Runs of
  /// different lengths then average over the same number of periods, the latest.
  std::optional<int> last_periods;
};

struct ViscosityAverage {
  double mean = 0.0;                           ///< mean of eta/eta0 over the window
  double error = 0.0;                          ///< standard error of the mean from the block means
  double min = 0.0;                            ///< smallest sample in the window
  double max = 0.0;                            ///< largest sample in the window
  int blocks = 0;                              ///< number of blocks
  AverageBlocks kind = AverageBlocks::Periods; ///< what the blocks are
  std::size_t samples = 0;                     ///< samples in the window
  double transient = 0.0;                      ///< [T] the transient used
  double window_start = 0.0;                   ///< [T] the window is (window_start, window_end]
  double window_end = 0.0;                     ///< [T] the time of the last sample
  std::string method;                          ///< how the blocks were chosen, in words
  std::vector<double> block_means;             ///< the mean of each block, earliest first
};

/// The average of \p y (eta/eta0) sampled at increasing times \p t. Throws AnalysisError when
/// the series is too short (fewer than 2 samples, a transient as long as the run, a block
/// without a sample) and std::invalid_argument when \p t and \p y differ in length or the
/// period or transient is negative.
ViscosityAverage average_viscosity(std::span<const double> t, std::span<const double> y,
                                   const AverageOptions& options = {});

struct ViscositySeries {
  std::vector<double> t;   ///< [T]
  std::vector<double> eta; ///< eta/eta0
};

/// The columns time[T] and eta_over_eta0 of a run's series.csv, found by header name. Throws
/// IoError when the file cannot be read or lacks a column (a periodic box has no walls, so no
/// eta_over_eta0).
ViscositySeries read_viscosity_series(const std::string& series_csv);

/// The same columns of a series already read (\p series_csv names it in the errors).
ViscositySeries viscosity_series(const CsvTable& table, const std::string& series_csv);

/// The period 2 pi / omega_H of a rotating or oscillating field; 0 for none or a static field.
double field_period(const MagneticParams& magnetics);

} // namespace magsph
