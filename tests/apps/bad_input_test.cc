// Bad input never crashes and never loses data (issue 10): every file of tests/data/bad/ is
// handed to the command that reads it; each must exit 2 with a message that names the file,
// where in it (line, data row, column or key) and what was expected and found, and leave no
// output folder behind.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../scratch_dir.h"
#include "run_railvbi.h"

namespace {

namespace fs = std::filesystem;
using railvbi::testing_support::Result;
using railvbi::testing_support::RunRailvbi;
using ::testing::HasSubstr;

// How a bad file is read.
enum class Reader { kMeasurements, kMeasurementsWithGaps, kConfig, kSweep, kProfile };

struct BadFile {
  const char* name;  // under tests/data/bad/
  Reader reader;
  std::vector<const char*> message;  // each a part of the error message
};

std::ostream& operator<<(std::ostream& out, const BadFile& f) { return out << f.name; }

const std::string kSource = RAILVBI_SOURCE_DIR;

std::string Command(const BadFile& f, const std::string& out) {
  const std::string file = kSource + "/tests/data/bad/" + f.name;
  switch (f.reader) {
    case Reader::kMeasurements:
      return "filter --config " + kSource + "/configs/measured_example.yaml --measurements " +
             file + " --out " + out;
    case Reader::kMeasurementsWithGaps:
      return "filter --config " + kSource +
             "/configs/measured_example.yaml --set measurement.allow_gaps=true --measurements " +
             file + " --out " + out;
    case Reader::kConfig:
      return "simulate --config " + file + " --out " + out;
    case Reader::kSweep:
      return "experiment --config " + file + " --out " + out;
    case Reader::kProfile:
      return "simulate --config " + kSource +
             "/configs/default.yaml --set track.profile=file --set track.file=" + file + " --out " +
             out;
  }
  return "";
}

class BadInput : public ::testing::TestWithParam<BadFile> {
 protected:
  void SetUp() override { dir_ = railvbi::testing_support::FreshScratchDir("railvbi_bad_input"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_P(BadInput, ExitsTwoWithALocatedMessageAndWritesNothing) {
  const BadFile& f = GetParam();
  const fs::path out = dir_ / "out";
  const Result r = RunRailvbi(Command(f, out.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(std::string("tests/data/bad/") + f.name));
  for (const char* part : f.message) EXPECT_THAT(r.output, HasSubstr(part));
  EXPECT_FALSE(fs::exists(out)) << "output written on failure";
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadInput,
    ::testing::Values(
        // measurements files
        BadFile{"empty.csv", Reader::kMeasurements, {"empty file, expected a header line"}},
        BadFile{"header_only.csv", Reader::kMeasurements, {"expected at least 2 samples, found 0"}},
        BadFile{"one_sample.csv", Reader::kMeasurements, {"expected at least 2 samples, found 1"}},
        BadFile{"nan_in_channel.csv",
                Reader::kMeasurements,
                {"nan_in_channel.csv:14:", "column 'yc_dd_mps2'", "expected a finite number",
                 "found 'nan'"}},
        BadFile{"inf_time.csv",
                Reader::kMeasurements,
                {"inf_time.csv:7:", "column 't_s'", "found 'inf'"}},
        BadFile{"non_numeric.csv",
                Reader::kMeasurements,
                {"non_numeric.csv:22:", "column 'theta_dd_radps2'", "found '0.0o1'"}},
        BadFile{"empty_field.csv",
                Reader::kMeasurements,
                {"empty_field.csv:9:", "column 'v_mps'", "found ''"}},
        BadFile{"truncated_line.csv",
                Reader::kMeasurements,
                {"truncated_line.csv:31:", "expected 6 fields as in the header, found 2"}},
        BadFile{"extra_field.csv",
                Reader::kMeasurements,
                {"extra_field.csv:11:", "expected 6 fields as in the header, found 7"}},
        BadFile{
            "duplicate_time.csv", Reader::kMeasurements, {"t_s must increase", "(data row 11)"}},
        BadFile{
            "decreasing_time.csv", Reader::kMeasurements, {"t_s must increase", "(data row 2)"}},
        BadFile{"missing_channel.csv",
                Reader::kMeasurements,
                {"expected a column 'theta_dd_radps2' (or theta_dd_ with another unit)",
                 "found only t_s, x_front_m"}},
        BadFile{"no_position_or_speed.csv",
                Reader::kMeasurements,
                {"expected a column x_front_m or v_mps", "found neither"}},
        BadFile{"duplicate_header.csv",
                Reader::kMeasurements,
                {"duplicate_header.csv:1:", "header column 6", "expected a unique name",
                 "again (column 5)", "found 'yc_dd_mps2'"}},
        BadFile{"binary_garbage.csv", Reader::kMeasurements, {"binary_garbage.csv:2:", "expected"}},
        BadFile{"unknown_unit.csv",
                Reader::kMeasurements,
                {"column 'yc_dd_ftps2' (yc_dd_mps2): expected a unit suffix _mps2, _mmps2, _g",
                 "found '_ftps2'"}},
        BadFile{"two_columns_one_channel.csv",
                Reader::kMeasurements,
                {"expected one column for yc_dd_mps2, found 'yc_dd_mps2' and 'yc_dd_g'"}},
        BadFile{"zero_speed.csv",
                Reader::kMeasurements,
                {"data row 1", "expected the train moving forwards", "found 0.000000 m/s"}},
        BadFile{"negative_speed.csv",
                Reader::kMeasurements,
                {"data row 1", "v_mps > 0", "found -40.000000 m/s"}},
        BadFile{"misses_the_bridge.csv",
                Reader::kMeasurements,
                {"expected the crossing to cover the bridge", "found the front axle from -300 m"}},
        BadFile{"starts_on_the_bridge.csv",
                Reader::kMeasurements,
                {"expected the crossing to cover the bridge", "found the front axle from 20 m"}},
        BadFile{"time_jump.csv",
                Reader::kMeasurements,
                {"expected no gaps", "found 1 gap(s), the longest 50 lost samples (0.05 s) from "
                 "t = 0.6 s", "measurement.allow_gaps: true"}},
        BadFile{"gap_too_long.csv",
                Reader::kMeasurementsWithGaps,
                {"expected gaps of at most measurement.max_gap_s = 0.1 s",
                 "found 300 lost samples (0.3 s) from t = 0.6 s"}},
        // configs
        BadFile{"unknown_key.yaml",
                Reader::kConfig,
                {"unknown_key.yaml:3:3:", "bridge.span_lenght_m: unknown key",
                 "did you mean 'span_length_m'?"}},
        BadFile{"wrong_type.yaml",
                Reader::kConfig,
                {"wrong_type.yaml:2:3:", "bridge.spans: expected an integer, found 'two'"}},
        BadFile{"negative_mass.yaml",
                Reader::kConfig,
                {"negative_mass.yaml:2:3:", "vehicle.body_mass_kg: must be > 0, found -41800"}},
        BadFile{"zero_span_length.yaml",
                Reader::kConfig,
                {"bridge.span_length_m: must be > 0, found 0"}},
        BadFile{"zero_stiffness.yaml",
                Reader::kConfig,
                {"vehicle.spring_front_Npm: must be > 0, found 0"}},
        BadFile{"zero_speed.yaml", Reader::kConfig, {"run.speed_kmh: must be > 0, found 0"}},
        BadFile{"weak_formulation.yaml",
                Reader::kConfig,
                {"weak_formulation.yaml:2:3:", "calibration.formulation: expected strong",
                 "the weak formulation was retired", "found 'weak'"}},
        BadFile{"negative_function_tolerance.yaml",
                Reader::kConfig,
                {"negative_function_tolerance.yaml:2:3:", "calibration.function_tolerance: invalid",
                 "function_tolerance = -1", ">= 0"}},
        BadFile{"nan_value.yaml",
                Reader::kConfig,
                {"bridge.youngs_modulus_Pa: expected a finite number, found '.nan'"}},
        BadFile{"malformed.yaml",
                Reader::kConfig,
                {"malformed.yaml:3:", "not valid YAML", "end of sequence flow not found"}},
        BadFile{"deeply_nested.yaml",
                Reader::kConfig,
                {"deeply_nested.yaml:1:", "nested at most 32 deep, found deeper"}},
        BadFile{"not_a_map.yaml",
                Reader::kConfig,
                {"expected a map of sections (vehicle, bridge, ...), found a list"}},
        BadFile{"binary_garbage.yaml", Reader::kConfig, {"binary_garbage.yaml:", "not valid YAML"}},
        // sweep files
        BadFile{"sweep_unknown_key.yaml",
                Reader::kSweep,
                {"sweep_unknown_key.yaml:3:1:", "axis: unknown key", "did you mean 'axes'?"}},
        BadFile{"sweep_empty_axis.yaml",
                Reader::kSweep,
                {"sweep_empty_axis.yaml:4:", "axes.run.speed_kmh: expected a list of one or more"}},
        BadFile{"sweep_unknown_method.yaml",
                Reader::kSweep,
                {"methods: expected one of filter", "found 'kalman'"}},
        BadFile{"sweep_bad_config_key.yaml",
                Reader::kSweep,
                {"axes.run.sped_kmh: not a config key", "did you mean 'run.speed_kmh'?"}},
        // profile files
        BadFile{"profile_decreasing_x.csv",
                Reader::kProfile,
                {"profile_decreasing_x.csv:4:", "x_m must be strictly increasing", "found 0.5"}},
        BadFile{"profile_nan.csv",
                Reader::kProfile,
                {"profile_nan.csv:3:", "column 'R_m'", "found 'nan'"}}));

}  // namespace
