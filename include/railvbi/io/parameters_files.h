#ifndef RAILVBI_IO_PARAMETERS_FILES_H_
#define RAILVBI_IO_PARAMETERS_FILES_H_

#include <optional>
#include <string>
#include <vector>

#include "railvbi/calibrate/calibration_outcome.h"

namespace railvbi {

// The files of the calibrator's folder (calibrate/).
std::vector<std::string> CalibrationFileNames();

// parameters.json (CONTRACT.md): for each calibrated parameter name, nominal, initial,
// estimate, std (and true when `truth` is given), then correlation and identifiability
// (eigen-directions, warnings, verdict).
std::string ParametersJson(const CalibrationOutcome& outcome,
                           const std::optional<ParameterVector>& truth);

// The calibrated parameters as a table a person reads, one row each: where the calibration
// started (the estimator's value), the estimate, its std and, when `truth` is given, the truth,
// the error in percent and in stds; then the warnings, the identifiability verdict, a roughness
// prior that binds (SolverReport::roughness_warning) and the model fit. Empty when the
// covariance could not be computed.
std::string ParameterTable(const CalibrationOutcome& outcome,
                           const std::optional<ParameterVector>& truth);

}  // namespace railvbi

#endif  // RAILVBI_IO_PARAMETERS_FILES_H_
