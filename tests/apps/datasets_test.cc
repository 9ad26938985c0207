// Issue 10's acceptance 3: each crossing of datasets/ calibrates with k, mc and E within 3% of
// the values that made it and the noise, estimated from the data, within 10% of what was added
// (expected.yaml), despite its imperfections (datasets/README.md).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "../scratch_dir.h"
#include "railvbi/io/experiment_files.h"
#include "run_railvbi.h"

namespace {

namespace fs = std::filesystem;
using railvbi::testing_support::Result;
using railvbi::testing_support::RunRailvbi;

struct Dataset {
  const char* folder;  // under datasets/
  const char* config;  // relative to the source tree
  const char* sets = "";  // more --set flags
  const char* name = "";  // the case's name when a folder is used twice
};

std::ostream& operator<<(std::ostream& out, const Dataset& d) {
  return out << (*d.name ? d.name : d.folder);
}

class Datasets : public ::testing::TestWithParam<Dataset> {
 protected:
  void SetUp() override { dir_ = railvbi::testing_support::FreshScratchDir("railvbi_datasets"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_P(Datasets, CalibratesWithinThreePercentAndEstimatesTheNoiseWithinTenPercent) {
  const std::string source = RAILVBI_SOURCE_DIR;
  const fs::path folder = fs::path(source) / "datasets" / GetParam().folder;
  const Result r = RunRailvbi("calibrate --config " + source + "/" + GetParam().config +
                              " --measurements " + (folder / "crossing.csv").string() + " --out " +
                              dir_.string() + " --set calibration.profile_intervals=false " +
                              GetParam().sets);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const YAML::Node expected = YAML::LoadFile((folder / "expected.yaml").string());
  const railvbi::ParameterFields p =
      railvbi::ReadParameterFields((dir_ / "calibrate" / "parameters.json").string());
  ASSERT_EQ(p.parameters.size(), 3u);
  for (const auto& [name, fields] : p.parameters) {
    const auto estimate = std::find_if(fields.begin(), fields.end(),
                                       [](const auto& f) { return f.first == "estimate"; });
    ASSERT_NE(estimate, fields.end()) << name;
    const double ratio = std::stod(estimate->second) / expected[name].as<double>();
    std::printf("%s: %s estimate / truth %.4f\n", GetParam().folder, name.c_str(), ratio);
    EXPECT_NEAR(ratio, 1.0, 0.03) << name;
  }
  const YAML::Node solver = YAML::LoadFile((dir_ / "calibrate" / "solver.json").string());
  EXPECT_EQ(solver["measurement_sigma_source"].as<std::string>(), "estimated");
  for (const char* channel : {"yc_dd_mps2", "theta_dd_radps2"}) {
    const double ratio = solver["measurement_sigma"][channel].as<double>() /
                         expected[std::string(channel) + "_sigma"].as<double>();
    std::printf("%s: %s noise estimate / truth %.4f\n", GetParam().folder, channel, ratio);
    EXPECT_NEAR(ratio, 1.0, 0.1) << channel;
  }
  if (expected["spiked_samples"]) {
    EXPECT_GE(solver["downweighted_samples"].as<int>(), expected["spiked_samples"].as<int>());
  }
  // The recorder's gap: exactly its lost records are left out of the measurements.
  EXPECT_EQ(solver["missing_samples"].as<int>(),
            expected["lost_samples"] ? expected["lost_samples"].as<int>() : 0);
  EXPECT_THAT(r.output, ::testing::HasSubstr("model fit: consistent"));
  if (solver["odometer_scale"]) {  // within 0.5% of the truth's
    const double scale = solver["odometer_scale"]["estimate"].as<double>();
    std::printf("odometer scale %.5f (truth %g)\n", scale, expected["odometer_scale"].as<double>());
    EXPECT_NEAR(scale / expected["odometer_scale"].as<double>(), 1.0, 0.005);
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, Datasets,
                         ::testing::Values(Dataset{"bare_250kmh", "configs/measured_example.yaml"},
                                           Dataset{"recorder_200kmh",
                                                   "datasets/recorder_200kmh/config.yaml"},
                                           // The odometer's scale not given but estimated.
                                           Dataset{"recorder_200kmh",
                                                   "datasets/recorder_200kmh/config.yaml",
                                                   "--set measurement.odometer_scale=1 --set "
                                                   "measurement.odometer_scale_range=[0.97,1.03]",
                                                   "recorder_200kmh_scale_estimated"}),
                         [](const ::testing::TestParamInfo<Dataset>& param_info) {
                           return std::string(*param_info.param.name ? param_info.param.name
                                                                : param_info.param.folder);
                         });

}  // namespace
