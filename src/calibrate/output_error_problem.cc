#include "railvbi/calibrate/output_error_problem.h"

#include <glog/logging.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <mutex>
#include <numeric>
#include <random>

#include "railvbi/calibrate/refined_kinematics.h"
#include "railvbi/calibrate/smoother_grid.h"
#include "railvbi/calibrate/split_recurrence_step.h"
#include "railvbi/calibrate/sweep_qr.h"
#include "railvbi/core/input_error.h"
#include "railvbi/core/parallel_for.h"
#include "railvbi/core/thread_count.h"
#include "railvbi/core/triangular_gram.h"

namespace railvbi {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// ProfiledCost stops re-minimizing when a Gauss-Newton step would lower the cost by less than
// this, and subtracts that predicted decrease: the estimate's error is a fraction of it, far
// below the profile likelihood's thresholds (0.5 and 1.92).
constexpr double kProfiledCostTolerance = 2e-2;

// The sweeps' stages, in samples: long enough that a stage's rows
// outnumber the frontier it adds to, short enough that its pass carries few knots.
constexpr int kSweepStageSamples = 64;

// JointSweepIsCheaper's estimates of the two factorizations' work are in this ratio where the
// two calibrations measured equally fast (ten crossings on 2 spans: 7.92 s and 7.91 s, the fine
// problem's estimates 8.7e8 and 5.8e8: the joint stages' dense QRs do more flops per second than
// the stacked triangles' staircase); the joint sweep is taken below it.
constexpr double kJointSweepWorkRatio = 1.5;

// A crossing's steps cut into the sweep's stages of kSweepStageSamples samples each, the last one
// up to twice that (a short last stage could have fewer rows than the columns it is first to
// read): each stage's first step, then the number of steps.
std::vector<size_t> UniformStages(size_t num_steps, int substeps) {
  const size_t length = static_cast<size_t>(kSweepStageSamples) * substeps;
  const size_t count = std::max<size_t>(1, num_steps / length);
  std::vector<size_t> begin(count + 1, num_steps);
  for (size_t s = 0; s < count; ++s) begin[s] = s * length;
  return begin;
}

// The stage (of `begin`'s) that holds step k: the last one beginning at or before it (stages may
// be empty).
int StageOf(const std::vector<size_t>& begin, size_t k) {
  const int s =
      static_cast<int>(std::upper_bound(begin.begin(), begin.end(), k) - begin.begin()) - 1;
  return std::clamp(s, 0, static_cast<int>(begin.size()) - 2);
}

}  // namespace

// The inner problem at one theta: A z = b in least squares, its QR, the solution and, with the
// sensitivity, the reduced Jacobian of the free parameters.
// Its columns are in z's order (KnotColumn, QIndex); its rows in the factorization's layout
// (row_position_: GroupedQR's, its groups' rows in staircase order or, for the sweeps, in
// Linearize's own).
struct OutputErrorProblem::Linearization {
  explicit Linearization(MatrixPool* from) : pool(from) {}
  ~Linearization() { qr.Release(pool); }
  Linearization(const Linearization&) = delete;
  Linearization& operator=(const Linearization&) = delete;

  // The factorization, either one.
  Eigen::VectorXd AbsDiagonal() const { return sweep ? sweep->AbsDiagonal() : qr.AbsDiagonal(); }
  void ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const {
    sweep ? sweep->ApplyQTranspose(x) : qr.ApplyQTranspose(x);
  }
  void ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const { sweep ? sweep->ApplyQ(x) : qr.ApplyQ(x); }
  // R^-1 y for y the first nz rows of Q^T b (R's coordinates, in the factorization's order): the
  // solution, in z's order.
  Eigen::MatrixXd SolveR(const Eigen::MatrixXd& y) const {
    if (sweep) return sweep->SolveR(y);
    return qr.RBlock().triangularView<Eigen::Upper>().solve(y);
  }
  // R (upper triangular, R^T R = A^T A, zero below the diagonal) in z's order; formed once, by
  // the first caller (safe from concurrent ones).
  const Eigen::MatrixXd& UpperR() const {
    std::call_once(upper_r_formed, [this] {
      upper_r =
          sweep ? sweep->UpperR() : Eigen::MatrixXd(qr.RBlock().triangularView<Eigen::Upper>());
    });
    return upper_r;
  }

  MatrixPool* pool;  // the problem's: the factor's matrix comes from it and goes back to it
  Eigen::VectorXd theta;
  GroupedQR qr;
  // Instead of qr: one crossing's sweep, or the joint one (InnerFactorization::kJointSweep).
  std::unique_ptr<SweepQR> sweep;
  mutable std::once_flag upper_r_formed;
  mutable Eigen::MatrixXd upper_r;
  // A single sweep only (the spectrum prior solves it again): the right-hand side, in the
  // row layout.
  Eigen::VectorXd b;
  Eigen::VectorXd z;
  Eigen::VectorXd residual;  // A z - b
  double cost = 0.0;         // 0.5 |residual|^2 + the parameters' prior
  // Per crossing and step, the recurrence solved for q_{k+1} (it depends on theta only):
  // q_{k+1} = T_previous q_{k-1} + T_current q_k - J_next^-1 (the rest), in its coupled blocks.
  std::vector<std::vector<SplitRecurrenceStep>> steps;
  int threads = 1;  // for the crossings' passes (Linearize's and the sensitivity's)
  // With the sensitivity: D = P_perp E (rows x free) and X = (A^T A)^-1 A^T E (nz x free), E =
  // d residual / d theta at fixed z (kept for a single sweep only, as b).
  Eigen::MatrixXd sensitivity, reduced_jacobian, coupling;
};

