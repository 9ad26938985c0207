// The paper's filter per sample against the bridge's size: `build/bench/railvbi_bench
// --benchmark_filter=BM_FilterPerSample`. Figures in docs/performance.md.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <random>

#include "railvbi/estimate/unknown_input_filter.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/pipeline/estimator_model.h"

namespace railvbi {
namespace {

// The default job's vehicle crossing a line of `spans` default spans at 200 km/h, sampled at
// 1 kHz from the front axle's arrival to the rear axle's departure. The filter's work does not
// depend on what the car body measured, so the accelerations are noise: no truth simulation
// (which would take minutes on 20 spans).
Crossing Passage(const Config& config) {
  const double v = 200.0 / 3.6, dt = 1e-3;
  const double travel = config.bridge.length_m() + config.vehicle.axle_spacing_m();
  const int N = static_cast<int>(travel / (v * dt)) + 1;
  Crossing c;
  c.t_s = Eigen::VectorXd::LinSpaced(N, 0.0, (N - 1) * dt);
  c.x_front_m = v * c.t_s;
  c.v_mps = Eigen::VectorXd::Constant(N, v);
  c.a_mps2 = Eigen::VectorXd::Zero(N);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.01);
  c.yc_dd_mps2.resize(N);
  c.theta_dd_radps2.resize(N);
  for (int k = 0; k < N; ++k) {
    c.yc_dd_mps2(k) = noise(rng);
    c.theta_dd_radps2(k) = 0.1 * noise(rng);
  }
  return c;
}

// Arguments: spans, modes per span, and 1 for pier springs (global modes from the
// finite-element basis, every mode coupled while the vehicle is on the bridge). Counters: the
// time per sample (the whole pass over the samples), the samples, and the process's peak memory
// (one argument per process for its own figure).
void BM_FilterPerSample(benchmark::State& state) {
  Config config = LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/default.yaml");
  config.bridge.spans = static_cast<int>(state.range(0));
  config.estimator.modes_per_span = static_cast<int>(state.range(1));
  config.bridge.pier_rotational_spring_Nmprad = state.range(2) != 0 ? 5e9 : 0.0;
  const VbiModel model = MakeEstimatorModel(config, true);
  const Crossing c = Passage(config);
  UnknownInputFilterOptions options;
  options.measurement_covariance = Eigen::Vector2d(1e-4, 1e-6).asDiagonal();
  for (auto _ : state) benchmark::DoNotOptimize(RunUnknownInputFilter(model, c, options));
  state.counters["per_sample"] = benchmark::Counter(
      static_cast<double>(c.num_samples()) * state.iterations(),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  state.counters["samples"] = c.num_samples();
  state.counters["peak_rss_MB"] = usage.ru_maxrss / 1024.0;
}
BENCHMARK(BM_FilterPerSample)
    ->ArgNames({"spans", "modes", "piers"})
    ->Args({2, 1, 0})
    ->Args({2, 3, 0})
    ->Args({2, 5, 0})
    ->Args({2, 8, 0})
    ->Args({8, 8, 0})
    ->Args({20, 8, 0})
    ->Args({2, 8, 1})
    ->Args({8, 8, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace railvbi
