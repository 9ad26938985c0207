#include "railvbi/pipeline/smoother_stage.h"

#include <chrono>
#include <limits>

#include "railvbi/calibrate/crossing_problem.h"
#include "railvbi/io/solver_options.h"
#include "railvbi/pipeline/calibrate_stage.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/smoother_start.h"

namespace railvbi {

SolverReport SolveProblem(CrossingProblem* problem) {
  SolverReport r;
  r.num_parameters = problem->problem().NumParameters();
  r.num_residuals = problem->problem().NumResiduals();
  const bool calibrating = problem->calibrating();
  const VariableProjectionSummary summary =
      calibrating ? problem->Calibrate(/*verbose=*/true) : problem->Smooth(/*verbose=*/true);
  r.termination = summary.termination;
  r.converged = summary.converged();
  r.usable = r.converged;
  r.iterations = summary.iterations;
  r.initial_cost = summary.initial_cost;
  r.final_cost = summary.final_cost;
  r.solve_time_s = summary.time_s - summary.variance_time_s;
  r.covariance_time_s = summary.variance_time_s;
  r.linear_solver =
      calibrating ? "VARIABLE_PROJECTION (CHOLMOD normal Cholesky)" : "CHOLMOD normal Cholesky";
  r.message = summary.message;
  return r;
}

SmootherOutcome SolveAndReport(CrossingProblem* problem) {
  SmootherOutcome out;
  out.report = SolveProblem(problem);
  SolverReport& r = out.report;

  const int knots = problem->grid().num_knots();
  out.x_m.resize(knots);
  for (int i = 0; i < knots; ++i) out.x_m(i) = problem->grid().knot_x(i);
  out.R_m = problem->ProfileAtKnots();
  if (!problem->options().profile_std) {
    out.R_std_m = Eigen::VectorXd::Constant(knots, std::numeric_limits<double>::quiet_NaN());
    r.message += "; R_std_m not computed (calibration.profile_std: false)";
    return out;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::optional<Eigen::VectorXd> std_m = problem->ProfileStdAtKnots();
  r.covariance_time_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (std_m) {
    out.R_std_m = *std_m;
  } else {
    out.R_std_m = Eigen::VectorXd::Constant(knots, std::numeric_limits<double>::quiet_NaN());
    r.message += "; the profile's covariance could not be computed";
  }
  return out;
}

std::vector<CrossingInput> CrossingInputs(const Config& config,
                                          const std::vector<SmoothingCrossing>& crossings) {
  const int n = MakeEstimatorModel(config, true).num_dofs();
  std::vector<CrossingInput> inputs;
  for (const SmoothingCrossing& c : crossings) {
    inputs.push_back({&c.crossing, c.measurement_covariance,
                      StartFromFilter(c.filter, n, config.vehicle.axle_spacing_m())});
  }
  return inputs;
}

SmootherOutcome RunSmoother(const Config& config, const std::vector<SmoothingCrossing>& crossings) {
  if (config.calibration.formulation == "strong") {
    // The calibrator with every parameter held: one linear solve on the same problem.
    Config held = config;
    held.calibration.parameters.clear();
    held.calibration.per_crossing.clear();
    return RunCalibration(held, crossings).smoother;
  }
  SmootherOptions options = SmootherOptionsOf(config.calibration);
  options.calibrated.clear();  // the smoother: every parameter at its nominal value
  options.per_crossing.clear();
  options.huber_scale = EffectiveHuberScale(config, crossings);
  CrossingProblem problem(MakeEstimatorModel(config, true), CrossingInputs(config, crossings),
                          options);
  SmootherOutcome out = SolveAndReport(&problem);
  out.report.measurement_sigma = MeasurementSigmas(crossings);
  out.report.missing_samples = MissingSamples(crossings);
  out.report.message += CrossingNotes(crossings);
  return out;
}

}  // namespace railvbi
