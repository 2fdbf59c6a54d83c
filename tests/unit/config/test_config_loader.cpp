// Unit tests of the TOML configuration loader: defaults, round trip through to_toml, overrides,
// and one test per class of bad input, checking the text of each message (file:line:col: key).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "magsph/config/config_loader.hpp"
#include "magsph/core/error.hpp"
#include "support/config_issues.hpp"

namespace magsph {
namespace {

/// The issues that parse_config() reports for `text` (fails the test if it does not throw).
std::vector<std::string> issues_of(const std::string& text,
                                   const std::vector<std::string>& overrides = {}) {
  return testing_support::config_issues([&] { (void)parse_config(text, "cfg.toml", overrides); });
}

/// The single issue reported for `text`.
std::string issue_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const auto issues = issues_of(text, overrides);
  EXPECT_EQ(issues.size(), 1u) << ::testing::PrintToString(issues);
  return issues.empty() ? std::string() : issues.front();
}

void expect_same(const SimulationParams& a, const SimulationParams& b) {
  EXPECT_EQ(a.box.kind, b.box.kind);
  EXPECT_EQ(a.box.lx, b.box.lx);
  EXPECT_EQ(a.box.ly, b.box.ly);
  EXPECT_EQ(a.box.lz, b.box.lz);
  EXPECT_EQ(a.fluid.dx, b.fluid.dx);
  EXPECT_EQ(a.fluid.h_over_dx, b.fluid.h_over_dx);
  EXPECT_EQ(a.fluid.rho0, b.fluid.rho0);
  EXPECT_EQ(a.fluid.eta0, b.fluid.eta0);
  EXPECT_EQ(a.fluid.sound_speed, b.fluid.sound_speed);
  EXPECT_EQ(a.fluid.gamma, b.fluid.gamma);
  EXPECT_EQ(a.fluid.rho_ref_factor, b.fluid.rho_ref_factor);
  EXPECT_EQ(a.fluid.max_mach, b.fluid.max_mach);
  EXPECT_EQ(a.fluid.shifting, b.fluid.shifting);
  EXPECT_EQ(a.fluid.density, b.fluid.density);
  EXPECT_EQ(a.flow.shear_rate, b.flow.shear_rate);
  EXPECT_EQ(a.flow.body_force.x, b.flow.body_force.x);
  EXPECT_EQ(a.flow.body_force.y, b.flow.body_force.y);
  EXPECT_EQ(a.flow.body_force.z, b.flow.body_force.z);
  EXPECT_EQ(a.flow.reference_velocity, b.flow.reference_velocity);
  EXPECT_EQ(a.time.dt, b.time.dt);
  EXPECT_EQ(a.time.end_time, b.time.end_time);
  EXPECT_EQ(a.time.dt_safety, b.time.dt_safety);
  EXPECT_EQ(a.neighbour.skin_over_dx, b.neighbour.skin_over_dx);
  EXPECT_EQ(a.output.every, b.output.every);
  EXPECT_EQ(a.output.profile_bins, b.output.profile_bins);
  EXPECT_EQ(a.output.stress_planes, b.output.stress_planes);
  EXPECT_EQ(a.output.stress_profile, b.output.stress_profile);
  EXPECT_EQ(a.output.progress_seconds, b.output.progress_seconds);
  EXPECT_EQ(a.output.checkpoint_every, b.output.checkpoint_every);
  EXPECT_EQ(a.output.checkpoint_minutes, b.output.checkpoint_minutes);
  EXPECT_EQ(a.threads, b.threads);
  EXPECT_EQ(a.flow.jitter, b.flow.jitter);
  EXPECT_EQ(a.flow.jitter_seed, b.flow.jitter_seed);
}

TEST(ConfigLoader, EmptyFileGivesDefaults) {
  expect_same(parse_config("", "empty.toml"), SimulationParams{});
  expect_same(parse_config("# only a comment\n\n", "empty.toml"), SimulationParams{});
}

TEST(ConfigLoader, MinimalConfigKeepsOtherDefaults) {
  const auto p = parse_config("[fluid]\neta0 = 2\n[box]\nkind = \"periodic\"\n", "min.toml");
  EXPECT_EQ(p.fluid.eta0, 2.0); // an integer is accepted where a float is expected
  EXPECT_EQ(p.box.kind, BoxParams::Kind::Periodic);
  EXPECT_EQ(p.fluid.dx, FluidParams{}.dx);
  EXPECT_FALSE(p.fluid.sound_speed.has_value());
  EXPECT_FALSE(p.time.dt.has_value());
}

TEST(ConfigLoader, FullConfigRoundTripsThroughToToml) {
  SimulationParams p;
  p.box = {BoxParams::Kind::Walls, 2.5, 2.0, 5.0};
  p.fluid.dx = 0.25;
  p.fluid.h_over_dx = 1.2;
  p.fluid.rho0 = 0.1 + 0.2; // 0.30000000000000004 must survive exactly
  p.fluid.eta0 = 1e-3;
  p.fluid.sound_speed = 12.5;
  p.fluid.gamma = 1.0;
  p.fluid.rho_ref_factor = 1.5;
  p.fluid.max_mach = 0.05;
  p.fluid.shifting = 0.125;
  p.flow.shear_rate = -0.75;
  p.flow.body_force = {1e-20, 0.0, -2.5e-3};
  p.flow.reference_velocity = 1.5;
  p.flow.jitter = 0.05;
  p.flow.jitter_seed = 9223372036854775807u; // the largest seed TOML holds survives exactly
  p.time.dt = 1e-4;
  p.time.end_time = 20.0;
  p.time.dt_safety = 0.8;
  p.neighbour.skin_over_dx = 0.0;
  p.output.every = 50;
  p.output.profile_bins = 32;
  p.output.stress_planes = 0;
  p.output.progress_seconds = 2.5;
  p.output.checkpoint_every = 0;
  p.output.checkpoint_minutes = 0.1 + 0.7; // 0.7999999999999999 must survive exactly
  p.threads = 4;

  const std::string text = to_toml(p);
  const SimulationParams back = parse_config(text, "round_trip.toml");
  expect_same(back, p);
  EXPECT_EQ(to_toml(back), text);
  for (const char* table :
       {"[box]", "[fluid]", "[flow]", "[time]", "[neighbour]", "[output]", "[run]"})
    EXPECT_NE(text.find(table), std::string::npos) << table;
}

TEST(ConfigLoader, ToTomlWritesUnsetOptionalsAsComments) {
  const std::string text = to_toml(SimulationParams{});
  EXPECT_NE(text.find("# sound_speed = (derived)"), std::string::npos) << text;
  EXPECT_NE(text.find("# dt = (derived)"), std::string::npos) << text;
  EXPECT_NE(text.find("lx = 3.0"), std::string::npos) << text;
  EXPECT_NE(text.find("every = 100"), std::string::npos) << text;
  expect_same(parse_config(text, "defaults.toml"), SimulationParams{});
}

TEST(ConfigLoader, UnknownKeyIsReportedWithItsLocation) {
  const auto msg = issue_of("[fluid]\ndx = 0.3\nviscosty = 0.5\n");
  EXPECT_EQ(msg.rfind("cfg.toml:3:1: fluid.viscosty: unknown key \"viscosty\"; allowed in "
                      "[fluid]: dx, h_over_dx, rho0, eta0",
                      0),
            0u)
      << msg;
}

TEST(ConfigLoader, UnknownKeyCloseToAKnownOneGetsASuggestion) {
  EXPECT_EQ(issue_of("[time]\n  end_tme = 2.0\n"),
            "cfg.toml:2:3: time.end_tme: unknown key \"end_tme\" (did you mean \"end_time\"?)");
}

TEST(ConfigLoader, UnknownTableIsReported) {
  EXPECT_EQ(issue_of("[fluids]\ndx = 0.3\n"),
            "cfg.toml:1:2: fluids: unknown table [fluids] (did you mean \"fluid\"?)");
  const auto msg = issue_of("[box]\nlx = 3.0\n\n[electric]\nfield = 1.0\n");
  EXPECT_EQ(msg.rfind("cfg.toml:4:2: electric: unknown table [electric]; allowed: box, fluid", 0),
            0u)
      << msg;
  EXPECT_EQ(issue_of("[fluid.extra]\nx = 1\n"),
            "cfg.toml:1:8: fluid.extra: unknown table [fluid.extra]; allowed in [fluid]: dx, "
            "h_over_dx, rho0, eta0, sound_speed, gamma, rho_ref_factor, max_mach, "
            "lattice_viscosity_correction, isotropic_viscosity, no_slip_max_ratio, no_slip_rigid, "
            "no_slip_bound, body_background_pressure, shifting, density");
}

TEST(ConfigLoader, WrongTypesReportExpectedAndGot) {
  EXPECT_EQ(issue_of("[fluid]\neta0 = \"thick\"\n"),
            "cfg.toml:2:8: fluid.eta0: expected a number (got string \"thick\")");
  EXPECT_EQ(issue_of("[output]\nevery = 2.5\n"),
            "cfg.toml:2:9: output.every: expected an integer (got float 2.5)");
  EXPECT_EQ(issue_of("[flow]\nbody_force = [0, 1]\n"),
            "cfg.toml:2:14: flow.body_force: expected an array of 3 numbers [x, y, z] (got "
            "array [ 0, 1 ])");
  EXPECT_EQ(issue_of("[box]\nkind = 1\n"),
            "cfg.toml:2:8: box.kind: expected a string, one of \"walls\", \"periodic\" (got "
            "integer 1)");
  EXPECT_EQ(issue_of("box = 3\n"), "cfg.toml:1:7: box: expected a table (got integer 3)");
}

TEST(ConfigLoader, OutOfRangeValuesReportTheValueReceived) {
  EXPECT_EQ(issue_of("[fluid]\neta0 = -0.5\n"), "cfg.toml:2:8: fluid.eta0: must be > 0 (got -0.5)");
  EXPECT_EQ(issue_of("[box]\nkind = \"wals\"\n"),
            "cfg.toml:2:8: box.kind: must be one of \"walls\", \"periodic\" (got \"wals\")");
  EXPECT_EQ(issue_of("[fluid]\ndensity = \"summed\"\n"),
            "cfg.toml:2:11: fluid.density: must be one of \"summation\", \"continuity\" (got "
            "\"summed\")");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[fluid]\nh_over_dx = 3", "fluid.h_over_dx: must be in [0.5, 2] (got 3)"},
      {"[fluid]\nrho0 = 0", "fluid.rho0: must be > 0 (got 0)"},
      {"[fluid]\nsound_speed = -1.0", "fluid.sound_speed: must be > 0 (got -1)"},
      {"[fluid]\ngamma = 0.5", "fluid.gamma: must be >= 1 (got 0.5)"},
      {"[fluid]\nrho_ref_factor = 0.0", "fluid.rho_ref_factor: must be in (0, 1.5] (got 0)"},
      {"[fluid]\nmax_mach = 0.6", "fluid.max_mach: must be in (0, 0.5] (got 0.6)"},
      {"[fluid]\nshifting = -0.1", "fluid.shifting: must be in [0, 1] (got -0.1)"},
      {"[flow]\nshear_rate = nan", "flow.shear_rate: must be finite (got nan)"},
      {"[flow]\nbody_force = [0, inf, 0]", "flow.body_force: component y must be finite (got inf)"},
      {"[flow]\nreference_velocity = -1", "flow.reference_velocity: must be >= 0 (got -1)"},
      {"[flow]\njitter = 0.5", "flow.jitter: must be in [0, 0.3] (got 0.5)"},
      {"[flow]\njitter_seed = -3", "flow.jitter_seed: must be >= 0 (got -3)"},
      {"[time]\ndt = 0.0", "time.dt: must be > 0 (got 0)"},
      {"[time]\nend_time = -2", "time.end_time: must be > 0 (got -2)"},
      {"[time]\ndt_safety = 1.5", "time.dt_safety: must be in (0, 1] (got 1.5)"},
      {"[neighbour]\nskin_over_dx = 1", "neighbour.skin_over_dx: must be in [0, 1) (got 1)"},
      {"[output]\nevery = 0", "output.every: must be >= 1 (got 0)"},
      {"[output]\nprofile_bins = 100001", "output.profile_bins: must be in [1, 100000] (got "
                                          "100001)"},
      {"[output]\nstress_planes = -1", "output.stress_planes: must be in [0, 1000] (got -1)"},
      {"[output]\nprogress_seconds = 0", "output.progress_seconds: must be > 0 (got 0)"},
      {"[output]\ncheckpoint_minutes = -1", "output.checkpoint_minutes: must be >= 0 (got -1)"},
      {"[run]\nthreads = -1", "run.threads: must be >= 0 (got -1)"},
  };
  for (const auto& [text, expected] : cases) {
    const auto msg = issue_of(text + "\n");
    EXPECT_EQ(msg.rfind("cfg.toml:2:", 0), 0u) << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << "got: " << msg << "\nwant: " << expected;
  }
}

