// The row of summary.csv for one run directory: the average over whole field periods (the
// period read from the run's resolved configuration), breakups and the wall time of run.toml.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <string>

#include "magsph/sweep/sweep_summary.hpp"
#include "support/temp_dir.hpp"

namespace magsph {
namespace {

using testing_support::TempDir;

/// A completed run of a rotating field of period 2 whose eta/eta0 is 1.5 + 0.25 sin(2 pi t / 2).
void write_run(const TempDir& dir, bool with_breakup, double climb = 0.0) {
  std::ofstream(dir.file("run.toml")) << "start = \"2024-05-01T12:00:00Z\"\n"
                                         "end = \"2024-05-01T13:01:05Z\"\nstatus = \"completed\"\n";
  std::ofstream(dir.file("config.resolved.toml"))
      << "[flow]\nshear_rate = 0.5\n[magnetics]\nfield = \"rotating\"\nomega = "
      << std::setprecision(17) << std::numbers::pi << "\n";
  std::ofstream series(dir.file("series.csv"));
  series << "step,time[T],eta_over_eta0\n";
  for (int k = 0; k <= 200; ++k) // 20 samples a period, 10 periods
    series << k << ',' << 0.1 * k << ','
           << 1.5 + climb * 0.1 * k + 0.25 * std::sin(std::numbers::pi * 0.1 * k) << '\n';
  std::ofstream events(dir.file("breakups.csv"));
  events << "step,time[T],chain,event,after_bead,gap[L],x[L],y[L],z[L]\n"
            "50,5,0,-1,2,0.1,1,1,1\n";
  if (with_breakup)
    events << "70,7,0,1,2,0.6,1,1,1\n";
}

TEST(SweepSummary, AveragesOverWholeFieldPeriodsOfTheRunsField) {
  TempDir dir;
  write_run(dir, true);
  const SweepRow row = summarise_run(dir.path().string(), {});
  EXPECT_EQ(row.status, "completed");
  EXPECT_NEAR(row.period, 2.0, 1e-6);
  ASSERT_TRUE(row.average) << row.note;
  EXPECT_EQ(row.average->kind, AverageBlocks::Periods);
  EXPECT_EQ(row.average->blocks, 9); // 10 periods less the one-period transient
  EXPECT_NEAR(row.average->mean, 1.5, 1e-6);
  EXPECT_TRUE(row.broken);
  ASSERT_TRUE(row.wall_seconds);
  EXPECT_EQ(*row.wall_seconds, 3665.0); // end - start: a record without the total
  std::ofstream(dir.file("run.toml"), std::ios::app) << "wall_seconds_total = 7200.5\n";
  const SweepRow resumed = summarise_run(dir.path().string(), {});
  ASSERT_TRUE(resumed.wall_seconds);
  EXPECT_EQ(*resumed.wall_seconds, 7200.5); // the sum over the invocations, when recorded
}

TEST(SweepSummary, JoiningIsNotABreakupAndUnfinishedRunsAreAveragedSoFar) {
  TempDir dir;
  write_run(dir, false);
  EXPECT_FALSE(summarise_run(dir.path().string(),
                             {.transient = 4.0, .transient_strain = {}, .last_periods = {}})
                   .broken);
  EXPECT_EQ(summarise_run(dir.path().string(),
                          {.transient = 4.0, .transient_strain = {}, .last_periods = {}})
                .average->blocks,
            8);
  std::ofstream(dir.file("run.toml")) << "status = \"interrupted\"\n";
  const SweepRow row = summarise_run(dir.path().string(), {});
  EXPECT_EQ(row.status, "interrupted");
  ASSERT_TRUE(row.average) << row.note; // over what the run has written so far
  EXPECT_EQ(row.average->blocks, 9);
  EXPECT_NEAR(row.average->mean, 1.5, 1e-6);
  EXPECT_EQ(row.period_means.size(), 10u);
  EXPECT_FALSE(row.wall_seconds);
  std::ofstream(dir.file("run.toml")) << "status = \"running\"\n"; // killed: the same
  EXPECT_NEAR(summarise_run(dir.path().string(), {}).average->mean, 1.5, 1e-6);
  const SweepRow pending = summarise_run(dir.file("absent"), {});
  EXPECT_EQ(pending.status, "pending");
  EXPECT_FALSE(pending.average);
}

TEST(SweepSummary, ATransientStrainDiscardsMoreAndThePeriodMeansShowTheClimb) {
  TempDir dir;
  write_run(dir, false, 0.01); // eta climbs by 0.02 a period of 2 T
  const SweepRow plain = summarise_run(dir.path().string(), {});
  EXPECT_NEAR(plain.shear_rate, 0.5, 1e-12);
  ASSERT_TRUE(plain.average) << plain.note;
  EXPECT_EQ(plain.average->blocks, 9);
  // A strain of 3 at gamma_dot = 0.5 is 6 T, three periods: 7 periods are left.
  const SweepRow strained = summarise_run(
      dir.path().string(), {.transient = {}, .transient_strain = 3.0, .last_periods = {}});
  ASSERT_TRUE(strained.average) << strained.note;
  EXPECT_NEAR(strained.average->transient, 6.0, 1e-12);
  EXPECT_EQ(strained.average->blocks, 7);
  EXPECT_GT(strained.average->mean, plain.average->mean + 0.019); // later, higher data only
  // A strain shorter than the given transient leaves it as it is.
  EXPECT_EQ(summarise_run(dir.path().string(),
                          {.transient = 8.0, .transient_strain = 1.0, .last_periods = {}})
                .average->blocks,
            6);
  // last_periods: the same runs averaged over their last two periods only.
  const SweepRow last = summarise_run(
      dir.path().string(), {.transient = {}, .transient_strain = 3.0, .last_periods = 2});
  ASSERT_TRUE(last.average) << last.note;
  EXPECT_EQ(last.average->blocks, 2);
  EXPECT_NEAR(last.average->window_start, 16.0, 1e-9);
  EXPECT_GT(last.average->mean, strained.average->mean + 0.049); // 2.5 periods later on average
  ASSERT_EQ(strained.period_means.size(), 10u); // every whole period, the transient included
  for (std::size_t k = 1; k < 10; ++k)
    EXPECT_NEAR(strained.period_means[k] - strained.period_means[k - 1], 0.02, 1e-9) << k;
}

TEST(SweepSummary, FewerThanTwoPeriodsAfterTheTransientAreAveragedOverHalfPeriods) {
  TempDir dir;
  write_run(dir, false);
  // 1.5 periods of 2 T after a transient of 17 T: three half periods; the period means are
  // those of the whole run, as before.
  const SweepRow row = summarise_run(
      dir.path().string(), {.transient = 17.0, .transient_strain = {}, .last_periods = {}});
  ASSERT_TRUE(row.average) << row.note;
  EXPECT_EQ(row.average->kind, AverageBlocks::HalfPeriods);
  EXPECT_EQ(row.average->blocks, 3);
  EXPECT_NEAR(row.average->window_start, 17.0, 1e-9);
  EXPECT_EQ(row.period_means.size(), 10u);
}

TEST(SweepSummary, ThePressurePartIsAveragedOverTheSameWindow) {
  TempDir dir;
  write_run(dir, false);
  EXPECT_FALSE(summarise_run(dir.path().string(), {}).pressure_part); // no stress_planes.csv
  // 5 in the one-period transient (t <= 2), 0.2 after it; a NaN (every plane blocked) at the
  // sample given.
  auto write_planes = [&](int nan_at) {
    std::ofstream planes(dir.file("stress_planes.csv"));
    planes << "step,time[T],planes,pressure_part,viscous_part,total\n";
    for (int k = 0; k <= 200; ++k) {
      const double t = 0.1 * k, part = t <= 2.0 + 1e-9 ? 5.0 : 0.2;
      if (k == nan_at)
        planes << k << ',' << t << ",0,nan,nan,nan\n";
      else
        planes << k << ',' << t << ",4," << part << ",1," << 1.0 + part << '\n';
    }
  };
  write_planes(10); // in the transient: no matter
  const SweepRow row = summarise_run(dir.path().string(), {});
  ASSERT_TRUE(row.pressure_part) << row.note;
  EXPECT_NEAR(*row.pressure_part, 0.2, 1e-12);
  // In the window: the defined samples would be a biased mean, so there is none.
  write_planes(150);
  EXPECT_FALSE(summarise_run(dir.path().string(), {}).pressure_part);
}

} // namespace
} // namespace magsph
