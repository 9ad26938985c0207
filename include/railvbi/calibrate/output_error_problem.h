#ifndef RAILVBI_CALIBRATE_OUTPUT_ERROR_PROBLEM_H_
#define RAILVBI_CALIBRATE_OUTPUT_ERROR_PROBLEM_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "railvbi/calibrate/crossing_dynamics.h"
#include "railvbi/calibrate/crossing_input.h"
#include "railvbi/calibrate/dynamics_residual.h"
#include "railvbi/calibrate/grouped_qr.h"
#include "railvbi/calibrate/model_parameters.h"
#include "railvbi/calibrate/profile_grid.h"
#include "railvbi/calibrate/smoother_options.h"
#include "railvbi/calibrate/spectrum_prior.h"
#include "railvbi/calibrate/theta_layout.h"
#include "railvbi/core/matrix_pool.h"

namespace railvbi {

// The calibrator in output-error (strong-constraint) form (docs/calibration.md). The states are
// not unknowns: every crossing's states are the model's exact response (the Newmark recurrence
// of CrossingDynamics solved forward, r_k = 0, at SmootherOptions::substeps steps per sample
// interval) from its first two steps' states, so for given
// parameters theta the car-body accelerations are an affine function of z = (each crossing's
// q_0 and q_1, the profile's B-spline coefficients). The inner problem, min over z of the
// whitened measurement residuals and the priors on z (roughness, gauge, the bridge at its start
// state), is a linear least-squares problem solved by Householder QR (no normal equations: the
// gauge and the priors span 1e12 in scale), swept over the crossings' stages (SweepQR,
// InnerFactorization). theta
// takes Ceres' Levenberg-Marquardt steps on the reduced cost (SolveParameters,
// parameter_solver.h: variable projection, Kaufman's Jacobian from the sensitivity recursion of
// the states to theta), under the Gaussian prior of SmootherOptions.
class OutputErrorProblem {
 public:
  // The inner problem's factorization, both exact: each crossing by SweepQR over the crossing
  // cut into stages (multiple shooting: its work grows with the length), with
  // several crossings a GroupedQR, one group per crossing, whose stacked triangles are dense over
  // the knots (their work grows with the cube of the profile's length); or one SweepQR over the
  // track for every crossing (kJointSweep): the crossings cut into stages at the same track
  // positions, each stage every crossing's rows side by side on their states and the knots
  // there, so the work grows linearly with the length and, per stage, with about the cube of the
  // number of crossings. With one crossing the two sweeps are the same. The constructor takes the
  // sweep for one crossing; for several the joint one when JointSweepIsCheaper or a crossing's
  // own sweep would be short of rows (SweepsHaveTheRows), each crossing's own otherwise.
  enum class InnerFactorization { kSweep, kJointSweep };
  void set_factorization(InnerFactorization factorization);
  InnerFactorization factorization() const { return factorization_; }

  OutputErrorProblem(const VbiModel& nominal, const std::vector<CrossingInput>& crossings,
                     const SmootherOptions& options);
  ~OutputErrorProblem();
  OutputErrorProblem(const OutputErrorProblem&) = delete;
  OutputErrorProblem& operator=(const OutputErrorProblem&) = delete;

  // The cost (half the squared whitened residuals and priors) at `theta` with z solved for; the
  // problem's solution becomes theta's. Nothing when the inner problem cannot be solved.
  std::optional<double> CostAt(const Eigen::VectorXd& theta);
  // The point a solver of theta evaluates (SolveParameters: Ceres, through LinearizationCallback
  // and ProjectedCostFunction): the inner problem solved at `theta` and, with `sensitivity`, its
  // reduced Jacobian, the point already solved there reused. A point with its sensitivity becomes
  // the solution (theta(); Ceres asks for Jacobians only at the points it accepts), one without
  // stays a trial beside it. False when the inner problem cannot be solved at `theta`.
  bool PrepareEvaluation(const Eigen::VectorXd& theta, bool sensitivity);
  // Whether the problem holds a solution (a solved point with its sensitivity).
  bool has_solution() const;
  // Whether the prepared point is `theta`'s (with its sensitivity, when asked).
  bool IsPrepared(const Eigen::VectorXd& theta, bool sensitivity) const;
  // The reduced problem at the prepared point as a general least-squares solver sees it: the
  // inner problem's residuals followed by the free parameters' prior rows (theta_i /
  // prior_sigma_i), whose half squared norm is the cost (num_projected_residuals()), and, when
  // `jacobian` is given, Kaufman's Jacobian in the whole of theta (row-major,
  // num_projected_residuals() x layout().size(), zero in the columns of the fixed entries).
  void PreparedResiduals(double* residuals, double* jacobian) const;

