#ifndef RAILVBI_PIPELINE_SMOOTHING_INPUTS_H_
#define RAILVBI_PIPELINE_SMOOTHING_INPUTS_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "railvbi/calibrate/smoother_outcome.h"
#include "railvbi/estimate/method_estimate.h"
#include "railvbi/io/config.h"
#include "railvbi/simulate/crossing.h"

namespace railvbi {

// One crossing that `smooth` and `calibrate` read: the measurements, their noise covariance,
// the filter's estimate that starts the solve, and whether the crossing was simulated (then
// the config's vehicle and bridge are the truth).
struct SmoothingCrossing {
  std::string measurements_csv;
  Crossing crossing;
  Eigen::Matrix2d measurement_covariance;
  MethodEstimate filter;
  bool simulated = false;
  std::string measurement_sigma_source = "recorded";  // MeasurementNoise::source
  std::string note = "";  // what reading did to the measurements (MeasuredCrossing::note)
};

// The crossings' notes, "; "-joined with their files named, for a solver report's message.
std::string CrossingNotes(const std::vector<SmoothingCrossing>& crossings);

// Each crossing's noise stds and their source, as solver.json reports them.
std::vector<SolverReport::MeasurementSigma> MeasurementSigmas(
    const std::vector<SmoothingCrossing>& crossings);

// The samples lost in the crossings' gaps (Crossing::missing), all crossings together.
int MissingSamples(const std::vector<SmoothingCrossing>& crossings);

// The Huber scale the smoother and the calibrator use on these crossings:
// calibration.huber_scale when > 0, else calibration.measured_huber_scale when any crossing is
// measured (no covariance recorded beside it), else 0 (plain least squares).
double EffectiveHuberScale(const Config& config, const std::vector<SmoothingCrossing>& crossings);

// `measurements`: one or more measurements.csv files or folders holding one, each crossing
// with its own speed profile. `init_dirs`: none (the paper's filter then runs here on every
// crossing) or one --out of a filter run per measurement, in the same order. Throws
// InputError naming the file when anything is missing or inconsistent (the filter's states
// must be this config's estimator's, at the same samples).
std::vector<SmoothingCrossing> LoadSmoothingInputs(const Config& config,
                                                   const std::vector<std::string>& measurements,
                                                   const std::vector<std::string>& init_dirs);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_SMOOTHING_INPUTS_H_
