// Issue 4's acceptance 1: with the parameters fixed and no robust loss the smoother's problem is
// linear in the states and the profile's coefficients, and its solution equals a direct sparse
// solve of the same linear least-squares system.

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <Eigen/SparseQR>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "railvbi/calibrate/crossing_problem.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/filter_stage.h"
#include "railvbi/pipeline/simulation.h"
#include "railvbi/pipeline/smoother_start.h"

namespace railvbi {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The free unknowns in a fixed order: the states (blocks of num_dofs, in Ceres' order, which is
// time order) first, then the profile's coefficients (blocks of 1). Coefficients last because
// the gauge residual couples them all: any coefficient eliminated early fills every later row
// of R (Eigen's COLAMD ordering: 3x slower here, 8x on two spans).
std::vector<double*> FreeBlocks(ceres::Problem& problem) {
  std::vector<double*> all, free;
  problem.GetParameterBlocks(&all);
  for (double* block : all) {
    if (!problem.IsParameterBlockConstant(block)) free.push_back(block);
  }
  std::stable_partition(free.begin(), free.end(),
                        [&problem](double* b) { return problem.ParameterBlockSize(b) > 1; });
  return free;
}

Eigen::VectorXd Gather(ceres::Problem& problem, const std::vector<double*>& blocks) {
  int size = 0;
  for (double* b : blocks) size += problem.ParameterBlockSize(b);
  Eigen::VectorXd x(size);
  int at = 0;
  for (double* b : blocks) {
    for (int i = 0; i < problem.ParameterBlockSize(b); ++i) x(at++) = b[i];
  }
  return x;
}

void Scatter(ceres::Problem& problem, const std::vector<double*>& blocks,
             const Eigen::VectorXd& x) {
  int at = 0;
  for (double* b : blocks) {
    for (int i = 0; i < problem.ParameterBlockSize(b); ++i) b[i] = x(at++);
  }
}

// The linearization of the whole problem at the current values, r0 + J dx over `blocks`
// (residuals in the order of `residual_blocks`), and the direct sparse QR of J with its columns
// scaled to unit norm (so that the rank decision does not depend on their units).
class DirectSparseSolve {
 public:
  DirectSparseSolve(ceres::Problem& problem, const std::vector<double*>& blocks,
                    const std::vector<ceres::ResidualBlockId>& residual_blocks)
      : x0_(Gather(problem, blocks)) {
    ceres::Problem::EvaluateOptions options;
    options.parameter_blocks = blocks;
    options.residual_blocks = residual_blocks;
    std::vector<double> residuals;
    ceres::CRSMatrix crs;
    EXPECT_TRUE(problem.Evaluate(options, nullptr, &residuals, nullptr, &crs));
    r0_ = Eigen::Map<const Eigen::VectorXd>(residuals.data(), residuals.size());
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(crs.values.size());
    for (int row = 0; row < crs.num_rows; ++row) {
      for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k)
        entries.emplace_back(row, crs.cols[k], crs.values[k]);
    }
    Eigen::SparseMatrix<double> J(crs.num_rows, crs.num_cols);
    J.setFromTriplets(entries.begin(), entries.end());
    scale_.resize(J.cols());
    for (Eigen::Index j = 0; j < J.cols(); ++j) scale_(j) = 1.0 / J.col(j).norm();
    J = J * scale_.asDiagonal();
    J.makeCompressed();
    qr_.setPivotThreshold(1e-14);  // rank deficient only where a column is (numerically) zero
    qr_.compute(J);
    EXPECT_EQ(qr_.info(), Eigen::Success);
  }

  const Eigen::VectorXd& r0() const { return r0_; }
  Eigen::Index rank() const { return qr_.rank(); }
  Eigen::Index cols() const { return scale_.size(); }
  // x0 + argmin |J dx + r|.
  Eigen::VectorXd Solution(const Eigen::VectorXd& r) const {
    const Eigen::VectorXd scaled_dx = qr_.solve(-r);
    return x0_ + scale_.asDiagonal() * scaled_dx;
  }

 private:
  Eigen::VectorXd x0_, r0_, scale_;
  Eigen::SparseQR<Eigen::SparseMatrix<double>, Eigen::NaturalOrdering<int>> qr_;
};

// The paper's example 1 (25 m spans, the Table 1 vehicle, 5% noise, the paper's fidelity) made
// small: one span, 250 km/h instead of 100, 3 modes per span in the estimator (the truth keeps
// 10): 591 samples of 5 degrees of freedom and 231 profile coefficients, 3186 unknowns.
// Started from the filter's estimate, as `smooth` is; SmootherOptions() holds the parameters
// (calibrated empty: theta is a constant block) and has no robust loss.
struct SmallProblem {
  Crossing crossing;  // the problem keeps a pointer to it
  std::unique_ptr<CrossingProblem> smoother;
};
std::unique_ptr<SmallProblem> MakeSmallProblem() {
  Config c = LoadConfig(std::string(RAILVBI_SOURCE_DIR) + "/configs/paper/example1.yaml");
  c.bridge.spans = 1;
  c.run.speed_kmh = 250.0;
  c.estimator.modes_per_span = 3;
  c.filter.methods = {"vbi"};
  auto s = std::make_unique<SmallProblem>();
  const SimulatedCrossing sim = SimulateFromConfig(c);
  s->crossing = sim.measured;
  const auto& noise = sim.noise;
  const Eigen::Matrix2d P =
      Eigen::Vector2d(noise[0].sigma * noise[0].sigma, noise[1].sigma * noise[1].sigma)
          .asDiagonal();
  std::vector<std::string> notes;
  const MethodEstimate filter = RunFilterMethods(c, s->crossing, P, &notes).front();
  const VbiModel model = MakeEstimatorModel(c, true);
  const SmootherOptions options;
  EXPECT_TRUE(options.calibrated.empty());
  EXPECT_EQ(options.huber_scale, 0.0);
  s->smoother = std::make_unique<CrossingProblem>(
      model, s->crossing, P, options,
      StartFromFilter(filter, model.num_dofs(), c.vehicle.axle_spacing_m()));
  return s;
}

// Acceptance 1: with the parameters fixed and no robust loss the problem is linear in the
// states and the profile, and the smoother (Ceres, sparse normal Cholesky, trust radius 1e20)
// lands on the least-squares solution that a direct sparse QR of the same Jacobian at the same
// starting point gives, within 1e-8 relative over all unknowns (and over the profile's
// coefficients alone). The QR works on J itself and never forms the normal equations J^T J
// that Ceres factorizes (condition number about 1e16: the square of J's), so agreement says the
// smoother is exact, not merely converged. The negative control: the same QR with the residual
// of one measurement (yc'' at the middle sample) moved by one sigma must not agree, so the
// comparison can fail.
TEST(ExactSmoother, EqualsADirectSparseSolveOfTheSameLinearSystem) {
  auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<SmallProblem> small = MakeSmallProblem();
  CrossingProblem* smoother = small->smoother.get();
  ceres::Problem& problem = smoother->problem();
  const std::vector<double*> blocks = FreeBlocks(problem);
  const Eigen::VectorXd x0 = Gather(problem, blocks);
  const int num_knots = smoother->grid().num_knots();
  const Eigen::Index num_states = x0.size() - num_knots;
  ASSERT_EQ(num_states, static_cast<Eigen::Index>(smoother->dynamics().num_samples()) *
                            smoother->dynamics().num_dofs());
  std::printf("%ld unknowns (%ld states, %d coefficients), %d residuals; built in %.2f s\n",
              static_cast<long>(x0.size()), static_cast<long>(num_states), num_knots,
              problem.NumResiduals(), Seconds(start));

  start = std::chrono::steady_clock::now();
  const ceres::Solver::Summary summary = smoother->Solve();
  EXPECT_EQ(summary.termination_type, ceres::CONVERGENCE) << summary.BriefReport();
  EXPECT_EQ(summary.linear_solver_type_used, ceres::SPARSE_NORMAL_CHOLESKY);
  const Eigen::VectorXd x_ceres = Gather(problem, blocks);
  std::printf("ceres: %s in %zu iterations, cost %.6e -> %.9e, %.2f s\n",
              ceres::TerminationTypeToString(summary.termination_type), summary.iterations.size(),
              summary.initial_cost, summary.final_cost, Seconds(start));

  start = std::chrono::steady_clock::now();
  Scatter(problem, blocks, x0);
  std::vector<ceres::ResidualBlockId> residual_blocks;
  problem.GetResidualBlocks(&residual_blocks);
  const DirectSparseSolve qr(problem, blocks, residual_blocks);
  EXPECT_EQ(qr.rank(), qr.cols());
  const Eigen::VectorXd x_qr = qr.Solution(qr.r0());
  const Eigen::VectorXd diff = x_ceres - x_qr;
  const double relative = diff.norm() / x_qr.norm();
  const double relative_states = diff.head(num_states).norm() / x_qr.head(num_states).norm();
  const double relative_profile = diff.tail(num_knots).norm() / x_qr.tail(num_knots).norm();
  std::printf(
      "sparse QR: rank %ld of %ld, %.2f s; |x_ceres - x_qr| / |x_qr| = %.3e (states %.3e, "
      "profile coefficients %.3e, largest coefficient difference %.3e m)\n",
      static_cast<long>(qr.rank()), static_cast<long>(qr.cols()), Seconds(start), relative,
      relative_states, relative_profile, diff.tail(num_knots).cwiseAbs().maxCoeff());
  EXPECT_LE(relative, 1e-8);
  EXPECT_LE(relative_profile, 1e-8);

  // Linear: the cost at the QR's solution is Ceres' final cost.
  Scatter(problem, blocks, x_qr);
  double cost_qr = 0.0;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost_qr, nullptr, nullptr, nullptr);
  std::printf("cost at the QR's solution %.9e\n", cost_qr);
  EXPECT_NEAR(cost_qr, summary.final_cost, 1e-9 * summary.final_cost);

