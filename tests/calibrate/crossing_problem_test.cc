#include "railvbi/calibrate/crossing_problem.h"

#include <glog/logging.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "../default_job.h"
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
  const Eigen::Matrix2d P = RecordedCovariance(filtered.crossings.front().simulated);
  CrossingProblem problem(model, filtered.crossings.front().simulated.measured, P,
                          SmootherOptions(),
                          StartFromFilter(filtered.crossings.front().estimates[0], model.num_dofs(),
                                          c.vehicle.axle_spacing_m()));
  const ceres::Solver::Summary summary = problem.Solve();
  EXPECT_EQ(summary.termination_type, ceres::CONVERGENCE) << summary.BriefReport();
  EXPECT_EQ(summary.linear_solver_type_used, ceres::SPARSE_NORMAL_CHOLESKY);

  Eigen::VectorXd knot_x(problem.grid().num_knots());
  for (int i = 0; i < knot_x.size(); ++i) knot_x(i) = problem.grid().knot_x(i);
  const auto [x0, x1] = EvaluatedRange(c);
  const ProfileMetrics smoother =
      EvaluateProfile({knot_x, problem.ProfileAtKnots()},
                      {filtered.crossings.front().simulated.profile_x_m,
                       filtered.crossings.front().simulated.profile_R_m},
                      x0, x1);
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
  Config c = testing_support::DefaultJobWithTrueParameters();
  c.run.stages = {"filter", "smoother"};  // the calibrator is not what this checks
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

// Ceres' own covariance of the profile's values at some knots (sparse QR of the whole
// Jacobian): the reference for the factorization-based standard deviations.
Eigen::VectorXd CeresKnotStd(CrossingProblem* problem, const std::vector<int>& knots) {
  const Eigen::VectorXd& c = problem->coefficients();
  std::vector<std::pair<const double*, const double*>> pairs;
  for (int i : knots) {
    for (int a = i - 1; a <= i + 1; ++a) {
      for (int b = a; b <= i + 1; ++b) pairs.emplace_back(&c(a), &c(b));
    }
  }
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::SPARSE_QR;
  ceres::Covariance covariance(options);
  EXPECT_TRUE(covariance.Compute(pairs, &problem->problem()));
  Eigen::VectorXd std_m(knots.size());
  for (size_t j = 0; j < knots.size(); ++j) {
    const int i = knots[j];
    const Eigen::Vector3d w(1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0);
    Eigen::Matrix3d cov;
    for (int a = 0; a < 3; ++a) {
      for (int b = a; b < 3; ++b) {
        covariance.GetCovarianceBlock(&c(i - 1 + a), &c(i - 1 + b), &cov(a, b));
        cov(b, a) = cov(a, b);
      }
    }
    std_m(j) = std::sqrt(w.dot(cov * w));
  }
  return std_m;
}

// ceres::Covariance (sparse QR) of the whole theta block (its layout's order).
Eigen::MatrixXd CeresThetaCovariance(CrossingProblem* problem) {
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::SPARSE_QR;
  ceres::Covariance covariance(options);
  const double* theta = problem->theta().data();
  const std::vector<std::pair<const double*, const double*>> block = {{theta, theta}};
  CHECK(covariance.Compute(block, &problem->problem()));
  const int size = problem->layout().size();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(size, size);
  covariance.GetCovarianceBlock(theta, theta, out.data());
  return out;
}

// Example 2 (the paper's, 250 km/h) simulated and filtered: the estimator's model, the
// crossing, its noise covariance and the smoother's start from the filter.
struct FilteredExample2 {
  FilteredExample2()
      : config(Example2()),
        filtered(RunPipeline(config)),
        model(MakeEstimatorModel(config, true)),
        P(RecordedCovariance(filtered.crossings.front().simulated)),
        start(StartFromFilter(filtered.crossings.front().estimates[0], model.num_dofs(),
                              config.vehicle.axle_spacing_m())) {}
  static Config Example2() {
    Config c = LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/paper/example2.yaml");
    c.filter.methods = {"vbi"};
    c.calibration.run_smoother = false;
    return c;
  }
  Config config;
  PipelineResult filtered;
  VbiModel model;
  Eigen::Matrix2d P;
  SmootherStart start;
};

