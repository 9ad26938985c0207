#ifndef RAILVBI_CALIBRATE_VARIABLE_PROJECTION_H_
#define RAILVBI_CALIBRATE_VARIABLE_PROJECTION_H_

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace railvbi {

// A linear combination of scalar unknowns: (pointer into a parameter block, weight) terms.
using LinearCombination = std::vector<std::pair<const double*, double>>;

struct VariableProjectionOptions {
  int max_iterations = 50;
  // Converged when a step changes no free parameter by more than this many of its standard
  // deviations (from the reduced information), or the cost by less than cost_tolerance
  // relative.
  double step_tolerance = 1e-2;
  double cost_tolerance = 1e-12;
  // Robust losses make the inner problem nonlinear: it is then iterated (reweighted least
  // squares) at most this many times per outer step.
  int max_inner_iterations = 10;
  // Combinations of the inner unknowns (e.g. the profile's values at its knots) whose variance
  // to report at the solution, marginal over theta.
  std::vector<LinearCombination> variance_of;
  // A trial step is taken when its gain ratio (actual over predicted decrease of the cost)
  // exceeds this.
  double min_gain_ratio = 1e-3;
  // > 0: the inner factorization may add a ridge up to this (CholmodLeastSquares::set_max_ridge)
  // where J_z^T J_z is numerically singular; 0: such a point is unusable. The smoother uses it.
  double max_ridge = 0.0;
  // Threads of the residual evaluations (SeparableProblem; 0: the hardware's).
  int num_threads = 0;

  bool IsValid(std::string* why) const;
};

struct VariableProjectionSummary {
  // CONVERGENCE (a step or decrease below the tolerances), NO_CONVERGENCE (max_iterations),
  // FAILURE (the inner problem could not be solved at the start: no solution).
  std::string termination = "FAILURE";
  bool converged() const { return termination == "CONVERGENCE"; }
  bool IsSolutionUsable() const { return termination != "FAILURE"; }
  int iterations = 0;  // outer (parameter) steps taken, accepted or not
  // initial_cost: at the starting theta with the states and profile already solved for (not
  // at the start's states, as Ceres reports it).
  double initial_cost = 0.0, final_cost = 0.0;
  double time_s = 0.0;           // all of it, the set-up (VariableProjection's constructor) too
  double variance_time_s = 0.0;  // of which the variances of options.variance_of
  std::string message;
  double ridge = 0.0;  // the inner factorization's ridge at the solution (max_ridge)
  // The Gauss-Newton information of the free parameters at the solution, with the inner
  // unknowns eliminated (the Schur complement D^T D, D = P_perp J_theta): its inverse is the
  // parameters' marginal covariance.
  Eigen::MatrixXd reduced_information;
  // The variances of options.variance_of: e^T (J_z^T J_z)^-1 e + (e^T X) C_theta (X^T e) with
  // X = (J_z^T J_z)^-1 J_z^T J_theta and C_theta the inverse reduced information (the
  // Gauss-Newton marginal covariance, what ceres::Covariance gives for the joint problem).
  Eigen::VectorXd variance;
};

// Minimizes a ceres::Problem whose residuals are linear in every parameter block but one,
// `nonlinear_block` (a calibrator's theta, possibly on a SubsetManifold), by variable
// projection (Golub and Pereyra; Kaufman's Jacobian): for each theta the inner unknowns are
// the exact linear least-squares solution (one sparse Cholesky of J_z^T J_z), and theta takes
// Levenberg-Marquardt steps on the reduced cost, whose Jacobian is J_theta projected off the
// range of J_z. The joint iteration zig-zags along the valleys that the products of states and
// parameters make (mc and E move together); the projected one does not.
//
// In two parts: the constructor sets up what depends on the problem's structure only (the
// evaluation patterns, the elimination ordering, the symbolic factorization); it reads no
// parameter value, so it may run in a thread of its own while another problem is solved.
// Solve() minimizes from the blocks' current values and leaves the solution in them; `verbose`
// logs one line per step at VLOG(1) (`--v=1`). The problem's structure must not change between.
class VariableProjection {
 public:
  VariableProjection(ceres::Problem* problem, double* nonlinear_block,
                     VariableProjectionOptions options);
  ~VariableProjection();
  VariableProjection(const VariableProjection&) = delete;
  VariableProjection& operator=(const VariableProjection&) = delete;

  VariableProjectionSummary Solve(bool verbose = false);

 private:
  struct Workspace;
  std::unique_ptr<Workspace> w_;
};

// Both parts at once.
VariableProjectionSummary SolveByVariableProjection(ceres::Problem* problem,
                                                    double* nonlinear_block,
                                                    const VariableProjectionOptions& options,
                                                    bool verbose = false);

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_VARIABLE_PROJECTION_H_
