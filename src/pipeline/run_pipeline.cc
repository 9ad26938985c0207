#include "railvbi/pipeline/run_pipeline.h"

#include "railvbi/pipeline/calibrate_stage.h"
#include "railvbi/pipeline/filter_stage.h"
#include "railvbi/pipeline/simulation.h"
#include "railvbi/pipeline/smoother_stage.h"

namespace railvbi {

PipelineResult RunPipeline(const Config& config,
                           const std::function<void(const std::string&)>& stage) {
  const auto tell = [&stage](const std::string& what) {
    if (stage) stage(what);
  };
  PipelineResult result;
  tell("simulate the crossing");
  result.crossing = SimulateFromConfig(config);
  const SimulatedCrossing& c = result.crossing;

  if (config.run.HasStage("filter")) {
    tell("filter (" + std::to_string(config.filter.methods.size()) + " methods)");
    const Eigen::Matrix2d recorded =
        Eigen::Vector2d(c.noise[0].sigma * c.noise[0].sigma, c.noise[1].sigma * c.noise[1].sigma)
            .asDiagonal();
    const Eigen::Matrix2d P =
        FilterMeasurementCovariance(config, recorded, "the simulated crossing");
    result.estimates = RunFilterMethods(config, c.measured, P, &result.notes);
    for (const MethodEstimate& e : result.estimates) {
      if (e.method != "filter" || !config.calibration.run_smoother) continue;
      const std::vector<SmoothingCrossing> crossings = {{"", c.measured, P, e, true}};
      if (config.run.HasStage("smoother")) {
        tell("smooth (Ceres, parameters fixed)");
        result.smoother = RunSmoother(config, crossings);
      }
      if (config.run.HasStage("calibrate")) {
        tell("calibrate (" + std::to_string(config.calibration.parameters.size()) +
             " parameters free)");
        result.calibration = RunCalibration(config, crossings);
      }
    }
  }

  tell("compare with the truth and draw");
  std::vector<NamedProfile> profiles;
  for (const MethodEstimate& e : result.estimates) {
    profiles.push_back({e.method, {e.x_front_m, e.R_f_m}});
  }
  if (result.smoother) {
    profiles.push_back(
        {"smoother", {result.smoother->x_m, result.smoother->R_m, result.smoother->R_std_m}});
  }
  if (result.calibration) {
    const SmootherOutcome& c = result.calibration->smoother;
    profiles.push_back({"calibrate", {c.x_m, c.R_m, c.R_std_m}});
  }
  result.report = CompareWithTruth(config, {c.profile_x_m, c.profile_R_m}, &c.measured, profiles);
  return result;
}

}  // namespace railvbi
