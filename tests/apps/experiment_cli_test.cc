// `railvbi experiment` as a user runs it: small sweeps of short cases, resumed, failing,
// sharded and merged.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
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

// A crossing of a short single span, small models: a fraction of a second per case.
constexpr const char* kFastBase =
    "bridge: {spans: 1, span_length_m: 24.0}\n"
    "run: {speed_kmh: 300, fidelity: full, start_state: rest, time_step_s: 2.0e-4, "
    "modes_per_span: 4}\n"
    "measurement: {rate_hz: 500, noise_level: 0.05}\n"
    "estimator: {modes_per_span: 2, fidelity: full, parameter_factors: {k: 0.9}}\n"
    "track: {profile: spectrum, spectrum: german_low, min_wavelength_m: 2.0, "
    "max_wavelength_m: 50.0}\n"
    "calibration: {coarse_modes_per_span: 0}\n";

class ExperimentCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = railvbi::testing_support::FreshScratchDir("experiment_cli");
    std::ofstream(dir_ / "base.yaml") << kFastBase;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Sweep(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << "base: base.yaml\n" << text;
    return (dir_ / name).string();
  }
  Result Experiment(const std::string& sweep, const fs::path& out, const std::string& more = "") {
    return RunRailvbi("experiment --config " + sweep + " --out " + out.string() + " --jobs 2 " +
                      more);
  }
  // results.csv without its wall_s column (the only one that differs between two runs).
  static railvbi::ResultTable WithoutWall(const fs::path& csv) {
    railvbi::ResultTable t = railvbi::ReadResultTableCsv(csv.string());
    const int wall = t.Column("wall_s");
    t.columns.erase(t.columns.begin() + wall);
    for (auto& row : t.rows) row.erase(row.begin() + wall);
    return t;
  }

  fs::path dir_;
};

TEST_F(ExperimentCli, UnknownKeysAreRejectedBeforeAnyCaseRuns) {
  const fs::path out = dir_ / "out";
  const Result r =
      Experiment(Sweep("s.yaml",
                       "methods: [filter]\naxes:\n  run.speed_kmh: [250]\n  track.wavelenght_m: "
                       "[10]\n"),
                 out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("s.yaml:5:3"), HasSubstr("axes.track.wavelenght_m"),
                              HasSubstr("'track.wavelength_m'")));
  EXPECT_FALSE(fs::exists(out));
  // A value no case can run with is found before any case runs too.
  const Result bad =
      Experiment(Sweep("v.yaml", "methods: [filter]\naxes:\n  run.speed_kmh: [250, fast]\n"), out);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, AllOf(HasSubstr("case-0002"), HasSubstr("run.speed_kmh")));
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ExperimentCli, RunsEveryCaseThenKeepsFinishedOnesAndRerunsAChangedOne) {
  const fs::path out = dir_ / "out";
  const std::string sweep =
      Sweep("s.yaml",
            "methods: [filter, calibrate]\naxes:\n  run.speed_kmh: [250, 300]\n"
            "zip:\n  - {measurement.noise_level: [0.02, 0.05], measurement.seed: [3, "
            "4]}\n");
  const Result first = Experiment(sweep, out);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_THAT(first.output, AllOf(HasSubstr("4/4 done, 0 failed"), HasSubstr("ETA")));
  const railvbi::ResultTable t = railvbi::ReadResultTableCsv((out / "results.csv").string());
  ASSERT_EQ(t.rows.size(), 8u);  // 4 cases x 2 methods
  for (const char* column : {"case", "run.speed_kmh", "measurement.noise_level", "measurement.seed",
                             "repeat", "method", "rms_error_mm_detrended", "k_estimate", "k_std",
                             "k_true", "E_estimate", "error", "wall_s"}) {
    EXPECT_GE(t.Column(column), 0) << column;
  }
  EXPECT_EQ(t.rows[7][t.Column("case")], "case-0004");
  EXPECT_EQ(t.rows[7][t.Column("method")], "calibrate");
  EXPECT_EQ(t.rows[7][t.Column("run.speed_kmh")], "300");
  EXPECT_EQ(t.rows[7][t.Column("measurement.seed")], "4");
  EXPECT_FALSE(t.rows[7][t.Column("k_estimate")].empty());
  EXPECT_TRUE(t.rows[6][t.Column("k_estimate")].empty());  // the filter's row
  EXPECT_TRUE(fs::exists(out / "results.md"));
  EXPECT_TRUE(fs::exists(out / "plots" / "rms_error_mm_detrended.svg"));
  EXPECT_TRUE(fs::exists(out / "plots" / "parameters.svg"));
  EXPECT_TRUE(fs::exists(out / "cases" / "case-0003" / "calibrate" / "parameters.json"));

  const auto stamp = [&out](const char* c) {
    return fs::last_write_time(out / "cases" / c / "metrics.json");
  };
  const auto before1 = stamp("case-0001"), before4 = stamp("case-0004");
  const railvbi::ResultTable before = WithoutWall(out / "results.csv");
  const Result again = Experiment(sweep, out);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("run 0 of 4 cases, 4 kept"));
  EXPECT_EQ(stamp("case-0001"), before1);
  EXPECT_EQ(WithoutWall(out / "results.csv").rows, before.rows);

  // 300 -> 320 km/h changes cases 3 and 4 only.
  const std::string changed =
      Sweep("s.yaml",
            "methods: [filter, calibrate]\naxes:\n  run.speed_kmh: [250, 320]\n"
            "zip:\n  - {measurement.noise_level: [0.02, 0.05], measurement.seed: [3, "
            "4]}\n");
  const Result third = Experiment(changed, out);
  ASSERT_EQ(third.exit_code, 0) << third.output;
  EXPECT_THAT(third.output, HasSubstr("run 2 of 4 cases, 2 kept"));
  EXPECT_EQ(stamp("case-0001"), before1);
  EXPECT_NE(stamp("case-0004"), before4);
  const railvbi::ResultTable t3 = railvbi::ReadResultTableCsv((out / "results.csv").string());
  EXPECT_EQ(t3.rows[7][t3.Column("run.speed_kmh")], "320");
}

