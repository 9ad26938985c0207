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

// One crossing that `run` simulated, and the filter methods' estimates on it.
struct CrossingRun {
  Config config;  // this crossing's (CrossingConfigs)
  SimulatedCrossing simulated;
  std::vector<MethodEstimate> estimates;
};

// Everything `run` computes for one config.
struct PipelineResult {
  std::vector<CrossingRun> crossings;             // one per run.speeds_kmh, or one
  std::optional<SmootherOutcome> smoother;        // run.stages' smoother, over every crossing
  std::optional<CalibrationOutcome> calibration;  // run.stages' calibrate, over every crossing
  // The first crossing's filter methods and the joint smoother and calibrator (one profile)
  // against the truth.
  ComparisonReport report;
  std::vector<std::string> notes;  // methods skipped, and why
};

// Simulates the crossings of `config` (CrossingConfigs), runs the stages of run.stages (the
// filter methods on each crossing with its recorded noise covariance; the batch smoother and
// the calibrator, started from the paper's filter on each, jointly over every crossing, on the
// estimator's model and its parameters), and scores every profile against the truth. `stage`
// (may be empty) is told the name of each stage as it starts, for progress lines.
PipelineResult RunPipeline(const Config& config,
                           const std::function<void(const std::string&)>& stage = {});

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_RUN_PIPELINE_H_
