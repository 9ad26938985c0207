#ifndef RAILVBI_PIPELINE_SMOOTHER_STAGE_H_
#define RAILVBI_PIPELINE_SMOOTHER_STAGE_H_

#include <Eigen/Core>
#include <vector>

#include "railvbi/calibrate/crossing_input.h"
#include "railvbi/calibrate/smoother_outcome.h"
#include "railvbi/estimate/method_estimate.h"
#include "railvbi/io/config.h"
#include "railvbi/pipeline/smoothing_inputs.h"
#include "railvbi/simulate/crossing.h"

namespace railvbi {

// The crossings' inputs of one problem, each started from its filter estimate (the paper's
// filter on `filters_model`, the estimator's model, or on `config`'s).
std::vector<CrossingInput> CrossingInputs(const VbiModel& filters_model,
                                          const std::vector<SmoothingCrossing>& crossings);
std::vector<CrossingInput> CrossingInputs(const Config& config,
                                          const std::vector<SmoothingCrossing>& crossings);

// The batch smoother with the parameters fixed (MODEL.md 9) over one or several crossings
// sharing one profile: the calibrator (RunCalibration) with every parameter held, one linear
// least-squares solve.
SmootherOutcome RunSmoother(const Config& config, const std::vector<SmoothingCrossing>& crossings);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_SMOOTHER_STAGE_H_
