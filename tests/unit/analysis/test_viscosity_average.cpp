// The average of eta/eta0 over whole field periods after a transient, and its block error bar,
// on synthetic series with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <vector>

#include "magsph/analysis/viscosity_average.hpp"
#include "support/temp_dir.hpp"

namespace magsph {
namespace {

using std::numbers::pi;

struct Series {
  std::vector<double> t, y;
};

/// Samples every dt from 0 to t_end of f(t).
template <class F> Series sample(double dt, double t_end, F f) {
  Series s;
  for (int k = 0; k * dt <= t_end + 1e-9 * dt; ++k) {
    s.t.push_back(k * dt);
    s.y.push_back(f(k * dt));
  }
  return s;
}

TEST(ViscosityAverage, SineAveragesToItsOffsetOverWholePeriods) {
  const double period = 2.0;
  // 20 samples a period, 9.35 periods: the window is the last 8 whole periods before t_end.
  const Series s = sample(period / 20, 18.7, [&](double t) {
    return 1.25 + 0.5 * std::sin(2 * pi * t / period + 0.3);
  });
  const ViscosityAverage a =
      average_viscosity(s.t, s.y, {.period = period, .transient = {}, .last_periods = {}});
  EXPECT_EQ(a.kind, AverageBlocks::Periods);
  EXPECT_EQ(a.blocks, 8); // (18.7 - 2) / 2 = 8.35 periods after the default transient
  EXPECT_NEAR(a.mean, 1.25, 1e-12);
  EXPECT_LT(a.error, 1e-12); // every period averages to the offset
  EXPECT_NEAR(a.window_end, 18.7, 1e-12);
  EXPECT_NEAR(a.window_start, 18.7 - 8 * period, 1e-12);
  EXPECT_EQ(a.samples, 8u * 20u);
  EXPECT_NEAR(a.min, 0.75, 1e-2);
  EXPECT_NEAR(a.max, 1.75, 1e-2);
}

TEST(ViscosityAverage, TransientIsExcluded) {
  const double period = 1.0;
  const auto f = [&](double t) { return t < 3.0 ? 50.0 : 2.0 + std::cos(2 * pi * t / period); };
  const Series s = sample(0.05, 10.0, f);
  const ViscosityAverage a =
      average_viscosity(s.t, s.y, {.period = period, .transient = 3.0, .last_periods = {}});
  EXPECT_EQ(a.blocks, 7);
  EXPECT_NEAR(a.mean, 2.0, 1e-12);
  EXPECT_GE(a.window_start, 3.0);
  EXPECT_LE(a.max, 3.0 + 1e-12);
  // The default transient (one period) keeps the start-up: the mean is pulled up.
  EXPECT_GT(
      average_viscosity(s.t, s.y, {.period = period, .transient = {}, .last_periods = {}}).mean,
      2.5);
}

TEST(ViscosityAverage, BlockMeansFollowAClimbPeriodByPeriod) {
  // A sine on a ramp 0.1 t: period k (t in (k, k + 1]) averages to 1 + 0.1 (k + 1/2), so the
  // block means show the climb the overall mean and its error bar hide.
  const Series s = sample(0.01, 6.0, [](double t) { return 1.0 + 0.1 * t + std::sin(2 * pi * t); });
  const ViscosityAverage a =
      average_viscosity(s.t, s.y, {.period = 1.0, .transient = 2.0, .last_periods = {}});
  ASSERT_EQ(a.block_means.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) // block k is period k + 2; a sample every 0.01
    EXPECT_NEAR(a.block_means[k], 1.0 + 0.1 * (static_cast<double>(k) + 2.5), 2e-3) << k;
  const ViscosityAverage all =
      average_viscosity(s.t, s.y, {.period = 1.0, .transient = 0.0, .last_periods = {}});
  ASSERT_EQ(all.block_means.size(), 6u);
  EXPECT_DOUBLE_EQ(all.block_means[5], a.block_means[3]);
}

TEST(ViscosityAverage, LastPeriodsKeepsOnlyTheLatestPeriods) {
  // The ramp of the climb test over 6 periods after a transient of 2: with last_periods = 2
  // the window is the last two, (6, 8], and the climb before them is left out.
  const Series s = sample(0.01, 8.0, [](double t) { return 1.0 + 0.1 * t + std::sin(2 * pi * t); });
  const ViscosityAverage a =
      average_viscosity(s.t, s.y, {.period = 1.0, .transient = 2.0, .last_periods = 2});
  EXPECT_EQ(a.kind, AverageBlocks::Periods);
  EXPECT_EQ(a.blocks, 2);
  EXPECT_NEAR(a.window_start, 6.0, 1e-12);
  EXPECT_NEAR(a.mean, 1.7, 2e-3);
  EXPECT_NE(a.method.find("the last 2 of 6 after the transient"), std::string::npos) << a.method;
  // More than fit: all that fit, as without the option.
  const ViscosityAverage all =
      average_viscosity(s.t, s.y, {.period = 1.0, .transient = 2.0, .last_periods = 9});
  EXPECT_EQ(all.blocks, 6);
  EXPECT_EQ(all.method.find("the last"), std::string::npos) << all.method;
  EXPECT_THROW(
      (void)average_viscosity(s.t, s.y, {.period = 1.0, .transient = 2.0, .last_periods = 1}),
      std::invalid_argument);
}

TEST(ViscosityAverage, WithoutAPeriodEightEqualBlocksAfterAQuarterOfTheRun) {
  const Series s = sample(0.1, 40.0, [](double t) { return t < 9.0 ? -7.0 : 3.0; });
  const ViscosityAverage a = average_viscosity(s.t, s.y);
  EXPECT_EQ(a.kind, AverageBlocks::Equal);
  EXPECT_EQ(a.blocks, kFallbackBlocks);
  EXPECT_DOUBLE_EQ(a.transient, 10.0);
  EXPECT_DOUBLE_EQ(a.mean, 3.0);
  EXPECT_DOUBLE_EQ(a.min, 3.0);
  EXPECT_NE(a.method.find("no field period"), std::string::npos) << a.method;
}

TEST(ViscosityAverage, FewerThanTwoWholePeriodsFallsBackToHalfPeriods) {
  // eta(t) of a chain in a rotating field oscillates at twice the field frequency (the forces
  // are quadratic in H). 1.5 periods after the one-period transient: three half periods, each
  // a whole oscillation, so the mean is the offset and the error bar zero. Eight equal blocks
  // of the same window would each hold three eighths of an oscillation.
  const double period = 1.0;
  const Series s =
      sample(0.005, 2.5, [&](double t) { return 0.8 + std::cos(4 * pi * t / period); });
  const ViscosityAverage a =
      average_viscosity(s.t, s.y, {.period = period, .transient = {}, .last_periods = {}});
  EXPECT_EQ(a.kind, AverageBlocks::HalfPeriods);
  EXPECT_STREQ(to_string(a.kind), "half_periods");
  EXPECT_EQ(a.blocks, 3);
  EXPECT_NEAR(a.window_start, 1.0, 1e-12);
  EXPECT_NEAR(a.mean, 0.8, 1e-12);
  EXPECT_LT(a.error, 1e-12);
  EXPECT_NE(a.method.find("only 1 whole field period"), std::string::npos) << a.method;
  EXPECT_NE(a.method.find("3 whole half periods of 0.5 [T]"), std::string::npos) << a.method;

  // The window is counted back from the last sample, as for whole periods: 1.3 periods after
  // the transient hold two half periods, (1.3, 2.3].
  const Series longer = sample(0.005, 2.3, [](double t) { return t; });
  const ViscosityAverage b =
      average_viscosity(longer.t, longer.y, {.period = 1.0, .transient = {}, .last_periods = {}});
  EXPECT_EQ(b.kind, AverageBlocks::HalfPeriods);
  ASSERT_EQ(b.block_means.size(), 2u);
  EXPECT_NEAR(b.window_start, 1.3, 1e-12);
  EXPECT_NEAR(b.block_means[0], 1.55, 1e-2);
  EXPECT_NEAR(b.block_means[1], 2.05, 1e-2);
}

TEST(ViscosityAverage, FewerThanTwoHalfPeriodsFallsBackToEqualBlocks) {
  const Series s = sample(0.01, 1.8, [](double t) { return 1.0 + 0.1 * t; });
  const ViscosityAverage a =
      average_viscosity(s.t, s.y, {.period = 1.0, .transient = {}, .last_periods = {}});
  EXPECT_EQ(a.kind, AverageBlocks::Equal); // 0.8 periods after the one-period transient
  EXPECT_STREQ(to_string(a.kind), "equal_blocks");
  EXPECT_EQ(a.blocks, kFallbackBlocks);
  EXPECT_NEAR(a.window_start, 1.0, 1e-12);
  EXPECT_NEAR(a.mean, 1.14, 1e-3);
  EXPECT_NE(a.method.find("only 1 whole half period"), std::string::npos) << a.method;
}

// White noise of standard deviation sigma: the error bar estimates the spread of the mean,
// sigma / sqrt(samples in the window) (= the spread of a block mean over sqrt(blocks)).
TEST(ViscosityAverage, ErrorBarOfWhiteNoiseMatchesTheSpreadOfTheMean) {
  const double sigma = 0.3, period = 800.0;
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> noise(1.0, sigma);
  constexpr int kReplicas = 400;
  double sum_error = 0.0, sum_mean = 0.0, sum_mean2 = 0.0;
  int covered = 0;
  std::size_t samples = 0;
  for (int r = 0; r < kReplicas; ++r) {
    const Series s = sample(1.0, 7999.0, [&](double) { return noise(rng); });
    const ViscosityAverage a =
        average_viscosity(s.t, s.y, {.period = period, .transient = {}, .last_periods = {}});
    ASSERT_EQ(a.blocks, 8);
    samples = a.samples;
    sum_error += a.error;
    sum_mean += a.mean;
    sum_mean2 += a.mean * a.mean;
    covered += std::abs(a.mean - 1.0) < a.error;
  }
  const double expected = sigma / std::sqrt(static_cast<double>(samples));
  const double mean_error = sum_error / kReplicas;
  const double spread = std::sqrt((sum_mean2 - sum_mean * sum_mean / kReplicas) / (kReplicas - 1));
  // E[s_b] = c4(8) sigma_b = 0.965 sigma_b; the spread of 400 means is known to ~4%.
  EXPECT_NEAR(mean_error / expected, 0.965, 0.08);
  EXPECT_NEAR(spread / expected, 1.0, 0.12);
  // Student t with 7 degrees of freedom: P(|t| < 1) = 0.65.
  EXPECT_NEAR(static_cast<double>(covered) / kReplicas, 0.65, 0.08);
}

TEST(ViscosityAverage, TooShortSeriesIsAClearError) {
  const std::vector<double> one{0.0}, value{1.0};
  EXPECT_THROW((void)average_viscosity(one, value), AnalysisError);
  const Series s = sample(1.0, 5.0, [](double) { return 1.0; }); // 6 samples for 8 blocks
  try {
    (void)average_viscosity(s.t, s.y);
    ADD_FAILURE() << "no AnalysisError";
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("holds no sample"), std::string::npos) << e.what();
  }
  try {
    (void)average_viscosity(s.t, s.y, {.period = 0.0, .transient = 5.0, .last_periods = {}});
    ADD_FAILURE() << "no AnalysisError";
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find("not shorter than the series"), std::string::npos)
        << e.what();
  }
}

