// Speed of the stages on the shipped configs (Release build): `build/bench/railvbi_bench`.
// Figures are in docs/performance.md.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <utility>

#include "railvbi/calibrate/output_error_problem.h"
#include "railvbi/calibrate/parameter_solver.h"
#include "railvbi/estimate/unknown_input_filter.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/pipeline/calibrate_stage.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/filter_stage.h"
#include "railvbi/pipeline/simulation.h"
#include "railvbi/io/solver_options.h"
#include "railvbi/pipeline/smoother_stage.h"
#include "railvbi/pipeline/smoother_start.h"

namespace railvbi {
namespace {

Config Load(const char* name) {
  return LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/" + name);
}

Eigen::Matrix2d Covariance(const SimulatedCrossing& sim) {
  return Eigen::Vector2d(sim.noise[0].sigma * sim.noise[0].sigma,
                         sim.noise[1].sigma * sim.noise[1].sigma)
      .asDiagonal();
}

// The truth of the default job: 2 + 2 x 16 modes, Newmark at 1e-4 s over 1.15 s.
void BM_SimulateDefault(benchmark::State& state) {
  const Config config = Load("default.yaml");
  for (auto _ : state) benchmark::DoNotOptimize(SimulateFromConfig(config));
}
BENCHMARK(BM_SimulateDefault)->Unit(benchmark::kMillisecond);

// The paper's filter on the default crossing: 8 modes per span, 1153 samples at 1 kHz.
void BM_FilterDefault(benchmark::State& state) {
  const Config config = Load("default.yaml");
  const SimulatedCrossing sim = SimulateFromConfig(config);
  const VbiModel model = MakeEstimatorModel(config, true);
  UnknownInputFilterOptions options;
  options.measurement_covariance = Covariance(sim);
  for (auto _ : state)
    benchmark::DoNotOptimize(RunUnknownInputFilter(model, sim.measured, options));
}
BENCHMARK(BM_FilterDefault)->Unit(benchmark::kMillisecond);

// The batch smoother with parameters fixed (build, one linear solve, the reported profile's
// standard deviations) as `smooth` runs it (RunSmoother: the calibrator with every parameter
// held): argument 0 on example 2 (the parameters true), 1 on the default job (k, mc, E off).
void BM_Smoother(benchmark::State& state) {
  Config config = Load(state.range(0) == 0 ? "paper/example2.yaml" : "default.yaml");
  config.filter.methods = {"vbi"};
  const SimulatedCrossing sim = SimulateFromConfig(config);
  std::vector<std::string> notes;
  const Eigen::Matrix2d P = Covariance(sim);
  const std::vector<SmoothingCrossing> inputs = {
      {"", sim.measured, P, RunFilterMethods(config, sim.measured, P, &notes).front(), true}};
  for (auto _ : state) benchmark::DoNotOptimize(RunSmoother(config, inputs));
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = usage.ru_maxrss / 1024.0;
}
BENCHMARK(BM_Smoother)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Issue 4's acceptance 11: the calibrator on example-2 crossings at 1 kHz with 8 estimator
// modes per span (the default job with k 0.8, mc 1.2, E 0.85 in the estimator), from the
// filter's start to the parameters with their covariance and the profile with its standard
// deviations: coarse stage, fine stage, covariances and (second argument 1) the
// profile-likelihood intervals, on `threads` threads (third argument; 0: the hardware's). First
// argument: the number of crossings (speeds spread over 150-250 km/h, each with its own noise).
// The peak resident memory is the process's: run one argument per process for its own figure.
// The default job with the estimator's k 0.8, mc 1.2, E 0.85 and the paper's filter only.
Config WrongStartJob() {
  Config config = Load("default.yaml");
  config.estimator.parameter_factors.k = 0.8;
  config.estimator.parameter_factors.mc = 1.2;
  config.estimator.parameter_factors.E = 0.85;
  config.filter.methods = {"vbi"};
  return config;
}

// The samples a benchmark ran on and the process's peak resident memory, as its counters.
void CountSamplesAndPeakMemory(int samples, benchmark::State* state) {
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  state->counters["samples"] = samples;
  state->counters["peak_rss_MB"] = usage.ru_maxrss / 1024.0;
}

// `crossings` simulated crossings of `config` with the paper's filter's estimate each, at speeds
// spread over 150-250 km/h (one: the config's), each with its own noise; *samples their total.
std::vector<SmoothingCrossing> FilteredCrossings(const Config& config, int crossings,
                                                 int* samples) {
  std::vector<SmoothingCrossing> inputs;
  *samples = 0;
  for (int i = 0; i < crossings; ++i) {
    Config at = config;
    if (crossings > 1) at.run.speed_kmh = 150.0 + 100.0 * i / (crossings - 1);
    at.measurement.seed = 1 + i;
    const SimulatedCrossing sim = SimulateFromConfig(at);
    std::vector<std::string> notes;
    const Eigen::Matrix2d P = Covariance(sim);
    inputs.push_back(
        {"", sim.measured, P, RunFilterMethods(at, sim.measured, P, &notes).front(), true});
    *samples += sim.measured.num_samples();
  }
  return inputs;
}

void BM_CalibrateExample2(benchmark::State& state) {
  Config config = WrongStartJob();
  config.calibration.profile_intervals = state.range(1) != 0;
  config.calibration.threads = static_cast<int>(state.range(2));
  int samples = 0;
  const std::vector<SmoothingCrossing> inputs =
      FilteredCrossings(config, static_cast<int>(state.range(0)), &samples);
  CalibrationOutcome outcome;
  for (auto _ : state) {
    outcome = RunCalibration(config, inputs);
    benchmark::DoNotOptimize(outcome);
  }
  // The solver's own clocks: both stages, and the covariances with the intervals.
  state.counters["solve_s"] = outcome.smoother.report.solve_time_s;
  state.counters["covariance_s"] = outcome.smoother.report.covariance_time_s;
  CountSamplesAndPeakMemory(samples, &state);
}
BENCHMARK(BM_CalibrateExample2)
    ->ArgNames({"crossings", "intervals", "threads"})
    ->Args({1, 0, 0})
    ->Args({1, 1, 0})
    ->Args({1, 1, 1})
    ->Args({3, 1, 0})
    ->Args({10, 1, 0})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

// The default job's calibration (k, mc, E from 0.8, 1.2, 0.85, with the covariance, without
// the intervals) on a bridge of `spans` default spans: how its cost grows with the bridge's
// length (issue 11). The truth is simulated with the estimator's modes per span, not twice
// them, so that 8 spans simulate in seconds.
Config SpansJob(int spans) {
  Config config = WrongStartJob();
  config.bridge.spans = spans;
  config.run.modes_per_span = config.estimator.modes_per_span;
  config.calibration.profile_intervals = false;
  return config;
}

void CalibrateSpans(benchmark::State& state, int crossings) {
  const Config config = SpansJob(static_cast<int>(state.range(0)));
  int samples = 0;
  const std::vector<SmoothingCrossing> inputs = FilteredCrossings(config, crossings, &samples);
  for (auto _ : state) benchmark::DoNotOptimize(RunCalibration(config, inputs));
  CountSamplesAndPeakMemory(samples, &state);
}
// BM_CalibrateSpans: one crossing; BM_CalibrateSpansThreeCrossings: three (150, 200, 250 km/h),
// by the joint sweep over the track (each crossing's own sweep, their triangles stacked dense
// over the knots, would grow with the bridge's length: docs/performance.md). 16 spans: the
// growth beyond.
const bool kCalibrateSpansRegistered = [] {
  for (const auto& [name, crossings] :
       {std::pair{"BM_CalibrateSpans", 1}, std::pair{"BM_CalibrateSpansThreeCrossings", 3}}) {
    benchmark::RegisterBenchmark(name, CalibrateSpans, crossings)
        ->ArgName("spans")
        ->Arg(2)
        ->Arg(8)
        ->Arg(16)
        ->Unit(benchmark::kSecond)
        ->Iterations(1)
        ->UseRealTime();
  }
  return true;
}();

// Ceres' minimization of the default job's fine problem alone (4 modes per span, two substeps,
// k 0.8, mc 1.2, E 0.85 in the estimator, no coarse stage, no covariance): its iterations and
// how many times it solved the inner problem (LinearizationCallback shares one solve between a
// point's residuals and its Jacobian).
void BM_CalibrateOuterLoop(benchmark::State& state) {
  Config config = WrongStartJob();
  const SimulatedCrossing sim = SimulateFromConfig(config);
  const Eigen::Matrix2d P = Covariance(sim);
  std::vector<std::string> notes;
  const std::vector<SmoothingCrossing> crossings = {
      {"", sim.measured, P, RunFilterMethods(config, sim.measured, P, &notes).front(), true}};
  Config own = config;
  own.estimator.modes_per_span = config.calibration.modes_per_span;
  const VbiModel filters_model = MakeEstimatorModel(config, true);
  const VbiModel model = MakeEstimatorModel(own, true);
  std::vector<CrossingInput> inputs = CrossingInputs(config, crossings);
  for (CrossingInput& in : inputs)
    in.start = ProjectStart(in.start, *filters_model.bridge_basis(), *model.bridge_basis());
  SmootherOptions options = SmootherOptionsOf(config.calibration);
  options.substeps = config.calibration.substeps;
  options.calibrated = {kSpringK, kBodyMassMc, kModulusE};
  double final_cost = 0.0;
  int iterations = 0, linearizations = 0;
  for (auto _ : state) {
    OutputErrorProblem problem(model, inputs, options);
    const ceres::Solver::Summary summary =
        SolveParameters(&problem, config.calibration.solver);
    final_cost = summary.final_cost;
    iterations = static_cast<int>(summary.iterations.size()) - 1;
    linearizations = problem.linearizations();
  }
  state.counters["final_cost"] = final_cost;
  state.counters["iterations"] = iterations;
  state.counters["linearizations"] = linearizations;
}
BENCHMARK(BM_CalibrateOuterLoop)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace railvbi
