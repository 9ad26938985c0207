#include "railvbi/pipeline/calibrate_stage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <memory>
#include <optional>
#include <utility>

#include "railvbi/calibrate/output_error_problem.h"
#include "railvbi/calibrate/parameter_solver.h"
#include "railvbi/core/input_error.h"
#include "railvbi/core/parallel_for.h"
#include "railvbi/core/thread_count.h"
#include "railvbi/evaluate/parameter_figure.h"
#include "railvbi/io/parameters_files.h"
#include "railvbi/io/smoother_files.h"
#include "railvbi/io/solver_options.h"
#include "railvbi/pipeline/calibration_setup.h"

namespace railvbi {
namespace {

// The report's calibrated parameters as the figure takes them (SI units).
CalibratedParameters FigureData(const CalibrationOutcome& o, const ParameterReport& r,
                                const std::optional<ParameterVector>& truth) {
  CalibratedParameters data;
  if (truth) data.truth.emplace();
  for (size_t i = 0; i < r.calibrated.size(); ++i) {
    const ModelParameter p = r.calibrated[i].parameter;
    const double estimate = o.Estimate(r.calibrated[i]);
    data.names.push_back(r.calibrated[i].Name());
    data.estimate.push_back(estimate);
    data.estimate_std.push_back(estimate * r.theta_std(static_cast<Eigen::Index>(i)));
    data.nominal.push_back(o.nominal(p));
    if (truth) data.truth->push_back((*truth)(p));
    if (!r.intervals.empty()) {
      const IntervalValues v = ValuesOf(r.intervals[i], estimate);
      data.interval95.push_back({v.lower95, v.upper95});
    }
  }
  return data;
}

// The parameters' report from a solved problem's free parameters and covariance.
void ReportParameters(const OutputErrorProblem& problem, const SmootherOptions& options,
                      CalibrationOutcome* out) {
  const auto covariance = problem.ParameterCovariance();
  if (!covariance) {
    out->smoother.report.message += "; the parameters' covariance could not be computed";
    return;
  }
  const std::vector<CalibratedParameter> free = problem.FreeParameters();
  Eigen::VectorXd theta_free(free.size()), prior(free.size());
  for (size_t i = 0; i < free.size(); ++i) {
    theta_free(i) = problem.theta()(problem.layout().Index(free[i]));
    prior(i) = options.prior_sigma(free[i].parameter);
  }
  out->report = MakeParameterReport(free, theta_free, *covariance, prior);
}

// The estimates every crossing uses.
void ReadEstimates(const OutputErrorProblem& problem, const ParameterVector& nominal,
                   CalibrationOutcome* out) {
  out->nominal = nominal;
  out->estimate = out->nominal.array() * problem.CrossingTheta(0).array().exp();
  if (problem.layout().size() > kNumModelParameters) {
    for (int c = 0; c < problem.num_crossings(); ++c)
      out->crossing_estimate.push_back(out->nominal.array() *
                                       problem.CrossingTheta(c).array().exp());
  }
}

// Each free parameter's profile-likelihood intervals: its two one-sided scans, all 2 x free of
// them spread over `num_threads` (0: the hardware's) (each point re-minimizes the others from the
// solution, which it only reads).
std::vector<LikelihoodInterval> LikelihoodIntervals(const OutputErrorProblem& problem,
                                                    const Eigen::VectorXd& theta_std,
                                                    int num_threads) {
  const int scans = 2 * static_cast<int>(theta_std.size());
  const double at_solution = problem.cost();
  std::vector<LikelihoodInterval> sides(scans);
  ParallelFor(scans, ThreadCount(num_threads), [&](int s) {
    const int j = s / 2;
    const auto rise = [&](double offset) -> std::optional<double> {
      const std::optional<double> cost = problem.ProfiledCost(j, offset);
      if (!cost) return std::nullopt;
      return *cost - at_solution;
    };
    sides[s] = ScanProfileLikelihood(rise, theta_std(j), {}, s % 2 == 0 ? +1 : -1);
  });
  std::vector<LikelihoodInterval> intervals;
  for (int j = 0; 2 * j < scans; ++j)
    intervals.push_back(MergeSides(sides[2 * j], sides[2 * j + 1]));
  return intervals;
}

// Runs `build` in a second thread when there is more than one (else when its result is asked
// for): a stage's set-up beside another stage's solve. An error in either surfaces once both are
// done (the future's destructor waits).
template <class Build>
auto BuildBeside(int num_threads, Build build) {
  return std::async(ThreadCount(num_threads) > 1 ? std::launch::async : std::launch::deferred,
                    std::move(build));
}

// Above this mean square of the roughness prior's rows at the solution the prior binds, and the
// profile likelihood's parameters are biased, by about -1.3 std of mc per unit of it at 10% noise
// (5e-5 m: 0.95 and -1.27 std; 1.5e-4 m: 0.17 and -0.20; the default 5e-4 m: 0.017 and none
// measurable; docs/calibration.md, The profile prior's scale).
constexpr double kBindingRoughnessMeanSquare = 0.1;

std::string Format(const char* format, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

// What SolveRobustly did beyond its solves: a note for the report's message, and whether the
// robust loss's weights settled (true without one).
struct RobustSolve {
  std::string note;
  bool settled = true;
};

// Solves `problem` from its theta with Ceres (SolveParameters); with a Huber scale > 0 by
// iteratively reweighted least squares: every sample reweighted by its residual at the start (the
// inner problem solved there) and after each solve, and solved again from the last solution,
// until no weight moves by more than 1e-3 (settled) or after `max_reweightings`. Each solve's
// record is appended to *solves under `stage`; *downweighted, when given, gets the samples below
// full weight at the end (-1 without Huber).
RobustSolve SolveRobustly(OutputErrorProblem* problem, double huber_scale, int max_reweightings,
                          const ParameterSolverOptions& solve_options, const std::string& stage,
                          std::vector<CeresSolveRecord>* solves, int* downweighted) {
  int below = -1;
  if (huber_scale > 0.0 && problem->CostAt(problem->theta())) {
    problem->ReweightForHuber(huber_scale, &below);
  }
  solves->push_back(RecordOf(SolveParameters(problem, solve_options), stage));
  RobustSolve out;
  if (huber_scale > 0.0 && solves->back().usable) {
    int rounds = 0;
    double change = 1.0;
    for (; change > 1e-3 && rounds < max_reweightings && solves->back().usable; ++rounds) {
      change = problem->ReweightForHuber(huber_scale, &below);
      solves->push_back(RecordOf(SolveParameters(problem, solve_options),
                                 stage + ", reweighting " + std::to_string(rounds + 1)));
    }
    out.settled = change <= 1e-3;
    out.note = "; Huber at " + Format("%g", huber_scale) + " sigma: " + std::to_string(rounds) +
               " reweightings, " + std::to_string(below) + " samples down-weighted" +
               (out.settled ? "" : ", the weights still moving by " + Format("%.2g", change));
  }
  if (downweighted != nullptr) *downweighted = below;
  return out;
}

// The report's summary of the solves (every one's time and iterations; the fine stage's first
// cost, from `first_fine`; the last one's termination and cost).
void SummarizeSolves(const std::vector<CeresSolveRecord>& solves, size_t first_fine,
                     bool parameters_held, SolverReport* r) {
  const CeresSolveRecord& last = solves.back();
  r->termination = last.termination_type;
  r->usable = last.usable;
  r->converged = last.converged;
  r->linear = parameters_held;
  r->initial_cost = solves[first_fine].initial_cost;
  r->final_cost = last.final_cost;
  r->iterations = 0;
  r->solve_time_s = 0.0;
  for (const CeresSolveRecord& s : solves) {
    r->iterations += s.successful_steps + s.unsuccessful_steps;
    r->solve_time_s += s.time.total_s;
  }
  r->message = parameters_held ? "one linear least-squares solve: every parameter held"
                               : "Ceres: " + last.message;
  r->solves = solves;
}

// Residual rows (per crossing, one per interior sample) of the samples at full weight: the
// model-fit test reads the samples the robust loss kept, not the outliers it set aside.
std::vector<Eigen::MatrixX2d> FullWeightRows(const OutputErrorProblem& problem,
                                             const std::vector<Eigen::MatrixX2d>& rows) {
  std::vector<Eigen::MatrixX2d> kept;
  for (size_t c = 0; c < rows.size(); ++c) {
    const Eigen::VectorXd w = problem.measurement_weights()[c];
    std::vector<Eigen::Index> full;
    for (Eigen::Index k = 0; k < w.size(); ++k)
      if (w(k) >= 1.0) full.push_back(k);
    kept.push_back(rows[c](full, Eigen::all));
  }
  return kept;
}

std::vector<std::vector<Eigen::MatrixX2d>> FullWeightRows(
    const OutputErrorProblem& problem, const std::vector<std::vector<Eigen::MatrixX2d>>& draws) {
  std::vector<std::vector<Eigen::MatrixX2d>> kept;
  for (const auto& draw : draws) kept.push_back(FullWeightRows(problem, draw));
  return kept;
}

// The reported profile under the German spectrum's shape, its level estimated from the data,
// with the stds relative to the profile's line over the evaluated range: the roughness prior
// the parameters are calibrated under is ten times looser than the track, so its stds are
// several times the errors (docs/calibration.md, The reported profile). False when the
// posterior cannot be factorized (solver.json says so): the profile is then the roughness
// prior's.
bool ReportUnderSpectrumPrior(const OutputErrorProblem& problem,
                              const std::pair<double, double>& evaluated_range,
                              SmootherOutcome* out) {
  const SpectrumShape shape;
  const auto [x0, x1] = evaluated_range;
  const std::optional<OutputErrorProblem::SpectrumProfile> profile =
      problem.ProfileUnderSpectrumPrior(shape, x0, x1);
  if (!profile) {
    out->report.message +=
        "; the spectrum prior's posterior could not be factorized: the "
        "profile is the roughness prior's";
    return false;
  }
  out->R_m = profile->values_m;
  out->R_std_m = profile->std_m;
  out->report.profile_prior =
      SolverReport::ProfilePrior{shape.Or_radpm, shape.Oc_radpm, profile->Av, profile->Av_at_bound};
  return true;
}

// solver.json's linear_solver: how the inner problem was factorized and what moved theta.
std::string LinearSolverName(const OutputErrorProblem& problem) {
  using Factorization = OutputErrorProblem::InnerFactorization;
  const Factorization factorization = problem.factorization();
  std::string name =
      problem.num_crossings() == 1
          ? "output error: Householder QR of the inner problem, swept over the crossing's stages"
      : factorization == Factorization::kJointSweep
          ? "output error: Householder QR of the inner problem, swept over the track's stages, "
            "the crossings side by side"
          : "output error: Householder QR of the inner problem, swept over each crossing's "
            "stages, the crossings' triangles stacked";
  if (!problem.FreeParameters().empty()) name += "; the parameters by Ceres' Levenberg-Marquardt";
  return name;
}

// The calibrator (OutputErrorProblem) of `setup`, from the coarse stage's theta when there is
// one: the high modes' phases, which a percent of E turns by radians over a crossing, make the
// fine cost rippled in E; the coarse one is smooth.
CalibrationOutcome CalibrateOutputError(const CalibrationSetup& setup) {
  const SmootherOptions& options = setup.options;
  const bool held = options.calibrated.empty();  // the smoother
  // The fine problem does not depend on the coarse stage's theta: built beside it (the coarse
  // stage's sensitivity pass, one crossing's, leaves a core idle).
  auto building = BuildBeside(options.num_threads, [&setup] {
    return std::make_unique<OutputErrorProblem>(setup.model, setup.inputs, setup.options);
  });
  std::vector<CeresSolveRecord> solves;
  std::optional<Eigen::VectorXd> coarse_theta;
  std::vector<Eigen::VectorXd> coarse_weights;
  std::string coarse_note;
  if (setup.coarse_model) {
    // On the samples alone: it only starts the fine stage, whose substeps remove its bias.
    SmootherOptions coarse_options = options;
    coarse_options.substeps = 1;
    OutputErrorProblem coarse_problem(*setup.coarse_model, setup.coarse_inputs, coarse_options);
    const std::string modes = std::to_string(setup.coarse_modes_per_span) + " modes per span";
    SolveRobustly(&coarse_problem, options.huber_scale, setup.max_reweightings, setup.solver,
                  "coarse (" + modes + ")", &solves, nullptr);
    if (solves.back().usable && coarse_problem.has_solution()) {
      coarse_theta = coarse_problem.theta();
      if (options.huber_scale > 0.0) coarse_weights = coarse_problem.measurement_weights();
    }
    coarse_note = "; coarse stage (" + modes + "): " + solves.back().termination_type;
  }
  const std::unique_ptr<OutputErrorProblem> fine = building.get();
  OutputErrorProblem& problem = *fine;
  if (coarse_theta) problem.set_theta(*coarse_theta);
  if (!coarse_weights.empty()) problem.set_measurement_weights(coarse_weights);
  int downweighted = -1;
  const size_t first_fine = solves.size();
  const RobustSolve robust = SolveRobustly(&problem, options.huber_scale, setup.max_reweightings,
                                           setup.solver, "fine", &solves, &downweighted);
  CalibrationOutcome out;
  SolverReport& r = out.smoother.report;
  SummarizeSolves(solves, first_fine, held, &r);
  r.converged = r.converged && robust.settled;
  r.message += robust.note + coarse_note;
  r.downweighted_samples = downweighted;
  r.linear_solver = LinearSolverName(problem);
  r.num_parameters = problem.num_unknowns() + static_cast<int>(problem.FreeParameters().size());
  r.num_residuals = problem.num_residuals();
  const int knots = problem.grid().num_knots();
  out.smoother.x_m.resize(knots);
  for (int i = 0; i < knots; ++i) out.smoother.x_m(i) = problem.grid().knot_x(i);
  if (!r.usable || !problem.has_solution()) return out;
  r.roughness_mean_square = problem.RoughnessMeanSquare();
  if (!held && r.roughness_mean_square > kBindingRoughnessMeanSquare) {
    r.roughness_warning = "the roughness prior binds (its rows' mean square " +
                          Format("%.2g", r.roughness_mean_square) + ", above " +
                          Format("%g", kBindingRoughnessMeanSquare) +
                          "): it biases the calibrated parameters; raise "
                          "calibration.roughness_sigma_m (docs/calibration.md, The profile "
                          "prior's scale)";
    r.message += "; " + r.roughness_warning;
  }
  r.model_fit = AssessModelFit(FullWeightRows(problem, problem.WhitenedMeasurementResiduals()),
                               FullWeightRows(problem, problem.NullResiduals(20)));
  out.smoother.R_m = problem.ProfileAtKnots();
  const auto start = std::chrono::steady_clock::now();
  if (!setup.profile_std) {
    out.smoother.R_std_m = Eigen::VectorXd::Constant(knots, std::nan(""));
    r.message += "; the roughness prior's profile, R_std_m not computed (calibration.profile_std: "
                 "false)";
  } else if (setup.reported_profile_prior != ReportedProfilePrior::kSpectrum ||
             !ReportUnderSpectrumPrior(problem, setup.evaluated_range, &out.smoother)) {
    out.smoother.R_std_m = problem.ProfileStdAtKnots();  // the roughness prior's
  }
  ReadEstimates(problem, setup.nominal, &out);
  if (!held) ReportParameters(problem, options, &out);
  if (setup.profile_intervals && out.report)
    AddLikelihoodIntervals(LikelihoodIntervals(problem, out.report->theta_std, options.num_threads),
                           &*out.report);
  r.covariance_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace

CalibrationOutcome RunCalibration(const Config& config,
                                  const std::vector<SmoothingCrossing>& crossings) {
  CalibrationOutcome out = CalibrateOutputError(ResolveCalibration(config, crossings));
  out.smoother.report.measurement_sigma = MeasurementSigmas(crossings);
  out.smoother.report.missing_samples = MissingSamples(crossings);
  out.smoother.report.message += CrossingNotes(crossings);
  return out;
}

void WriteCalibrationOutputs(const CalibrationOutcome& outcome,
                             const std::optional<ParameterVector>& truth,
                             const std::string& run_yaml, OutputFolder* folder) {
  WriteSmootherOutputs(outcome.smoother, run_yaml, folder);
  folder->Write("parameters.json",
                [&](std::ostream& out) { out << ParametersJson(outcome, truth); });
  if (outcome.report) {  // without the covariance there are no error bars to draw
    folder->WriteFile("plots/parameters.svg", [&](const std::string& path) {
      WriteFigureSvg(ParameterFigure(FigureData(outcome, *outcome.report, truth)), path);
    });
  }
}

}  // namespace railvbi