TEST(ConfigLoader, BoxLengthMustBeAMultipleOfDx) {
  EXPECT_EQ(issue_of("[box]\nlx = 3.1\n"),
            "cfg.toml:2:6: box.lx: must be an integer multiple of fluid.dx = 0.3 (got 3.1 = "
            "10.3333 dx; nearest multiple 3 = 10 dx)");
  // Within the relative tolerance of 1e-6: accepted.
  EXPECT_NO_THROW((void)parse_config("[box]\nlx = 3.0000001\n", "ok.toml"));
  // A default length that a new dx no longer divides is reported too, at the [box] table.
  EXPECT_EQ(issue_of("[box]\nlx = 2.8\nly = 2.8\n[fluid]\ndx = 0.35\n"),
            "cfg.toml:1:1: box.lz: must be an integer multiple of fluid.dx = 0.35 (got 6 = "
            "17.1429 dx [default value]; nearest multiple 5.95 = 17 dx)");
  // dx must be smaller than every length (lz = 6 then also fails the multiple and width checks).
  const auto issues = issues_of("[fluid]\ndx = 4\n");
  ASSERT_EQ(issues.size(), 4u) << ::testing::PrintToString(issues);
  EXPECT_EQ(issues[0], "cfg.toml:2:6: fluid.dx: must be smaller than every box length (got 4 >= "
                       "box.lx = 3 [default value])");
}

