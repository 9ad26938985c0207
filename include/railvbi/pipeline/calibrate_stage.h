#ifndef RAILVBI_PIPELINE_CALIBRATE_STAGE_H_
#define RAILVBI_PIPELINE_CALIBRATE_STAGE_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "railvbi/calibrate/calibration_outcome.h"
#include "railvbi/calibrate/crossing_input.h"
#include "railvbi/estimate/method_estimate.h"
#include "railvbi/io/config.h"
#include "railvbi/io/output_folder.h"
#include "railvbi/pipeline/calibration_setup.h"
#include "railvbi/pipeline/smoothing_inputs.h"
#include "railvbi/simulate/crossing.h"

namespace railvbi {

// The batch smoother with calibration.parameters free (MODEL.md 9) over one or several
// crossings (one profile, shared parameters), started from the filters: first with
// calibration.coarse_modes_per_span modes, then from there with at most
// calibration.modes_per_span (the filters' starts projected onto their bases). The config is
// resolved once (ResolveCalibration).
CalibrationOutcome RunCalibration(const Config& config,
                                  const std::vector<SmoothingCrossing>& crossings);

// Writes the calibrator's folder (profile.csv, solver.json, run.yaml, parameters.json and, when
// the covariance was computed, plots/parameters.svg), uncommitted. `truth`: the true
// parameter values of a simulated crossing.
void WriteCalibrationOutputs(const CalibrationOutcome& outcome,
                             const std::optional<ParameterVector>& truth,
                             const std::string& run_yaml, OutputFolder* folder);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_CALIBRATE_STAGE_H_