// The standard deviations railvbi reports come from its own factorization of the normal
// equations; they must be Ceres' (ceres::Covariance, sparse QR) for the smoother and, marginal
// over the parameters, for the calibrator; the parameters' covariance likewise.
TEST(CrossingProblem, ReportedStandardDeviationsAreCeresCovariances) {
  const FilteredExample2 e;

  CrossingProblem smoother(e.model, e.filtered.crossings.front().simulated.measured, e.P,
                           SmootherOptions(), e.start);
  ASSERT_EQ(smoother.Solve().termination_type, ceres::CONVERGENCE);
  const int n = smoother.grid().num_knots();
  const std::vector<int> knots = {5, n / 4, n / 2, 3 * n / 4, n - 6};
  const Eigen::VectorXd ours = *smoother.ProfileStdAtKnots();
  const Eigen::VectorXd ceres_std = CeresKnotStd(&smoother, knots);
  for (size_t j = 0; j < knots.size(); ++j) {
    std::printf("smoother, knot %d: std %.5f mm, ceres %.5f mm\n", knots[j], 1e3 * ours(knots[j]),
                1e3 * ceres_std(j));
    EXPECT_NEAR(ours(knots[j]), ceres_std(j), 1e-3 * ceres_std(j));
  }

  SmootherOptions options;
  options.calibrated = {kSpringK, kBodyMassMc, kModulusE};
  CrossingProblem calibrator(e.model, e.filtered.crossings.front().simulated.measured, e.P, options,
                             e.start);
  ASSERT_TRUE(calibrator.Calibrate().converged());
  const Eigen::VectorXd marginal = *calibrator.ProfileStdAtKnots();
  const Eigen::VectorXd ceres_marginal = CeresKnotStd(&calibrator, knots);
  for (size_t j = 0; j < knots.size(); ++j) {
    std::printf("calibrator, knot %d: std %.5f mm, ceres %.5f mm\n", knots[j],
                1e3 * marginal(knots[j]), 1e3 * ceres_marginal(j));
    EXPECT_NEAR(marginal(knots[j]), ceres_marginal(j), 1e-3 * ceres_marginal(j));
  }
  const auto theta_cov = *calibrator.ParameterCovariance();
  const Eigen::MatrixXd reference = CeresThetaCovariance(&calibrator);
  const std::vector<CalibratedParameter> free = calibrator.FreeParameters();
  ASSERT_EQ(free.size(), options.calibrated.size());
  for (size_t i = 0; i < free.size(); ++i) {
    const int p = free[i].parameter;
    std::printf("%s: std %.4f%%, ceres %.4f%%\n", free[i].Name().c_str(),
                100.0 * std::sqrt(theta_cov(i, i)), 100.0 * std::sqrt(reference(p, p)));
    EXPECT_NEAR(theta_cov(i, i), reference(p, p), 1e-3 * reference(p, p));
  }
}

// With per-crossing parameters the covariance comes back in FreeParameters()' order, whose
// entries sit at ThetaLayout::Index in the theta block: against ceres::Covariance over the
// whole block, off-diagonal terms included (one crossing, mc its own).
TEST(CrossingProblem, PerCrossingParameterCovarianceIsCeresCovarianceInLayoutOrder) {
  const FilteredExample2 e;
  SmootherOptions options;
  options.calibrated = {kModulusE, kBodyMassMc, kSpringK};
  options.per_crossing = {kBodyMassMc};
  options.profile_std = false;
  CrossingProblem calibrator(e.model, e.filtered.crossings.front().simulated.measured, e.P, options,
                             e.start);
  EXPECT_FALSE(calibrator.ParameterCovariance().has_value());  // nothing before Calibrate()
  ASSERT_TRUE(calibrator.Calibrate().converged());
  const std::vector<CalibratedParameter> free = calibrator.FreeParameters();
  ASSERT_EQ(free.size(), 3u);
  EXPECT_EQ(free[2].Name(), "mc[1]");
  const Eigen::MatrixXd ours = *calibrator.ParameterCovariance();
  const Eigen::MatrixXd reference = CeresThetaCovariance(&calibrator);
  for (size_t i = 0; i < free.size(); ++i) {
    for (size_t j = 0; j < free.size(); ++j) {
      const int a = calibrator.layout().Index(free[i]);
      const int b = calibrator.layout().Index(free[j]);
      const double scale = std::sqrt(reference(a, a) * reference(b, b));
      EXPECT_NEAR(ours(i, j), reference(a, b), 1e-3 * scale)
          << free[i].Name() << ", " << free[j].Name();
    }
  }
  EXPECT_GT(std::abs(reference(calibrator.layout().Index(kBodyMassMc, 0), kModulusE)),
            0.1 * std::sqrt(reference(kModulusE, kModulusE) *
                            reference(calibrator.layout().Index(kBodyMassMc, 0),
                                      calibrator.layout().Index(kBodyMassMc, 0))));
}

}  // namespace
}  // namespace railvbi