TEST(ConfigLoader, BoxNarrowerThanTwoCutoffRadiiIsRejected) {
  // dx = 0.3, h = dx: r_cut = 0.9, so every length needs >= 1.8; 1.5 = 5 dx fails.
  EXPECT_EQ(issue_of("[box]\nly = 1.5\n"),
            "cfg.toml:2:6: box.ly: box narrower than 2 r_cut: must be >= 2 r_cut = 1.8, with "
            "r_cut = 3 h_over_dx dx = 0.9 (got 1.5)");
  EXPECT_NO_THROW((void)parse_config("[box]\nlx = 1.8\nly = 1.8\nlz = 1.8\n", "ok.toml"));
  const auto issues = issues_of("[box]\nkind = \"periodic\"\nlz = 1.2\n[fluid]\nh_over_dx = 2\n");
  ASSERT_EQ(issues.size(), 3u) << ::testing::PrintToString(issues);
  EXPECT_NE(issues[0].find("cfg.toml:1:1: box.lx: box narrower than 2 r_cut"), std::string::npos);
  EXPECT_NE(issues[2].find("cfg.toml:3:6: box.lz: box narrower than 2 r_cut"), std::string::npos);
}

TEST(ConfigLoader, ShearNeedsWalls) {
  EXPECT_EQ(issue_of("[box]\nkind = \"periodic\"\n[flow]\nshear_rate = 1.0\n"),
            "cfg.toml:4:14: flow.shear_rate: must be 0 with box.kind = \"periodic\" (shear is "
            "driven by the walls) (got 1)");
}

