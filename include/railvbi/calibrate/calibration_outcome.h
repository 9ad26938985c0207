#ifndef RAILVBI_CALIBRATE_CALIBRATION_OUTCOME_H_
#define RAILVBI_CALIBRATE_CALIBRATION_OUTCOME_H_

#include <optional>
#include <vector>

#include "railvbi/calibrate/model_parameters.h"
#include "railvbi/calibrate/parameter_report.h"
#include "railvbi/calibrate/smoother_outcome.h"
#include "railvbi/calibrate/theta_layout.h"

namespace railvbi {

// What a calibration produced: the profile, the solver's report and the parameters.
struct CalibrationOutcome {
  SmootherOutcome smoother;  // the profile and the solver's report
  ParameterVector nominal;   // the estimator's values the multipliers scale
  ParameterVector estimate;  // nominal * exp(theta), as the first crossing uses
  // With per-crossing parameters: what each crossing uses (else empty: all use `estimate`).
  std::vector<ParameterVector> crossing_estimate;
  std::optional<ParameterReport> report;  // nothing when the covariance failed

  // The estimate of one calibrated scalar.
  double Estimate(const CalibratedParameter& p) const {
    return p.crossing < 0 ? estimate(p.parameter) : crossing_estimate[p.crossing](p.parameter);
  }
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_CALIBRATION_OUTCOME_H_