TEST(ViscosityAverage, ReadsTheSeriesColumnsByName) {
  testing_support::TempDir dir;
  const std::string path = dir.file("series.csv");
  std::ofstream(path) << "step,time[T],kinetic_energy[M L^2 T^-2],eta_over_eta0\n"
                         "0,0,0,1.5\n10,0.5,2,1.25\n20,1,3,1.125\n30,1.5"; // last row cut short
  const ViscositySeries s = read_viscosity_series(path);
  EXPECT_EQ(s.t, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(s.eta, (std::vector<double>{1.5, 1.25, 1.125}));
  std::ofstream(path) << "step,time[T],kinetic_energy[M L^2 T^-2]\n0,0,0\n";
  EXPECT_THROW((void)read_viscosity_series(path), IoError);
}

TEST(ViscosityAverage, FieldPeriodOfRotatingAndOscillatingFields) {
  MagneticParams m;
  m.omega = 0.5;
  EXPECT_EQ(field_period(m), 0.0); // no field
  m.field = MagneticParams::Field::Static;
  EXPECT_EQ(field_period(m), 0.0);
  m.field = MagneticParams::Field::Rotating;
  EXPECT_DOUBLE_EQ(field_period(m), 4 * pi);
  m.field = MagneticParams::Field::Oscillating;
  EXPECT_DOUBLE_EQ(field_period(m), 4 * pi);
}

} // namespace
} // namespace magsph