TEST_F(ExperimentCli, AFailingCaseIsRecordedAndTheOthersFinish) {
  const fs::path out = dir_ / "out";
  // The profile file is read when the case runs: valid config, failing run.
  const Result r =
      Experiment(Sweep("s.yaml",
                       "methods: [filter]\naxes:\n  track.profile: [spectrum, file, sinusoid]\n"
                       "set: {track.file: " +
                           (dir_ / "missing.csv").string() + "}\n"),
                 out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("case-0002 FAILED"), HasSubstr("3/3 done, 1 failed")));
  const railvbi::ResultTable t = railvbi::ReadResultTableCsv((out / "results.csv").string());
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_THAT(t.rows[1][t.Column("error")], AllOf(HasSubstr("missing.csv"), HasSubstr("exit 2")));
  EXPECT_TRUE(t.rows[0][t.Column("error")].empty());
  EXPECT_FALSE(t.rows[0][t.Column("rms_error_mm")].empty());
  EXPECT_FALSE(t.rows[2][t.Column("rms_error_mm")].empty());
  std::ifstream md(out / "results.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_THAT(text.str(), AllOf(HasSubstr("1 failed"), HasSubstr("- case-0002: exit 2")));
}

TEST_F(ExperimentCli, ShardsCoverEveryCaseOnceAndMergeLikeOneRun) {
  const std::string sweep =
      Sweep("s.yaml",
            "methods: [filter, smoother]\nrepeat: 2\naxes:\n  run.speed_kmh: [250, 280, 300]\n");
  const Result whole = Experiment(sweep, dir_ / "whole");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  std::multiset<std::string> seen;
  std::string merge;
  for (int i = 1; i <= 4; ++i) {
    const fs::path shard = dir_ / ("shard-" + std::to_string(i));
    const Result r = Experiment(sweep, shard, "--shard " + std::to_string(i) + "/4");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const railvbi::ResultTable t = railvbi::ReadResultTableCsv((shard / "results.csv").string());
    for (const auto& row : t.rows) {
      if (row[t.Column("method")] == "filter") seen.insert(row[t.Column("case")]);
    }
    merge += " " + shard.string();
  }
  ASSERT_EQ(seen.size(), 6u);
  for (const std::string& c : seen) EXPECT_EQ(seen.count(c), 1u) << c;
  const Result merged =
      RunRailvbi("experiment --merge" + merge + " --out " + (dir_ / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  const railvbi::ResultTable a = WithoutWall(dir_ / "whole" / "results.csv");
  const railvbi::ResultTable b = WithoutWall(dir_ / "merged" / "results.csv");
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.rows.size(), 12u);
  // The tables of results.md come back from results.csv alone.
  const Result table = RunRailvbi("experiment --table " + (dir_ / "merged").string());
  ASSERT_EQ(table.exit_code, 0) << table.output;
  EXPECT_THAT(table.output, AllOf(HasSubstr("## rms_error_mm_detrended"), HasSubstr("| 280 |")));
  const Result bad = RunRailvbi("experiment --config " + sweep + " --out " + (dir_ / "x").string() +
                                " --shard 5/4");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--shard"));
}

}  // namespace
