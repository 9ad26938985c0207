#ifndef RAILVBI_CALIBRATE_SMOOTHER_OPTIONS_H_
#define RAILVBI_CALIBRATE_SMOOTHER_OPTIONS_H_

#include <string>
#include <vector>

#include "railvbi/calibrate/model_parameters.h"

namespace railvbi {

// The calibrator's options: its problem's (OutputErrorProblem; the smoother's is the same with no
// parameter free) and how Ceres solves its parameters (SolveParameters).

// The output-error problem's options.
struct SmootherOptions {
  double grid_spacing_m = 0.25;
  // The expected second difference of neighbouring profile coefficients (h^2 R''): ten times
  // German low-disturbance track's 5e-5 m at h = 0.25 m (docs/calibration.md).
  double roughness_sigma_m = 5e-4;
  // Only selects the gauge (the profile's level and slope, which the car body cannot see: any
  // value gives the same estimate).
  double gauge_sigma_m = 1e-6;
  // The bridge's modal coordinates at the first two steps are held near the start's (at rest
  // as the train enters; docs/calibration.md).
  double initial_bridge_sigma_m = 1e-7;
  // Which parameters are free (empty: the smoother, all fixed at their nominal values) and the
  // prior's standard deviation of each log-multiplier.
  std::vector<ModelParameter> calibrated;
  // Of those, the vehicle parameters each crossing has its own value of (ThetaLayout).
  std::vector<ModelParameter> per_crossing;
  ParameterVector prior_sigma = ParameterVector::Constant(0.25);
  double huber_scale = 0.0;  // > 0: Huber loss on the whitened measurement residuals
  // Threads of the residual evaluations and of the profile-likelihood scans (0: the hardware's).
  int num_threads = 0;
  // The recurrence's steps per measurement interval: the Newmark recurrence errs by O(dt^2),
  // which biased E by +0.05% at 1 kHz on one (docs/calibration.md).
  int substeps = 2;

  bool IsValid(std::string* why) const;
};

// How Ceres minimizes the calibrator's reduced cost over theta (SolveParameters; the config's
// calibration.* keys of the same names, docs/calibration.md, Solver).
struct ParameterSolverOptions {
  int max_iterations = 50;
  // Ceres' own stops: the cost's relative decrease, the gradient's max norm, the step relative
  // to theta. Tight, so that std_tolerance decides: they say nothing of the estimate's precision.
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-10;
  // StdRelativeStop: done when the Gauss-Newton step is within this many stds of every free
  // parameter (0: off).
  double std_tolerance = 1e-3;

  // Ceres' own Solver::Options::IsValid of the options these make, and std_tolerance >= 0; `why`
  // names Ceres' option (max_num_iterations for max_iterations).
  bool IsValid(std::string* why) const;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_SMOOTHER_OPTIONS_H_
