// The output-error problem: its construction, the linearization at a theta (the recurrence
// evaluated, the inner problem factorized and solved) and the points a solver evaluates.

#include "railvbi/calibrate/output_error_problem.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "output_error_linearization.h"
#include "railvbi/calibrate/refined_kinematics.h"
#include "railvbi/calibrate/smoother_grid.h"
#include "railvbi/calibrate/split_recurrence_step.h"
#include "railvbi/calibrate/sweep_qr.h"
#include "railvbi/core/input_error.h"
#include "railvbi/core/parallel_for.h"
#include "railvbi/core/thread_count.h"

namespace railvbi {
namespace {

// The inner problem is taken as singular at a theta (that point refused) when R's smallest
// diagonal is below this fraction of its largest: a few thousand times the double precision's
// rounding, on a problem whose priors span 1e12 in scale (the gauge against the roughness).
constexpr double kRankCut = 1e-13;

}  // namespace

OutputErrorProblem::OutputErrorProblem(const VbiModel& nominal,
                                       const std::vector<CrossingInput>& crossings,
                                       const SmootherOptions& options)
    : options_(options),
      grid_(SmootherGrid(nominal, crossings, options)),
      layout_(static_cast<int>(crossings.size()), options.per_crossing),
      theta_(Eigen::VectorXd::Zero(layout_.size())),
      pool_(3 + ThreadCount(options.num_threads)) {
  for (const CalibratedParameter& p : FreeParameters()) free_.push_back(layout_.Index(p));
  num_coefficients_ = grid_.num_knots();
  substeps_ = options.substeps;
  threads_ = ThreadCount(options.num_threads);
  std::tie(gauge_mean_, gauge_slope_) = GaugeTargets(StartCoefficients(grid_, crossings));
  for (size_t c = 0; c < crossings.size(); ++c) {
    const CrossingInput& input = crossings[c];
    const int N = input.crossing->num_samples();
    if (N < 10) throw InputError("calibrator: a crossing of fewer than 10 samples");
    dynamics_.push_back(
        std::make_unique<CrossingDynamics>(nominal, RefinedKinematics(*input.crossing, substeps_)));
    const CrossingDynamics& dynamics = *dynamics_.back();
    const int steps = dynamics.num_samples();
    n_ = dynamics.num_dofs();
    // The recurrence's rows scaled by their masses, so its Jacobians are of order one.
    VbiMatrices nominal_0;
    dynamics.terms(0).Combine(VbiTerms::Multipliers::Ones(), &nominal_0);
    const Eigen::VectorXd scale = nominal_0.M.diagonal().cwiseInverse();
    std::vector<std::unique_ptr<DynamicsResidual>> residuals;
    for (int j = 1; j + 1 < steps; ++j) {
      residuals.push_back(std::make_unique<DynamicsResidual>(dynamics, j, grid_, scale, layout_,
                                                             static_cast<int>(c)));
    }
    residuals_.push_back(std::move(residuals));
    Eigen::MatrixX2d measured(N, 2);
    measured << input.crossing->yc_dd_mps2.head(N), input.crossing->theta_dd_radps2.head(N);
    measured_.push_back(measured);
    measurement_info_.push_back(input.measurement_covariance.diagonal().cwiseSqrt().cwiseInverse());
    start_q0_.push_back(input.start.q.row(0).transpose());
    // The start's second state one step (not one sample) after the first.
    start_q1_.push_back(start_q0_.back() +
                        (input.start.q.row(1).transpose() - start_q0_.back()) / substeps_);
    measurement_row0_.push_back(measurement_rows_);
    measurement_rows_ += 2 * (N - 2);
    Eigen::VectorXd observed(N - 2);  // a lost sample is no measurement: weight 0
    for (int k = 1; k + 1 < N; ++k) observed(k - 1) = input.crossing->observed(k) ? 1.0 : 0.0;
    sqrt_weights_.push_back(observed);
  }
  nz_ = 2 * n_ * num_crossings() + num_coefficients_;
  rows_ = measurement_rows_ + (num_coefficients_ - 2) + 2 + 2 * (n_ - 2) * num_crossings();
  // A state is coupled at a step when its residual's terms can couple it (DynamicsResidual::
  // coupled(): their patterns, which theta does not change). The measurements read the car body.
  for (int c = 0; c < num_crossings(); ++c) {
    const size_t num_steps = residuals_[c].size();
    std::vector<size_t> first(n_, num_steps), until(n_, 0);
    for (size_t k = num_steps; k-- > 0;)
      for (const int i : residuals_[c][k]->coupled()) first[i] = k;
    for (size_t k = 0; k < num_steps; ++k)
      for (const int i : residuals_[c][k]->coupled()) until[i] = k + 1;
    first[0] = first[1] = 0;
    until[0] = until[1] = num_steps + 1;
    first_coupled_.push_back(std::move(first));
    coupled_until_.push_back(std::move(until));
  }
  // (One crossing's sweep, and the joint one, stack every row of A: they lack rows at a stage
  // only where A itself is rank deficient. Each crossing's own sweep sees only its own rows.)
  factorization_ = num_crossings() == 1                            ? InnerFactorization::kSweep
                   : !SweepsHaveTheRows() || JointSweepIsCheaper() ? InnerFactorization::kJointSweep
                                                                   : InnerFactorization::kSweep;
  OrderRows();
}

OutputErrorProblem::~OutputErrorProblem() = default;

void OutputErrorProblem::set_theta(const Eigen::VectorXd& theta) {
  CHECK_EQ(theta.size(), theta_.size()) << "set_theta: another layout";
  theta_ = theta;
  DropSolution();
}

void OutputErrorProblem::DropSolution() {
  prepared_ = nullptr;
  trial_.reset();
  at_.reset();
}

bool OutputErrorProblem::EvaluateSteps(const Eigen::VectorXd& theta, int threads,
                                       Linearization* lin, StepTerms* terms) const {
  Linearization& L = *lin;
  const int C = num_crossings();
  const int parts = std::max(1, threads / C);
  L.steps.resize(C);
  terms->J_knots.resize(C);
  terms->r0.resize(C);
  for (int c = 0; c < C; ++c) {
    const size_t num_steps = residuals_[c].size();
    L.steps[c].resize(num_steps);
    terms->J_knots[c].resize(num_steps);
    terms->r0[c].resize(num_steps);
  }
  // Every step's recurrence (its Jacobians do not depend on the states: the model is linear in
  // them), with what the profile and the rest add at zero states; each crossing's steps in
  // `parts` pieces side by side.
  std::vector<char> evaluated(C * parts, 1);
  ParallelFor(C * parts, threads, [&](int task) {
    const int c = task / parts, part = task % parts;
    const size_t num_steps = residuals_[c].size();
    DynamicsResidual::Recurrence recurrence;
    for (size_t k = num_steps * part / parts; k < num_steps * (part + 1) / parts; ++k) {
      const DynamicsResidual& residual = *residuals_[c][k];
      // A residual that cannot be evaluated makes theta unusable (a rejected step), not a crash.
      if (!residual.EvaluateRecurrence(theta.data(), &recurrence)) {
        evaluated[task] = 0;
        return;
      }
      L.steps[c][k] =
          SplitRecurrenceStep(residual.coupled(), recurrence.blocks, recurrence.diagonals);
      terms->J_knots[c][k] = std::move(recurrence.J_knots);
      terms->r0[c][k] = std::move(recurrence.rest);
    }
  });
  return std::find(evaluated.begin(), evaluated.end(), 0) == evaluated.end();
}

std::unique_ptr<OutputErrorProblem::Linearization> OutputErrorProblem::Linearize(
    const Eigen::VectorXd& theta, bool sensitivity, int threads) const {
  ++linearizations_;
  auto lin = std::make_unique<Linearization>(&pool_);
  Linearization& L = *lin;
  L.theta = theta;
  L.threads = threads;
  StepTerms terms;
  if (!EvaluateSteps(theta, threads, &L, &terms)) return nullptr;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(rows_);
  // Each crossing's stages; the first's sweep (or the joint one) carries the gauge.
  const int C = num_crossings();
  std::vector<std::vector<SweepQR::Stage>> parts(C);
  for (int c = 0; c < C; ++c) parts[c] = CrossingStages(c, terms, threads, L, &b);
  const bool joint = factorization_ == InnerFactorization::kJointSweep || C == 1;
  std::vector<std::unique_ptr<SweepQR>> sweeps;
  for (int c = 0; c < (joint ? 1 : C); ++c) {
    sweeps.push_back(std::make_unique<SweepQR>(groups_[c].columns.size()));
    for (size_t s = 0; s < parts[c].size(); ++s) {
      std::vector<SweepQR::Stage> side;
      for (int p = joint ? 0 : c; p < (joint ? C : c + 1); ++p)
        side.push_back(std::move(parts[p][s]));
      if (c == 0) side.push_back(gauge_stages_[s]);
      sweeps.back()->AddStage(SweepQR::SideBySide(std::move(side)));
    }
  }
  if (joint) {
    L.sweep = std::move(sweeps.front());
  } else {
    L.qr.Start(nz_, groups_, std::move(sweeps), &pool_);
  }
  AddPriorRows(&L, &b);
  if (!(L.sweep ? L.sweep->Factorize() : L.qr.Factorize(threads))) return nullptr;
  const Eigen::VectorXd diagonal = L.AbsDiagonal();
  if (!(diagonal.minCoeff() > kRankCut * diagonal.maxCoeff())) return nullptr;
  // z = R^-1 (Q^T b)_1 and the residual A z - b = -Q [0; (Q^T b)_2].
  Eigen::MatrixXd y = b;
  if (L.sweep) L.b = std::move(b);
  L.ApplyQTranspose(y);
  L.z = L.SolveR(y.topRows(nz_));
  y.topRows(nz_).setZero();
  L.ApplyQ(y);
  L.residual = -y;
  double prior = 0.0;
  for (const int i : free_) {
    const double e = theta(i) / options_.prior_sigma(i % kNumModelParameters);
    prior += e * e;
  }
  L.cost = 0.5 * (L.residual.squaredNorm() + prior);
  if (!std::isfinite(L.cost)) return nullptr;
  if (sensitivity && !AddSensitivity(&L)) return nullptr;
  return lin;
}

Eigen::Index OutputErrorProblem::LargestSweepFrontier() const {
  CHECK(at_) << "LargestSweepFrontier before a solve";
  if (at_->sweep) return at_->sweep->LargestFrontier();
  Eigen::Index largest = 0;
  for (int g = 0; g < at_->qr.num_groups() && factorization_ == InnerFactorization::kSweep; ++g)
    largest = std::max(largest, at_->qr.GroupSweep(g).LargestFrontier());
  return largest;
}

Eigen::VectorXd OutputErrorProblem::coefficients() const {
  CHECK(at_) << "the profile before a solve";
  return at_->z.head(num_coefficients_).reverse();
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> OutputErrorProblem::StartStates(int crossing) const {
  CHECK(at_) << "the start states before a solve";
  return {at_->z.segment(QIndex(crossing, 0), n_), at_->z.segment(QIndex(crossing, 1), n_)};
}

std::optional<double> OutputErrorProblem::CostAt(const Eigen::VectorXd& theta) {
  std::unique_ptr<Linearization> lin = Linearize(theta, true, threads_);
  if (!lin) return std::nullopt;
  DropSolution();
  theta_ = theta;
  at_ = std::move(lin);
  prepared_ = at_.get();
  return at_->cost;
}

bool OutputErrorProblem::PrepareEvaluation(const Eigen::VectorXd& theta, bool sensitivity) {
  CHECK_EQ(theta.size(), theta_.size()) << "PrepareEvaluation: another layout";
  Linearization* point = nullptr;
  if (at_ && at_->theta == theta) {
    point = at_.get();
  } else if (trial_ && trial_->theta == theta) {
    point = trial_.get();
  } else {
    trial_ = Linearize(theta, sensitivity, threads_);
    point = trial_.get();
  }
  prepared_ = nullptr;
  if (point == nullptr || (sensitivity && !AddSensitivity(point))) return false;
  if (sensitivity && point == trial_.get()) {
    at_ = std::move(trial_);
    theta_ = theta;
  }
  prepared_ = point;
  return true;
}

bool OutputErrorProblem::has_solution() const {
  return at_ != nullptr && (free_.empty() || at_->reduced_jacobian.size() > 0);
}

bool OutputErrorProblem::IsPrepared(const Eigen::VectorXd& theta, bool sensitivity) const {
  return prepared_ != nullptr && prepared_->theta == theta &&
         (!sensitivity || free_.empty() || prepared_->reduced_jacobian.size() > 0);
}

void OutputErrorProblem::PreparedResiduals(double* residuals, double* jacobian) const {
  CHECK(prepared_) << "PreparedResiduals before PrepareEvaluation";
  const Linearization& L = *prepared_;
  const Eigen::Index p = static_cast<Eigen::Index>(free_.size());
  Eigen::Map<Eigen::VectorXd> r(residuals, rows_ + p);
  r.head(rows_) = L.residual;
  for (Eigen::Index j = 0; j < p; ++j)
    r(rows_ + j) = L.theta(free_[j]) / options_.prior_sigma(free_[j] % kNumModelParameters);
  if (jacobian == nullptr) return;
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
      jacobian, rows_ + p, layout_.size());
  J.setZero();
  for (Eigen::Index j = 0; j < p; ++j) {
    J.col(free_[j]).head(rows_) = L.reduced_jacobian.col(j);
    J(rows_ + j, free_[j]) = 1.0 / options_.prior_sigma(free_[j] % kNumModelParameters);
  }
}

double OutputErrorProblem::cost() const {
  CHECK(at_) << "the cost before a solve";
  return at_->cost;
}

}  // namespace railvbi