TEST(ConfigLoader, StressProfileRoundTripsAndNeedsShearedWallsAndPlanes) {
  SimulationParams p;
  p.flow.shear_rate = 0.5;
  p.output.stress_profile = true;
  const std::string text = to_toml(p);
  EXPECT_NE(text.find("stress_profile = true"), std::string::npos) << text;
  EXPECT_TRUE(parse_config(text, "round_trip.toml").output.stress_profile);
  EXPECT_FALSE(parse_config("", "empty.toml").output.stress_profile);
  const std::string needs = "output.stress_profile: needs output.stress_planes > 0, box.kind = "
                            "\"walls\" and flow.shear_rate != 0";
  for (const std::string& bad : {
           std::string("[flow]\nshear_rate = 0.5\n[output]\nstress_planes = 0\nstress_profile = "
                       "true\n"),
           std::string("[output]\nstress_profile = true\n"), // no shear
       }) {
    const auto msg = issue_of(bad);
    EXPECT_NE(msg.find(needs), std::string::npos) << msg;
    EXPECT_NE(msg.find("stress_profile"), std::string::npos) << msg;
  }
  EXPECT_EQ(issue_of("[output]\nstress_profile = true\n").rfind("cfg.toml:2:", 0), 0u);
}

TEST(ConfigLoader, DensityByContinuityRoundTripsAndExcludesShifting) {
  SimulationParams p;
  p.fluid.density = FluidParams::Density::Continuity;
  const std::string text = to_toml(p);
  EXPECT_NE(text.find("density = \"continuity\""), std::string::npos) << text;
  EXPECT_EQ(parse_config(text, "round_trip.toml").fluid.density, p.fluid.density);
  EXPECT_EQ(parse_config("", "empty.toml").fluid.density, FluidParams::Density::Summation);
  const auto msg = issue_of("[fluid]\nshifting = 0.1\ndensity = \"continuity\"\n");
  EXPECT_EQ(msg.rfind("cfg.toml:3:11: fluid.density: \"continuity\" cannot be combined with "
                      "fluid.shifting > 0",
                      0),
            0u)
      << msg;
}

