#ifndef RAILVBI_IO_SOLVER_OPTIONS_H_
#define RAILVBI_IO_SOLVER_OPTIONS_H_

#include <string>

#include "railvbi/calibrate/smoother_options.h"
#include "railvbi/estimate/unknown_input_filter.h"
#include "railvbi/io/config.h"

namespace railvbi {

// The filter's options from filter.* (the measurement covariance left at I: the pipeline sets
// it per crossing, ResolveMeasurementNoise).
UnknownInputFilterOptions FilterOptionsOf(const FilterConfig& filter);

// The smoother's and the calibrator's options from calibration.*: the numbers, the calibrated
// and per-crossing parameters (names that are not parameters are left out: CalibrationConfig::
// IsValid reports them) and their priors. huber_scale is calibration.huber_scale; the pipeline
// raises it for measured crossings (EffectiveHuberScale).
SmootherOptions SmootherOptionsOf(const CalibrationConfig& calibration);

// The calibration.* key that ParameterSolverOptions::IsValid's message `why` is about (Ceres
// names its own options: max_num_iterations is calibration.max_iterations).
std::string ParameterSolverKey(const std::string& why);

}  // namespace railvbi

#endif  // RAILVBI_IO_SOLVER_OPTIONS_H_
