#include "railvbi/pipeline/smoother_stage.h"

#include "railvbi/io/solver_options.h"
#include "railvbi/pipeline/calibrate_stage.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/smoother_start.h"

namespace railvbi {

std::vector<CrossingInput> CrossingInputs(const VbiModel& filters_model,
                                          const std::vector<SmoothingCrossing>& crossings) {
  std::vector<CrossingInput> inputs;
  for (const SmoothingCrossing& c : crossings) {
    inputs.push_back({&c.crossing, c.measurement_covariance,
                      StartFromFilter(c.filter, filters_model.num_dofs(),
                                      filters_model.vehicle().axle_spacing_m())});
  }
  return inputs;
}

std::vector<CrossingInput> CrossingInputs(const Config& config,
                                          const std::vector<SmoothingCrossing>& crossings) {
  return CrossingInputs(MakeEstimatorModel(config, true), crossings);
}

SmootherOutcome RunSmoother(const Config& config, const std::vector<SmoothingCrossing>& crossings) {
  // The calibrator with every parameter held: one linear solve on the same problem.
  Config held = config;
  held.calibration.parameters.clear();
  held.calibration.per_crossing.clear();
  return RunCalibration(held, crossings).smoother;
}

}  // namespace railvbi