  const ThetaLayout& layout() const { return layout_; }
  const Eigen::VectorXd& theta() const { return theta_; }
  void set_theta(const Eigen::VectorXd& theta);
  ParameterVector CrossingTheta(int crossing) const {
    return layout_.Effective(theta_.data(), crossing);
  }
  std::vector<CalibratedParameter> FreeParameters() const {
    return layout_.Free(options_.calibrated);
  }
  int num_crossings() const { return static_cast<int>(dynamics_.size()); }
  const ProfileGrid& grid() const { return grid_; }
  Eigen::VectorXd ProfileAtKnots() const { return grid_.Values(coefficients()); }
  // The solution's inner unknowns: the profile's B-spline coefficients (knot order) and
  // crossing's states at its first two steps.
  Eigen::VectorXd ProfileCoefficients() const { return coefficients(); }
  std::pair<Eigen::VectorXd, Eigen::VectorXd> StartStates(int crossing) const;
  // The profile's standard deviation at every knot, marginal over the free parameters.
  Eigen::VectorXd ProfileStdAtKnots() const;
  // The profile at the solution's theta under the track spectrum's prior of `shape`
  // (SpectrumPriorRows on the knot values) in place of the roughness prior, its level Av
  // estimated from the data (FindSpectrumLevel): the knot values and their stds,
  // marginal over the free parameters, relative to the profile's least-squares line over the
  // knots in [reference_x0_m, reference_x1_m] (the profile's level and slope are not in the
  // car body's accelerations). Nothing when the posterior cannot be factorized.
  struct SpectrumProfile {
    Eigen::VectorXd values_m, std_m;
    double Av = 0.0;
    bool Av_at_bound = false;
  };
  std::optional<SpectrumProfile> ProfileUnderSpectrumPrior(const SpectrumShape& shape,
                                                           double reference_x0_m,
                                                           double reference_x1_m) const;
  // The gradient of the cost in the free parameters at the solution, D^T r plus the prior's
  // (exact for the projected cost: the part Kaufman's Jacobian drops is orthogonal to r).
  Eigen::VectorXd ReducedGradient() const;
  // The covariance of FreeParameters(): the inverse of the reduced information with the prior.
  std::optional<Eigen::MatrixXd> ParameterCovariance() const;
  // The profile likelihood's building block: the cost minimized over the other free parameters
  // (and z) with free parameter j held at the solution's value + `offset` (a log-multiplier),
  // by Gauss-Newton steps from the covariance's prediction of the others until the predicted
  // decrease is below 0.02 (which is then subtracted). Reads the solution without changing it,
  // so calls may run concurrently. Nothing when the inner problem cannot be solved.
  std::optional<double> ProfiledCost(int j, double offset) const;
  // How much the roughness prior binds at the solution: the mean square of its rows, the
  // coefficients' second differences over roughness_sigma_m (about 0.01 on the default job; near
  // 1 when the prior is as tight as the track's own roughness). Profiling the profile out under a
  // prior that binds biases the parameters, by a share of the log-determinant's gradient that
  // grows with this (docs/calibration.md, The profile prior's scale).
  double RoughnessMeanSquare() const;
  // The cost at the solution (the profile's reference).
  double cost() const;
  int num_projected_residuals() const { return static_cast<int>(rows_ + free_.size()); }
  // Per crossing the whitened car-body residuals ((samples - 2) x 2) at the solution, with
  // the samples' weights (set_measurement_weights) in them.
  std::vector<Eigen::MatrixX2d> WhitenedMeasurementResiduals() const;
  // Per crossing and sample (its rows as WhitenedMeasurementResiduals', samples - 2 of them) a
  // weight in [0, 1] on both car-body channels' squared residuals: the robust loss's reweighting
  // (ReweightForHuber). 1, or 0 at a lost sample (Crossing::missing), until set; setting them
  // drops the solution.
  void set_measurement_weights(const std::vector<Eigen::VectorXd>& weights);
  // The weights (not their square roots), as set.
  std::vector<Eigen::VectorXd> measurement_weights() const;
  // Huber's weights at the solution, min(1, scale / |r_k|) for each sample's pair of whitened
  // residuals r_k (their weights taken out), set as the problem's; lost samples stay at 0.
  // Returns the largest change of a weight and, in *downweighted, the number of samples it put
  // below full weight (lost ones not counted).
  double ReweightForHuber(double scale, int* downweighted);
  // What the inner fit at the solution leaves of `draws` draws of white unit noise on every
  // residual (seeded: the same every time), in the same shape: AssessModelFit's null draws.
  std::vector<std::vector<Eigen::MatrixX2d>> NullResiduals(int draws) const;
  // At the solution, the most columns the inner factorization's sweep carried from one stage back
  // to the one before (its frontier: the crossings' states under the axles and the knots between
  // them, whatever the bridge's length); with each crossing's own sweep the largest of theirs.
  Eigen::Index LargestSweepFrontier() const;
  int num_residuals() const { return static_cast<int>(rows_); }
  // How many times the inner problem has been solved (each theta's linearization), for tests
  // and benchmarks of the solvers' reuse of a point.
  int linearizations() const { return linearizations_.load(); }
  int num_unknowns() const { return static_cast<int>(nz_); }

