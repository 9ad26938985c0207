#ifndef RAILVBI_CALIBRATE_SMOOTHER_OUTCOME_H_
#define RAILVBI_CALIBRATE_SMOOTHER_OUTCOME_H_

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "railvbi/calibrate/ceres_solve_record.h"
#include "railvbi/calibrate/model_fit.h"

namespace railvbi {

// What the solver did (solver.json).
struct SolverReport {
  std::string termination;  // Ceres' termination type (the last solve's)
  bool usable = false;      // Ceres' IsSolutionUsable (the last solve's): exit code 0 or 1
  bool converged = false;   // termination CONVERGENCE or USER_SUCCESS
  // No parameter was free: the problem was one linear least-squares solve (the smoother).
  bool linear = false;
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  double solve_time_s = 0.0, covariance_time_s = 0.0;
  std::string linear_solver;  // the one Ceres used
  int num_parameters = 0, num_residuals = 0;
  std::string message;  // Ceres' own words
  // Every ceres::Solve, in order (the coarse stage's, the robust loss's reweightings').
  std::vector<CeresSolveRecord> solves;
  // The residuals' test at the solution (the samples the robust loss keeps at full weight).
  std::optional<ModelFit> model_fit;
  // The reported profile's prior: the track spectrum's shape with its level estimated from the
  // data (OutputErrorProblem::ProfileUnderSpectrumPrior), when the profile is reported under it.
  struct ProfilePrior {
    double Or_radpm = 0.0, Oc_radpm = 0.0;
    double Av_m2radpm = 0.0;
    bool at_bound = false;  // the level's search ended at its edge
  };
  std::optional<ProfilePrior> profile_prior;
  // Per crossing, the car-body channels' noise stds [yc_dd_mps2, theta_dd_radps2] the solve
  // assumed and where they came from ("config", "recorded" or "estimated").
  struct MeasurementSigma {
    Eigen::Vector2d sigma = Eigen::Vector2d::Zero();
    std::string source;
  };
  std::vector<MeasurementSigma> measurement_sigma;
  // OutputErrorProblem::RoughnessMeanSquare at the solution (NaN when there is none), and, when
  // parameters are free and that prior binds, what that does to them (else empty).
  double roughness_mean_square = std::numeric_limits<double>::quiet_NaN();
  std::string roughness_warning;
  // With the robust loss: the samples it set below full weight (-1: no robust loss).
  int downweighted_samples = -1;
  // Samples lost in the measurements' gaps, left out of the solve (every crossing's).
  int missing_samples = 0;
  // measurement.odometer_scale when it was estimated (SearchOdometerScale).
  struct OdometerScale {
    double estimate = 1.0;
    double std = 0.0;  // the cost's curvature alone: not the estimate's error (see the search)
    double range[2] = {1.0, 1.0};
    int calibrations = 0;
    bool at_bound = false;  // the minimum is at the range's edge
  };
  std::optional<OdometerScale> odometer_scale;
};

// The smoother's identified profile at its knots, with standard deviations.
struct SmootherOutcome {
  Eigen::VectorXd x_m, R_m, R_std_m;
  SolverReport report;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_SMOOTHER_OUTCOME_H_
