#ifndef RAILVBI_CALIBRATE_CROSSING_PROBLEM_H_
#define RAILVBI_CALIBRATE_CROSSING_PROBLEM_H_

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "railvbi/calibrate/crossing_dynamics.h"
#include "railvbi/calibrate/model_parameters.h"
#include "railvbi/calibrate/profile_grid.h"
#include "railvbi/calibrate/theta_layout.h"
#include "railvbi/calibrate/variable_projection.h"

namespace railvbi {

struct SmootherOptions {
  double grid_spacing_m = 0.25;
  // The force balance is trusted to this acceleration per degree of freedom: row i of the
  // dynamics residual is divided by dynamics_sigma * M_ii (m/s^2, rad/s^2, modal).
  double dynamics_sigma = 1e-3;
  // The expected second difference of neighbouring profile coefficients (h^2 R''): 5e-5 m for
  // German low-disturbance track at h = 0.25 m (docs/calibration.md).
  double roughness_sigma_m = 5e-5;
  // Only selects the gauge (any value gives the same estimate); tight keeps the normal
  // equations well conditioned (7 Gauss-Newton iterations on example 2 instead of 16 at 1e-3).
  double gauge_sigma_m = 1e-6;
  // The bridge's modal coordinates at the first two samples are held near the start's
  // (InitialBridgeStateResidual).
  double initial_bridge_sigma_m = 1e-4;
  // Which parameters are free (empty: the smoother, all fixed at their nominal values) and the
  // prior's standard deviation of each log-multiplier.
  std::vector<ModelParameter> calibrated;
  // Of those, the vehicle parameters each crossing has its own value of (ThetaLayout).
  std::vector<ModelParameter> per_crossing;
  ParameterVector prior_sigma = ParameterVector::Constant(0.25);
  double huber_scale = 0.0;  // > 0: Huber loss on the whitened measurement residuals
  int max_iterations = 50;
  // Threads of the residual evaluations and of the profile-likelihood scans (0: the hardware's).
  int num_threads = 0;
  bool profile_std = true;  // the calibrator computes the profile's variances
  // The output-error calibrator's recurrence steps per measurement interval: its Newmark
  // recurrence errs by O(dt^2), which biased E by +0.05% at 1 kHz (docs/calibration.md). The
  // weak formulation (CrossingProblem) supports only 1.
  int substeps = 1;

  bool IsValid(std::string* why) const;
};

// One crossing's initial guess: the filter's states (samples x n, the estimator's coordinates)
// and its profile merged from both axles (x increasing).
struct SmootherStart {
  Eigen::MatrixXd q;
  Eigen::VectorXd profile_x_m, profile_R_m;
};

// One crossing of the problem: its measurements (with their own speed profile), the noise
// covariance of the two car-body channels, and the initial guess.
struct CrossingInput {
  const Crossing* crossing;
  Eigen::Matrix2d measurement_covariance;
  SmootherStart start;
};

// The profile's grid of a smoother or calibrator over these crossings: it covers every axle's
// path. Throws InputError for invalid options or no crossing.
ProfileGrid SmootherGrid(const VbiModel& nominal, const std::vector<CrossingInput>& crossings,
                         const SmootherOptions& options);
// The profile's initial guess on `grid`: at each knot the mean of the starts that reach it (held
// at the ends beyond every start's range).
Eigen::VectorXd StartCoefficients(const ProfileGrid& grid,
                                  const std::vector<CrossingInput>& crossings);
// The gauge's targets (GaugeResidual): the mean and the least-squares slope over the knot index
// of the coefficients `c`.
std::pair<double, double> GaugeTargets(const Eigen::VectorXd& c);

// The batch smoother's least-squares problem over one or several crossings of the same bridge
// by the same vehicle (MODEL.md 9): the states q_k at every sample of every crossing, one
// profile shared by both axles and by every crossing (aligned by x), and the log-multipliers
// theta, shared by all but for the vehicle parameters asked for per crossing (one block laid
// out by ThetaLayout); residuals: measurements, dynamics, roughness, gauge, initial bridge
// states and the parameter prior. Owns its blocks; build, solve and read back are separate
// steps.
class CrossingProblem {
 public:
  CrossingProblem(const VbiModel& nominal, const std::vector<CrossingInput>& crossings,
                  const SmootherOptions& options);
  CrossingProblem(const VbiModel& nominal, const Crossing& crossing,
                  const Eigen::Matrix2d& measurement_covariance, const SmootherOptions& options,
                  const SmootherStart& start)
      : CrossingProblem(nominal, {{&crossing, measurement_covariance, start}}, options) {}
  // Ceres holds pointers into the blocks, theta_ among them: not copyable nor movable.
  CrossingProblem(const CrossingProblem&) = delete;
  CrossingProblem& operator=(const CrossingProblem&) = delete;

