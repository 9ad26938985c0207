// Reading sweep files: the grid, the checks made before any case runs, and the round trip.

#include "railvbi/io/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "railvbi/core/input_error.h"

namespace railvbi {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text) {
  try {
    ParseSweep(text, "s.yaml", "/sweeps");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(Sweep, ReadsEverySection) {
  const Sweep s = ParseSweep(
      "base: ../configs/default.yaml\n"
      "methods: [filter, calibrate]\n"
      "repeat: 3\n"
      "seed: 7\n"
      "axes:\n"
      "  run.speed_kmh: [150, 200]\n"
      "  calibration.parameters: [[k, mc], [k, mc, E]]\n"
      "zip:\n"
      "  - {track.wavelength_m: [10, 20], measurement.noise_level: [0.01, 0.05]}\n"
      "set: {estimator.parameter_factors.k: 0.8}\n"
      "uniform: {estimator.parameter_factors.mc: [0.8, 1.2]}\n",
      "s.yaml", "/sweeps");
  EXPECT_EQ(s.base, "/configs/default.yaml");
  EXPECT_THAT(s.methods, ElementsAre("filter", "calibrate"));
  EXPECT_EQ(s.repeat, 3);
  EXPECT_EQ(s.seed, 7u);
  ASSERT_EQ(s.axes.size(), 3u);
  EXPECT_THAT(s.axes[0].keys, ElementsAre("run.speed_kmh"));
  EXPECT_EQ(s.axes[0].values[1][0], "200");
  EXPECT_EQ(s.axes[1].values[1][0], "[k, mc, E]");  // a list value as --set would read it
  EXPECT_THAT(s.axes[2].keys, ElementsAre("track.wavelength_m", "measurement.noise_level"));
  EXPECT_THAT(s.axes[2].values[1], ElementsAre("20", "0.05"));
  ASSERT_EQ(s.set.size(), 1u);
  EXPECT_EQ(s.set[0].second, "0.8");
  ASSERT_EQ(s.uniform.size(), 1u);
  EXPECT_EQ(s.uniform[0].max, 1.2);
  EXPECT_THAT(s.VaryingKeys(),
              ElementsAre("run.speed_kmh", "calibration.parameters", "track.wavelength_m",
                          "measurement.noise_level", "estimator.parameter_factors.mc"));
}

TEST(Sweep, WritesBackToTheSameSweep) {
  const Sweep s = ParseSweep(
      "base: /c.yaml\nmethods: [smoother]\nrepeat: 2\naxes: {run.speed_kmh: [150, 200.5]}\n"
      "zip: [{track.seed: [1, 2], measurement.seed: [3, 4]}]\nset: {calibration.parameters: [k]}\n"
      "uniform: {estimator.parameter_factors.E: [0.9, 1.1]}\n",
      "s.yaml", "");
  const std::string yaml = SweepToYaml(s);
  EXPECT_EQ(SweepToYaml(ParseSweep(yaml, "again.yaml", "")), yaml);
  const Sweep again = ParseSweep(yaml, "again.yaml", "");
  EXPECT_EQ(again.VaryingKeys(), s.VaryingKeys());
  EXPECT_EQ(again.axes[0].values, s.axes[0].values);
  EXPECT_EQ(again.set, s.set);
}

TEST(Sweep, UnknownKeysNameTheNearestValidOne) {
  EXPECT_THAT(ErrorOf("base: c.yaml\nmethods: [filter]\naxis: {run.speed_kmh: [1]}\n"),
              AllOf(HasSubstr("s.yaml:3:1"), HasSubstr("axis"), HasSubstr("'axes'")));
  EXPECT_THAT(
      ErrorOf("base: c.yaml\nmethods: [filter]\naxes:\n  run.sped_kmh: [150]\n"),
      AllOf(HasSubstr("s.yaml:4:3"), HasSubstr("axes.run.sped_kmh"), HasSubstr("'run.speed_kmh'")));
  EXPECT_THAT(ErrorOf("base: c.yaml\nmethods: [filter]\nset: {estimator.parameter_factor.k: 1}\n"),
              HasSubstr("'estimator.parameter_factors.k'"));
  EXPECT_THAT(ErrorOf("base: c.yaml\nmethods: [filter, smoothr]\n"),
              AllOf(HasSubstr("methods"), HasSubstr("'smoothr'"), HasSubstr("'smoother'")));
}

TEST(Sweep, RejectsMalformedGrids) {
  EXPECT_THAT(ErrorOf("methods: [filter]\n"), HasSubstr("base: expected the path of a config"));
  EXPECT_THAT(ErrorOf("base: c.yaml\n"), HasSubstr("methods: expected a list"));
  EXPECT_THAT(ErrorOf("base: c.yaml\nmethods: [filter]\nzip:\n  - {track.seed: [1, 2], "
                      "measurement.seed: [1]}\n"),
              AllOf(HasSubstr("zip"), HasSubstr("same length")));
  EXPECT_THAT(ErrorOf("base: c.yaml\nmethods: [filter]\naxes: {track.seed: [1]}\n"
                      "set: {track.seed: 2}\n"),
              AllOf(HasSubstr("track.seed"), HasSubstr("more than once")));
  EXPECT_THAT(ErrorOf("base: c.yaml\nmethods: [filter]\nset: {run.stages: [filter]}\n"),
              AllOf(HasSubstr("run.stages"), HasSubstr("methods")));
  EXPECT_THAT(ErrorOf("base: c.yaml\nmethods: [filter]\nrepeat: 0\n"),
              AllOf(HasSubstr("repeat"), HasSubstr(">= 1")));
  EXPECT_THAT(ErrorOf("base: c.yaml\nmethods: [filter]\naxes: {run.speed_kmh: []}\n"),
              HasSubstr("one or more values"));
  EXPECT_THAT(ErrorOf("base: c.yaml\nmethods: [filter]\nuniform: {track.seed: [2, 1]}\n"),
              HasSubstr("min <= max"));
  EXPECT_THAT(ErrorOf("base: c.yaml\nmethods: [filter]\naxes: {run.speed_kmh: [1\n"),
              HasSubstr("not valid YAML"));
}

}  // namespace
}  // namespace railvbi
