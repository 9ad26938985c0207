#ifndef RAILVBI_PIPELINE_RUN_PIPELINE_H_
#define RAILVBI_PIPELINE_RUN_PIPELINE_H_

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "railvbi/calibrate/calibration_outcome.h"
#include "railvbi/calibrate/smoother_outcome.h"
#include "railvbi/estimate/method_estimate.h"
#include "railvbi/io/config.h"
#include "railvbi/pipeline/compare_stage.h"
#include "railvbi/simulate/simulated_crossing.h"

namespace railvbi {

// Everything `run` computes for one config.
struct PipelineResult {
  SimulatedCrossing crossing;
  std::vector<MethodEstimate> estimates;
  std::optional<SmootherOutcome> smoother;        // run.stages' smoother
  std::optional<CalibrationOutcome> calibration;  // run.stages' calibrate
  ComparisonReport report;
  std::vector<std::string> notes;  // methods skipped, and why
};

// Simulates the crossing of `config`, runs the stages of run.stages on it (the filter methods
// with the recorded noise covariance; the batch smoother and the calibrator, both started from
// the paper's filter, on the estimator's model and its parameters), and scores every profile
// against the truth. `stage` (may be empty) is told the name of each stage as it starts, for
// progress lines.
PipelineResult RunPipeline(const Config& config,
                           const std::function<void(const std::string&)>& stage = {});

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_RUN_PIPELINE_H_
