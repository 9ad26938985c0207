// The output-error problem's stage assembly: the measurement and prior rows of the inner
// problem as the sweeps' stages.

#include "railvbi/calibrate/output_error_problem.h"

#include <glog/logging.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "output_error_linearization.h"
#include "railvbi/calibrate/split_recurrence_step.h"
#include "railvbi/calibrate/sweep_qr.h"
#include "railvbi/core/parallel_for.h"

namespace railvbi {

namespace {

// A stage pass's matrix (CrossingStage) in the stage's columns. The pass's columns: the nl local
// states' values at the stage's first step, their second step's, the entering states' first
// step's, their second step's, then the knots. The stage's: the local state (as the pass's), per
// entering state its two start states (the two step columns turned into those by its free map),
// the knots.
Eigen::MatrixXd InStageColumns(const Eigen::MatrixXd& pass, Eigen::Index nl,
                               const std::vector<int>& entering,
                               const std::vector<Eigen::Matrix2d>& free_map) {
  const Eigen::Index ne = static_cast<Eigen::Index>(entering.size());
  const Eigen::Index nk = pass.cols() - 2 * nl - 2 * ne;
  Eigen::MatrixXd out(pass.rows(), pass.cols());
  out.leftCols(2 * nl) = pass.leftCols(2 * nl);
  for (Eigen::Index e = 0; e < ne; ++e) {
    const Eigen::Matrix2d& F = free_map[entering[e]];
    const auto first_step = pass.col(2 * nl + e), second_step = pass.col(2 * nl + ne + e);
    out.col(2 * nl + 2 * e) = F(0, 0) * first_step + F(1, 0) * second_step;
    out.col(2 * nl + 2 * e + 1) = F(0, 1) * first_step + F(1, 1) * second_step;
  }
  out.rightCols(nk) = pass.rightCols(nk);
  return out;
}

}  // namespace

Eigen::Index OutputErrorProblem::MeasurementRow(int crossing, size_t step, int channel) const {
  return measurement_row0_[crossing] +
         2 * static_cast<Eigen::Index>((step + 1) / substeps_ - 1) + channel;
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
  // The sweeps carry the gauge in their stages (GaugeStages): its two rows here have no entries.
  for (int g = 0; g < 2; ++g) rows.push_back({0, {}, targets(g)});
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
  Eigen::Index row = measurement_rows_;
  for (PriorRow& prior : PriorRows()) {
    (*b)(row_position_[row]) = prior.rhs;
    if (!prior.entries.empty()) {
      AddSweepRow(row, prior.crossing, std::move(prior.entries),
                  L.sweep ? L.sweep.get() : &L.qr.GroupSweep(prior.crossing));
    }
    ++row;
  }
}

std::vector<SweepQR::Stage> OutputErrorProblem::CrossingStages(int c, const StepTerms& terms,
                                                               int threads, const Linearization& L,
                                                               Eigen::VectorXd* b) const {
  AddMeasurementRhs(c, terms, L, b);
  const std::vector<Eigen::Matrix2d> free_map = FreeVibrationMaps(c, L);
  // Each stage's rows and transition, from its own pass (the stages side by side). Its local
  // state: the states coupled before its first step and again at or after it (the car body, the
  // modes of the spans the axles are on or have just left), at its first two steps; a state first
  // coupled within the stage reads z's start states through free_map; a span's modes drop out
  // once no later step couples them; the knots its steps read are its columns of z. A stage
  // before the crossing's first step or after its last (the joint sweep's) is empty.
  std::vector<SweepQR::Stage> stages(stage_begin_[c].size() - 1);
  ParallelFor(static_cast<int>(stages.size()), threads,
              [&](int s) { stages[s] = CrossingStage(c, s, terms, L, free_map); });
  return stages;
}

void OutputErrorProblem::AddMeasurementRhs(int c, const StepTerms& terms, const Linearization& L,
                                           Eigen::VectorXd* b) const {
  const int n = n_;
  const std::vector<SplitRecurrenceStep>& steps = L.steps[c];
  const std::vector<size_t>& until = coupled_until_[c];
  const size_t num_steps = steps.size();
  // One pass at zero z for what the rest of the recurrence drives (phi: b's measurement rows).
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
        (*b)(row_position_[MeasurementRow(c, k, d)]) =
            MeasurementRhs(c, static_cast<int>((k + 1) / substeps_), d, SecondDifference(phi, d));
      }
    }
    std::swap(phi[0], phi[1]);
    std::swap(phi[1], phi[2]);
  }
}

std::vector<Eigen::Matrix2d> OutputErrorProblem::FreeVibrationMaps(int c,
                                                                   const Linearization& L) const {
  const int n = n_;
  const std::vector<SplitRecurrenceStep>& steps = L.steps[c];
  const std::vector<size_t>& first = first_coupled_[c];
  const std::vector<size_t>& begin = stage_begin_[c];
  const size_t num_steps = steps.size();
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
  return free_map;
}

SweepQR::Stage OutputErrorProblem::CrossingStage(int c, int s, const StepTerms& terms,
                                                 const Linearization& L,
                                                 const std::vector<Eigen::Matrix2d>& free_map) const {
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
  const auto sweep_row = [&](Eigen::Index row) { return row_position_[row] - group_row0_[c]; };
  const auto column = [&](Eigen::Index j) { return sweep_column_[c][j]; };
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
  SweepQR::Stage stage;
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
        rows.row(row) = weight * w(d) * inv_dt2 * SecondDifference(q, d);
        stage.row_index.push_back(sweep_row(MeasurementRow(c, k, d)));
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
  stage.state_size = static_cast<int>(2 * nl);
  for (const int i : entering) {
    stage.columns.push_back(column(QIndex(c, 0) + i));
    stage.columns.push_back(column(QIndex(c, 1) + i));
  }
  for (const int knot : knots) stage.columns.push_back(column(KnotColumn(knot)));
  stage.rows = InStageColumns(rows.topRows(row), nl, entering, free_map);
  if (!last) stage.transition = InStageColumns(transition, nl, entering, free_map);
  return stage;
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

}  // namespace railvbi