 private:
  struct Linearization;
  // Forgets every solved point (at_, trial_, prepared_).
  void DropSolution();
  // The gradient (D^T r plus the prior's) and the information (D^T D plus the prior's) of the
  // free parameters at a linearization with its sensitivity.
  Eigen::VectorXd GradientAt(const Linearization& L) const;
  Eigen::MatrixXd InformationAt(const Linearization& L) const;
  // The measurement rows of a residual vector, per crossing.
  std::vector<Eigen::MatrixX2d> MeasurementRows(const Eigen::VectorXd& residual) const;
  // Solves the inner problem at `theta`; with `sensitivity` also the reduced Jacobian of the
  // free parameters; the crossings' passes on up to `threads` threads. Nothing when the inner
  // problem is singular.
  std::unique_ptr<Linearization> Linearize(const Eigen::VectorXd& theta, bool sensitivity,
                                           int threads) const;
  // The reduced Jacobian of the free parameters at a solved linearization (once).
  // False when a residual cannot be evaluated (the point is then unusable).
  bool AddSensitivity(Linearization* lin) const;
  Eigen::VectorXd coefficients() const;
  // The knot values as a linear map of the coefficients (knots x coefficients).
  Eigen::MatrixXd ValuesOfCoefficients() const;
  // z's layout: the profile's coefficients backwards in x, then each crossing's first two states
  // (a measurement row then starts at the last knot the axles have reached: the stacked
  // triangles of several crossings' own sweeps are staircases).
  Eigen::Index KnotColumn(int knot) const { return num_coefficients_ - 1 - knot; }
  Eigen::Index QIndex(int crossing, int sample) const {
    return num_coefficients_ + 2 * n_ * crossing + n_ * sample;
  }
  // Whether every crossing's sweep has at each stage at least as many rows of its own as columns
  // first read there (then SweepQR::Factorize cannot fail for want of rows). A crossing after
  // the first has only its measurements for its knots, two rows per sample: a low sample rate at
  // a high speed (more knots passed per sample than two) leaves it short, and the joint sweep,
  // which takes every crossing's rows together, is used instead.
  bool SweepsHaveTheRows() const;
  // Per crossing its sweep stages' first steps, then its number of steps: kSweepStageSamples
  // samples each; for the joint sweep the first crossing's so, and every other crossing's cut
  // where its axles reach the knot the first crossing's had reached there.
  std::vector<std::vector<size_t>> SweepStageBegins(InnerFactorization factorization) const;
  // Per crossing and stage of `begins` the knots its steps read, sorted.
  std::vector<std::vector<std::vector<int>>> StageKnots(
      const std::vector<std::vector<size_t>>& begins) const;
  // Whether the joint sweep's estimated work per factorization (its stages' dense QRs) is below
  // the stacked triangles' (kJointSweepWorkRatio).
  bool JointSweepIsCheaper() const;
  // Sets groups_, row_position_, sweep_column_, group_row0_, stage_begin_, stage_knots_ and
  // gauge_stages_ (the rows' structure does not depend on theta).
  void OrderRows();
  // OrderRows' two layouts: the joint sweep's one group on all of z; a group per crossing (the
  // factorization's groups, GroupedQR: its rows, its start states' prior, the first's also the
  // roughness and gauge rows; on the knots it reads, the first's all, and its own start states),
  // each its own sweep.
  void OrderRowsInOneSweep();
  void OrderRowsInEachCrossingsSweep();
  // Linearize's pieces: every step's recurrence and what the passes read of it (false when a
  // residual cannot be evaluated); the measurement rows and b's by the sweep's stages; the priors'
  // rows.
  struct StepTerms;
  bool EvaluateSteps(const Eigen::VectorXd& theta, int threads, Linearization* lin,
                     StepTerms* terms) const;
  // A crossing's part of each sweep stage (its own states, its start states and knots; z's
  // columns numbered as its sweep's), and the gauge's part, in the first crossing's sweep (or
  // the joint one): its two running sums over the knots (each added at the first of
  // `knots_read`'s stages that reads it, the knots none reads at the first) and, at the last
  // stage, its two rows (it does not depend on theta: formed by OrderRows).
  std::vector<SweepQR::Stage> CrossingStages(int crossing, const StepTerms& terms, int threads,
                                             const Linearization& lin, Eigen::VectorXd* b) const;
  // CrossingStages' pieces: b's measurement rows (a pass at zero z); per state first coupled
  // after the crossing's start, the map from its start states to its values at the first two
  // steps of the stage it enters (it vibrates freely until then); one stage's rows and
  // transition.
  void AddMeasurementRhs(int crossing, const StepTerms& terms, const Linearization& lin,
                         Eigen::VectorXd* b) const;
  std::vector<Eigen::Matrix2d> FreeVibrationMaps(int crossing, const Linearization& lin) const;
  SweepQR::Stage CrossingStage(int crossing, int stage, const StepTerms& terms,
                               const Linearization& lin,
                               const std::vector<Eigen::Matrix2d>& free_map) const;
  std::vector<SweepQR::Stage> GaugeStages(const std::vector<std::vector<int>>& knots_read) const;
  void AddPriorRows(Linearization* lin, Eigen::VectorXd* b) const;
  // The priors' rows in Linearize's order (after the measurements'): the roughness rows (one per
  // interior knot), the gauge's two, the bridge's start states' (per crossing); each its
  // crossing (the group it belongs to), its entries on z and its right-hand side.
  struct PriorRow {
    int crossing = 0;
    std::vector<std::pair<Eigen::Index, double>> entries;
    double rhs = 0.0;
  };
  std::vector<PriorRow> PriorRows() const;
  // ProfileUnderSpectrumPrior's posterior of the coefficients: with a single sweep (one crossing's
  // or the joint one), by the sweep solved again under the spectrum prior at each level of the
  // search; otherwise (several crossings' sweeps, their triangles stacked) from the
  // inner problem's R reduced to the coefficients' dense information. G: the prior's rows, V:
  // the knot values' map, both on the coefficients.
  struct SpectrumPosteriorOfCoefficients;
  std::optional<SpectrumPosteriorOfCoefficients> SpectrumPosteriorDense(
      const Eigen::SparseMatrix<double>& G, const Eigen::SparseMatrix<double>& V) const;
  std::optional<SpectrumPosteriorOfCoefficients> SpectrumPosteriorBySweep(
      const Eigen::SparseMatrix<double>& G, const Eigen::SparseMatrix<double>& V) const;
  // Row `row` (Linearize's number) with `entries` on z added to crossing's sweep.
  void AddSweepRow(Eigen::Index row, int crossing,
                   std::vector<std::pair<Eigen::Index, double>> entries, SweepQR* sweep) const;
  // The number (Linearize's order) of crossing's measurement row of `channel` at the sample that
  // step + 1 is.
  Eigen::Index MeasurementRow(int crossing, size_t step, int channel) const;
  // A measurement row's right-hand side: crossing's sample (1 .. samples - 2) and channel,
  // weighted and whitened, less what the states' response at zero z (phi) gives there.
  double MeasurementRhs(int crossing, int sample, int channel, double phi_second_difference) const;
  // The gauge's two rows (the coefficients' mean and slope, over gauge_sigma_m): per knot (by
  // index) its two coefficients, and the rows' right-hand sides.
  void GaugeRows(Eigen::MatrixX2d* coefficients, Eigen::Vector2d* targets) const;

