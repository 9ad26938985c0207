#include "railvbi/calibrate/crossing_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "railvbi/io/config_yaml.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/run_pipeline.h"
#include "railvbi/pipeline/smoother_start.h"

namespace railvbi {
namespace {

// The P that `simulate` records for the two car-body channels.
Eigen::Matrix2d RecordedCovariance(const SimulatedCrossing& crossing) {
  const auto& noise = crossing.noise;
  return Eigen::Vector2d(noise[0].sigma * noise[0].sigma, noise[1].sigma * noise[1].sigma)
      .asDiagonal();
}

// The smoother with the parameters fixed, on example 2 at 5% noise (truth: 16 modes, Newmark at
// 1e-4 s; model: 8 modes at 1 kHz): one profile shared by both axles over-determines it, and
// the detrended error falls well below the filter's.
TEST(CrossingProblem, SmootherBeatsTheFilterOnExample2) {
  Config c = LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/paper/example2.yaml");
  c.filter.methods = {"vbi"};
  c.calibration.run_smoother = false;  // solved here, by hand
  const PipelineResult filtered = RunPipeline(c);
  const VbiModel model = MakeEstimatorModel(c, true);
  const Eigen::Matrix2d P = RecordedCovariance(filtered.crossing);
  CrossingProblem problem(
      model, filtered.crossing.measured, P, SmootherOptions(),
      StartFromFilter(filtered.estimates[0], model.num_dofs(), c.vehicle.axle_spacing_m()));
  const ceres::Solver::Summary summary = problem.Solve();
  EXPECT_EQ(summary.termination_type, ceres::CONVERGENCE) << summary.BriefReport();
  EXPECT_EQ(summary.linear_solver_type_used, ceres::SPARSE_NORMAL_CHOLESKY);

  Eigen::VectorXd knot_x(problem.grid().num_knots());
  for (int i = 0; i < knot_x.size(); ++i) knot_x(i) = problem.grid().knot_x(i);
  const auto [x0, x1] = EvaluatedRange(c);
  const ProfileMetrics smoother =
      EvaluateProfile({knot_x, problem.ProfileAtKnots()},
                      {filtered.crossing.profile_x_m, filtered.crossing.profile_R_m}, x0, x1);
  const ProfileMetrics& filter = filtered.report.metrics.front().second;
  std::printf(
      "detrended rms: filter %.4f mm, smoother %.4f mm; max abs %.4f / %.4f mm (%d "
      "iterations)\n",
      filter.detrended.rms_error_mm, smoother.detrended.rms_error_mm,
      filter.detrended.max_abs_error_mm, smoother.detrended.max_abs_error_mm,
      static_cast<int>(summary.iterations.size()));
  EXPECT_LE(smoother.detrended.rms_error_mm, 0.5 * filter.detrended.rms_error_mm);
  EXPECT_LE(smoother.detrended.rms_error_mm, 0.05);
}

// Issue 4's acceptance 2 on the default job (example 2 at 250 km/h, 5% noise, a truth at full
// fidelity with 16 modes per span; the estimators at full fidelity with 8): the smoother's
// detrended RMS error is at most half the filter's and at most 0.05 mm.
TEST(CrossingProblem, SmootherHalvesTheFiltersErrorOnTheDefaultJob) {
  const Config c = LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/default.yaml");
  ASSERT_EQ(c.run.fidelity, Fidelity::kFull);
  ASSERT_TRUE(c.calibration.run_smoother);
  const PipelineResult result = RunPipeline(c);
  ASSERT_TRUE(result.smoother.has_value());
  EXPECT_TRUE(result.smoother->report.converged) << result.smoother->report.message;
  const ProfileMetrics* filter = nullptr;
  const ProfileMetrics* smoother = nullptr;
  for (const auto& [method, m] : result.report.metrics) {
    if (method == "filter") filter = &m;
    if (method == "smoother") smoother = &m;
  }
  ASSERT_TRUE(filter != nullptr && smoother != nullptr);
  std::printf("default job, detrended rms: filter %.4f mm, smoother %.4f mm\n",
              filter->detrended.rms_error_mm, smoother->detrended.rms_error_mm);
  EXPECT_LE(smoother->detrended.rms_error_mm, 0.5 * filter->detrended.rms_error_mm);
  EXPECT_LE(smoother->detrended.rms_error_mm, 0.05);
}

}  // namespace
}  // namespace railvbi
