#include "railvbi/io/config_yaml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "railvbi/core/input_error.h"

namespace railvbi {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// The message of the InputError that parsing `text` throws ("" if it does not throw).
std::string ErrorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    ParseConfig(text, "test.yaml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigYaml, EmptyConfigGivesTheDefaults) {
  const Config c = ParseConfig("", "empty.yaml");
  EXPECT_EQ(c.vehicle.body_mass_kg, 4.18e4);
  EXPECT_EQ(c.bridge.span_length_m, 32.0);
  EXPECT_EQ(c.run.fidelity, Fidelity::kFull);
  EXPECT_EQ(c.estimator.fidelity, Fidelity::kPaper);
  EXPECT_EQ(c.run.modes_per_span, 2 * c.estimator.modes_per_span);  // resolved
  EXPECT_GT(c.track.components, 0);                                 // resolved
}

TEST(ConfigYaml, ReadsEveryKindOfValue) {
  const Config c = ParseConfig(R"(
vehicle: {body_mass_kg: 5.0e4}
bridge: {spans: 3, pier_rotational_spring_Nmprad: 6.6e9}
track: {profile: sinusoid, amplitude_mm: 2.5}
run: {fidelity: paper, start_state: rest, speed_table: [[0, 100], [1.5, 120]]}
measurement: {seed: 42}
estimator: {modes_per_span: 3, parameter_factors: {k: 0.75}}
)",
                               "x.yaml");
  EXPECT_EQ(c.vehicle.body_mass_kg, 5.0e4);
  EXPECT_EQ(c.bridge.spans, 3);
  EXPECT_EQ(c.bridge.pier_rotational_spring_Nmprad, 6.6e9);
  EXPECT_EQ(c.track.profile, ProfileKind::kSinusoid);
  EXPECT_EQ(c.track.amplitude_mm, 2.5);
  EXPECT_EQ(c.run.fidelity, Fidelity::kPaper);
  EXPECT_EQ(c.run.start_state, StartState::kRest);
  ASSERT_EQ(c.run.speed_table.size(), 2u);
  EXPECT_EQ(c.run.speed_table[1][0], 1.5);
  EXPECT_EQ(c.run.speed_table[1][1], 120.0);
  EXPECT_EQ(c.measurement.seed, 42u);
  EXPECT_EQ(c.estimator.parameter_factors.k, 0.75);
  EXPECT_EQ(c.estimator.parameter_factors.mc, 1.0);
  EXPECT_EQ(c.run.modes_per_span, 6);
}

TEST(ConfigYaml, WrittenConfigReadsBackToTheSameConfig) {
  const Config c = ParseConfig(
      "run: {speed_table: [[0, 100], [2, 150]], speed_kmh: 123.4}\ntrack: {seed: 9}\n", "x.yaml");
  YAML::Node provenance;
  provenance["command"] = "simulate";
  const std::string text = ConfigToYaml(c, provenance);
  const Config back = ParseConfig(text, "run.yaml");
  EXPECT_EQ(ConfigToYaml(back), ConfigToYaml(c));
  EXPECT_EQ(back.run.speed_kmh, 123.4);
  EXPECT_EQ(back.track.seed, 9u);
  EXPECT_THAT(text, HasSubstr("provenance:"));
}

TEST(ConfigYaml, OverridesAreReadAsYaml) {
  const Config c = ParseConfig("bridge: {spans: 2}\n", "x.yaml",
                               {"bridge.spans=4", "estimator.parameter_factors.E=0.8",
                                "run.fidelity=paper", "track.profile=sinusoid"});
  EXPECT_EQ(c.bridge.spans, 4);
  EXPECT_EQ(c.estimator.parameter_factors.E, 0.8);
  EXPECT_EQ(c.run.fidelity, Fidelity::kPaper);
}

TEST(ConfigYaml, UnknownKeyNamesTheKeyItsLineAndTheNearestValidKey) {
  const std::string error = ErrorOf("vehicle:\n  body_mass_kg: 4.0e4\n  body_mas_kg: 1\n");
  EXPECT_THAT(error, AllOf(HasSubstr("test.yaml:3:"), HasSubstr("vehicle.body_mas_kg"),
                           HasSubstr("unknown key"), HasSubstr("'body_mass_kg'")));
  EXPECT_THAT(ErrorOf("brige: {spans: 2}\n"), AllOf(HasSubstr("brige"), HasSubstr("'bridge'")));
  EXPECT_THAT(ErrorOf("", {"bridge.span_lenght_m=3"}),
              AllOf(HasSubstr("--set bridge.span_lenght_m=3:"), HasSubstr("'span_length_m'")));
}

// The parameter names come from one list (calibrate/model_parameters.h): a name that is none of
// them, and a bridge parameter per crossing, are named with the valid ones.
TEST(ConfigYaml, CalibratedParameterNamesComeFromTheModelsList) {
  EXPECT_THAT(ErrorOf("calibration: {parameters: [k, mk]}\n"),
              HasSubstr("test.yaml:1:15: calibration.parameters: expected names among k, mc, E, "
                        "c, zeta, mb, Jc, found 'mk' (did you mean 'k'?)"));
  EXPECT_THAT(ErrorOf("calibration: {parameters: [k, E], per_crossing: [E]}\n"),
              HasSubstr("calibration.per_crossing: expected vehicle parameters among k, mc, c, Jc "
                        "(the bridge is the same for every crossing), found 'E'"));
}

