// The railvbi program as a user runs it: exit codes, messages, and the files it leaves.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "../scratch_dir.h"
#include "railvbi/io/experiment_files.h"
#include "run_railvbi.h"

namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

using railvbi::testing_support::Result;
using railvbi::testing_support::RunRailvbi;

std::string Shipped(const std::string& name) {
  return std::string(RAILVBI_SOURCE_DIR) + "/configs/" + name;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class RailvbiCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = railvbi::testing_support::FreshScratchDir("railvbi_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes a config and returns its path.
  std::string Config(const std::string& text) {
    const fs::path path = dir_ / "config.yaml";
    std::ofstream(path) << text;
    return path.string();
  }
  // Runs simulate with `config` into a fresh folder and checks that it fails as bad input,
  // leaving nothing behind; returns the message.
  std::string SimulateFails(const std::string& config_path, const std::string& extra = "") {
    const fs::path out = dir_ / "out";
    const Result r =
        RunRailvbi("simulate --config " + config_path + " --out " + out.string() + " " + extra);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "output written on failure";
    return r.output;
  }

  fs::path dir_;
};

TEST_F(RailvbiCli, HelpListsTheCommands) {
  const Result r = RunRailvbi("help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, AllOf(HasSubstr("modes"), HasSubstr("simulate")));
  const Result one = RunRailvbi("help simulate");
  EXPECT_EQ(one.exit_code, 0);
  EXPECT_THAT(one.output, HasSubstr("--out DIR"));
}

// Issue 26: every command's --help and -h print its help and exit 0, wherever they stand among
// its flags (the others then ignored, not checked); a misspelt one is still an unknown flag.
TEST_F(RailvbiCli, EveryCommandsHelpFlagPrintsItsHelp) {
  for (const char* command :
       {"modes", "simulate", "filter", "smooth", "calibrate", "compare", "run", "experiment"}) {
    SCOPED_TRACE(command);
    const Result help = RunRailvbi(std::string(command) + " --help");
    EXPECT_EQ(help.exit_code, 0) << help.output;
    EXPECT_THAT(help.output,
                AllOf(HasSubstr(std::string("railvbi ") + command + ":"), HasSubstr("usage:")));
    const Result h = RunRailvbi(std::string(command) + " --config nowhere.yaml -h");
    EXPECT_EQ(h.exit_code, 0) << h.output;
    EXPECT_EQ(h.output, help.output);
  }
  const Result typo = RunRailvbi("calibrate --hepl");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_THAT(typo.output, HasSubstr("flag --hepl: unknown for `railvbi calibrate`; did you mean"));
}

// Issue 26: --version prints the project's version (CMakeLists.txt's), and the commit when built
// from a git checkout.
TEST_F(RailvbiCli, VersionPrintsTheProjectVersion) {
  const Result r = RunRailvbi("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr(std::string("railvbi ") + RAILVBI_VERSION));
  if (fs::exists(fs::path(RAILVBI_SOURCE_DIR) / ".git")) {
    EXPECT_THAT(r.output, HasSubstr("(git "));
  }
}

TEST_F(RailvbiCli, NoCommandOrUnknownCommandIsBadInput) {
  EXPECT_EQ(RunRailvbi("").exit_code, 2);
  const Result r = RunRailvbi("simulat --config x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, AllOf(HasSubstr("unknown command 'simulat'"), HasSubstr("'simulate'")));
}

TEST_F(RailvbiCli, BadFlagsAreBadInput) {
  const Result unknown = RunRailvbi("modes --config " + Shipped("default.yaml") + " --confg x");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.output, AllOf(HasSubstr("--confg"), HasSubstr("--config")));
  const Result value =
      RunRailvbi("modes --config " + Shipped("default.yaml") + " --modes_per_span=many");
  EXPECT_EQ(value.exit_code, 2);
  EXPECT_THAT(value.output, AllOf(HasSubstr("--modes_per_span"), HasSubstr("'many'")));
  const Result missing = RunRailvbi("simulate --config " + Shipped("default.yaml"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("--out"));
  const Result positional = RunRailvbi("modes config.yaml");
  EXPECT_EQ(positional.exit_code, 2);
}

TEST_F(RailvbiCli, MissingConfigIsBadInput) {
  EXPECT_THAT(SimulateFails((dir_ / "nope.yaml").string()),
              AllOf(HasSubstr("nope.yaml"), HasSubstr("cannot read")));
}

TEST_F(RailvbiCli, MalformedConfigIsBadInput) {
  EXPECT_THAT(SimulateFails(Config("bridge:\n  spans: [2\n")),
              AllOf(HasSubstr("config.yaml:"), HasSubstr("not valid YAML")));
}

TEST_F(RailvbiCli, UnknownKeyIsBadInputNamingTheNearestKey) {
  EXPECT_THAT(SimulateFails(Config("bridge:\n  spans: 2\n  span_lenght_m: 30\n")),
              AllOf(HasSubstr("config.yaml:3:"), HasSubstr("bridge.span_lenght_m"),
                    HasSubstr("span_length_m")));
}

TEST_F(RailvbiCli, WrongTypeIsBadInput) {
  EXPECT_THAT(SimulateFails(Config("run:\n  speed_kmh: fast\n")),
              AllOf(HasSubstr("config.yaml:2:"), HasSubstr("run.speed_kmh"),
                    HasSubstr("expected a finite number"), HasSubstr("found 'fast'")));
}

TEST_F(RailvbiCli, NonPositiveMassLengthOrStiffnessIsBadInput) {
  EXPECT_THAT(SimulateFails(Config("vehicle:\n  body_mass_kg: -4.18e4\n")),
              AllOf(HasSubstr("config.yaml:2:"), HasSubstr("vehicle.body_mass_kg"),
                    HasSubstr("must be > 0"), HasSubstr("found -41800")));
  EXPECT_THAT(SimulateFails(Config("bridge:\n  span_length_m: 0\n")),
              AllOf(HasSubstr("bridge.span_length_m"), HasSubstr("must be > 0")));
  EXPECT_THAT(SimulateFails(Config("vehicle:\n  spring_rear_Npm: 0\n")),
              AllOf(HasSubstr("vehicle.spring_rear_Npm"), HasSubstr("must be > 0")));
  EXPECT_THAT(SimulateFails(Config("{}"), "--set bridge.second_moment_m4=-3.2"),
              AllOf(HasSubstr("--set bridge.second_moment_m4"), HasSubstr("must be > 0")));
}

TEST_F(RailvbiCli, ASpeedProfileThatStopsOnTheBridgeIsBadInput) {
  EXPECT_THAT(SimulateFails(Config("run: {speed_kmh: 50, acceleration_mps2: -2}\n")),
              AllOf(HasSubstr("stops before"), HasSubstr("x = 80 m")));
  EXPECT_THAT(SimulateFails(Config("run: {time_step_s: 3.0e-4}\n")),
              AllOf(HasSubstr("run.time_step_s"), HasSubstr("whole multiple")));
}

TEST_F(RailvbiCli, SimulateWritesTheContractFilesAndRefusesToOverwrite) {
  const fs::path out = dir_ / "run";
  const std::string args =
      "simulate --config " + Shipped("default.yaml") + " --out " + out.string();
  const Result first = RunRailvbi(args);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  for (const char* name : {"measurements.csv", "truth.csv", "profile_truth.csv", "run.yaml"}) {
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  EXPECT_THAT(ReadFile(out / "measurements.csv"),
              HasSubstr("t_s,x_front_m,v_mps,a_mps2,yc_dd_mps2,theta_dd_radps2,wheel_f_dd_mps2,"
                        "wheel_r_dd_mps2,stroke_f_m,stroke_r_m\n"));
  EXPECT_THAT(ReadFile(out / "truth.csv"), HasSubstr("t_s,x_front_m,R_f_m,R_r_m,yc_m,theta_rad,"));
  EXPECT_THAT(ReadFile(out / "profile_truth.csv"), HasSubstr("x_m,R_m\n"));
  EXPECT_THAT(ReadFile(out / "run.yaml"), HasSubstr("measurement_covariance"));
  const std::string before = ReadFile(out / "measurements.csv");

  const Result again = RunRailvbi(args + " --set measurement.seed=5");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.output, HasSubstr("--force"));
  EXPECT_EQ(ReadFile(out / "measurements.csv"), before) << "overwritten without --force";
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST_F(RailvbiCli, SameSeedGivesIdenticalFilesAndRunYamlReproducesTheRun) {
  const fs::path a = dir_ / "a", b = dir_ / "b", c = dir_ / "c";
  ASSERT_EQ(
      RunRailvbi("simulate --config " + Shipped("default.yaml") + " --out " + a.string()).exit_code,
      0);
  ASSERT_EQ(
      RunRailvbi("simulate --config " + Shipped("default.yaml") + " --out " + b.string()).exit_code,
      0);
  ASSERT_EQ(RunRailvbi("simulate --config " + (a / "run.yaml").string() + " --out " + c.string())
                .exit_code,
            0);
  for (const char* name : {"measurements.csv", "truth.csv", "profile_truth.csv", "run.yaml"}) {
    EXPECT_EQ(ReadFile(a / name), ReadFile(b / name)) << name;
    EXPECT_EQ(ReadFile(a / name), ReadFile(c / name)) << name << " from run.yaml";
  }
}

TEST_F(RailvbiCli, ModesPrintsTheTable3Frequencies) {
  const Result r = RunRailvbi("modes --config " + Shipped("paper/example2.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("5.2570"), HasSubstr("336.45")));
}

TEST_F(RailvbiCli, SimulateFilterCompareChainWritesTheContractFiles) {
  const std::string sim = (dir_ / "sim").string();
  const std::string config = Shipped("paper/example1.yaml");
  ASSERT_EQ(RunRailvbi("simulate --config " + config + " --out " + sim).exit_code, 0);
  const Result filter =
      RunRailvbi("filter --config " + config + " --measurements " + sim + " --out " + sim);
  ASSERT_EQ(filter.exit_code, 0) << filter.output;
  for (const char* method : {"filter", "filter_no_vbi", "inertial", "axlebox"}) {
    for (const char* file : {"estimate.csv", "profile.csv", "run.yaml"}) {
      EXPECT_TRUE(fs::exists(dir_ / "sim" / method / file)) << method << "/" << file;
    }
  }
  EXPECT_THAT(ReadFile(dir_ / "sim" / "filter" / "estimate.csv"),
              HasSubstr("t_s,x_front_m,R_f_m,R_r_m,yc_m,theta_rad,"));
  const Result again =
      RunRailvbi("filter --config " + config + " --measurements " + sim + " --out " + sim);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.output, HasSubstr("--force"));

  const std::string cmp = (dir_ / "cmp").string();
  const Result compare =
      RunRailvbi("compare --truth " + sim + " --estimates " + sim + " --out " + cmp);
  ASSERT_EQ(compare.exit_code, 0) << compare.output;
  const std::string json = ReadFile(dir_ / "cmp" / "metrics.json");
  for (const char* key :
       {"\"evaluated_range_m\": [16, 50]",
        "\"filter\":", "\"filter_no_vbi\":", "\"inertial\":", "\"axlebox\":", "\"peak_error_pct\":",
        "\"max_abs_error_mm\":", "\"rms_error_mm\":", "\"correlation\":", "\"d1_std_mm\":",
        "\"d2_std_mm\":", "\"rms_error_mm_bandlimited\":", "\"peak_error_pct_detrended\":"}) {
    EXPECT_THAT(json, HasSubstr(key));
  }
  for (const char* plot : {"profile", "error", "psd", "measurements"}) {
    EXPECT_THAT(ReadFile(dir_ / "cmp" / "plots" / (std::string(plot) + ".svg")), HasSubstr("<svg"));
  }
}

TEST_F(RailvbiCli, FilterAndCompareBadInputs) {
  const std::string config = Shipped("paper/example1.yaml");
  const Result no_measurements = RunRailvbi("filter --config " + config + " --out x");
  EXPECT_EQ(no_measurements.exit_code, 2);
  EXPECT_THAT(no_measurements.output, HasSubstr("--measurements"));
  const fs::path csv = dir_ / "m.csv";
  std::ofstream(csv) << "t_s,x_front_m,yc_dd_mps2\n0,0,0.1\n0.001,0.1,0.2\n";
  const Result missing_column = RunRailvbi("filter --config " + config + " --measurements " +
                                           csv.string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(missing_column.exit_code, 2);
  EXPECT_THAT(missing_column.output, AllOf(HasSubstr("m.csv"), HasSubstr("theta_dd_radps2")));
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  std::ofstream(csv) << "t_s,x_front_m,yc_dd_mps2,theta_dd_radps2\n0,0,0.1,0\n0.001,0.1,abc,0\n";
  const Result bad_number = RunRailvbi("filter --config " + config + " --measurements " +
                                       csv.string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(bad_number.exit_code, 2);
  EXPECT_THAT(bad_number.output, AllOf(HasSubstr("m.csv:3"), HasSubstr("'abc'")));
  const Result no_estimates = RunRailvbi("compare --truth " + dir_.string() + " --estimates " +
                                         dir_.string() + " --out " + (dir_ / "c").string());
  EXPECT_EQ(no_estimates.exit_code, 2);
}

TEST_F(RailvbiCli, RunPrintsTheTableAndWritesEverything) {
  const fs::path out = dir_ / "run";
  const Result r = RunRailvbi("run --config " + Shipped("paper/example1.yaml") + " --out " +
                              out.string() + " --set 'filter.methods=[vbi, axlebox]'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output,
              AllOf(HasSubstr("| filter |"), HasSubstr("| axlebox |"), HasSubstr("band-limited")));
  for (const char* file : {"measurements.csv", "truth.csv", "metrics.json", "metrics.md",
                           "filter/profile.csv", "axlebox/profile.csv", "smoother/profile.csv",
                           "smoother/solver.json", "plots/profile.svg"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  EXPECT_EQ(RunRailvbi("run --config " + Shipped("paper/example1.yaml") + " --out " + out.string())
                .exit_code,
            2);
  // A forced rerun with fewer methods leaves no stale method folder behind.
  ASSERT_EQ(RunRailvbi("run --config " + Shipped("paper/example1.yaml") + " --out " + out.string() +
                       " --force --set 'filter.methods=[vbi]'")
                .exit_code,
            0);
  EXPECT_TRUE(fs::exists(out / "filter" / "profile.csv"));
  EXPECT_FALSE(fs::exists(out / "axlebox"));
}

// The rows of the parameter table (k, mc, E) in a command's output.
std::string ParameterRows(const std::string& output) {
  std::istringstream lines(output);
  std::string line, rows;
  while (std::getline(lines, line)) {
    for (const char* name : {"k ", "mc ", "E "}) {
      if (line.rfind(name, 0) == 0) rows += line + "\n";
    }
  }
  return rows;
}

// run.speeds_kmh: one crossing per speed, each with its own noise seed, the first where a
// single crossing's files are and the others in crossing-K/, calibrated jointly: the same
// estimates as `calibrate` on the files it wrote.
TEST_F(RailvbiCli, RunWithSeveralSpeedsCalibratesTheCrossingsJointly) {
  const fs::path out = dir_ / "two";
  const std::string settings =
      " --set 'run.speeds_kmh=[200, 250]' --set 'run.stages=[filter, calibrate]'"
      " --set 'filter.methods=[vbi]' --set measurement.seed=7";
  const Result run =
      RunRailvbi("run --config " + Shipped("default.yaml") + " --out " + out.string() + settings);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, AllOf(HasSubstr("simulate the crossing 2 of 2 (250 km/h)"),
                                HasSubstr("2 crossings")));
  for (const char* file :
       {"measurements.csv", "filter/profile.csv", "crossing-2/measurements.csv",
        "crossing-2/run.yaml", "crossing-2/filter/profile.csv", "calibrate/parameters.json"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  EXPECT_FALSE(fs::exists(out / "crossing-1"));
  EXPECT_FALSE(fs::exists(out / "crossing-3"));
  const std::string first = ReadFile(out / "run.yaml");
  const std::string second = ReadFile(out / "crossing-2" / "run.yaml");
  EXPECT_THAT(first, AllOf(HasSubstr("speed_kmh: 200"), HasSubstr("seed: 7")));
  EXPECT_THAT(second, AllOf(HasSubstr("speed_kmh: 250"), HasSubstr("seed: 8")));
  EXPECT_THAT(second, HasSubstr("speeds_kmh: []"));  // a crossing of its own

  const Result calibrate = RunRailvbi(
      "calibrate --config " + Shipped("default.yaml") + " --measurements " + out.string() +
      " --measurements " + (out / "crossing-2").string() + " --out " + (dir_ / "again").string());
  ASSERT_EQ(calibrate.exit_code, 0) << calibrate.output;
  EXPECT_FALSE(ParameterRows(run.output).empty()) << run.output;
  EXPECT_EQ(ParameterRows(calibrate.output), ParameterRows(run.output));

  const Result bad = RunRailvbi("run --config " + Shipped("default.yaml") + " --out " +
                                (dir_ / "bad").string() + " --set 'run.speeds_kmh=[200, -1]'");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, AllOf(HasSubstr("run.speeds_kmh"), HasSubstr("found -1")));
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(RailvbiCli, SmoothRunsFromAFilterAndSaysWhenItDidNotConverge) {
  const std::string dir = (dir_ / "s").string();
  const std::string config = Shipped("paper/example1.yaml") + " --set run.speed_kmh=250";
  ASSERT_EQ(RunRailvbi("simulate --config " + config + " --out " + dir).exit_code, 0);
  ASSERT_EQ(RunRailvbi("filter --config " + config + " --measurements " + dir + " --out " + dir +
                       " --set 'filter.methods=[vbi]'")
                .exit_code,
            0);
  // One --init per --measurements (or none: the filter then runs in smooth itself).
  const Result two_inits = RunRailvbi("smooth --config " + config + " --measurements " + dir +
                                      " --init " + dir + " --init " + dir + " --out " + dir);
  EXPECT_EQ(two_inits.exit_code, 2);
  EXPECT_THAT(two_inits.output, HasSubstr("flag --init: expected none"));

  const Result smooth = RunRailvbi("smooth --config " + config + " --measurements " + dir +
                                   " --init " + dir + " --out " + dir);
  ASSERT_EQ(smooth.exit_code, 0) << smooth.output;
  EXPECT_THAT(ReadFile(dir_ / "s" / "smoother" / "profile.csv"), HasSubstr("x_m,R_m,R_std_m\n"));
  const std::string solver = ReadFile(dir_ / "s" / "smoother" / "solver.json");
  // The calibrator with every parameter held: Ceres takes no step, one linear solve.
  EXPECT_THAT(solver, AllOf(HasSubstr("\"termination\": \"CONVERGENCE\""),
                            HasSubstr("\"parameters_held\": true"),
                            HasSubstr("No non-constant parameter blocks found"),
                            HasSubstr("\"linear_solver\": \"output error: Householder QR")));
  EXPECT_THAT(smooth.output, HasSubstr("one linear least-squares solve, the parameters held"));

  // Two crossings at their own speeds in one problem, the filter run inside smooth.
  const std::string dir2 = (dir_ / "s2").string();
  ASSERT_EQ(RunRailvbi("simulate --config " + Shipped("paper/example1.yaml") +
                       " --set run.speed_kmh=200 --set measurement.seed=2 --out " + dir2)
                .exit_code,
            0);
  const Result both = RunRailvbi("smooth --config " + config + " --measurements " + dir +
                                 " --measurements " + dir2 + " --out " + dir2);
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_THAT(both.output, HasSubstr("2 crossings"));
  EXPECT_THAT(ReadFile(dir_ / "s2" / "smoother" / "solver.json"), HasSubstr("\"converged\": true"));

  // Without a robust loss the smoother is one linear solve; under one it is solved again after
  // each reweighting, and one reweighting leaves the Huber weights unsettled.
  const Result stopped =
      RunRailvbi("smooth --config " + config + " --measurements " + dir + " --init " + dir +
                 " --out " + dir +
                 " --force --set calibration.max_reweightings=1 --set calibration.huber_scale=1");
  EXPECT_EQ(stopped.exit_code, 1) << stopped.output;
  EXPECT_THAT(stopped.output, HasSubstr("did not converge"));
  EXPECT_THAT(ReadFile(dir_ / "s" / "smoother" / "solver.json"), HasSubstr("\"converged\": false"));
}

TEST_F(RailvbiCli, CalibrateWritesParametersWithTheirStandardDeviations) {
  const std::string dir = (dir_ / "k").string();
  const std::string config =
      Shipped("paper/example2.yaml") + " --set estimator.parameter_factors.k=0.75";
  ASSERT_EQ(RunRailvbi("simulate --config " + config + " --out " + dir).exit_code, 0);
  ASSERT_EQ(RunRailvbi("filter --config " + config + " --measurements " + dir + " --out " + dir +
                       " --set 'filter.methods=[vbi]'")
                .exit_code,
            0);
  const Result r = RunRailvbi("calibrate --config " + config + " --measurements " + dir +
                              " --init " + dir + " --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string json = ReadFile(dir_ / "k" / "calibrate" / "parameters.json");
  for (const char* key : {"\"name\": \"k\"", "\"name\": \"mc\"", "\"name\": \"E\"", "\"nominal\"",
                          "\"initial\"", "\"estimate\"", "\"std\"", "\"true\"", "\"correlation\"",
                          "\"identifiability\"", "\"verdict\""}) {
    EXPECT_THAT(json, HasSubstr(key));
  }
  EXPECT_THAT(r.output, HasSubstr("identifiability: all determined"));
  for (const char* file : {"profile.csv", "solver.json", "run.yaml"}) {
    EXPECT_TRUE(fs::exists(dir_ / "k" / "calibrate" / file)) << file;
  }

  // Stopped by the iteration limit (acceptance 10): exit 1, said, and solver.json says so.
  const Result stopped =
      RunRailvbi("calibrate --config " + config + " --measurements " + dir + " --out " + dir +
                 " --force --set calibration.max_iterations=1");
  EXPECT_EQ(stopped.exit_code, 1) << stopped.output;
  EXPECT_THAT(stopped.output, HasSubstr("did not converge"));
  EXPECT_THAT(ReadFile(dir_ / "k" / "calibrate" / "solver.json"),
              HasSubstr("\"converged\": false"));
}

// The contract's six columns of a simulation's measurements.csv (t_s, x_front_m, v_mps, a_mps2
// and the two car-body channels), with every field but t_s of the data rows [lost_begin,
// lost_end) written "nan": a logger's lost records.
// With odometer_step_m > 0: no speed nor acceleration column, and the position counted in steps
// of that length (an odometer's wheel pulses).
void WriteBareCrossing(const fs::path& measurements, const fs::path& bare, int lost_begin = 0,
                       int lost_end = 0, double odometer_step_m = 0.0) {
  std::ifstream in(measurements);
  std::ofstream out(bare);
  std::vector<std::string> keep = {"t_s",    "x_front_m",  "v_mps",
                                   "a_mps2", "yc_dd_mps2", "theta_dd_radps2"};
  if (odometer_step_m > 0.0) keep = {"t_s", "x_front_m", "yc_dd_mps2", "theta_dd_radps2"};
  std::string line;
  std::vector<int> columns;
  for (int row = 0; std::getline(in, line); ++row) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (row == 0) {
      for (const std::string& name : keep)
        columns.push_back(
            static_cast<int>(std::find(cells.begin(), cells.end(), name) - cells.begin()));
    }
    const bool lost = row >= lost_begin && row < lost_end;
    if (row > 0 && odometer_step_m > 0.0) {
      const double x = std::stod(cells.at(columns[1]));
      cells.at(columns[1]) = std::to_string(odometer_step_m * std::floor(x / odometer_step_m));
    }
    for (size_t i = 0; i < columns.size(); ++i)
      out << (i ? "," : "") << (lost && i > 0 ? "nan" : cells.at(columns[i]));
    out << "\n";
  }
}

// k, mc and E of a calibration within 3% of the default job's truth, and no truth claimed.
void ExpectDefaultJobsParametersWithinThreePercent(const fs::path& calibrate_dir) {
  const std::map<std::string, double> truth = {{"k", 1.18e6}, {"mc", 4.18e4}, {"E", 3.45e10}};
  const railvbi::ParameterFields p =
      railvbi::ReadParameterFields((calibrate_dir / "parameters.json").string());
  ASSERT_EQ(p.parameters.size(), 3u);
  for (const auto& [name, fields] : p.parameters) {
    SCOPED_TRACE(name);
    const auto estimate = std::find_if(fields.begin(), fields.end(),
                                       [](const auto& f) { return f.first == "estimate"; });
    ASSERT_NE(estimate, fields.end());
    EXPECT_NEAR(std::stod(estimate->second) / truth.at(name), 1.0, 0.03);
    for (const auto& f : fields) EXPECT_NE(f.first, "true") << "no truth is known";
  }
}

// The nominal model of the bare-file tests: the truth's with k 20% low, mc 15% and E 20% high
// (the default job's start).
const char* const kNominalOff =
    " --set vehicle.spring_front_Npm=9.44e5 --set vehicle.spring_rear_Npm=9.44e5"
    " --set vehicle.body_mass_kg=48070 --set bridge.youngs_modulus_Pa=4.14e10";

// Issue 10's acceptance 4: a bare measured file (t_s, x_front_m, v_mps, a_mps2 and the two
// car-body channels, no run.yaml beside it) with a config that records no noise calibrates,
// the noise estimated from the data, and k, mc, E come back within 3% from 20% off.
TEST_F(RailvbiCli, ABareMeasuredFileCalibratesWithTheNoiseEstimated) {
  const fs::path sim = dir_ / "sim", bare = dir_ / "bare.csv";
  ASSERT_EQ(RunRailvbi("simulate --config " + Shipped("default.yaml") + " --out " + sim.string())
                .exit_code,
            0);
  WriteBareCrossing(sim / "measurements.csv", bare);
  const Result r = RunRailvbi("calibrate --config " + Shipped("measured_example.yaml") +
                              " --measurements " + bare.string() + " --out " +
                              (dir_ / "cal").string() + kNominalOff);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string solver = ReadFile(dir_ / "cal" / "calibrate" / "solver.json");
  EXPECT_THAT(solver, HasSubstr("\"measurement_sigma_source\": \"estimated\""));
  EXPECT_THAT(solver, HasSubstr("\"missing_samples\": 0,"));
  ExpectDefaultJobsParametersWithinThreePercent(dir_ / "cal" / "calibrate");
}

// Gaps (issue 10): 40 records lost as NaN rows are bad input unless measurement.allow_gaps; with
// it they are left out (solver.json counts them) and the calibration is as good.
TEST_F(RailvbiCli, NanRowsAreLeftOutOfTheCalibrationWhenGapsAreAllowed) {
  const fs::path sim = dir_ / "sim", bare = dir_ / "bare.csv";
  ASSERT_EQ(RunRailvbi("simulate --config " + Shipped("default.yaml") + " --out " + sim.string())
                .exit_code,
            0);
  WriteBareCrossing(sim / "measurements.csv", bare, 600, 640);
  const std::string calibrate = "calibrate --config " + Shipped("measured_example.yaml") +
                                " --measurements " + bare.string() + " --out " +
                                (dir_ / "cal").string() + kNominalOff;
  const Result refused = RunRailvbi(calibrate);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.output, HasSubstr("bare.csv:601: column 'x_front_m': expected a finite "
                                        "number, found 'nan'"));
  EXPECT_FALSE(fs::exists(dir_ / "cal"));
  const Result r = RunRailvbi(calibrate + " --set measurement.allow_gaps=true");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string solver = ReadFile(dir_ / "cal" / "calibrate" / "solver.json");
  EXPECT_THAT(solver, HasSubstr("\"missing_samples\": 40,"));
  EXPECT_THAT(solver, HasSubstr("40 samples lost in 1 gap(s), the longest 0.04 s"));
  ExpectDefaultJobsParametersWithinThreePercent(dir_ / "cal" / "calibrate");
}

// A coarse odometer (issue 10): positions counted in 0.1 m steps, no speed column. Central
// differences of the steps give zero speeds between pulses (bad input); the speed from local
// quadratic fits over measurement.speed_window_s calibrates as well as the exact positions.
TEST_F(RailvbiCli, ACoarseOdometerCalibratesWithTheSmoothedSpeed) {
  const fs::path sim = dir_ / "sim", bare = dir_ / "coarse.csv";
  ASSERT_EQ(RunRailvbi("simulate --config " + Shipped("default.yaml") + " --out " + sim.string())
                .exit_code,
            0);
  WriteBareCrossing(sim / "measurements.csv", bare, 0, 0, 0.1);
  const std::string calibrate = "calibrate --config " + Shipped("measured_example.yaml") +
                                " --measurements " + bare.string() + " --out " +
                                (dir_ / "cal").string() + kNominalOff;
  const Result raw = RunRailvbi(calibrate + " --set measurement.speed_window_s=0");
  EXPECT_EQ(raw.exit_code, 2);
  EXPECT_THAT(raw.output, HasSubstr("expected the train moving forwards"));
  const Result r = RunRailvbi(calibrate);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ExpectDefaultJobsParametersWithinThreePercent(dir_ / "cal" / "calibrate");
}

}  // namespace