OutputErrorProblem::OutputErrorProblem(const VbiModel& nominal,
                                       const std::vector<CrossingInput>& crossings,
                                       const SmootherOptions& options)
    : options_(options),
      grid_(SmootherGrid(nominal, crossings, options)),
      layout_(static_cast<int>(crossings.size()), options.per_crossing),
      theta_(Eigen::VectorXd::Zero(layout_.size())),
      pool_((crossings.size() > 1 ? crossings.size() + 1 : 1) *
            (3 + ThreadCount(options.num_threads))) {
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

std::vector<std::vector<size_t>> OutputErrorProblem::SweepStageBegins(
    InnerFactorization factorization) const {
  std::vector<std::vector<size_t>> begins;
  for (int c = 0; c < num_crossings(); ++c)
    begins.push_back(UniformStages(residuals_[c].size(), substeps_));
  if (factorization != InnerFactorization::kJointSweep) return begins;
  // The knot the axles have reached by each step (the largest read so far).
  const auto reached = [&](int c) {
    std::vector<int> out;
    int knot = -1;
    for (const auto& residual : residuals_[c]) {
      for (const int k : residual->knots()) knot = std::max(knot, k);
      out.push_back(knot);
    }
    return out;
  };
  const std::vector<int> reached_0 = reached(0);
  const std::vector<size_t>& begin_0 = begins[0];
  for (int c = 1; c < num_crossings(); ++c) {
    const std::vector<int> reached_c = reached(c);
    std::vector<size_t>& begin = begins[c];
    begin.assign(begin_0.size(), reached_c.size());
    begin[0] = 0;
    for (size_t s = 1; s + 1 < begin_0.size(); ++s) {
      begin[s] = std::lower_bound(reached_c.begin(), reached_c.end(), reached_0[begin_0[s]]) -
                 reached_c.begin();
    }
  }
  return begins;
}

std::vector<std::vector<std::vector<int>>> OutputErrorProblem::StageKnots(
    const std::vector<std::vector<size_t>>& begins) const {
  std::vector<std::vector<std::vector<int>>> out(num_crossings());
  for (int c = 0; c < num_crossings(); ++c) {
    const std::vector<size_t>& begin = begins[c];
    for (size_t s = 0; s + 1 < begin.size(); ++s) {
      std::vector<int>& knots = out[c].emplace_back();
      for (size_t k = begin[s]; k < begin[s + 1]; ++k) {
        const std::vector<int>& read = residuals_[c][k]->knots();
        knots.insert(knots.end(), read.begin(), read.end());
      }
      std::sort(knots.begin(), knots.end());
      knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
    }
  }
  return out;
}

bool OutputErrorProblem::JointSweepIsCheaper() const {
  // A factorization's work, roughly: a joint stage is a dense QR of its width (every crossing's
  // state there and the knots alive at it: read at it, or before and after it) by its height
  // (the frontier, as wide, and each crossing's block reduced to what it reads), height x width^2;
  // the stacked triangles' QR about C K^3 (each dense over the knots).
  const std::vector<std::vector<size_t>> begins = SweepStageBegins(InnerFactorization::kJointSweep);
  const std::vector<std::vector<std::vector<int>>> knots = StageKnots(begins);
  const int C = num_crossings(), K = num_coefficients_, S = static_cast<int>(begins[0].size()) - 1;
  std::vector<int> first_stage(K, S), last_stage(K, -1);
  std::vector<double> width(S, 0.0), reduced(S, 0.0);
  for (int c = 0; c < C; ++c) {
    const size_t num_steps = residuals_[c].size();
    for (int s = 0; s < S; ++s) {
      const size_t k0 = begins[c][s], k1 = begins[c][s + 1];
      double state = 0.0, reads = static_cast<double>(knots[c][s].size());
      for (int i = 0; i < n_; ++i) {
        if (k0 < num_steps && first_coupled_[c][i] < k0 && coupled_until_[c][i] > k0) state += 2.0;
        if (first_coupled_[c][i] >= k0 && first_coupled_[c][i] < k1) reads += 2.0;
      }
      for (const int knot : knots[c][s]) {
        first_stage[knot] = std::min(first_stage[knot], s);
        last_stage[knot] = std::max(last_stage[knot], s);
      }
      width[s] += state;
      reduced[s] += std::min(state + reads, 2.0 * static_cast<double>((k1 - k0) / substeps_));
    }
  }
  for (int knot = 0; knot < K; ++knot)
    for (int s = first_stage[knot]; s <= last_stage[knot]; ++s) width[s] += 1.0;
  double joint = 0.0;
  for (int s = 0; s < S; ++s) joint += (width[s] + reduced[s]) * width[s] * width[s];
  const double stacked = C * std::pow(static_cast<double>(K), 3);
  return joint < kJointSweepWorkRatio * stacked;
}

bool OutputErrorProblem::SweepsHaveTheRows() const {
  // The first crossing's roughness rows (one per knot) are due with the knots they read, and an
  // entering mode's two start rows with its two start states; a later crossing's knots have only
  // its measurements, two rows per sample.
  const std::vector<std::vector<size_t>> begins = SweepStageBegins(InnerFactorization::kSweep);
  for (int c = 1; c < num_crossings(); ++c) {
    const std::vector<std::unique_ptr<DynamicsResidual>>& residuals = residuals_[c];
    const int stages = static_cast<int>(begins[c].size()) - 1;
    std::vector<int> rows(stages, 0), columns(stages, 0);
    std::vector<char> read(num_coefficients_, 0);
    for (size_t k = 0; k < residuals.size(); ++k) {
      const int s = StageOf(begins[c], k);
      if ((k + 1) % substeps_ == 0) rows[s] += 2;
      for (const int knot : residuals[k]->knots()) {
        if (!read[knot]) ++columns[s];
        read[knot] = 1;
      }
    }
    columns[0] += 4;  // the car body's start states: no prior row reads them
    for (int s = 0; s < stages; ++s)
      if (rows[s] < columns[s]) return false;
  }
  return true;
}

void OutputErrorProblem::set_factorization(InnerFactorization factorization) {
  CHECK(factorization != InnerFactorization::kSweep || SweepsHaveTheRows())
      << "set_factorization: a crossing's sweep would have fewer rows than columns at a stage";
  factorization_ = factorization;
  OrderRows();
  DropSolution();
}

void OutputErrorProblem::OrderRows() {
  const int C = num_crossings(), K = num_coefficients_;
  // The knots the sweep that carries the gauge reads at each stage (GaugeStages): the joint
  // sweep's every crossing's, otherwise the first crossing's.
  std::vector<std::vector<int>> gauge_knots;
  if (factorization_ != InnerFactorization::kStaircase) {
    stage_begin_ = SweepStageBegins(factorization_);
    stage_knots_ = StageKnots(stage_begin_);
    gauge_knots = stage_knots_[0];
    for (int c = 1; c < C && factorization_ == InnerFactorization::kJointSweep; ++c) {
      for (size_t s = 0; s < gauge_knots.size(); ++s) {
        std::vector<int>& knots = gauge_knots[s];
        knots.insert(knots.end(), stage_knots_[c][s].begin(), stage_knots_[c][s].end());
        std::sort(knots.begin(), knots.end());
        knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
      }
    }
  }
  if (factorization_ == InnerFactorization::kJointSweep) {
    // One sweep on all of z, its rows numbered in Linearize's order.
    std::vector<Eigen::Index> all(nz_);
    std::iota(all.begin(), all.end(), Eigen::Index{0});
    groups_.assign(1, {});
    groups_[0].columns = all;
    sweep_column_.assign(C, all);
    group_row0_.assign(C, 0);
    row_position_.resize(rows_);
    std::iota(row_position_.begin(), row_position_.end(), Eigen::Index{0});
    gauge_stages_ = GaugeStages(gauge_knots);
    return;
  }
  if (factorization_ == InnerFactorization::kSweep) {
    // A group per crossing: its measurement rows, (the first's) the roughness and gauge rows,
    // its start rows, each in Linearize's order (with one crossing, that order itself); on the
    // knots its steps read (the first's: all, for the roughness and the gauge) and its own start
    // states.
    const Eigen::Index roughness_row = measurement_rows_, start_row = roughness_row + K;
    const Eigen::Index start_rows = 2 * (n_ - 2);
    row_position_.resize(rows_);
    group_row0_.assign(C, 0);
    groups_.assign(C, {});
    sweep_column_.assign(C, std::vector<Eigen::Index>(nz_, -1));
    Eigen::Index position = 0;
    const auto place = [&](Eigen::Index first, Eigen::Index count) {
      for (Eigen::Index row = first; row < first + count; ++row) row_position_[row] = position++;
    };
    for (int c = 0; c < C; ++c) {
      group_row0_[c] = position;
      place(measurement_row0_[c], 2 * (measured_[c].rows() - 2));
      if (c == 0) place(roughness_row, K);
      place(start_row + c * start_rows, start_rows);
      std::vector<char> reads(nz_, 0);
      for (const auto& residual : residuals_[c])
        for (const int knot : residual->knots()) reads[KnotColumn(knot)] = 1;
      for (Eigen::Index j = 0; j < 2 * n_; ++j) reads[QIndex(c, 0) + j] = 1;
      if (c == 0) std::fill(reads.begin(), reads.begin() + K, 1);
      for (Eigen::Index j = 0; j < nz_; ++j) {
        if (!reads[j]) continue;
        sweep_column_[c][j] = static_cast<Eigen::Index>(groups_[c].columns.size());
        groups_[c].columns.push_back(j);
      }
    }
    CHECK_EQ(position, rows_);
    gauge_stages_ = GaugeStages(gauge_knots);
    return;
  }
  // Each row's crossing (its group when grouped; -1: the roughness and gauge rows, the first
  // crossing's group) and first nonzero column, the rows in Linearize's order: a measurement row
  // reads the states, which depend on the knots the axles have reached (their largest index so
  // far), the roughness rows three knots, the gauge rows every knot, the start rows one state
  // (its column counted from the crossing's first start state).
  std::vector<int> crossing_of;
  std::vector<Eigen::Index> first, start_offset;
  const auto add = [&](int c, Eigen::Index column, Eigen::Index offset) {
    crossing_of.push_back(c);
    first.push_back(column);
    start_offset.push_back(offset);
  };
  for (int c = 0; c < C; ++c) {
    int reached = 0;
    for (size_t k = 0; k < residuals_[c].size(); ++k) {
      for (const int knot : residuals_[c][k]->knots()) reached = std::max(reached, knot);
      if ((k + 1) % substeps_ == 0) {
        for (int d = 0; d < 2; ++d) add(c, KnotColumn(reached), -1);
      }
    }
  }
  for (int i = 1; i + 1 < K; ++i) add(-1, KnotColumn(i + 1), -1);
  for (int g = 0; g < 2; ++g) add(-1, 0, -1);
  for (int c = 0; c < C; ++c)
    for (int s = 0; s < 2; ++s)
      for (int j = 2; j < n_; ++j) add(c, -1, n_ * s + j);
  CHECK_EQ(static_cast<Eigen::Index>(first.size()), rows_);
  // One group per crossing when there are several and each has as many rows as its columns.
  const Eigen::Index local_columns = K + 2 * n_;
  std::vector<Eigen::Index> group_rows(C, 0);
  for (const int c : crossing_of) ++group_rows[std::max(c, 0)];
  const bool by_crossing =
      C > 1 && *std::min_element(group_rows.begin(), group_rows.end()) >= local_columns;
  groups_.assign(by_crossing ? C : 1, {});
  for (int g = 0; g < static_cast<int>(groups_.size()); ++g) {
    std::vector<Eigen::Index>& columns = groups_[g].columns;
    columns.resize(K);
    std::iota(columns.begin(), columns.end(), Eigen::Index{0});
    const Eigen::Index own = by_crossing ? QIndex(g, 0) : K,
                       count = by_crossing ? 2 * n_ : 2 * n_ * C;
    for (Eigen::Index j = own; j < own + count; ++j) columns.push_back(j);
  }
  row_group_.resize(rows_);
  for (Eigen::Index i = 0; i < rows_; ++i) {
    const int c = std::max(crossing_of[i], 0);
    row_group_[i] = GroupOf(c);
    if (start_offset[i] >= 0) first[i] = StartColumn(c) + start_offset[i];
  }
  // Each group's rows sorted by their first column: its staircase; the groups one after another.
  row_local_.resize(rows_);
  row_position_.resize(rows_);
  Eigen::Index group_row = 0;
  for (int g = 0; g < static_cast<int>(groups_.size()); ++g) {
    std::vector<Eigen::Index> order;
    for (Eigen::Index i = 0; i < rows_; ++i)
      if (row_group_[i] == g) order.push_back(i);
    std::stable_sort(order.begin(), order.end(),
                     [&first](Eigen::Index a, Eigen::Index b) { return first[a] < first[b]; });
    std::vector<Eigen::Index>& first_column = groups_[g].first_column;
    first_column.resize(order.size());
    for (size_t position = 0; position < order.size(); ++position) {
      row_local_[order[position]] = static_cast<Eigen::Index>(position);
      row_position_[order[position]] = group_row + static_cast<Eigen::Index>(position);
      first_column[position] = first[order[position]];
    }
    group_row += static_cast<Eigen::Index>(order.size());
  }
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

// Per crossing and step what Linearize's passes read besides the recurrence (L.steps): the
// recurrence's Jacobian in the profile and its rest at zero states and profile.
struct OutputErrorProblem::StepTerms {
  std::vector<std::vector<Eigen::MatrixXd>> J_knots;  // per step; column i: d r / d c_knots[i]
  std::vector<std::vector<Eigen::VectorXd>> r0;
};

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
  if (factorization_ != InnerFactorization::kStaircase) {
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
      L.qr.StartSweeps(nz_, groups_, std::move(sweeps), &pool_);
    }
  } else {
    L.qr.Start(nz_, groups_, &pool_);  // zero where a row may be nonzero
    FillStaircase(terms, threads, &L, &b);
  }
  AddPriorRows(&L, &b);
  if (!(L.sweep ? L.sweep->Factorize() : L.qr.Factorize(threads))) return nullptr;
  const Eigen::VectorXd diagonal = L.AbsDiagonal();
  if (!(diagonal.minCoeff() > 1e-13 * diagonal.maxCoeff())) return nullptr;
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

void OutputErrorProblem::FillStaircase(const StepTerms& terms, int threads, Linearization* lin,
                                       Eigen::VectorXd* b_out) const {
  Linearization& L = *lin;
  Eigen::VectorXd& b = *b_out;
  const int n = n_, K = num_coefficients_, C = num_crossings();
  const Eigen::VectorXd zero_q = Eigen::VectorXd::Zero(n);
  const std::vector<std::vector<Eigen::MatrixXd>>& J_knots = terms.J_knots;
  const std::vector<std::vector<Eigen::VectorXd>>& r0 = terms.r0;
  const std::vector<std::vector<size_t>>& coupled_until = coupled_until_;
  // The states as affine functions of z, q_k = Phi_k z + phi_k, by the recurrence r_k = 0; the
  // knots' part of Phi_k is zero left of the knots reached (the columns run backwards in x), so
  // only its trailing `active` columns are carried. The crossings' passes are independent (their
  // own rows, their own states' columns), and so are the columns of a crossing's pass: with more
  // threads than crossings, each crossing's columns are taken in `parts` pieces side by side.
  const int parts = std::max(1, threads / C);
  // The pieces of the columns: knot column j (knot K - 1 - j) is carried from when the axles
  // reach its knot, for about (j + 1) / K of the steps, the start states' 2n columns and phi's
  // for all of them (the last piece's, after its knot columns).
  std::vector<Eigen::Index> split(parts + 1, K);
  split[0] = 0;
  {
    const double total = 0.5 * K * (K + 1.0) + (2.0 * n + 1.0) * K;
    double work = 0.0;
    int piece = 1;
    for (Eigen::Index j = 0; j < K && piece < parts; ++j) {
      work += j + 1.0;
      if (work >= piece * total / parts) split[piece++] = j + 1;
    }
  }
  ParallelFor(C * parts, threads, [&](int task) {
    const int c = task / parts, part = task % parts;
    const Eigen::Index lo = split[part], hi = split[part + 1];
    const bool carries_starts = part + 1 == parts;
    Eigen::Index row = measurement_row0_[c];  // in Linearize's order; row_local_ places it
    Eigen::MatrixXd& A = L.qr.GroupMatrix(GroupOf(c));
    const CrossingDynamics& dynamics = *dynamics_[c];
    const double inv_dt2 = 1.0 / (dynamics.dt_s() * dynamics.dt_s());
    const Eigen::Vector2d& w = measurement_info_[c];
    const std::vector<SplitRecurrenceStep>& steps = L.steps[c];
    const size_t num_steps = steps.size();
    Eigen::MatrixXd knots_of[3] = {Eigen::MatrixXd::Zero(n, K), Eigen::MatrixXd::Zero(n, K),
                                   Eigen::MatrixXd::Zero(n, K)};
    const Eigen::Index num_starts = carries_starts ? 2 * n : 0;
    Eigen::MatrixXd starts_of[3] = {Eigen::MatrixXd::Zero(n, num_starts),
                                    Eigen::MatrixXd::Zero(n, num_starts),
                                    Eigen::MatrixXd::Zero(n, num_starts)};
    Eigen::VectorXd phi[3] = {zero_q, zero_q, zero_q};
    if (carries_starts) {
      starts_of[0].leftCols(n).setIdentity();
      starts_of[1].rightCols(n).setIdentity();
    }
    // The states whose rows of knots_of have been coupled to the knots (the others are zero),
    // and of all the states those still read later.
    std::vector<char> reads_knots(n, 0), alive(n, 1);
    SplitRecurrenceStep::Scratch scratch;
    Eigen::Index active = 0;
    for (size_t k = 0; k < num_steps; ++k) {
      const std::vector<int>& knots = residuals_[c][k]->knots();
      const SplitRecurrenceStep& step = steps[k];
      for (int i = 0; i < n; ++i) alive[i] = coupled_until[c][i] > k + 1;
      // Phi_{k+1} = T_previous Phi_{k-1} + T_current Phi_k - J_next^-1 J_c, likewise phi; in
      // the blocks the step couples (the bridge modes of spans without an axle are free), on
      // the rows still alive and this piece's columns.
      for (const int knot : knots) active = std::max<Eigen::Index>(active, knot + 1);
      const Eigen::Index from = std::max(K - active, lo);
      for (const int i : step.coupled()) reads_knots[i] = 1;
      for (int i = 0; i < n; ++i) reads_knots[i] = reads_knots[i] && alive[i];
      if (from < hi)
        step.Advance(knots_of[0], knots_of[1], from, hi - from, &reads_knots, &scratch,
                     knots_of[2]);
      for (size_t i = 0; i < knots.size(); ++i) {
        const Eigen::Index column = KnotColumn(knots[i]);
        if (column >= lo && column < hi)
          step.SubtractSolved(J_knots[c][k].col(i), &scratch, knots_of[2].col(column));
      }
      if (carries_starts) {
        step.Advance(starts_of[0], starts_of[1], 0, 2 * n, &alive, &scratch, starts_of[2]);
        step.Advance(phi[0], phi[1], 0, 1, &alive, &scratch, phi[2]);
        step.SubtractSolved(r0[c][k], &scratch, phi[2]);
      }
      // The car-body accelerations measured at sample k are the second differences of the
      // states at steps j - 1, j, j + 1, for j = k * substeps.
      const int j = static_cast<int>(k) + 1;
      if (j % substeps_ == 0) {
        const double weight = sqrt_weights_[c](j / substeps_ - 1);
        for (int d = 0; d < 2; ++d, ++row) {
          const double wd = weight * w(d) * inv_dt2;
          const Eigen::Index at = row_local_[row];
          if (from < hi) {
            const auto carried = Eigen::seq(from, hi - 1);
            A.row(at)(carried) =
                wd * (knots_of[2].row(d)(carried) - 2.0 * knots_of[1].row(d)(carried) +
                      knots_of[0].row(d)(carried));
          }
          if (!carries_starts) continue;
          A.row(at).segment(StartColumn(c), 2 * n) =
              wd * (starts_of[2].row(d) - 2.0 * starts_of[1].row(d) + starts_of[0].row(d));
          b(row_position_[row]) =
              MeasurementRhs(c, j / substeps_, d, phi[2](d) - 2.0 * phi[1](d) + phi[0](d));
        }
      }
      for (Eigen::MatrixXd* rotated : {knots_of, starts_of}) {
        std::swap(rotated[0], rotated[1]);
        std::swap(rotated[1], rotated[2]);
      }
      std::swap(phi[0], phi[1]);
      std::swap(phi[1], phi[2]);
    }
  });
}

double OutputErrorProblem::MeasurementRhs(int crossing, int sample, int channel,
                                          double phi_second_difference) const {
  const double weighted =
      sqrt_weights_[crossing](sample - 1) * measurement_info_[crossing](channel);
  const double dt = dynamics_[crossing]->dt_s(), inv_dt2 = 1.0 / (dt * dt);
  return weighted * measured_[crossing](sample, channel) -
         weighted * inv_dt2 * phi_second_difference;
}

void OutputErrorProblem::GaugeRows(Eigen::MatrixX2d* coefficients, Eigen::Vector2d* targets) const {
  const int K = num_coefficients_;
  const double inv_gauge = 1.0 / options_.gauge_sigma_m;
  const double mid = 0.5 * (K - 1);
  double s2 = 0.0;
  for (int i = 0; i < K; ++i) s2 += (i - mid) * (i - mid);
  coefficients->resize(K, 2);
  for (int i = 0; i < K; ++i) {
    (*coefficients)(i, 0) = inv_gauge / K;
    (*coefficients)(i, 1) = inv_gauge * K * (i - mid) / s2;
  }
  *targets << inv_gauge * gauge_mean_, inv_gauge * K * gauge_slope_;
}

std::vector<OutputErrorProblem::PriorRow> OutputErrorProblem::PriorRows() const {
  const int K = num_coefficients_;
  std::vector<PriorRow> rows;
  const double inv_roughness = 1.0 / options_.roughness_sigma_m;
  for (int i = 1; i + 1 < K; ++i) {
    rows.push_back({0,
                    {{KnotColumn(i - 1), inv_roughness},
                     {KnotColumn(i), -2.0 * inv_roughness},
                     {KnotColumn(i + 1), inv_roughness}},
                    0.0});
  }
  Eigen::MatrixX2d gauge;
  Eigen::Vector2d targets;
  GaugeRows(&gauge, &targets);
  for (int g = 0; g < 2; ++g) {
    PriorRow row{0, {}, targets(g)};
    // The sweeps carry the gauge in their stages (GaugeStages): no entries here.
    if (factorization_ == InnerFactorization::kStaircase)
      for (int i = 0; i < K; ++i) row.entries.emplace_back(KnotColumn(i), gauge(i, g));
    rows.push_back(std::move(row));
  }
  const double inv_bridge = 1.0 / options_.initial_bridge_sigma_m;
  for (int c = 0; c < num_crossings(); ++c) {
    for (int s = 0; s < 2; ++s) {
      const Eigen::VectorXd& start = s == 0 ? start_q0_[c] : start_q1_[c];
      for (int j = 2; j < n_; ++j)
        rows.push_back({c, {{QIndex(c, s) + j, inv_bridge}}, inv_bridge * start(j)});
    }
  }
  CHECK_EQ(measurement_rows_ + static_cast<Eigen::Index>(rows.size()), rows_);
  return rows;
}

void OutputErrorProblem::AddSweepRow(Eigen::Index row, int crossing,
                                     std::vector<std::pair<Eigen::Index, double>> entries,
                                     SweepQR* sweep) const {
  for (auto& entry : entries) entry.first = sweep_column_[crossing][entry.first];
  sweep->AddRow(row_position_[row] - group_row0_[crossing], std::move(entries));
}

void OutputErrorProblem::AddPriorRows(Linearization* lin, Eigen::VectorXd* b) const {
  Linearization& L = *lin;
  const int K = num_coefficients_;
  Eigen::Index row = measurement_rows_;
  for (PriorRow& prior : PriorRows()) {
    (*b)(row_position_[row]) = prior.rhs;
    if (factorization_ != InnerFactorization::kStaircase) {
      if (!prior.entries.empty()) {
        AddSweepRow(row, prior.crossing, std::move(prior.entries),
                    L.sweep ? L.sweep.get() : &L.qr.GroupSweep(prior.crossing));
      }
    } else {
      Eigen::MatrixXd& A = L.qr.GroupMatrix(GroupOf(prior.crossing));
      for (const auto& [j, value] : prior.entries) {
        const Eigen::Index local =
            j < K ? j : StartColumn(prior.crossing) + (j - QIndex(prior.crossing, 0));
        A(row_local_[row], local) = value;
      }
    }
    ++row;
  }
}

std::vector<SweepQR::Stage> OutputErrorProblem::CrossingStages(int c, const StepTerms& terms,
                                                               int threads, const Linearization& L,
                                                               Eigen::VectorXd* b) const {
  const int n = n_;
  const std::vector<SplitRecurrenceStep>& steps = L.steps[c];
  const std::vector<std::unique_ptr<DynamicsResidual>>& residuals = residuals_[c];
  const std::vector<size_t>& until = coupled_until_[c];
  const std::vector<size_t>& first = first_coupled_[c];
  const size_t num_steps = steps.size();
  const CrossingDynamics& dynamics = *dynamics_[c];
  const double inv_dt2 = 1.0 / (dynamics.dt_s() * dynamics.dt_s());
  const Eigen::Vector2d& w = measurement_info_[c];
  const std::vector<size_t>& begin = stage_begin_[c];
  const int S = static_cast<int>(begin.size()) - 1;
  // A measurement row's number (Linearize's order) from its step; a row's number in the sweep.
  const auto measurement_row = [&](size_t k, int d) {
    return measurement_row0_[c] + 2 * static_cast<Eigen::Index>((k + 1) / substeps_ - 1) + d;
  };
  const auto sweep_row = [&](Eigen::Index row) { return row_position_[row] - group_row0_[c]; };
  const auto column = [&](Eigen::Index j) { return sweep_column_[c][j]; };

  // One pass at zero z for what the rest of the recurrence drives (phi: b's measurement rows).
  {
    Eigen::VectorXd phi[3] = {Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                              Eigen::VectorXd::Zero(n)};
    std::vector<char> alive(n);
    SplitRecurrenceStep::Scratch scratch;
    for (size_t k = 0; k < num_steps; ++k) {
      for (int i = 0; i < n; ++i) alive[i] = until[i] > k + 1;
      steps[k].Advance(phi[0], phi[1], 0, 1, &alive, &scratch, phi[2]);
      steps[k].SubtractSolved(terms.r0[c][k], &scratch, phi[2]);
      if ((k + 1) % substeps_ == 0) {
        for (int d = 0; d < 2; ++d) {
          (*b)(row_position_[measurement_row(k, d)]) = MeasurementRhs(
              c, static_cast<int>((k + 1) / substeps_), d, phi[2](d) - 2.0 * phi[1](d) + phi[0](d));
        }
      }
      std::swap(phi[0], phi[1]);
      std::swap(phi[1], phi[2]);
    }
  }
  // A state first coupled after the crossing's first steps vibrates freely until then: free_map
  // is the map from its (q_0, q_1) to its first two steps' values in the stage it enters, by its
  // own row of each step's recurrence.
  std::vector<Eigen::Matrix2d> free_map(n, Eigen::Matrix2d::Identity());
  for (int i = 0; i < n; ++i) {
    if (first[i] >= num_steps) continue;
    const size_t entry = begin[StageOf(begin, first[i])];
    Eigen::Matrix2d& F = free_map[i];  // rows: the values at steps k and k + 1
    for (size_t k = 0; k < entry; ++k) {
      const std::optional<std::pair<double, double>> row = steps[k].FreeRow(i);
      CHECK(row) << "CrossingStages: state " << i << " coupled at step " << k
                 << " before its stage";
      const auto [a, b_k] = *row;
      const Eigen::RowVector2d next = a * F.row(0) + b_k * F.row(1);
      F.row(0) = F.row(1);
      F.row(1) = next;
    }
  }

  // Each stage's rows and transition, from its own pass (the stages side by side). Its local
  // state: the states coupled before its first step and again at or after it (the car body, the
  // modes of the spans the axles are on or have just left), at its first two steps; a state first
  // coupled within the stage reads z's start states through free_map; a span's modes drop out
  // once no later step couples them; the knots its steps read are its columns of z. A stage
  // before the crossing's first step or after its last (the joint sweep's) is empty.
  std::vector<SweepQR::Stage> stages(S);
  ParallelFor(S, threads, [&](int s) {
    const size_t k0 = begin[s], k1 = begin[s + 1];
    const bool last = k1 >= num_steps;
    std::vector<int> local, entering, next_local;
    for (int i = 0; i < n; ++i) {
      if (first[i] < k0 && until[i] > k0 && k0 < num_steps) {
        local.push_back(i);
      } else if (first[i] >= k0 && first[i] < k1) {
        entering.push_back(i);
      }
      if (!last && first[i] < k1 && until[i] > k1) next_local.push_back(i);
    }
    const std::vector<int>& knots = stage_knots_[c][s];
    const Eigen::Index nl = static_cast<Eigen::Index>(local.size()),
                       ne = static_cast<Eigen::Index>(entering.size()),
                       nk = static_cast<Eigen::Index>(knots.size());
    // The pass's columns: the local states' first and second step, the entering states' likewise,
    // the knots.
    const Eigen::Index knot0 = 2 * nl + 2 * ne, width = knot0 + nk;
    Eigen::MatrixXd q[3] = {Eigen::MatrixXd::Zero(n, width), Eigen::MatrixXd::Zero(n, width),
                            Eigen::MatrixXd::Zero(n, width)};
    std::vector<char> in_use(n, 0);
    for (Eigen::Index a = 0; a < nl; ++a) {  // x_s = [q_k0; q_k0+1 - q_k0]: well apart
      q[0](local[a], a) = q[1](local[a], a) = q[1](local[a], nl + a) = 1.0;
      in_use[local[a]] = 1;
    }
    for (Eigen::Index e = 0; e < ne; ++e) {
      q[0](entering[e], 2 * nl + e) = q[1](entering[e], 2 * nl + ne + e) = 1.0;
      in_use[entering[e]] = 1;
    }
    SweepQR::Stage& stage = stages[s];
    Eigen::MatrixXd rows(2 * static_cast<Eigen::Index>((k1 - k0) / substeps_ + 1), width);
    Eigen::Index row = 0;
    SplitRecurrenceStep::Scratch scratch;
    for (size_t k = k0; k < k1; ++k) {
      steps[k].Advance(q[0], q[1], 0, width, &in_use, &scratch, q[2]);
      const std::vector<int>& step_knots = residuals[k]->knots();
      for (size_t i = 0; i < step_knots.size(); ++i) {
        const Eigen::Index at =
            knot0 + (std::lower_bound(knots.begin(), knots.end(), step_knots[i]) - knots.begin());
        steps[k].SubtractSolved(terms.J_knots[c][k].col(i), &scratch, q[2].col(at));
      }
      if ((k + 1) % substeps_ == 0) {
        const double weight = sqrt_weights_[c]((k + 1) / substeps_ - 1);
        for (int d = 0; d < 2; ++d, ++row) {
          rows.row(row) = weight * w(d) * inv_dt2 * (q[2].row(d) - 2.0 * q[1].row(d) + q[0].row(d));
          stage.row_index.push_back(sweep_row(measurement_row(k, d)));
        }
      }
      std::swap(q[0], q[1]);
      std::swap(q[1], q[2]);
    }
    Eigen::MatrixXd transition(2 * next_local.size(), width);
    for (size_t a = 0; a < next_local.size(); ++a) {
      transition.row(a) = q[0].row(next_local[a]);
      transition.row(next_local.size() + a) = q[1].row(next_local[a]) - q[0].row(next_local[a]);
    }
    // In the stage's form: [the local state; z's columns: the entering states' start states
    // (their two columns turned into those by free_map), the knots read].
    const Eigen::Index globals = 2 * ne + nk;
    const auto in_z = [&](const Eigen::MatrixXd& pass) {
      Eigen::MatrixXd out(pass.rows(), 2 * nl + globals);
      out.leftCols(2 * nl) = pass.leftCols(2 * nl);
      for (Eigen::Index e = 0; e < ne; ++e) {
        const Eigen::Matrix2d& F = free_map[entering[e]];
        const auto first_step = pass.col(2 * nl + e), second_step = pass.col(2 * nl + ne + e);
        out.col(2 * nl + 2 * e) = F(0, 0) * first_step + F(1, 0) * second_step;
        out.col(2 * nl + 2 * e + 1) = F(0, 1) * first_step + F(1, 1) * second_step;
      }
      out.rightCols(nk) = pass.rightCols(nk);
      return out;
    };
    stage.state_size = static_cast<int>(2 * nl);
    for (const int i : entering) {
      stage.columns.push_back(column(QIndex(c, 0) + i));
      stage.columns.push_back(column(QIndex(c, 1) + i));
    }
    for (const int knot : knots) stage.columns.push_back(column(KnotColumn(knot)));
    stage.rows = in_z(rows.topRows(row));
    if (!last) stage.transition = in_z(transition);
  });
  return stages;
}

std::vector<SweepQR::Stage> OutputErrorProblem::GaugeStages(
    const std::vector<std::vector<int>>& knots_read) const {
  const int c = 0;  // the crossing whose sweep carries it
  // The gauge, a sum over every knot, is carried as two running sums in the stages' states and
  // is the last stage's two rows: no row of the sweep reads every knot.
  const int S = static_cast<int>(knots_read.size());
  std::vector<int> owner(num_coefficients_, -1);
  for (int s = S - 1; s >= 0; --s)
    for (const int knot : knots_read[s]) owner[knot] = s;
  Eigen::MatrixX2d gauge;
  Eigen::Vector2d targets;
  GaugeRows(&gauge, &targets);
  const Eigen::Index gauge_row = measurement_rows_ + (num_coefficients_ - 2);
  std::vector<SweepQR::Stage> stages(S);
  for (int s = 0; s < S; ++s) {
    SweepQR::Stage& stage = stages[s];
    stage.state_size = s > 0 ? 2 : 0;
    std::vector<int> added;
    for (const int knot : knots_read[s])
      if (owner[knot] == s) added.push_back(knot);
    for (int knot = 0; knot < num_coefficients_ && s == 0; ++knot)
      if (owner[knot] < 0) added.push_back(knot);
    // The sums after this stage: what they held and the knots it adds.
    Eigen::MatrixXd sums(2, stage.state_size + static_cast<Eigen::Index>(added.size()));
    if (s > 0) sums.leftCols(2).setIdentity();
    for (size_t j = 0; j < added.size(); ++j) {
      stage.columns.push_back(sweep_column_[c][KnotColumn(added[j])]);
      sums.col(stage.state_size + static_cast<Eigen::Index>(j)) = gauge.row(added[j]).transpose();
    }
    if (s + 1 < S) {
      stage.rows.resize(0, sums.cols());
      stage.transition = std::move(sums);
    } else {
      stage.rows = std::move(sums);
      const auto sweep_row = [&](Eigen::Index row) { return row_position_[row] - group_row0_[c]; };
      stage.row_index = {sweep_row(gauge_row), sweep_row(gauge_row + 1)};
    }
  }
  return stages;
}

bool OutputErrorProblem::AddSensitivity(Linearization* lin) const {
  Linearization& L = *lin;
  if (free_.empty() || L.reduced_jacobian.size() > 0) return true;
  const int n = n_;
  const Eigen::VectorXd zero_q = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd& theta = L.theta;
  // The states' sensitivity to the free parameters at fixed z, S_k = dq_k / dtheta, by the
  // same recurrence driven by dr_k / dtheta at the solution; E = dresidual / dtheta.
  const Eigen::Index p = static_cast<Eigen::Index>(free_.size());
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(rows_, p);
  const Eigen::VectorXd coefficients = L.z.head(num_coefficients_).reverse();
  std::vector<char> evaluated(num_crossings(), 0);
  ParallelFor(num_crossings(), L.threads, [&](int c) {
    Eigen::Index row = measurement_row0_[c];
    const CrossingDynamics& dynamics = *dynamics_[c];
    const double inv_dt2 = 1.0 / (dynamics.dt_s() * dynamics.dt_s());
    const Eigen::Vector2d& w = measurement_info_[c];
    Eigen::VectorXd q[3] = {L.z.segment(QIndex(c, 0), n), L.z.segment(QIndex(c, 1), n), zero_q};
    Eigen::MatrixXd S[3] = {Eigen::MatrixXd::Zero(n, p), Eigen::MatrixXd::Zero(n, p),
                            Eigen::MatrixXd::Zero(n, p)};
    RowMajor J_theta(n, layout_.size());
    SplitRecurrenceStep::Scratch scratch;
    for (size_t k = 0; k < residuals_[c].size(); ++k) {
      const DynamicsResidual& residual = *residuals_[c][k];
      const std::vector<int>& knots = residual.knots();
      std::vector<const double*> parameters = {q[0].data(), q[1].data(), zero_q.data(),
                                               theta.data()};
      for (const int knot : knots) parameters.push_back(&coefficients(knot));
      Eigen::VectorXd r(n);
      if (!residual.Evaluate(parameters.data(), r.data(), nullptr)) return;
      const SplitRecurrenceStep& step = L.steps[c][k];
      q[2].setZero();
      step.SubtractSolved(r, &scratch, q[2]);
      parameters[2] = q[2].data();
      std::vector<double*> jacobians(parameters.size(), nullptr);
      jacobians[3] = J_theta.data();
      if (!residual.Evaluate(parameters.data(), r.data(), jacobians.data())) return;
      Eigen::MatrixXd J_free(n, p);
      for (Eigen::Index j = 0; j < p; ++j) J_free.col(j) = J_theta.col(free_[j]);
      step.Advance(S[0], S[1], 0, p, nullptr, &scratch, S[2]);
      step.SubtractSolved(J_free, &scratch, S[2]);
      if ((k + 1) % substeps_ == 0) {  // step j = k + 1 is a measured sample's
        const double weight = sqrt_weights_[c](static_cast<Eigen::Index>(k + 1) / substeps_ - 1);
        for (int d = 0; d < 2; ++d, ++row)
          E.row(row_position_[row]) =
              weight * w(d) * inv_dt2 * (S[2].row(d) - 2.0 * S[1].row(d) + S[0].row(d));
      }
      std::swap(q[0], q[1]);
      std::swap(q[1], q[2]);
      std::swap(S[0], S[1]);
      std::swap(S[1], S[2]);
    }
    evaluated[c] = 1;
  });
  if (std::find(evaluated.begin(), evaluated.end(), 0) != evaluated.end()) return false;
  // Kaufman's Jacobian D = (I - Q1 Q1^T) E, and X = R^-1 Q1^T E.
  if (L.sweep) L.sensitivity = E;
  L.ApplyQTranspose(E);
  L.coupling = L.SolveR(E.topRows(nz_));
  E.topRows(nz_).setZero();
  L.ApplyQ(E);
  L.reduced_jacobian = std::move(E);
  return true;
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

std::optional<double> OutputErrorProblem::CostAt(const Eigen::VectorXd& theta) {
  std::unique_ptr<Linearization> lin = Linearize(theta, true, threads_);
  if (!lin) return std::nullopt;
  DropSolution();
  theta_ = theta;
  at_ = std::move(lin);
  prepared_ = at_.get();
  return at_->cost;
}

Eigen::VectorXd OutputErrorProblem::GradientAt(const Linearization& L) const {
  Eigen::VectorXd g = L.reduced_jacobian.transpose() * L.residual;
  for (size_t j = 0; j < free_.size(); ++j) {
    const double sigma = options_.prior_sigma(free_[j] % kNumModelParameters);
    g(j) += L.theta(free_[j]) / (sigma * sigma);
  }
  return g;
}

Eigen::MatrixXd OutputErrorProblem::InformationAt(const Linearization& L) const {
  Eigen::MatrixXd H = L.reduced_jacobian.transpose() * L.reduced_jacobian;
  for (size_t j = 0; j < free_.size(); ++j) {
    const double sigma = options_.prior_sigma(free_[j] % kNumModelParameters);
    H(j, j) += 1.0 / (sigma * sigma);
  }
  return H;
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

Eigen::VectorXd OutputErrorProblem::ReducedGradient() const {
  CHECK(at_) << "the gradient before a solve";
  return GradientAt(*at_);
}

std::optional<Eigen::MatrixXd> OutputErrorProblem::ParameterCovariance() const {
  if (!at_ || free_.empty()) return std::nullopt;
  const Eigen::MatrixXd H = InformationAt(*at_);
  const Eigen::LLT<Eigen::MatrixXd> llt(H);
  if (llt.info() != Eigen::Success) return std::nullopt;
  return llt.solve(Eigen::MatrixXd::Identity(H.rows(), H.cols()));
}

std::optional<double> OutputErrorProblem::ProfiledCost(int j, double offset) const {
  CHECK(at_) << "ProfiledCost before a solve";
  const auto covariance = ParameterCovariance();
  if (!covariance) return std::nullopt;
  const Eigen::Index p = static_cast<Eigen::Index>(free_.size());
  CHECK(j >= 0 && j < p) << "ProfiledCost: no free parameter " << j;
  // Start the others where the covariance predicts their conditional minimum.
  Eigen::VectorXd theta = theta_;
  for (Eigen::Index i = 0; i < p; ++i)
    theta(free_[i]) += (*covariance)(i, j) / (*covariance)(j, j) * offset;
  std::vector<Eigen::Index> others;
  for (Eigen::Index i = 0; i < p; ++i)
    if (i != j) others.push_back(i);
  double estimate = 0.0;
  for (int iteration = 0; iteration < 6; ++iteration) {
    // One thread: the profile scans run concurrently (LikelihoodIntervals).
    const std::unique_ptr<Linearization> L = Linearize(theta, true, 1);
    if (!L) return std::nullopt;
    const Eigen::VectorXd g = GradientAt(*L)(others);
    const Eigen::MatrixXd H = InformationAt(*L)(others, others);
    const Eigen::VectorXd step = H.ldlt().solve(-g);
    const double predicted = -(g.dot(step) + 0.5 * step.dot(H * step));
    estimate = L->cost - std::max(predicted, 0.0);
    if (predicted < kProfiledCostTolerance) break;
    for (size_t i = 0; i < others.size(); ++i) theta(free_[others[i]]) += step(i);
  }
  return estimate;
}

Eigen::MatrixXd OutputErrorProblem::ValuesOfCoefficients() const {
  Eigen::MatrixXd V(num_coefficients_, num_coefficients_);
  for (int j = 0; j < num_coefficients_; ++j)
    V.col(j) = grid_.Values(Eigen::VectorXd::Unit(num_coefficients_, j));
  return V;
}

Eigen::VectorXd OutputErrorProblem::ProfileStdAtKnots() const {
  CHECK(at_) << "ProfileStdAtKnots before a solve";
  // The knot values as combinations of z.
  Eigen::MatrixXd knots_of_z = Eigen::MatrixXd::Zero(nz_, num_coefficients_);
  knots_of_z.topRows(num_coefficients_) = ValuesOfCoefficients().transpose().colwise().reverse();
  // Var = e^T (A^T A)^-1 e + (X^T e)^T C_theta (X^T e); the first term by the sweep's recursion
  // over its stages (linear in the knots), or from (A^T A)^-1 = R^-1 R^-T.
  Eigen::VectorXd variance;
  if (at_->sweep) {
    std::vector<SweepQR::Combination> combinations(num_coefficients_);
    for (int i = 0; i < num_coefficients_; ++i)
      for (Eigen::Index j = 0; j < num_coefficients_; ++j)
        if (knots_of_z(j, i) != 0.0) combinations[i].emplace_back(j, knots_of_z(j, i));
    variance = at_->sweep->Variances(combinations);
  } else {
    const Eigen::MatrixXd G =
        at_->UpperR().transpose().triangularView<Eigen::Lower>().solve(knots_of_z);
    variance = G.colwise().squaredNorm().transpose();
  }
  if (const auto C = ParameterCovariance()) {
    const Eigen::MatrixXd Y = at_->coupling.transpose() * knots_of_z;  // free x knots
    variance += (Y.transpose() * *C * Y).diagonal();
  }
  return variance.cwiseSqrt();
}

// The search's centre: the German low-disturbance level (the data move it by decades).
constexpr double kGermanLowAv_m2radpm = 4.032e-7;

// The coefficients' posterior under the spectrum prior: its level, mean and what the reported
// profile's stds are formed from.
struct OutputErrorProblem::SpectrumPosteriorOfCoefficients {
  SpectrumLevel level;
  Eigen::VectorXd mean;            // the coefficients'
  Eigen::VectorXd value_variance;  // diag(V H^-1 V^T): the knot values' (V: their map)
  // H^-1 x for x on the coefficients (a few columns).
  std::function<Eigen::MatrixXd(const Eigen::MatrixXd&)> solve;
  // The coefficients' sensitivity to the free parameters under this prior (coefficients x free;
  // empty without free parameters): H^-1 of the right-hand side's movement.
  Eigen::MatrixXd shift;
};

std::optional<OutputErrorProblem::SpectrumPosteriorOfCoefficients>
OutputErrorProblem::SpectrumPosteriorDense(const Eigen::SparseMatrix<double>& G,
                                           const Eigen::SparseMatrix<double>& V) const {
  const int nc = num_coefficients_;
  // The inner problem reduced to the coefficients (the crossings' start states eliminated): its
  // information S, the Schur complement of the states' block in R^T R (the coefficients come
  // first in R, backwards), and S c = h at the solution. The roughness prior's rows touch only
  // the coefficients and have no right-hand side, so taking them out of S leaves the
  // information of the data, the gauge and the bridge's start alone, with the same h.
  // R's blocks are read in place (UpperR: zero below the diagonal).
  const Eigen::MatrixXd& R = at_->UpperR();
  const Eigen::Index ns = nz_ - nc;
  const auto R11 = R.topLeftCorner(nc, nc), R12 = R.topRightCorner(nc, ns);
  const Eigen::MatrixXd R22 = R.bottomRightCorner(ns, ns).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd states_information = R12.transpose() * R12 + R22.transpose() * R22;
  const Eigen::LLT<Eigen::MatrixXd> states_llt(states_information);
  if (states_llt.info() != Eigen::Success) return std::nullopt;
  // cross^T states_information^-1 cross = T^T T, cross = R12^T R11 (states x coefficients).
  const Eigen::MatrixXd T =
      states_llt.matrixL().solve((R12.transpose() * R11.triangularView<Eigen::Upper>()).eval());
  Eigen::MatrixXd S = UpperTriangularGram(R11);
  S.noalias() -= T.transpose() * T;
  S.reverseInPlace();
  const Eigen::VectorXd h = S * coefficients();
  Eigen::MatrixXd M = S;
  const double w = 1.0 / (options_.roughness_sigma_m * options_.roughness_sigma_m);
  const double stencil[3] = {1.0, -2.0, 1.0};
  for (int i = 1; i + 1 < nc; ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) M(i - 1 + a, i - 1 + b) -= w * stencil[a] * stencil[b];
  std::optional<SpectrumPosterior> posterior =
      PosteriorWithEstimatedLevel(M, h, G, kGermanLowAv_m2radpm);
  if (!posterior) return std::nullopt;
  SpectrumPosteriorOfCoefficients out;
  out.level = {posterior->Av, posterior->at_bound, posterior->evaluations};
  out.value_variance = PosteriorVariances(*posterior, V);
  if (at_->coupling.size() > 0)
    out.shift = posterior->factor.solve(S * at_->coupling.topRows(nc).colwise().reverse());
  out.mean = std::move(posterior->mean);
  auto factor = std::make_shared<Eigen::LLT<Eigen::MatrixXd>>(std::move(posterior->factor));
  out.solve = [factor](const Eigen::MatrixXd& x) { return Eigen::MatrixXd(factor->solve(x)); };
  return out;
}

std::optional<OutputErrorProblem::SpectrumPosteriorOfCoefficients>
OutputErrorProblem::SpectrumPosteriorBySweep(const Eigen::SparseMatrix<double>& G,
                                             const Eigen::SparseMatrix<double>& V) const {
  const int nc = num_coefficients_;
  const Eigen::Index spectrum_rows = G.rows();
  // The same data under the spectrum prior: a sweep on the solution's stages with G's rows,
  // scaled by Av^-1/2, in place of the roughness rows (as many, with the same numbers and no
  // right-hand side either), the other priors' rows as they were.
  const SweepQR& solved = *at_->sweep;
  std::vector<PriorRow> priors = PriorRows();
  CHECK_EQ(spectrum_rows, nc - 2) << "SpectrumPosteriorBySweep: the roughness rows' count";
  const Eigen::SparseMatrix<double, Eigen::RowMajor> G_rows = G, V_rows = V;
  const auto on_z = [&](const Eigen::SparseMatrix<double, Eigen::RowMajor>& A, Eigen::Index i,
                        double scale) {
    SweepQR::Combination entries;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(A, i); it; ++it)
      entries.emplace_back(KnotColumn(static_cast<int>(it.col())), scale * it.value());
    return entries;
  };
  // The variances wanted at each level: G's rows (for the level's slope), then the knot values.
  std::vector<SweepQR::Combination> combinations;
  for (Eigen::Index i = 0; i < spectrum_rows; ++i) combinations.push_back(on_z(G_rows, i, 1.0));
  for (Eigen::Index i = 0; i < nc; ++i) combinations.push_back(on_z(V_rows, i, 1.0));
  std::shared_ptr<SweepQR> latest;
  Eigen::VectorXd mean, variance;
  const double rows = static_cast<double>(spectrum_rows);
  const auto evaluate = [&](double u) -> std::optional<SpectrumLevelPoint> {
    auto sweep = std::make_shared<SweepQR>(solved.SameStages());
    const double scale = std::exp(-0.5 * u);
    Eigen::Index row = measurement_rows_;
    for (size_t r = 0; r < priors.size(); ++r, ++row) {
      if (static_cast<Eigen::Index>(r) < spectrum_rows) {
        AddSweepRow(row, 0, on_z(G_rows, static_cast<Eigen::Index>(r), scale), sweep.get());
      } else if (!priors[r].entries.empty()) {
        AddSweepRow(row, priors[r].crossing, priors[r].entries, sweep.get());
      }
    }
    // No rank test relative to the largest pivot (Linearize's): the prior's rows, heavy at a
    // low level, raise it without the data's columns getting weaker. The prior pins every
    // coefficient but its null space, which the gauge pins.
    if (!sweep->Factorize()) return std::nullopt;
    const Eigen::VectorXd diagonal = sweep->AbsDiagonal();
    if (!(diagonal.minCoeff() > 0.0)) return std::nullopt;
    Eigen::MatrixXd y = at_->b;
    sweep->ApplyQTranspose(y);
    mean = sweep->SolveR(y.topRows(nz_)).col(0).head(nc).reverse();
    variance = sweep->Variances(combinations);
    CHECK(variance.allFinite() || !mean.allFinite())
        << "SpectrumPosteriorBySweep: a combination not read at a stage";
    latest = std::move(sweep);
    // -2 log p(data | Av) up to a constant: the residual's square and log det of the whole
    // information (the start states' block, which the prior does not touch, is the constant).
    const double value =
        y.bottomRows(y.rows() - nz_).squaredNorm() + 2.0 * diagonal.array().log().sum() + rows * u;
    return SpectrumLevelPoint{(G * mean).squaredNorm() + variance.head(spectrum_rows).sum(), value};
  };
  const std::optional<SpectrumLevel> level =
      FindSpectrumLevel(evaluate, rows, kGermanLowAv_m2radpm);
  if (!level) return std::nullopt;
  SpectrumPosteriorOfCoefficients out;
  out.level = *level;
  out.mean = std::move(mean);
  out.value_variance = variance.tail(nc);
  const Eigen::Index nz = nz_;
  // H^-1 = the coefficients' block of (A^T A)^-1 = R^-1 R^-T over z (columns backwards).
  out.solve = [latest, nc, nz](const Eigen::MatrixXd& x) {
    Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(nz, x.cols());
    padded.topRows(nc) = x.colwise().reverse();
    return Eigen::MatrixXd(
        latest->SolveR(latest->SolveRTranspose(padded)).topRows(nc).colwise().reverse());
  };
  if (at_->sensitivity.size() > 0) {  // the least-squares solution for the right-hand side E
    Eigen::MatrixXd e = at_->sensitivity;
    latest->ApplyQTranspose(e);
    out.shift = latest->SolveR(e.topRows(nz_)).topRows(nc).colwise().reverse();
  }
  return out;
}

std::optional<OutputErrorProblem::SpectrumProfile> OutputErrorProblem::ProfileUnderSpectrumPrior(
    const SpectrumShape& shape, double reference_x0_m, double reference_x1_m) const {
  CHECK(at_) << "ProfileUnderSpectrumPrior before a solve";
  const int nc = num_coefficients_;
  // The knot values of the coefficients, banded: a knot's value reads three coefficients.
  const Eigen::SparseMatrix<double> V = ValuesOfCoefficients().sparseView(0.0, 0.0);
  const Eigen::SparseMatrix<double> G = SpectrumPriorRows(nc, grid_.spacing_m(), shape) * V;
  // A single sweep (one crossing's or the joint one) is solved again at each level (linear in the
  // knots); the stacked triangles of several crossings' own sweeps are reduced to the
  // coefficients' dense information first.
  const std::optional<SpectrumPosteriorOfCoefficients> posterior =
      at_->sweep ? SpectrumPosteriorBySweep(G, V) : SpectrumPosteriorDense(G, V);
  if (!posterior) return std::nullopt;
  SpectrumProfile out;
  out.Av = posterior->level.Av;
  out.Av_at_bound = posterior->level.at_bound;
  // Only the diagonal of the knot values' covariance, relative to the reference line, is
  // reported: it is formed from solves with V and with a few columns, never as knots x knots
  // products.
  out.values_m = V * posterior->mean;
  Eigen::VectorXd variance = posterior->value_variance;  // diag(V P V^T)
  // Relative to the least-squares line over the reference knots: T = I - U Bw^T with
  // U = B (Bw^T Bw)^-1, so that diag(T Cov T^T) = diag(Cov) - 2 rowsums(U o (Cov Bw))
  // + rowsums((U Bw^T Cov Bw) o U), o the entrywise product.
  Eigen::MatrixX2d B(nc, 2);
  Eigen::MatrixX2d Bw = Eigen::MatrixX2d::Zero(nc, 2);
  for (int i = 0; i < nc; ++i) {
    B.row(i) << 1.0, grid_.knot_x(i);
    if (grid_.knot_x(i) >= reference_x0_m && grid_.knot_x(i) <= reference_x1_m)
      Bw.row(i) = B.row(i);
  }
  const Eigen::Matrix2d BwBw = Bw.transpose() * Bw;
  CHECK(BwBw.determinant() > 0.0) << "ProfileUnderSpectrumPrior: fewer than two reference knots";
  Eigen::MatrixX2d covariance_Bw = V * posterior->solve(V.transpose() * Bw);
  if (const auto C = ParameterCovariance()) {
    // The free parameters' share of the covariance: Y C Y^T, Y the knot values' sensitivity.
    const Eigen::MatrixXd Y = V * posterior->shift;
    variance += (Y * *C).cwiseProduct(Y).rowwise().sum();
    covariance_Bw += Y * (*C * (Y.transpose() * Bw));
  }
  const Eigen::MatrixX2d U = B * BwBw.inverse();
  const Eigen::Matrix2d line_covariance = Bw.transpose() * covariance_Bw;
  variance -= 2.0 * U.cwiseProduct(covariance_Bw).rowwise().sum();
  variance += (U * line_covariance).cwiseProduct(U).rowwise().sum();
  // Formed by subtraction: at a reference knot, where the detrended variance is near zero,
  // rounding may leave it a hair below.
  out.std_m = variance.cwiseMax(0.0).cwiseSqrt();
  return out;
}

std::vector<Eigen::MatrixX2d> OutputErrorProblem::MeasurementRows(
    const Eigen::VectorXd& residual) const {
  std::vector<Eigen::MatrixX2d> out;
  Eigen::Index row = 0;
  for (int c = 0; c < num_crossings(); ++c) {
    const Eigen::Index samples = measured_[c].rows() - 2;
    Eigen::MatrixX2d r(samples, 2);
    for (Eigen::Index k = 0; k < samples; ++k, row += 2)
      r.row(k) << residual(row_position_[row]), residual(row_position_[row + 1]);
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<Eigen::MatrixX2d> OutputErrorProblem::WhitenedMeasurementResiduals() const {
  CHECK(at_) << "residuals before a solve";
  return MeasurementRows(at_->residual);
}

void OutputErrorProblem::set_measurement_weights(const std::vector<Eigen::VectorXd>& weights) {
  CHECK_EQ(weights.size(), sqrt_weights_.size()) << "set_measurement_weights: crossings";
  for (size_t c = 0; c < weights.size(); ++c) {
    CHECK_EQ(weights[c].size(), sqrt_weights_[c].size()) << "set_measurement_weights: samples";
    CHECK((weights[c].array() >= 0.0).all() && (weights[c].array() <= 1.0).all())
        << "set_measurement_weights: weights in [0, 1]";
    sqrt_weights_[c] = weights[c].cwiseSqrt();
  }
  DropSolution();
}

std::vector<Eigen::VectorXd> OutputErrorProblem::measurement_weights() const {
  std::vector<Eigen::VectorXd> out;
  for (const Eigen::VectorXd& w : sqrt_weights_) out.push_back(w.cwiseAbs2());
  return out;
}

double OutputErrorProblem::ReweightForHuber(double scale, int* downweighted) {
  CHECK(scale > 0.0) << "ReweightForHuber: a scale > 0";
  const std::vector<Eigen::MatrixX2d> residuals = WhitenedMeasurementResiduals();
  std::vector<Eigen::VectorXd> weights;
  double change = 0.0;
  *downweighted = 0;
  for (size_t c = 0; c < residuals.size(); ++c) {
    const Eigen::VectorXd size = residuals[c].rowwise().norm().cwiseQuotient(sqrt_weights_[c]);
    Eigen::VectorXd w = (scale / size.array()).min(1.0).matrix();
    for (Eigen::Index k = 0; k < w.size(); ++k) {
      if (sqrt_weights_[c](k) == 0.0) {  // a lost sample stays out
        w(k) = 0.0;
        continue;
      }
      if (!(w(k) > 1e-12)) w(k) = 1e-12;  // a residual of inf or NaN size: as good as dropped
      change = std::max(change, std::abs(w(k) - sqrt_weights_[c](k) * sqrt_weights_[c](k)));
      *downweighted += w(k) < 1.0;
    }
    weights.push_back(std::move(w));
  }
  set_measurement_weights(weights);
  return change;
}

std::vector<std::vector<Eigen::MatrixX2d>> OutputErrorProblem::NullResiduals(int draws) const {
  CHECK(at_) << "residuals before a solve";
  std::mt19937_64 rng(20201);
  std::normal_distribution<double> normal;
  std::vector<std::vector<Eigen::MatrixX2d>> out;
  for (int d = 0; d < draws; ++d) {
    Eigen::MatrixXd w(rows_, 1);  // drawn in Linearize's row order, placed in the QR's
    for (Eigen::Index i = 0; i < rows_; ++i) w(row_position_[i], 0) = normal(rng);
    // The least-squares residual of w: (I - Q1 Q1^T) w.
    at_->ApplyQTranspose(w);
    w.topRows(nz_).setZero();
    at_->ApplyQ(w);
    out.push_back(MeasurementRows(w.col(0)));
  }
  return out;
}

}  // namespace railvbi