// A value given by --set is located as the --set it came from (KEY=VALUE), not as a line of
// the config file (or of a run.yaml read back).
TEST(ConfigYaml, SetValuesAreLocatedAsTheirSet) {
  EXPECT_THAT(ErrorOf("bridge:\n  spans: 2\n", {"bridge.spans=two"}),
              AllOf(HasSubstr("--set bridge.spans=two: bridge.spans: expected an integer"),
                    ::testing::Not(HasSubstr("test.yaml"))));
  EXPECT_THAT(ErrorOf("", {"vehicle.body_mass_kg=-5"}),
              HasSubstr("--set vehicle.body_mass_kg=-5: vehicle.body_mass_kg: must be > 0"));
  EXPECT_THAT(ErrorOf("", {"bridge.spans=[2"}),
              HasSubstr("--set bridge.spans=[2: the value is not valid YAML"));
}

TEST(ConfigYaml, WrongTypesNameExpectedAndFound) {
  EXPECT_THAT(ErrorOf("bridge:\n  span_length_m: long\n"),
              AllOf(HasSubstr("test.yaml:2:"), HasSubstr("bridge.span_length_m"),
                    HasSubstr("expected a finite number"), HasSubstr("found 'long'")));
  // NaN passes every range check, so no key takes it (found by the config fuzzer).
  EXPECT_THAT(ErrorOf("measurement: {bridge_start_x_m: .nan}\n"),
              HasSubstr("measurement.bridge_start_x_m: expected a finite number, found '.nan'"));
  EXPECT_THAT(ErrorOf("run: {acceleration_mps2: -.inf}\n"),
              HasSubstr("run.acceleration_mps2: expected a finite number, found '-.inf'"));
  EXPECT_THAT(
      ErrorOf("bridge: {spans: 2.5}\n"),
      AllOf(HasSubstr("bridge.spans"), HasSubstr("expected an integer"), HasSubstr("found '2.5'")));
  EXPECT_THAT(ErrorOf("run: {fidelity: exact}\n"),
              AllOf(HasSubstr("run.fidelity"), HasSubstr("paper | full"), HasSubstr("'exact'")));
  EXPECT_THAT(ErrorOf("vehicle: 3\n"), AllOf(HasSubstr("vehicle"), HasSubstr("expected a map")));
  EXPECT_THAT(ErrorOf("measurement: {seed: -1}\n"), HasSubstr("expected a non-negative integer"));
  EXPECT_THAT(ErrorOf("track: {spectrum: swiss}\n"),
              AllOf(HasSubstr("track.spectrum"), HasSubstr("german_low"), HasSubstr("'swiss'")));
}

TEST(ConfigYaml, NonPositiveMassesLengthsAndStiffnessesAreRejected) {
  EXPECT_THAT(ErrorOf("vehicle:\n  body_mass_kg: 0\n"),
              AllOf(HasSubstr("test.yaml:2:"), HasSubstr("vehicle.body_mass_kg"),
                    HasSubstr("must be > 0"), HasSubstr("found 0")));
  EXPECT_THAT(ErrorOf("bridge: {span_length_m: -32}\n"),
              AllOf(HasSubstr("bridge.span_length_m"), HasSubstr("found -32")));
  EXPECT_THAT(ErrorOf("vehicle: {spring_front_Npm: -1.0}\n"),
              HasSubstr("vehicle.spring_front_Npm: must be > 0"));
  EXPECT_THAT(ErrorOf("bridge: {youngs_modulus_Pa: 0}\n"), HasSubstr("bridge.youngs_modulus_Pa"));
}

TEST(ConfigYaml, CalibrationSettingsAreChecked) {
  EXPECT_THAT(ErrorOf("calibration: {parameters: [k, mc, k]}\n"),
              HasSubstr("calibration.parameters: lists 'k' more than once"));
  EXPECT_THAT(ErrorOf("calibration: {huber_scale: -1}\n"),
              AllOf(HasSubstr("calibration.huber_scale: must be >= 0"), HasSubstr("found -1")));
  EXPECT_THAT(ErrorOf("calibration: {coarse_modes_per_span: -2}\n"),
              HasSubstr("calibration.coarse_modes_per_span: must be >= 0"));
  EXPECT_THAT(ErrorOf("calibration: {per_crossing: [E]}\n"),
              AllOf(HasSubstr("calibration.per_crossing: expected vehicle parameters"),
                    HasSubstr("found 'E'")));
  EXPECT_THAT(ErrorOf("calibration: {parameters: [k, E], per_crossing: [mc]}\n"),
              HasSubstr("calibration.per_crossing: lists 'mc', which calibration.parameters"));
  EXPECT_THAT(ErrorOf("calibration: {per_crossing: [mc, mc]}\n"),
              HasSubstr("calibration.per_crossing: lists 'mc' more than once"));
  EXPECT_EQ(
      ParseConfig("calibration: {per_crossing: [mc, k]}\n", "test.yaml").calibration.per_crossing,
      (std::vector<std::string>{"mc", "k"}));
}

TEST(ConfigYaml, EveryProblemIsReportedAtOnce) {
  const std::string error = ErrorOf("vehicle: {body_mass_kg: x, wheel_mas_front_kg: 1}\n");
  EXPECT_THAT(error, AllOf(HasSubstr("body_mass_kg"), HasSubstr("wheel_mas_front_kg")));
}

TEST(ConfigYaml, MalformedYamlNamesTheLine) {
  EXPECT_THAT(ErrorOf("vehicle:\n  body_mass_kg: [1, 2\n"),
              AllOf(HasSubstr("test.yaml:"), HasSubstr("not valid YAML")));
}

TEST(ConfigYaml, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadConfig("/nonexistent/railvbi.yaml"), InputError);
}

TEST(ConfigYaml, ShippedConfigsAreValid) {
  for (const char* name : {"default.yaml", "paper/example1.yaml", "paper/example2.yaml"}) {
    EXPECT_NO_THROW(LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/" + name)) << name;
  }
}

}  // namespace
}  // namespace railvbi