  ceres::Problem& problem() { return *problem_; }
  const ProfileGrid& grid() const { return grid_; }
  int num_crossings() const { return static_cast<int>(dynamics_.size()); }
  const CrossingDynamics& dynamics(int crossing = 0) const { return *dynamics_[crossing]; }
  bool calibrating() const { return !options_.calibrated.empty(); }
  const SmootherOptions& options() const { return options_; }

  // The smoother (parameters fixed) by the calibrator's inner solve: with the parameters held
  // the problem is linear in the states and the profile, and this is its least-squares solution
  // from one sparse Cholesky factorization (CHOLMOD, the calibrator's fixed pattern and
  // ordering; reweighted under a robust loss), the profile's variances read from the same
  // factor. What `smooth` runs; Solve() is the reference it is tested against.
  VariableProjectionSummary Smooth(bool verbose = false);
  // The smoother by Ceres' Levenberg-Marquardt with sparse normal Cholesky (SuiteSparse); the
  // summary says whether it converged. With parameters free this is the joint Gauss-Newton
  // iteration, which stalls in the mc-E valley: calibrate with Calibrate().
  ceres::Solver::Summary Solve(bool verbose = false);
  // The calibrator: variable projection over theta (calibrate/variable_projection.h), from the
  // current theta (set_theta). Requires calibrating().
  VariableProjectionSummary Calibrate(bool verbose = false);
  // The calibrator's set-up, which reads no parameter value (theta may be set after): the first
  // Calibrate() does it when it has not been done; done beforehand, it may run in a thread of
  // its own while another problem is solved. Requires calibrating().
  void PrepareCalibration();

  // The whole theta block (layout()); the parameters crossing c uses: CrossingTheta(c).
  const Eigen::VectorXd& theta() const { return theta_; }
  const ThetaLayout& layout() const { return layout_; }
  ParameterVector CrossingTheta(int crossing) const {
    return layout_.Effective(theta_.data(), crossing);
  }
  // The calibrated scalars, in the order of ParameterCovariance().
  std::vector<CalibratedParameter> FreeParameters() const {
    return layout_.Free(options_.calibrated);
  }
  // Starts the calibrator elsewhere than at the nominal values (prior stays at theta = 0): a
  // block of the same layout (another CrossingProblem's theta()).
  void set_theta(const Eigen::VectorXd& theta);
  const Eigen::VectorXd& coefficients() const { return coefficients_; }
  Eigen::VectorXd ProfileAtKnots() const { return grid_.Values(coefficients_); }
  // The standard deviation of the profile's value at every knot at the solution, from the
  // factorized normal equations (marginal over the free parameters after Calibrate();
  // ceres::Covariance gives the same, tested); nothing when it cannot be computed. Given the
  // gauge: the unobservable mean and slope are not in it.
  std::optional<Eigen::VectorXd> ProfileStdAtKnots();
  // The covariance of FreeParameters() at the solution of Calibrate(): the inverse of their
  // reduced information, the Schur complement of the states and profile in J^T J, exactly what
  // ceres::Covariance computes (tested); nothing before Calibrate() or when it is singular.
  std::optional<Eigen::MatrixXd> ParameterCovariance() const;
  const Eigen::MatrixXd& states(int crossing = 0) const { return q_[crossing]; }  // n x samples

 private:
  void AddCrossing(int c, const CrossingInput& input);
  // The profile's value at every knot as a combination of the coefficients.
  std::vector<LinearCombination> KnotValues() const;
  // The inner solver's options from the smoother's: threads, iterations and, when asked, the
  // knots' variances.
  VariableProjectionOptions InnerSolveOptions(bool with_variances) const;

  SmootherOptions options_;
  std::vector<std::unique_ptr<CrossingDynamics>> dynamics_;
  ProfileGrid grid_;
  std::vector<Eigen::MatrixXd> q_;  // per crossing, column k: q_k
  Eigen::VectorXd coefficients_;
  ThetaLayout layout_;
  Eigen::VectorXd theta_;  // layout_.size(); Ceres holds its address: never resized
  std::optional<Eigen::MatrixXd> reduced_information_;  // after Calibrate(), free parameters
  std::optional<Eigen::VectorXd> profile_variance_;     // at the knots
  std::unique_ptr<ceres::Problem> problem_;
  std::unique_ptr<VariableProjection> calibrator_;  // after PrepareCalibration()
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_CROSSING_PROBLEM_H_
