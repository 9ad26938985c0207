#include "railvbi/pipeline/filter_stage.h"

#include <algorithm>
#include <filesystem>

#include "railvbi/core/input_error.h"
#include "railvbi/estimate/axle_box_integration.h"
#include "railvbi/estimate/inertial_reference.h"
#include "railvbi/estimate/noise_level.h"
#include "railvbi/estimate/unknown_input_filter.h"
#include "railvbi/io/estimate_files.h"
#include "railvbi/io/solver_options.h"
#include "railvbi/pipeline/estimator_model.h"

namespace railvbi {
namespace {

// The folders `filter` writes, by metrics name.
const char* const kMethodFolders[] = {"filter", "filter_no_vbi", "inertial", "axlebox"};

std::vector<std::string> StateNames(const VbiModel& model) {
  std::vector<std::string> names = {"yc_m", "theta_rad"};
  for (int i = 1; i <= model.num_modes(); ++i) names.push_back("qb" + std::to_string(i));
  names.insert(names.end(), {"yc_d_mps", "theta_d_radps"});
  for (int i = 1; i <= model.num_modes(); ++i) names.push_back("qb" + std::to_string(i) + "_d");
  return names;
}

MethodEstimate RunFilter(const std::string& method, const VbiModel& model, const Crossing& c,
                         const UnknownInputFilterOptions& options) {
  const FilterEstimate e = RunUnknownInputFilter(model, c, options);
  return {method, c.t_s, c.x_front_m, e.R_f_m, e.R_r_m, e.x, StateNames(model)};
}

}  // namespace

MeasurementNoise ResolveMeasurementNoise(const Config& config,
                                         const std::optional<Eigen::Matrix2d>& recorded,
                                         const Crossing& crossing, const std::string& source) {
  const auto& sigma = config.filter.measurement_sigma;
  if (sigma[0] > 0.0 && sigma[1] > 0.0) {
    return {Eigen::Vector2d(sigma[0] * sigma[0], sigma[1] * sigma[1]).asDiagonal(), "config"};
  }
  if (recorded && config.filter.measurement_sigma_source == MeasurementSigmaSource::kAuto) {
    Eigen::Matrix2d P = *recorded;
    P(0, 0) = std::max(P(0, 0), 1e-12);
    P(1, 1) = std::max(P(1, 1), 1e-12);
    return {P, "recorded"};
  }
  const Eigen::Vector2d estimated = CarBodyNoiseSigma(crossing);
  const char* channels[2] = {"yc_dd_mps2", "theta_dd_radps2"};
  for (int i = 0; i < 2; ++i) {
    if (!(estimated(i) > 0.0)) {
      throw InputError(source + ": cannot estimate the noise of " + channels[i] +
                       " from its samples (expected at least 23 finite samples that are not "
                       "all on one polynomial, found " +
                       std::to_string(crossing.num_samples()) +
                       " samples); give filter.measurement_sigma");
    }
  }
  return {estimated.cwiseAbs2().asDiagonal(), "estimated"};
}

std::vector<MethodEstimate> RunFilterMethods(const Config& config, const Crossing& crossing,
                                             const Eigen::Matrix2d& measurement_covariance,
                                             std::vector<std::string>* notes) {
  UnknownInputFilterOptions options = FilterOptionsOf(config.filter);
  options.measurement_covariance = measurement_covariance;

  std::vector<MethodEstimate> out;
  for (const std::string& method : config.filter.methods) {
    if (method == "vbi") {
      out.push_back(RunFilter("filter", MakeEstimatorModel(config, true), crossing, options));
    } else if (method == "no_vbi") {
      out.push_back(
          RunFilter("filter_no_vbi", MakeEstimatorModel(config, false), crossing, options));
    } else if (!crossing.has_wheel_channels()) {
      notes->push_back(method + ": skipped, the measurements have no axle-box and stroke channels");
    } else {
      BaselineOptions baseline;
      baseline.highpass_wavelength_m = config.filter.baseline_highpass_wavelength_m;
      const VehicleParams vehicle = EstimatorVehicle(config);
      const bool inertial = method == "inertial";
      const BaselineEstimate e = inertial ? InertialReference(crossing, vehicle, baseline)
                                          : AxleBoxIntegration(crossing, vehicle, baseline);
      out.push_back({inertial ? "inertial" : "axlebox",
                     crossing.t_s,
                     crossing.x_front_m,
                     e.R_f_m,
                     e.R_r_m,
                     Eigen::MatrixXd(),
                     {}});
    }
  }
  return out;
}

std::vector<std::unique_ptr<OutputFolder>> MakeFilterOutputFolders(const std::string& out_dir,
                                                                   bool force) {
  std::vector<std::unique_ptr<OutputFolder>> folders;
  for (const char* name : kMethodFolders) {
    folders.push_back(std::make_unique<OutputFolder>(
        (std::filesystem::path(out_dir) / name).string(), EstimateFileNames(), force));
  }
  return folders;
}

void WriteFilterOutputs(const std::vector<MethodEstimate>& estimates, const std::string& run_yaml,
                        const std::vector<std::unique_ptr<OutputFolder>>& folders) {
  for (const MethodEstimate& e : estimates) {
    for (size_t i = 0; i < std::size(kMethodFolders); ++i) {
      if (e.method == kMethodFolders[i]) WriteMethodEstimate(e, run_yaml, folders[i].get());
    }
  }
}

}  // namespace railvbi
