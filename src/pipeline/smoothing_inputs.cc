#include "railvbi/pipeline/smoothing_inputs.h"

#include <cmath>
#include <filesystem>

#include "railvbi/core/input_error.h"
#include "railvbi/io/estimate_files.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/filter_stage.h"
#include "railvbi/pipeline/measured_crossing.h"

namespace railvbi {
namespace {

MethodEstimate ReadFilterStart(const Config& config, const std::string& init_dir,
                               const SmoothingCrossing& in) {
  namespace fs = std::filesystem;
  const std::string estimate = (fs::path(init_dir) / "filter" / "estimate.csv").string();
  MethodEstimate filter = ReadMethodEstimate(estimate, "filter");
  const int n = MakeEstimatorModel(config, true).num_dofs();
  if (filter.states.cols() != 2 * n || filter.t_s.size() != in.crossing.t_s.size()) {
    throw InputError(estimate + ": expected the filter's states of this config's estimator (" +
                     std::to_string(2 * n) + " state columns) at the " +
                     std::to_string(in.crossing.num_samples()) + " samples of " +
                     in.measurements_csv + ", found " + std::to_string(filter.states.cols()) +
                     " columns and " + std::to_string(filter.t_s.size()) + " rows");
  }
  for (Eigen::Index k = 0; k < filter.t_s.size(); ++k) {
    if (std::abs(filter.t_s(k) - in.crossing.t_s(k)) >
        1e-9 * (1.0 + std::abs(in.crossing.t_s(k)))) {
      throw InputError(estimate + ": expected the samples of " + in.measurements_csv + "; row " +
                       std::to_string(k + 1) + " has t_s " + std::to_string(filter.t_s(k)) +
                       ", the measurements " + std::to_string(in.crossing.t_s(k)));
    }
  }
  return filter;
}

}  // namespace

std::vector<SolverReport::MeasurementSigma> MeasurementSigmas(
    const std::vector<SmoothingCrossing>& crossings) {
  std::vector<SolverReport::MeasurementSigma> out;
  for (const SmoothingCrossing& c : crossings)
    out.push_back({c.measurement_covariance.diagonal().cwiseSqrt(), c.measurement_sigma_source});
  return out;
}

std::string CrossingNotes(const std::vector<SmoothingCrossing>& crossings) {
  std::string out;
  for (const SmoothingCrossing& c : crossings)
    if (!c.note.empty()) out += "; " + c.measurements_csv + ": " + c.note;
  return out;
}

int MissingSamples(const std::vector<SmoothingCrossing>& crossings) {
  int n = 0;
  for (const SmoothingCrossing& c : crossings) n += c.crossing.num_missing();
  return n;
}

double EffectiveHuberScale(const Config& config, const std::vector<SmoothingCrossing>& crossings) {
  if (config.calibration.huber_scale > 0.0) return config.calibration.huber_scale;
  for (const SmoothingCrossing& c : crossings)
    if (!c.simulated) return config.calibration.measured_huber_scale;
  return 0.0;
}

std::vector<SmoothingCrossing> LoadSmoothingInputs(const Config& config,
                                                   const std::vector<std::string>& measurements,
                                                   const std::vector<std::string>& init_dirs) {
  namespace fs = std::filesystem;
  if (measurements.empty()) {
    throw InputError("flag --measurements: expected at least one, found none");
  }
  if (!init_dirs.empty() && init_dirs.size() != measurements.size()) {
    throw InputError(
        "flag --init: expected none (the filter runs here) or one per "
        "--measurements (" +
        std::to_string(measurements.size()) + "), found " + std::to_string(init_dirs.size()));
  }
  Config filter_config = config;
  filter_config.filter.methods = {"vbi"};
  std::vector<SmoothingCrossing> crossings(measurements.size());
  for (size_t i = 0; i < measurements.size(); ++i) {
    SmoothingCrossing& in = crossings[i];
    const fs::path m(measurements[i]);
    in.measurements_csv = fs::is_directory(m) ? (m / "measurements.csv").string() : m.string();
    MeasuredCrossing measured = LoadMeasuredCrossing(config, in.measurements_csv);
    in.crossing = std::move(measured.crossing);
    in.simulated = measured.simulated;
    in.measurement_covariance = measured.noise.covariance;
    in.measurement_sigma_source = measured.noise.source;
    in.note = measured.note;
    if (init_dirs.empty()) {
      std::vector<std::string> notes;
      in.filter =
          RunFilterMethods(filter_config, in.crossing, in.measurement_covariance, &notes).front();
    } else {
      in.filter = ReadFilterStart(config, init_dirs[i], in);
    }
  }
  return crossings;
}

}  // namespace railvbi
