// Issue 4's acceptance 3: the batch smoother on the paper's whole Table 2 grid (example 1,
// 5% noise, the paper's fidelity and 5 estimator modes), where the paper claims a peak error
// below 5% for its filter. The filter's figures are printed beside the smoother's, not asserted
// (paper_studies_test.cc and docs/paper-reproduction.md have them).

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "railvbi/io/config_yaml.h"
#include "railvbi/pipeline/run_pipeline.h"

namespace railvbi {
namespace {

struct Cell {
  double wavelength_m, speed_kmh;
  double filter_pct = 0.0, smoother_pct = 0.0;
  int iterations = 0;
  double seconds = 0.0;
};

const ProfileMetrics& MetricsOf(const PipelineResult& result, const std::string& method) {
  for (const auto& [name, metrics] : result.report.metrics) {
    if (name == method) return metrics;
  }
  ADD_FAILURE() << "no metrics for " << method;
  static const ProfileMetrics kNone;
  return kNone;
}

// The band-limited figure (MODEL.md 10): the filter's per-sample white noise, far above the
// track's wavelengths, would otherwise dominate its raw peak error (paper_studies_test.cc).
// The tightest cell is 10 m at 250 km/h (4.7%, the filter 0.9%): there the smoother's profile
// is 1.5% too small (0.2% at 100 km/h), pulled in largely by its roughness prior (5e-5 m, for
// German low-disturbance track; this wave's second differences are 1e-4 m; 10 times looser:
// 0.7% too small, peak error 2.1%). Noise-free the peak error is 0.01%.
TEST(SmootherTable2, BandLimitedPeakErrorBelowFivePercentInAllTwentyCells) {
  Config c = LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/paper/example1.yaml");
  c.calibration.run_smoother = true;
  c.calibration.profile_std = false;  // not scored here; half of each solve's time
  c.filter.methods = {"vbi"};
  ASSERT_EQ(c.estimator.modes_per_span, 5);
  ASSERT_DOUBLE_EQ(c.measurement.noise_level, 0.05);

  std::vector<Cell> cells;
  const auto start = std::chrono::steady_clock::now();
  for (const double wavelength : {10.0, 20.0, 30.0, 40.0}) {
    for (const double speed : {50.0, 100.0, 150.0, 200.0, 250.0}) {
      Cell cell{wavelength, speed};
      c.track.wavelength_m = wavelength;
      c.run.speed_kmh = speed;
      const auto cell_start = std::chrono::steady_clock::now();
      const PipelineResult result = RunPipeline(c);
      cell.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - cell_start).count();
      ASSERT_TRUE(result.smoother.has_value()) << wavelength << " m, " << speed << " km/h";
      EXPECT_TRUE(result.smoother->report.converged)
          << wavelength << " m, " << speed << " km/h: " << result.smoother->report.message;
      cell.iterations = result.smoother->report.iterations;
      cell.filter_pct = MetricsOf(result, "filter").bandlimited.peak_error_pct;
      cell.smoother_pct = MetricsOf(result, "smoother").bandlimited.peak_error_pct;
      EXPECT_LT(cell.smoother_pct, 5.0) << wavelength << " m, " << speed << " km/h";
      cells.push_back(cell);
    }
  }
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("band-limited peak error %%, filter / smoother (paper's filter, raw: Table 2)\n");
  std::printf("wavelength   km/h   filter  smoother  steps  time s\n");
  for (const Cell& cell : cells) {
    std::printf("%6.0f m   %5.0f  %7.3f  %8.3f  %5d  %6.2f\n", cell.wavelength_m, cell.speed_kmh,
                cell.filter_pct, cell.smoother_pct, cell.iterations, cell.seconds);
  }
  std::printf("20 cells in %.1f s\n", total_s);
}

}  // namespace
}  // namespace railvbi