  SmootherOptions options_;
  ProfileGrid grid_;
  ThetaLayout layout_;
  Eigen::VectorXd theta_;
  std::vector<int> free_;  // indices of the free entries of theta
  std::vector<std::unique_ptr<CrossingDynamics>> dynamics_;
  // Per crossing, step j = 1 .. (its steps - 2); measured sample k is step k * substeps.
  std::vector<std::vector<std::unique_ptr<DynamicsResidual>>> residuals_;
  std::vector<Eigen::MatrixX2d> measured_;
  std::vector<Eigen::Vector2d> measurement_info_;
  std::vector<Eigen::VectorXd> sqrt_weights_;         // per crossing, per interior sample
  std::vector<Eigen::VectorXd> start_q0_, start_q1_;  // the bridge's start states
  // Per crossing and state its first coupled step and one past its last (the car body: 0 and
  // past the end): a span's modes matter from when the first axle couples them until no later
  // step does (then they are free vibrations no measurement reads).
  std::vector<std::vector<size_t>> first_coupled_, coupled_until_;
  double gauge_mean_ = 0.0, gauge_slope_ = 0.0;
  int n_ = 0;
  int substeps_ = 1;
  int threads_ = 1;  // ThreadCount(options.num_threads)
  InnerFactorization factorization_ = InnerFactorization::kSweep;
  int num_coefficients_ = 0;
  Eigen::Index nz_ = 0, rows_ = 0, measurement_rows_ = 0;
  std::vector<Eigen::Index> measurement_row0_;  // each crossing's first, in Linearize's order
  // The factorization's groups, and per row (by its index in Linearize's order) its place in the
  // whole row layout (the groups' rows one group after another).
  std::vector<GroupedQR::Group> groups_;
  std::vector<Eigen::Index> row_position_;
  // The sweeps: per crossing, z's column -> its sweep's (-1: not read), and its group's first
  // row in the row layout.
  std::vector<std::vector<Eigen::Index>> sweep_column_;
  std::vector<Eigen::Index> group_row0_;
  // Per crossing its stages' first steps (SweepStageBegins) and per stage the knots its steps
  // read, sorted.
  std::vector<std::vector<size_t>> stage_begin_;
  std::vector<std::vector<std::vector<int>>> stage_knots_;
  std::vector<SweepQR::Stage> gauge_stages_;  // GaugeStages, per stage
  // The stacked triangles' matrices of several crossings' own sweeps (GroupedQR), reused: as many
  // as are alive at once (the solution, a trial, the one replacing it) and the scans' (one per
  // thread). Before at_, which returns its matrix to it when destroyed.
  mutable MatrixPool pool_;
  mutable std::atomic<int> linearizations_{0};
  std::unique_ptr<Linearization> at_;  // the solution at theta_ (with its sensitivity)
  std::unique_ptr<Linearization> trial_;  // a solver's trial point, not (yet) accepted
  const Linearization* prepared_ = nullptr;  // PrepareEvaluation's point: at_, trial_ or none
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_OUTPUT_ERROR_PROBLEM_H_
