// `railvbi experiment` on an 8-case sweep of the default job (filter, smoother, calibrator in
// every case), one iteration at --jobs 1 and one at --jobs 2: issue 8's acceptance 4 (at least
// 1.7x faster with two jobs on two cores). Figures are in docs/performance.md.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

void BM_ExperimentSweep8(benchmark::State& state) {
  const fs::path dir =
      fs::temp_directory_path() / ("railvbi_bench_sweep_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "sweep.yaml")
      << "base: " << RAILVBI_SOURCE_DIR << "/configs/default.yaml\n"
      << "methods: [filter, smoother, calibrate]\n"
      << "axes:\n  run.speed_kmh: [150, 180, 220, 250]\n  measurement.noise_level: [0.02, 0.05]\n";
  const std::string command = std::string(RAILVBI_BINARY) + " experiment --config " +
                              (dir / "sweep.yaml").string() + " --out " + (dir / "out").string() +
                              " --force --jobs " + std::to_string(state.range(0)) +
                              " > /dev/null 2>&1";
  for (auto _ : state) {
    if (std::system(command.c_str()) != 0) state.SkipWithError("the sweep failed");
  }
  fs::remove_all(dir);
  state.counters["cases"] = 8;
}
BENCHMARK(BM_ExperimentSweep8)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
