#include "railvbi/io/solver_options.h"

#include <optional>
#include <string>
#include <utility>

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
  options.roughness_sigma_m = calibration.roughness_sigma_m;
  options.initial_bridge_sigma_m = calibration.initial_bridge_sigma_m;
  options.huber_scale = calibration.huber_scale;
  options.substeps = calibration.substeps;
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

std::string ParameterSolverKey(const std::string& why) {
  for (const auto& [ceres_name, key] :
       {std::pair{"max_num_iterations", "max_iterations"},
        std::pair{"function_tolerance", "function_tolerance"},
        std::pair{"gradient_tolerance", "gradient_tolerance"},
        std::pair{"parameter_tolerance", "parameter_tolerance"},
        std::pair{"std_tolerance", "std_tolerance"}}) {
    if (why.find(ceres_name) != std::string::npos) return std::string("calibration.") + key;
  }
  return "calibration";
}

}  // namespace railvbi
