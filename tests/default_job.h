#ifndef RAILVBI_TESTS_DEFAULT_JOB_H_
#define RAILVBI_TESTS_DEFAULT_JOB_H_

// The shipped default job with its estimators on the truth's parameters. configs/default.yaml
// starts them wrong (k, mc, E off, for the calibrator to recover); the tests of the filter,
// the smoother and the discretization with a known model start from this instead.

#include <string>

#include "railvbi/io/config_yaml.h"

namespace railvbi::testing_support {

inline const char* const kTrueParameterFactors = "estimator.parameter_factors={k: 1, mc: 1, E: 1}";

// configs/<name> with the estimators' parameter factors at 1.
inline Config ShippedWithTrueParameters(const std::string& name) {
  return LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/" + name, {kTrueParameterFactors});
}

inline Config DefaultJobWithTrueParameters() { return ShippedWithTrueParameters("default.yaml"); }

}  // namespace railvbi::testing_support

#endif  // RAILVBI_TESTS_DEFAULT_JOB_H_
