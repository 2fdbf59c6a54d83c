// The command-line program: bad input gives a clear message (file:line:col, key path) and
// exit code 2 before any work starts; good input runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "magsph/io/directory_lock.hpp"
#include "support/run_cli.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

using Result = magsph::testing_support::CliResult;
using magsph::testing_support::kSmallCase;
using magsph::testing_support::read_text;
using magsph::testing_support::run_cli;

class CliTest : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("magsph_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(CliTest, MisspeltKeyIsReportedWithFileLineAndKeyPath) {
  const std::string cfg = write("bad.toml", "[fluid]\ndx = 0.3\nviscosty = 1.0\n");
  const Result r = run_cli("check " + cfg);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bad.toml:3:1: fluid.viscosty: unknown key"), std::string::npos)
      << r.output;
}

TEST_F(CliTest, AllProblemsAreReportedTogether) {
  const std::string cfg =
      write("many.toml", "[fluid]\neta0 = -1.0\nrho0 = \"one\"\n[time]\nend_time = 0\n");
  const Result r = run_cli("run " + cfg + " -o " + (dir_ / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("3 configuration errors"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("many.toml:2:8: fluid.eta0: must be > 0 (got -1)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("many.toml:3:8: fluid.rho0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("many.toml:5:12: time.end_time"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out")) << "no work may start on bad input";
}

TEST_F(CliTest, BadOverrideIsAConfigError) {
  const std::string cfg = write("ok.toml", kSmallCase);
  const Result r = run_cli("check " + cfg + " --set fluid.eta0=-2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--set: fluid.eta0: must be > 0"), std::string::npos) << r.output;
}

TEST_F(CliTest, MissingConfigFileIsAConfigError) {
  const Result r = run_cli("check " + (dir_ / "nope.toml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("nope.toml"), std::string::npos) << r.output;
}

TEST_F(CliTest, StillFluidGetsTheFreeSoundSpeed) {
  // No flow sets a velocity scale: c_s = 2 eta0 / (rho0 h) = 2 x 0.5 / 0.3, where the sound
  // bound equals the viscous one (dt is then limited by viscosity).
  const std::string cfg = write("still.toml", "[box]\nkind = \"periodic\"\n");
  const Result r = run_cli("check " + cfg);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("sound speed c_s                    3.33333 (derived)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("limited by: viscous"), std::string::npos) << r.output;
}

TEST_F(CliTest, UnknownOptionIsAnArgumentError) {
  const Result r = run_cli("run --no-such-option x.toml");
  EXPECT_EQ(r.code, 2);
}

TEST_F(CliTest, BenchChainRefusesTheFluidCasesOptions) {
  // The chain case is the paper's fixed cell: a particle count or a JSON file would be ignored.
  for (const char* extra : {"--particles 5000", "--json x.json"}) {
    const Result r = run_cli(std::string("bench --case chain --steps 1 ") + extra);
    EXPECT_EQ(r.code, 2) << extra;
    EXPECT_NE(r.output.find("apply to --case fluid only"), std::string::npos) << r.output;
  }
}

TEST_F(CliTest, CheckPrintsTheDerivedQuantities) {
  const Result r = run_cli("check " + write("ok.toml", kSmallCase));
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* what :
       {"fluid particles", "sound speed c_s", "limited by: viscous", "steps", "estimated run time",
        "Reynolds number", "every 10000 steps and every 15 wall minutes; at the end"})
    EXPECT_NE(r.output.find(what), std::string::npos) << what << "\n" << r.output;
}

TEST_F(CliTest, RunWritesSeriesAndRefusesToOverwrite) {
  const std::string cfg = write("ok.toml", kSmallCase);
  const std::string out = (dir_ / "run").string();
  const Result first = run_cli("run " + cfg + " -o " + out);
  ASSERT_EQ(first.code, 0) << first.output;
  for (const char* f : {"series.csv", "profile.csv", "config.resolved.toml", "run.toml"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  std::ifstream series(fs::path(out) / "series.csv");
  std::string header;
  std::getline(series, header);
  EXPECT_EQ(header.rfind("step,time[T],", 0), 0u) << header;
  const Result second = run_cli("run " + cfg + " -o " + out);
  EXPECT_EQ(second.code, 1);
  EXPECT_NE(second.output.find("--force"), std::string::npos) << second.output;
  EXPECT_EQ(run_cli("run " + cfg + " -o " + out + " --force").code, 0);
  // The resolved config is itself a valid config.
  EXPECT_EQ(run_cli("check " + (fs::path(out) / "config.resolved.toml").string()).code, 0);
}

TEST_F(CliTest, RunLeavesADirectoryInUseAlone) {
  const std::string cfg = write("ok.toml", kSmallCase);
  const std::string out = (dir_ / "run").string();
  ASSERT_EQ(run_cli("run " + cfg + " -o " + out).code, 0);
  const std::string series = read_text(fs::path(out) / "series.csv");
  const std::string record = read_text(fs::path(out) / "run.toml");
  {
    // What a run, a resume or a sweep's run holds while it writes.
    const magsph::DirectoryLock busy(out, ".run.lock", "held by the test");
    for (const std::string& args :
         {"run --resume " + out, "run --resume " + out + " --set time.end_time=0.004",
          "run " + cfg + " -o " + out + " --force"}) {
      const Result r = run_cli(args);
      EXPECT_EQ(r.code, 1) << args << "\n" << r.output;
      EXPECT_NE(r.output.find("is in use by another magsph process"), std::string::npos)
          << args << "\n"
          << r.output;
    }
    EXPECT_EQ(read_text(fs::path(out) / "series.csv"), series);
    EXPECT_EQ(read_text(fs::path(out) / "run.toml"), record);
  }
  // Free again: the resume extends the run.
  const Result resumed = run_cli("run --resume " + out + " --set time.end_time=0.004");
  EXPECT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(read_text(fs::path(out) / "series.csv"), series);
}

TEST_F(CliTest, RunTakesADirectoryThatHoldsOnlyALeftOverLock) {
  const std::string cfg = write("ok.toml", kSmallCase);
  const fs::path out = dir_ / "run";
  fs::create_directories(out);
  std::ofstream(out / ".run.lock").put('\n');
  const Result r = run_cli("run " + cfg + " -o " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "series.csv"));
}

} // namespace