TEST(ConfigLoader, SyntaxErrorBecomesAnIssueWithLocation) {
  const auto msg = issue_of("[fluid]\ndx = \n");
  EXPECT_EQ(msg.rfind("cfg.toml:2:6: TOML syntax error: ", 0), 0u) << msg;
}

TEST(ConfigLoader, OverridesAreApplied) {
  const auto p = parse_config("[fluid]\neta0 = 0.5\n", "cfg.toml",
                              {"fluid.eta0=0.7", "box.kind=periodic", " time.dt = 1e-4 ",
                               "flow.body_force=[0, 0, 1e-3]", "output.every=10"});
  EXPECT_EQ(p.fluid.eta0, 0.7);
  EXPECT_EQ(p.box.kind, BoxParams::Kind::Periodic);
  EXPECT_EQ(p.time.dt, 1e-4);
  EXPECT_EQ(p.flow.body_force.z, 1e-3);
  EXPECT_EQ(p.output.every, 10);
  EXPECT_EQ(parse_config("", "cfg.toml", {"box.kind=\"periodic\""}).box.kind,
            BoxParams::Kind::Periodic);
}

TEST(ConfigLoader, BadOverridesAreIssuesFromSet) {
  EXPECT_EQ(issue_of("", {"fluid.eta0"}),
            "--set: malformed override \"fluid.eta0\": expected key=value, e.g. fluid.eta0=0.7");
  EXPECT_EQ(issue_of("", {"fluid..eta0=1"}),
            "--set: malformed override \"fluid..eta0=1\": \"fluid..eta0\" is not a dotted key "
            "such as fluid.eta0");
  EXPECT_EQ(issue_of("", {"fluid.eta0="}),
            "--set: fluid.eta0: malformed override \"fluid.eta0=\": expected one value after '='");
  EXPECT_EQ(issue_of("", {"fluid.eta0=-1"}), "--set: fluid.eta0: must be > 0 (got -1)");
  EXPECT_EQ(issue_of("", {"fluid.eta0=thick"}),
            "--set: fluid.eta0: expected a number (got string \"thick\")");
  EXPECT_EQ(issue_of("", {"fluid.viscosty=1"}).rfind("--set: fluid.viscosty: unknown key", 0), 0u);
  EXPECT_EQ(issue_of("", {"flow.body_force=[1, 2"})
                .rfind("--set: flow.body_force: value [1, 2 is not valid TOML", 0),
            0u);
}

