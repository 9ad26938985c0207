#include "railvbi/pipeline/smoother_stage.h"

#include "railvbi/io/solver_options.h"
#include "railvbi/pipeline/calibrate_stage.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/smoother_start.h"

namespace railvbi {

std::vector<CrossingInput> CrossingInputs(const Config& config,
                                          const std::vector<SmoothingCrossing>& crossings) {
  const int n = MakeEstimatorModel(config, true).num_dofs();
  std::vector<CrossingInput> inputs;
  for (const SmoothingCrossing& c : crossings) {
    inputs.push_back({&c.crossing, c.measurement_covariance,
                      StartFromFilter(c.filter, n, config.vehicle.axle_spacing_m())});
  }
  return inputs;
}

SmootherOutcome RunSmoother(const Config& config, const std::vector<SmoothingCrossing>& crossings) {
  // The calibrator with every parameter held: one linear solve on the same problem.
  Config held = config;
  held.calibration.parameters.clear();
  held.calibration.per_crossing.clear();
  return RunCalibration(held, crossings).smoother;
}

}  // namespace railvbi
