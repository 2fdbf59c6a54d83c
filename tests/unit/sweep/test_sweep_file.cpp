// The sweep file: expansion into runs (grid, zip, ranges), run names, and validation with
// every problem reported at once as file:line:col: key: message.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "magsph/core/error.hpp"
#include "magsph/sweep/sweep_file.hpp"
#include "support/temp_dir.hpp"
#include "sweep_test_files.hpp"

namespace magsph {
namespace {

using testing_support::TempDir;
using testing_support::write_sweep;

std::vector<std::string> names(const std::vector<SweepRun>& runs) {
  std::vector<std::string> out;
  for (const SweepRun& r : runs)
    out.push_back(r.name);
  return out;
}

/// The issues of a sweep file that must not parse.
std::vector<std::string> issues_of(const std::string& path) {
  return testing_support::config_issues([&] { (void)read_sweep_file(path); });
}

TEST(SweepFile, GridVariesTheLastKeyFastest) {
  TempDir dir;
  const SweepFile s = read_sweep_file(write_sweep(dir.path(), R"(base = "base.toml"
[set]
"time.end_time" = 100.0
[parameters]
"magnetics.groups.ratio" = [0.16, 1]
"magnetics.sense" = ["co", "counter"]
)"));
  EXPECT_EQ(s.base, (dir.path() / "base.toml").string());
  EXPECT_EQ(s.output, (dir.path() / "sweep").string()); // the stem, next to the file
  const auto runs = expand_sweep(s);
  EXPECT_EQ(names(runs),
            (std::vector<std::string>{"0000_ratio=0.16_sense=co", "0001_ratio=0.16_sense=counter",
                                      "0002_ratio=1_sense=co", "0003_ratio=1_sense=counter"}));
  EXPECT_EQ(runs[2].overrides,
            (std::vector<std::string>{"time.end_time=100.0", "magnetics.groups.ratio=1",
                                      "magnetics.sense='co'", "run.threads=1"}));
}

TEST(SweepFile, ZipTakesTheKthValueOfEveryKey) {
  TempDir dir;
  const SweepFile s = read_sweep_file(write_sweep(dir.path(), R"(base = "base.toml"
output = "runs/zipped"
combine = "zip"
threads_per_run = 2
[parameters]
"fluid.eta0" = [0.5, 1.0, 2.0]
"flow.shear_rate" = [1, 2, 4]
)"));
  EXPECT_EQ(s.output, (dir.path() / "runs/zipped").string());
  const auto runs = expand_sweep(s);
  EXPECT_EQ(names(runs),
            (std::vector<std::string>{"0000_eta0=0.5_shear_rate=1", "0001_eta0=1_shear_rate=2",
                                      "0002_eta0=2_shear_rate=4"}));
  EXPECT_EQ(runs[1].overrides,
            (std::vector<std::string>{"fluid.eta0=1.0", "flow.shear_rate=2", "run.threads=2"}));
}

TEST(SweepFile, TheSummaryTableIsRead) {
  TempDir dir;
  const SweepFile s = read_sweep_file(write_sweep(dir.path(), R"(base = "base.toml"
[parameters]
"fluid.eta0" = [0.5]
[summary]
transient = 1628.6
last_periods = 2
)"));
  EXPECT_EQ(s.summary.transient, 1628.6);
  EXPECT_FALSE(s.summary.transient_strain);
  EXPECT_EQ(s.summary.last_periods, 2);
}

TEST(SweepFile, TheEndTimeIsNotPartOfARunsName) {
  // Raising a run's end time makes it longer, not another run: same name, same directory.
  TempDir dir;
  const SweepFile s = read_sweep_file(write_sweep(dir.path(), R"(base = "base.toml"
combine = "zip"
[parameters]
"fluid.eta0" = [0.5, 1.0]
"time.end_time" = [10.0, 20.0]
)"));
  const auto runs = expand_sweep(s);
  EXPECT_EQ(names(runs), (std::vector<std::string>{"0000_eta0=0.5", "0001_eta0=1"}));
  EXPECT_EQ(runs[1].overrides,
            (std::vector<std::string>{"fluid.eta0=1.0", "time.end_time=20.0", "run.threads=1"}));
}

TEST(SweepFile, AKeyIsWithinItselfAndTheTablesAboveIt) {
  EXPECT_TRUE(key_within("set", "set"));
  EXPECT_TRUE(key_within("set.fluid.dx", "set"));
  EXPECT_TRUE(key_within("fluid.dx", "fluid"));
  EXPECT_FALSE(key_within("settings", "set"));
  EXPECT_FALSE(key_within("fluid.dx_factor", "fluid.dx"));
  EXPECT_FALSE(key_within("fluid", "fluid.dx"));
  EXPECT_FALSE(key_within("", "set"));
}

TEST(SweepFile, RangesAreLinearOrLogarithmicWithExactEnds) {
  const auto lin = range_values(0.1, 1.0, 4, false);
  EXPECT_EQ(lin.front(), 0.1);
  EXPECT_EQ(lin.back(), 1.0);
  EXPECT_NEAR(lin[1], 0.4, 1e-15);
  EXPECT_NEAR(lin[2], 0.7, 1e-15);
  const auto log = range_values(0.1, 1.0, 4, true);
  EXPECT_EQ(log.front(), 0.1);
  EXPECT_EQ(log.back(), 1.0);
  EXPECT_NEAR(log[1] / log[0], std::pow(10.0, 1.0 / 3.0), 1e-12);
  EXPECT_NEAR(log[2] / log[1], std::pow(10.0, 1.0 / 3.0), 1e-12);

  TempDir dir;
  const SweepFile s = read_sweep_file(write_sweep(dir.path(), R"(base = "base.toml"
[parameters]
"flow.shear_rate" = { from = 0.1, to = 1.0, count = 4, log = true }
)"));
  ASSERT_EQ(s.parameters.size(), 1u);
  const auto& v = s.parameters[0].values;
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].toml, "0.1");
  EXPECT_EQ(v[3].toml, "1.0");
  EXPECT_EQ(*v[1].number, log[1]); // the exact value goes to --set, a short one to the name
  EXPECT_EQ(expand_sweep(s)[1].name, "0001_shear_rate=0.215443");
}

TEST(SweepFile, NamesAreSanitised) {
  EXPECT_EQ(sanitize_name("a b/c:d*e"), "a_b_c_d_e");
  EXPECT_EQ(sanitize_name("a / b"), "a_b");
  EXPECT_EQ(sanitize_name("eta0=1e-06"), "eta0=1e-06");
  TempDir dir;
  const SweepFile s = read_sweep_file(write_sweep(dir.path(), R"(base = "base.toml"
[parameters]
"output.snapshot_fields" = [["velocity", "density"]]
"magnetics.plane" = ["x/z y"]
)"));
  EXPECT_EQ(expand_sweep(s)[0].name, "0000_snapshot_fields=_velocity_density_plane=x_z_y");
}

TEST(SweepFile, NestedTablesAreDottedKeysInFileOrder) {
  TempDir dir;
  const SweepFile s = read_sweep_file(write_sweep(dir.path(), R"(base = "base.toml"
[set.time]
end_time = 2.0
[parameters]
"output.every" = [1, 2]
fluid.eta0 = [0.5]
)"));
  ASSERT_EQ(s.set.size(), 1u);
  EXPECT_EQ(s.set[0].key, "time.end_time");
  ASSERT_EQ(s.parameters.size(), 2u);
  EXPECT_EQ(s.parameters[0].key, "output.every"); // as written, not sorted
  EXPECT_EQ(s.parameters[1].key, "fluid.eta0");
}

TEST(SweepFile, EveryProblemIsReportedAtOnce) {
  TempDir dir;
  const std::string path = write_sweep(dir.path(), R"(base = "base.toml"
combine = "zip"
jobz = 2
threads_per_run = 0
[set]
"run.threads" = 4
[parameters]
"fluid.eta0" = [0.5, 1.0]
"flow.shear_rate" = [1.0, 2.0, 3.0]
"fluid.rho0" = []
"time.end_time" = { from = -1.0, to = 1.0, count = 3, log = true }
"time.dt" = { from = 0.1, to = 1.0, cuont = 3 }
"fluid.dx" = 0.3
[summary]
transient = -1
transient_strain = -20
last_periods = 1
)");
  const auto issues = issues_of(path);
  const auto has = [&](const std::string& text) {
    for (const auto& i : issues)
      if (i.find(text) != std::string::npos)
        return true;
    return false;
  };
  EXPECT_TRUE(has("sweep.toml:3:1: jobz: unknown key \"jobz\" (did you mean \"jobs\"?)"));
  EXPECT_TRUE(has("sweep.toml:4:19: threads_per_run: must be in [1, 4096] (got 0)"));
  EXPECT_TRUE(has("sweep.toml:6:17: set.run.threads: use threads_per_run instead"));
  EXPECT_TRUE(has("sweep.toml:9:22: parameters.flow.shear_rate: combine = \"zip\" needs lists "
                  "of one length: 3 values here, 2 in \"fluid.eta0\""));
  EXPECT_TRUE(has("sweep.toml:10:16: parameters.fluid.rho0: needs at least one value"));
  EXPECT_TRUE(has("sweep.toml:11:28: parameters.time.end_time.from: must be > 0 with log = true"));
  EXPECT_TRUE(has("sweep.toml:12:37: parameters.time.dt.cuont: unknown key \"cuont\"; allowed "
                  "in [parameters.time.dt]: from, to, count, log"));
  EXPECT_TRUE(has("sweep.toml:12:13: parameters.time.dt.count: missing required key"));
  EXPECT_TRUE(has("sweep.toml:13:14: parameters.fluid.dx: expected a list of values"));
  EXPECT_TRUE(has("sweep.toml:15:13: summary.transient: must be >= 0 (got -1)"));
  EXPECT_TRUE(has("sweep.toml:16:20: summary.transient_strain: must be >= 0 (got -20)"));
  EXPECT_TRUE(has("sweep.toml:17:16: summary.last_periods: must be in [2, 1000000] (got 1)"));
  EXPECT_EQ(issues.size(), 12u) << ::testing::PrintToString(issues);
}

TEST(SweepFile, MissingBaseAndSyntaxErrors) {
  TempDir dir;
  const auto missing = issues_of(write_sweep(dir.path(), "base = \"nope.toml\"\n"));
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_NE(missing[0].find("sweep.toml:1:8: base: no such configuration file"), std::string::npos)
      << missing[0];
  const auto syntax = issues_of(write_sweep(dir.path(), "base = \"base.toml\n"));
  ASSERT_EQ(syntax.size(), 1u);
  EXPECT_NE(syntax[0].find("TOML syntax error"), std::string::npos) << syntax[0];
  EXPECT_THROW((void)read_sweep_file(dir.file("absent.toml")), IoError);
}

} // namespace
} // namespace magsph