  // The negative control. The measurement blocks: 2 residuals on q_{k-1}, q_k, q_{k+1}.
  const int n = smoother->dynamics().num_dofs();
  std::vector<int> measurement_rows;
  int row = 0;
  for (ceres::ResidualBlockId id : residual_blocks) {
    std::vector<double*> on;
    problem.GetParameterBlocksForResidualBlock(id, &on);
    const int size = problem.GetCostFunctionForResidualBlock(id)->num_residuals();
    if (size == 2 && on.size() == 3 && problem.ParameterBlockSize(on[0]) == n)
      measurement_rows.push_back(row);
    row += size;
  }
  ASSERT_EQ(static_cast<int>(measurement_rows.size()), smoother->dynamics().num_samples() - 2);
  Eigen::VectorXd r_moved = qr.r0();
  r_moved(measurement_rows[measurement_rows.size() / 2]) += 1.0;  // whitened: one sigma
  const double relative_moved = (x_ceres - qr.Solution(r_moved)).norm() / x_qr.norm();
  std::printf("one measurement moved by one sigma: |x_ceres - x_qr'| / |x_qr| = %.3e\n",
              relative_moved);
  EXPECT_GT(relative_moved, 1e3 * 1e-8);
}

// Issue 11's smoother: CrossingProblem::Smooth (the calibrator's inner solve: one CHOLMOD
// factorization of the fixed pattern, what `smooth` runs) lands where Ceres' Levenberg-Marquardt
// does on the same problem, within 1e-8 relative over all unknowns and over the profile alone,
// and the profile's standard deviations it reads from that factor are those computed after
// Ceres' solve.
TEST(ExactSmoother, TheInnerSolveEqualsCeresSmoother) {
  const std::unique_ptr<SmallProblem> by_ceres = MakeSmallProblem();
  const std::unique_ptr<SmallProblem> by_cholmod = MakeSmallProblem();
  ceres::Problem& a = by_ceres->smoother->problem();
  ceres::Problem& b = by_cholmod->smoother->problem();
  const ceres::Solver::Summary ceres_summary = by_ceres->smoother->Solve();
  ASSERT_EQ(ceres_summary.termination_type, ceres::CONVERGENCE);
  const VariableProjectionSummary summary = by_cholmod->smoother->Smooth();
  EXPECT_TRUE(summary.converged()) << summary.message;
  const Eigen::VectorXd x_ceres = Gather(a, FreeBlocks(a)), x = Gather(b, FreeBlocks(b));
  const int knots = by_ceres->smoother->grid().num_knots();
  const double relative = (x - x_ceres).norm() / x_ceres.norm();
  const double relative_profile = (x - x_ceres).tail(knots).norm() / x_ceres.tail(knots).norm();
  std::printf("|x - x_ceres| / |x_ceres| = %.3e (profile %.3e); cost %.9e vs Ceres' %.9e\n",
              relative, relative_profile, summary.final_cost, ceres_summary.final_cost);
  EXPECT_LE(relative, 1e-8);
  EXPECT_LE(relative_profile, 1e-8);
  EXPECT_NEAR(summary.final_cost, ceres_summary.final_cost, 1e-9 * ceres_summary.final_cost);
  const std::optional<Eigen::VectorXd> std_ceres = by_ceres->smoother->ProfileStdAtKnots();
  const std::optional<Eigen::VectorXd> std_m = by_cholmod->smoother->ProfileStdAtKnots();
  ASSERT_TRUE(std_ceres && std_m);
  EXPECT_LE((*std_m - *std_ceres).norm(), 1e-8 * std_ceres->norm());
}

}  // namespace
}  // namespace railvbi
