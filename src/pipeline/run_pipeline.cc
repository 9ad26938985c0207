#include "railvbi/pipeline/run_pipeline.h"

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

  tell("filter (" + std::to_string(config.filter.methods.size()) + " methods)");
  const Eigen::Matrix2d recorded =
      Eigen::Vector2d(c.noise[0].sigma * c.noise[0].sigma, c.noise[1].sigma * c.noise[1].sigma)
          .asDiagonal();
  result.estimates = RunFilterMethods(
      config, c.measured, FilterMeasurementCovariance(config, recorded, "the simulated crossing"),
      &result.notes);

  const Eigen::Matrix2d P = FilterMeasurementCovariance(config, recorded, "the simulated crossing");
  for (const MethodEstimate& e : result.estimates) {
    if (e.method != "filter" || !config.calibration.run_smoother) continue;
    tell("smooth (Ceres, parameters fixed)");
    result.smoother = RunSmoother(config, {{"", c.measured, P, e, true}});
  }

  tell("compare with the truth and draw");
  std::vector<NamedProfile> profiles;
  for (const MethodEstimate& e : result.estimates) {
    profiles.push_back({e.method, {e.x_front_m, e.R_f_m}});
  }
  if (result.smoother)
    profiles.push_back({"smoother", {result.smoother->x_m, result.smoother->R_m}});
  result.report = CompareWithTruth(config, {c.profile_x_m, c.profile_R_m}, &c.measured, profiles);
  return result;
}

}  // namespace railvbi
