#include "railvbi/io/solver_options.h"

#include <optional>
#include <string>

namespace railvbi {

UnknownInputFilterOptions FilterOptionsOf(const FilterConfig& filter) {
  UnknownInputFilterOptions options;
  options.innovation = filter.innovation;
  options.start = filter.start;
  options.process_noise = filter.process_noise;
  options.initial_covariance = filter.initial_covariance;
  return options;
}

SmootherOptions SmootherOptionsOf(const CalibrationConfig& calibration) {
  SmootherOptions options;
  options.grid_spacing_m = calibration.grid_spacing_m;
  options.dynamics_sigma = calibration.dynamics_sigma;
  options.roughness_sigma_m = calibration.roughness_sigma_m;
  options.initial_bridge_sigma_m = calibration.initial_bridge_sigma_m;
  options.max_iterations = calibration.max_iterations;
  options.huber_scale = calibration.huber_scale;
  options.profile_std = calibration.profile_std;
  options.num_threads = calibration.threads;
  for (const std::string& name : calibration.parameters)
    if (const std::optional<ModelParameter> p = ParameterNamed(name)) options.calibrated.push_back(*p);
  for (const std::string& name : calibration.per_crossing)
    if (const std::optional<ModelParameter> p = ParameterNamed(name))
      options.per_crossing.push_back(*p);
  for (const auto& [name, sigma] : calibration.prior_sigma)
    if (const std::optional<ModelParameter> p = ParameterNamed(name)) options.prior_sigma(*p) = sigma;
  return options;
}

}  // namespace railvbi
