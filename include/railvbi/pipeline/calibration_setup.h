#ifndef RAILVBI_PIPELINE_CALIBRATION_SETUP_H_
#define RAILVBI_PIPELINE_CALIBRATION_SETUP_H_

#include <optional>
#include <utility>
#include <vector>

#include "railvbi/calibrate/crossing_input.h"
#include "railvbi/calibrate/model_parameters.h"
#include "railvbi/calibrate/smoother_options.h"
#include "railvbi/io/config.h"
#include "railvbi/model/vbi_model.h"
#include "railvbi/pipeline/smoothing_inputs.h"

namespace railvbi {

// What a calibration (or the smoother: no parameter free) reads of the config and the crossings,
// resolved once by ResolveCalibration and handed down: its models built once, the crossings'
// starts projected onto their bases once.
struct CalibrationSetup {
  explicit CalibrationSetup(VbiModel calibrators_model) : model(std::move(calibrators_model)) {}

  // The calibrator's model (at most calibration.modes_per_span modes per span) and the crossings
  // started from their filters on its basis.
  VbiModel model;
  std::vector<CrossingInput> inputs;
  // The coarse stage's (calibration.coarse_modes_per_span, fewer modes than `model`'s), when
  // parameters are free and it asks for one.
  int coarse_modes_per_span = 0;
  std::optional<VbiModel> coarse_model;
  std::vector<CrossingInput> coarse_inputs;
  SmootherOptions options;  // the Huber scale the crossings' (EffectiveHuberScale)
  ParameterSolverOptions solver;
  int max_reweightings = 10;
  bool profile_std = true, profile_intervals = true;
  ReportedProfilePrior reported_profile_prior = ReportedProfilePrior::kSpectrum;
  std::pair<double, double> evaluated_range{0.0, 0.0};  // the reported profile's line is fitted there
  ParameterVector nominal = ParameterVector::Zero();  // the estimator's values of the parameters
};

// The setup of `config`'s calibration of `crossings` (which must outlive it: the inputs point
// into them).
CalibrationSetup ResolveCalibration(const Config& config,
                                    const std::vector<SmoothingCrossing>& crossings);

// The nominal value of every model parameter in `config`'s estimator model (k: each spring,
// c: each damper, SI units).
ParameterVector EstimatorParameterValues(const Config& config);
// The truth's values (the config's vehicle and bridge, before the estimator's factors).
ParameterVector TrueParameterValues(const Config& config);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_CALIBRATION_SETUP_H_
