#include "railvbi/io/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace railvbi {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

// The defaults are a valid config; each validator names its own keys.
TEST(ConfigValidators, DefaultsAreValid) {
  const Config c;
  std::string why;
  EXPECT_TRUE(c.run.IsValid(&why)) << why;
  EXPECT_TRUE(c.measurement.IsValid(&why)) << why;
  EXPECT_TRUE(c.estimator.IsValid(&why)) << why;
  EXPECT_TRUE(c.filter.IsValid(&why)) << why;
  EXPECT_TRUE(c.calibration.IsValid(&why)) << why;
  EXPECT_TRUE(c.evaluate.IsValid(&why)) << why;
  EXPECT_TRUE(c.output.IsValid(&why)) << why;
}

// The numbers' rules are the solvers' own (SmootherOptions::IsValid,
// UnknownInputFilterOptions::IsValid), reached through the config's validators.
TEST(ConfigValidators, TheSolversRulesAreReachedThroughTheConfigs) {
  std::string why;
  CalibrationConfig calibration;
  calibration.roughness_sigma_m = 0.0;
  calibration.prior_sigma["E"] = -1.0;
  calibration.threads = -2;
  EXPECT_FALSE(calibration.IsValid(&why));
  EXPECT_THAT(why, HasSubstr("calibration.threads must be >= 0 (0: the hardware's), found -2\n"));
  EXPECT_THAT(why, HasSubstr("calibration.roughness_sigma_m must be > 0, found 0\n"));
  EXPECT_THAT(why, HasSubstr("calibration.prior_sigma.E must be > 0, found -1\n"));
  FilterConfig filter;
  filter.process_noise = -1.0;
  EXPECT_FALSE(filter.IsValid(&why));
  EXPECT_THAT(why, StartsWith("filter.process_noise must be >= 0, found -1"));
}

// A name that is not a parameter is reported once, as a name, not again by the solver's rules.
TEST(ConfigValidators, ParameterNamesAreCheckedBeforeTheSolversRules) {
  CalibrationConfig calibration;
  calibration.parameters = {"k", "mass", "k"};
  calibration.per_crossing = {"E"};
  std::string why;
  EXPECT_FALSE(calibration.IsValid(&why));
  EXPECT_THAT(why, HasSubstr("calibration.parameters expected names among k, mc, E"));
  EXPECT_THAT(why, HasSubstr("found 'mass'"));
  EXPECT_THAT(why, HasSubstr("calibration.parameters lists 'k' more than once\n"));
  EXPECT_THAT(why, HasSubstr("calibration.per_crossing expected vehicle parameters"));
  EXPECT_THAT(why, Not(HasSubstr("listed twice")));
}

TEST(ConfigValidators, MeasurementGapsAndOdometer) {
  MeasurementOptions m;
  m.max_gap_s = 0.0;
  m.odometer_scale = 3.0;
  std::string why;
  EXPECT_FALSE(m.IsValid(&why));
  EXPECT_THAT(why, HasSubstr("measurement.max_gap_s must be > 0, found 0"));
  EXPECT_THAT(why, HasSubstr("measurement.odometer_scale: expected a ratio"));
}

}  // namespace
}  // namespace railvbi