TEST(ConfigLoader, SeveralErrorsAreReportedTogetherInLineOrder) {
  const std::string text = "[box]\n"               // 1
                           "kind = \"periodic\"\n" // 2
                           "lx = -3.0\n"           // 3
                           "[fluid]\n"             // 4
                           "viscosty = 1e-3\n"     // 5
                           "eta0 = \"x\"\n"        // 6
                           "[output]\n"            // 7
                           "every = 0\n";          // 8
  try {
    (void)parse_config(text, "run.toml", {"run.threads=-2", "oops"});
    FAIL() << "no ConfigError";
  } catch (const ConfigError& error) {
    const auto& issues = error.issues();
    ASSERT_EQ(issues.size(), 6u) << error.what();
    EXPECT_EQ(issues[0].to_string(), "run.toml:3:6: box.lx: must be > 0 (got -3)");
    EXPECT_EQ(issues[1].line, 5);
    EXPECT_EQ(issues[1].column, 1);
    EXPECT_EQ(issues[1].key, "fluid.viscosty");
    EXPECT_EQ(issues[2].to_string(),
              "run.toml:6:8: fluid.eta0: expected a number (got string \"x\")");
    EXPECT_EQ(issues[3].to_string(), "run.toml:8:9: output.every: must be >= 1 (got 0)");
    EXPECT_EQ(issues[4].to_string(), "--set: malformed override \"oops\": expected key=value, "
                                     "e.g. fluid.eta0=0.7");
    EXPECT_EQ(issues[5].to_string(), "--set: run.threads: must be >= 0 (got -2)");
    const std::string what = error.what();
    EXPECT_EQ(what.rfind("6 configuration errors:\n  run.toml:3:6: box.lx: must be > 0", 0), 0u)
        << what;
  }
}

TEST(ConfigLoader, LoadConfigReadsAFileAndReportsItsName) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("magsph_config_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  const auto good = (dir / "good.toml").string();
  const auto bad = (dir / "bad.toml").string();
  std::ofstream(good) << "[fluid]\neta0 = 0.25\n";
  std::ofstream(bad) << "[fluid]\neta0 = 0\n";
  EXPECT_EQ(load_config(good).fluid.eta0, 0.25);
  EXPECT_EQ(load_config(good, {"fluid.eta0=0.5"}).fluid.eta0, 0.5);
  try {
    (void)load_config(bad);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.issues().at(0).to_string(), bad + ":2:8: fluid.eta0: must be > 0 (got 0)");
  }
  EXPECT_THROW((void)load_config((dir / "missing.toml").string()), IoError);
  EXPECT_THROW((void)load_config(dir.string()), IoError);
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace magsph
