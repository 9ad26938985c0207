#ifndef RAILVBI_CALIBRATE_PARAMETER_REPORT_H_
#define RAILVBI_CALIBRATE_PARAMETER_REPORT_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "railvbi/calibrate/profile_likelihood.h"
#include "railvbi/calibrate/theta_layout.h"

namespace railvbi {

// One eigen-direction of the calibrated parameters' posterior covariance (in log-multipliers).
struct IdentifiabilityDirection {
  double std = 0.0;         // standard deviation along the direction
  Eigen::VectorXd weights;  // unit vector over the calibrated parameters
  bool determined = true;   // the data shrank the prior's sigma along it below half
};

// What a calibration determined: estimates, standard deviations, correlations, and which
// directions of the parameter space the data do not determine (MODEL.md 9).
struct ParameterReport {
  std::vector<CalibratedParameter> calibrated;
  Eigen::VectorXd theta;                             // log-multipliers of the calibrated parameters
  Eigen::VectorXd theta_std;                         // their standard deviations
  Eigen::MatrixXd correlation;                       // between the calibrated parameters
  std::vector<IdentifiabilityDirection> directions;  // largest std first
  std::vector<std::string> warnings;                 // one line per problem
  std::string verdict;                               // "all determined" or a summary
  // Per calibrated parameter its profile-likelihood intervals in theta (offsets from theta);
  // empty when not computed (AddLikelihoodIntervals).
  std::vector<LikelihoodInterval> intervals;
};

// A profile-likelihood interval of a calibrated parameter as values of it (the scan's offsets
// are in theta, its log-multiplier): estimate * exp(offset).
struct IntervalValues {
  double lower68, upper68, lower95, upper95;
};
IntervalValues ValuesOf(const LikelihoodInterval& interval, double estimate);

// Adds the profile-likelihood intervals to a report, with a warning for each parameter whose
// scan found more than one minimum (the verdict then says so).
void AddLikelihoodIntervals(std::vector<LikelihoodInterval> intervals, ParameterReport* report);

// From the calibrated scalars' log-multipliers, their covariance and their prior's sigmas (in
// the order of `calibrated`). A direction counts as not determined when its posterior std
// exceeds half the prior's (the data added little to the prior); a pair is flagged when
// |correlation| > 0.95.
ParameterReport MakeParameterReport(const std::vector<CalibratedParameter>& calibrated,
                                    const Eigen::VectorXd& theta, const Eigen::MatrixXd& covariance,
                                    const Eigen::VectorXd& prior_sigma);

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_PARAMETER_REPORT_H_
