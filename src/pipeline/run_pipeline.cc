#include "railvbi/pipeline/run_pipeline.h"

#include <sstream>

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
  const std::vector<Config> configs = CrossingConfigs(config);
  std::vector<SmoothingCrossing> joint;  // what the smoother and the calibrator solve
  for (size_t i = 0; i < configs.size(); ++i) {
    std::ostringstream which;  // names the crossing when there are several
    if (configs.size() > 1)
      which << " " << i + 1 << " of " << configs.size() << " (" << configs[i].run.speed_kmh
            << " km/h)";
    tell("simulate the crossing" + which.str());
    CrossingRun run{configs[i], SimulateFromConfig(configs[i]), {}};
    const SimulatedCrossing& c = run.simulated;
    if (config.run.HasStage("filter")) {
      tell("filter" + which.str() + " (" + std::to_string(config.filter.methods.size()) +
           " methods)");
      const Eigen::Matrix2d recorded =
          Eigen::Vector2d(c.noise[0].sigma * c.noise[0].sigma, c.noise[1].sigma * c.noise[1].sigma)
              .asDiagonal();
      const MeasurementNoise noise =
          ResolveMeasurementNoise(config, recorded, c.measured, "the simulated crossing");
      std::vector<std::string> notes;  // the same for every crossing: the first one's kept
      run.estimates = RunFilterMethods(configs[i], c.measured, noise.covariance, &notes);
      if (i == 0) result.notes = notes;
      for (const MethodEstimate& e : run.estimates) {
        if (e.method == "filter")
          joint.push_back({"", c.measured, noise.covariance, e, true, noise.source});
      }
    }
    result.crossings.push_back(std::move(run));
  }
  if (!joint.empty() && config.calibration.run_smoother) {
    const std::string over =
        joint.size() == 1 ? "" : ", " + std::to_string(joint.size()) + " crossings";
    if (config.run.HasStage("smoother")) {
      tell("smooth (parameters fixed" + over + ")");
      result.smoother = RunSmoother(config, joint);
    }
    if (config.run.HasStage("calibrate")) {
      tell("calibrate (" + std::to_string(config.calibration.parameters.size()) +
           " parameters free" + over + ")");
      result.calibration = RunCalibration(config, joint);
    }
  }

  tell("compare with the truth and draw");
  const SimulatedCrossing& c = result.crossings.front().simulated;
  std::vector<NamedProfile> profiles;
  for (const MethodEstimate& e : result.crossings.front().estimates) {
    profiles.push_back({e.method, {e.x_front_m, e.R_f_m}});
  }
  if (result.smoother) {
    profiles.push_back(
        {"smoother", {result.smoother->x_m, result.smoother->R_m, result.smoother->R_std_m}});
  }
  if (result.calibration) {
    const SmootherOutcome& calibrated = result.calibration->smoother;
    profiles.push_back({"calibrate", {calibrated.x_m, calibrated.R_m, calibrated.R_std_m}});
  }
  result.report = CompareWithTruth(config, {c.profile_x_m, c.profile_R_m}, &c.measured, profiles);
  return result;
}

}  // namespace railvbi
