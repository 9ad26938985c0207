#include "railvbi/calibrate/sweep_qr.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace railvbi {

SweepQR SweepQR::SameStages() const {
  SweepQR out(cols_);
  out.stages_ = stages_;
  out.stacked_ = stacked_;
  for (const Stage& stage : *stages_)
    out.rows_ += static_cast<Eigen::Index>(stage.row_index.size());
  return out;
}

SweepQR::Stage SweepQR::SideBySide(std::vector<Stage> parts) {
  Stage out;
  Eigen::Index rows = 0, next_state = 0;
  // Each part's columns' places in the union.
  std::vector<std::vector<Eigen::Index>> at(parts.size());
  for (size_t p = 0; p < parts.size(); ++p) {
    const Stage& part = parts[p];
    out.state_size += part.state_size;
    rows += part.rows.rows();
    next_state += part.transition.rows();
    for (const Eigen::Index j : part.columns) {
      const auto found = std::find(out.columns.begin(), out.columns.end(), j);
      at[p].push_back(found - out.columns.begin());
      if (found == out.columns.end()) out.columns.push_back(j);
    }
  }
  const Eigen::Index width = out.state_size + static_cast<Eigen::Index>(out.columns.size());
  out.rows = Eigen::MatrixXd::Zero(rows, width);
  out.transition = Eigen::MatrixXd::Zero(next_state, width);
  Eigen::Index state = 0, row = 0, next_row = 0;
  for (size_t p = 0; p < parts.size(); ++p) {
    const Stage& part = parts[p];
    const int d = part.state_size;
    CHECK_EQ(part.rows.rows(), static_cast<Eigen::Index>(part.row_index.size()))
        << "SweepQR::SideBySide: a part's rows and their numbers";
    // What the part reads of the stage's local columns: its state, its columns in the union.
    std::vector<Eigen::Index> reads(d);
    std::iota(reads.begin(), reads.end(), state);
    for (const Eigen::Index j : at[p]) reads.push_back(out.state_size + j);
    const auto place = [&](const Eigen::MatrixXd& block, Eigen::Index row0, Eigen::MatrixXd* to) {
      for (size_t k = 0; k < reads.size(); ++k)
        to->col(reads[k]).segment(row0, block.rows()) = block.col(k);
    };
    if (part.rows.rows() > 0) {
      place(part.rows, row, &out.rows);
      Stage::Block block{row, part.rows.rows(), reads};
      std::sort(block.reads.begin(), block.reads.end());
      out.blocks.push_back(std::move(block));
    }
    if (part.transition.rows() > 0) place(part.transition, next_row, &out.transition);
    out.row_index.insert(out.row_index.end(), part.row_index.begin(), part.row_index.end());
    state += d;
    row += part.rows.rows();
    next_row += part.transition.rows();
  }
  return out;
}

SweepQR::StackedRows SweepQR::Stack(const Stage& stage) {
  StackedRows out;
  const Eigen::Index width = stage.rows.cols();
  out.rows = Eigen::MatrixXd::Zero(stage.rows.rows(), width);  // at most that many
  std::vector<char> reduced(stage.rows.rows(), 0);
  Eigen::Index row = 0;
  for (const Stage::Block& block : stage.blocks) {
    const Eigen::Index reads = static_cast<Eigen::Index>(block.reads.size());
    if (block.rows <= reads) continue;
    ReducedBlock& r = out.reduced.emplace_back();
    Eigen::MatrixXd local(block.rows, reads);
    for (Eigen::Index k = 0; k < reads; ++k)
      local.col(k) = stage.rows.col(block.reads[k]).segment(block.row0, block.rows);
    r.qr.compute(local);
    r.kept = reads;
    const Eigen::MatrixXd R = r.qr.matrixQR().topRows(reads).triangularView<Eigen::Upper>();
    for (Eigen::Index k = 0; k < reads; ++k)
      out.rows.col(block.reads[k]).segment(row, reads) = R.col(k);
    row += reads;
    for (Eigen::Index i = block.row0; i < block.row0 + block.rows; ++i) {
      r.rows.push_back(stage.row_index[i]);
      reduced[i] = 1;
    }
    out.dropped += block.rows - reads;
  }
  for (Eigen::Index i = 0; i < stage.rows.rows(); ++i) {
    if (reduced[i]) continue;
    out.rows.row(row++) = stage.rows.row(i);
    out.row_index.push_back(stage.row_index[i]);
  }
  out.rows.conservativeResize(row, width);
  return out;
}

void SweepQR::AddStage(Stage stage) {
  CHECK_EQ(stages_.use_count(), 1) << "SweepQR: a stage added to stages another sweep shares";
  CHECK_EQ(stage.rows.rows(), static_cast<Eigen::Index>(stage.row_index.size()))
      << "SweepQR: a stage's rows and their numbers";
  CHECK_EQ(stage.rows.cols(), stage.state_size + static_cast<Eigen::Index>(stage.columns.size()))
      << "SweepQR: a stage's rows read its state and its columns";
  CHECK(stage.transition.size() == 0 || stage.transition.cols() == stage.rows.cols())
      << "SweepQR: a stage's transition reads its state and its columns";
  for (const Stage::Block& block : stage.blocks) {
    CHECK(block.row0 >= 0 && block.rows >= 0 && block.row0 + block.rows <= stage.rows.rows() &&
          std::is_sorted(block.reads.begin(), block.reads.end()) &&
          (block.reads.empty() ||
           (block.reads.front() >= 0 && block.reads.back() < stage.rows.cols())))
        << "SweepQR: a stage's block outside its rows or columns";
  }
  std::vector<Stage>& stages = *stages_;
  if (stages.empty()) {
    CHECK_EQ(stage.state_size, 0) << "SweepQR: the first stage has no state of its own";
  } else {
    CHECK_EQ(stages.back().transition.rows(), stage.state_size)
        << "SweepQR: a transition gives the next stage's state";
  }
  rows_ += stage.rows.rows();
  stacked_->push_back(Stack(stage));
  stage.rows.resize(0, stage.rows.cols());  // kept stacked only
  stages.push_back(std::move(stage));
}

void SweepQR::AddRow(Eigen::Index row_index, std::vector<std::pair<Eigen::Index, double>> entries) {
  ++rows_;
  sparse_rows_.push_back({row_index, std::move(entries)});
}

bool SweepQR::Factorize() {
  const std::vector<Stage>& stages = *stages_;
  CHECK(!stages.empty()) << "SweepQR: no stage";
  CHECK_EQ(stages.back().transition.rows(), 0) << "SweepQR: the last stage has no next state";
  const int S = static_cast<int>(stages.size());
  CheckRowsAndColumns();
  // Each column is eliminated at the first stage that reads it (0 when none does).
  std::vector<int> due(cols_, S);
  for (int s = S - 1; s >= 0; --s)
    for (const Eigen::Index j : stages[s].columns) due[j] = s;
  for (int& d : due) d = d == S ? 0 : d;
  // A sparse row joins at the stage where its first column (in the sweep's order) is due.
  std::vector<std::vector<int>> rows_at(S);
  for (size_t g = 0; g < sparse_rows_.size(); ++g) {
    int at = 0;
    for (const auto& entry : sparse_rows_[g].entries) at = std::max(at, due[entry.first]);
    rows_at[at].push_back(static_cast<int>(g));
  }

  steps_.assign(S, {});
  position_.assign(cols_, -1);
  column_at_.assign(cols_, -1);
  Sweep sweep;
  sweep.slot.assign(cols_, -1);
  for (int s = S - 1; s >= 0; --s)
    if (!FactorizeStage(s, due, rows_at[s], &sweep)) return false;
  CHECK_EQ(sweep.next_position, cols_) << "SweepQR: a column left uneliminated";
  return true;
}

void SweepQR::CheckRowsAndColumns() const {
  // The rows' numbers a permutation of [0, rows), the columns inside z.
  std::vector<char> numbered(rows_, 0);
  const auto number = [&](Eigen::Index row) {
    CHECK(row >= 0 && row < rows_ && !numbered[row])
        << "SweepQR: row number " << row << " out of range or taken twice";
    numbered[row] = 1;
  };
  const auto inside = [&](Eigen::Index j) {
    CHECK(j >= 0 && j < cols_) << "SweepQR: column " << j << " outside z's " << cols_;
  };
  for (const Stage& stage : *stages_) {
    for (const Eigen::Index row : stage.row_index) number(row);
    for (const Eigen::Index j : stage.columns) inside(j);
  }
  for (const GlobalRow& row : sparse_rows_) {
    number(row.row_index);
    for (const auto& entry : row.entries) inside(entry.first);
  }
}

bool SweepQR::FactorizeStage(int s, const std::vector<int>& due, const std::vector<int>& rows_at,
                             Sweep* sweep) {
  Eigen::MatrixXd& frontier = sweep->frontier;
  std::vector<Eigen::Index>& frontier_columns = sweep->frontier_columns;
  std::vector<Eigen::Index>& slot = sweep->slot;
  const Stage& stage = (*stages_)[s];
  Step& step = steps_[s];
  const int d = stage.state_size;
  // The stacked matrix's global columns: the frontier's, the stage's, the joining rows'.
  std::vector<Eigen::Index> global = frontier_columns;
  global.insert(global.end(), stage.columns.begin(), stage.columns.end());
  for (const int g : rows_at)
    for (const auto& entry : sparse_rows_[g].entries) global.push_back(entry.first);
  if (s == 0) {  // everything left, also columns no row reads (zero columns of A)
    for (Eigen::Index j = 0; j < cols_; ++j)
      if (position_[j] < 0) global.push_back(j);
  }
  std::sort(global.begin(), global.end());
  global.erase(std::unique(global.begin(), global.end()), global.end());
  step.eliminated_columns.clear();
  step.frontier_columns.clear();
  for (const Eigen::Index j : global)
    (due[j] == s || s == 0 ? step.eliminated_columns : step.frontier_columns).push_back(j);
  const Eigen::Index E = static_cast<Eigen::Index>(step.eliminated_columns.size());
  const Eigen::Index width = E + d + static_cast<Eigen::Index>(step.frontier_columns.size());
  for (Eigen::Index i = 0; i < E; ++i) slot[step.eliminated_columns[i]] = i;
  for (size_t i = 0; i < step.frontier_columns.size(); ++i)
    slot[step.frontier_columns[i]] = E + d + static_cast<Eigen::Index>(i);

  step.state_size = d;
  step.frontier_in = frontier.rows();
  const StackedRows& stacked = (*stacked_)[s];
  step.appended = stacked.row_index;
  for (const int g : rows_at) step.appended.push_back(sparse_rows_[g].row_index);
  step.height = step.frontier_in + stacked.rows.rows() -
                static_cast<Eigen::Index>(stacked.row_index.size()) +
                static_cast<Eigen::Index>(step.appended.size());
  const Eigen::Index height = step.height;
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(height, width);
  // The frontier, carried back through x_{s+1} = T_s [x_s; z(columns_s)].
  const auto scatter = [&](const Eigen::MatrixXd& block, Eigen::Index row0) {
    W.block(row0, E, block.rows(), d) += block.leftCols(d);
    for (size_t i = 0; i < stage.columns.size(); ++i)
      W.block(row0, slot[stage.columns[i]], block.rows(), 1) += block.col(d + i);
  };
  if (step.frontier_in > 0) {
    const Eigen::Index next_d = stage.transition.rows();
    if (next_d > 0) scatter(frontier.leftCols(next_d) * stage.transition, 0);
    for (size_t i = 0; i < frontier_columns.size(); ++i)
      W.col(slot[frontier_columns[i]]).head(step.frontier_in) += frontier.col(next_d + i);
  }
  scatter(stacked.rows, step.frontier_in);
  Eigen::Index row = step.frontier_in + stacked.rows.rows();
  for (const int g : rows_at) {
    for (const auto& [j, value] : sparse_rows_[g].entries) W(row, slot[j]) += value;
    ++row;
  }
  if (height < E) return false;
  step.qr.compute(W);
  const Eigen::Index rank_rows = std::min(height, width);
  step.eliminated = E;
  step.frontier_out = rank_rows - E;
  const Eigen::MatrixXd R = step.qr.matrixQR().topRows(rank_rows).triangularView<Eigen::Upper>();
  step.final_rows = R.topRows(E);
  frontier = R.block(E, E, step.frontier_out, width - E);
  frontier_columns = step.frontier_columns;
  for (const Eigen::Index j : step.eliminated_columns) {
    position_[j] = sweep->next_position;
    column_at_[sweep->next_position++] = j;
  }
  return true;
}

Eigen::Index SweepQR::LargestFrontier() const {
  Eigen::Index largest = 0;
  for (const Step& step : steps_) largest = std::max(largest, step.frontier_out);
  return largest;
}

Eigen::VectorXd SweepQR::AbsDiagonal() const {
  Eigen::VectorXd diagonal(cols_);
  for (const Step& step : steps_)
    for (Eigen::Index i = 0; i < step.eliminated; ++i)
      diagonal(position_[step.eliminated_columns[i]]) = std::abs(step.final_rows(i, i));
  return diagonal;
}

void SweepQR::ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const {
  CHECK_EQ(x.rows(), rows_) << "SweepQR::ApplyQTranspose: rows";
  const Eigen::Index m = x.cols();
  Eigen::MatrixXd out(rows_, m);
  Eigen::Index rest = cols_;
  Eigen::MatrixXd frontier(0, m);
  for (int s = static_cast<int>(steps_.size()) - 1; s >= 0; --s) {
    const Step& step = steps_[s];
    Eigen::MatrixXd v(step.height, m);
    v.topRows(step.frontier_in) = frontier;
    Eigen::Index row = step.frontier_in;
    for (const ReducedBlock& reduced :
         (*stacked_)[s].reduced) {  // its triangle's rows in v, the rest below
      const Eigen::Index r = static_cast<Eigen::Index>(reduced.rows.size());
      Eigen::MatrixXd u(r, m);
      for (Eigen::Index i = 0; i < r; ++i) u.row(i) = x.row(reduced.rows[i]);
      u.applyOnTheLeft(reduced.qr.householderQ().adjoint());
      v.middleRows(row, reduced.kept) = u.topRows(reduced.kept);
      row += reduced.kept;
      out.middleRows(rest, r - reduced.kept) = u.bottomRows(r - reduced.kept);
      rest += r - reduced.kept;
    }
    for (size_t i = 0; i < step.appended.size(); ++i) v.row(row + i) = x.row(step.appended[i]);
    v.applyOnTheLeft(step.qr.householderQ().adjoint());
    for (Eigen::Index i = 0; i < step.eliminated; ++i)
      out.row(position_[step.eliminated_columns[i]]) = v.row(i);
    frontier = v.middleRows(step.eliminated, step.frontier_out);
    const Eigen::Index below = v.rows() - step.eliminated - step.frontier_out;
    out.middleRows(rest, below) = v.bottomRows(below);
    rest += below;
  }
  CHECK_EQ(rest, rows_);
  x = out;
}

void SweepQR::ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const {
  CHECK_EQ(x.rows(), rows_) << "SweepQR::ApplyQ: rows";
  const Eigen::Index m = x.cols();
  const Eigen::MatrixXd coordinates = x.topRows(cols_);
  // Where each stage's rows below its R and frontier went: after those of the later stages.
  std::vector<Eigen::Index> rest_at(steps_.size());
  Eigen::Index rest = cols_;
  for (int s = static_cast<int>(steps_.size()) - 1; s >= 0; --s) {
    const Step& step = steps_[s];
    rest_at[s] = rest;
    rest += (*stacked_)[s].dropped + step.height - step.eliminated - step.frontier_out;
  }
  Eigen::MatrixXd out(rows_, m);
  Eigen::MatrixXd frontier(0, m);
  for (size_t s = 0; s < steps_.size(); ++s) {
    const Step& step = steps_[s];
    const StackedRows& stacked = (*stacked_)[s];
    const Eigen::Index height = step.height;
    Eigen::MatrixXd v(height, m);
    for (Eigen::Index i = 0; i < step.eliminated; ++i)
      v.row(i) = coordinates.row(position_[step.eliminated_columns[i]]);
    v.middleRows(step.eliminated, step.frontier_out) = frontier;
    const Eigen::Index below = height - step.eliminated - step.frontier_out;
    v.bottomRows(below) = x.middleRows(rest_at[s] + stacked.dropped, below);
    v.applyOnTheLeft(step.qr.householderQ());
    frontier = v.topRows(step.frontier_in);
    Eigen::Index row = step.frontier_in, dropped = rest_at[s];
    for (const ReducedBlock& reduced : stacked.reduced) {
      const Eigen::Index r = static_cast<Eigen::Index>(reduced.rows.size());
      Eigen::MatrixXd u(r, m);
      u.topRows(reduced.kept) = v.middleRows(row, reduced.kept);
      u.bottomRows(r - reduced.kept) = x.middleRows(dropped, r - reduced.kept);
      u.applyOnTheLeft(reduced.qr.householderQ());
      for (Eigen::Index i = 0; i < r; ++i) out.row(reduced.rows[i]) = u.row(i);
      row += reduced.kept;
      dropped += r - reduced.kept;
    }
    for (size_t i = 0; i < step.appended.size(); ++i) out.row(step.appended[i]) = v.row(row + i);
  }
  x = out;
}

Eigen::MatrixXd SweepQR::SolveR(const Eigen::MatrixXd& y) const {
  CHECK_EQ(y.rows(), cols_) << "SweepQR::SolveR: rows";
  // Back substitution in the reverse order of elimination: the first stage's columns first, then
  // stage by stage forward, each stage's state from the last one's by its transition (it reads
  // only columns solved before).
  Eigen::MatrixXd z(cols_, y.cols());
  Eigen::MatrixXd state(0, y.cols());
  for (size_t s = 0; s < steps_.size(); ++s) {
    const Step& step = steps_[s];
    const Stage& stage = (*stages_)[s];
    const Eigen::Index E = step.eliminated;
    const int d = step.state_size;
    Eigen::MatrixXd rhs(E, y.cols());
    for (Eigen::Index i = 0; i < E; ++i) rhs.row(i) = y.row(position_[step.eliminated_columns[i]]);
    if (d > 0) rhs.noalias() -= step.final_rows.middleCols(E, d) * state;
    for (size_t k = 0; k < step.frontier_columns.size(); ++k)
      rhs.noalias() -= step.final_rows.col(E + d + k) * z.row(step.frontier_columns[k]);
    const Eigen::MatrixXd solved =
        step.final_rows.leftCols(E).triangularView<Eigen::Upper>().solve(rhs);
    for (Eigen::Index i = 0; i < E; ++i) z.row(step.eliminated_columns[i]) = solved.row(i);
    if (s + 1 < steps_.size()) {
      Eigen::MatrixXd next = stage.transition.leftCols(d) * state;
      for (size_t k = 0; k < stage.columns.size(); ++k)
        next.noalias() += stage.transition.col(d + k) * z.row(stage.columns[k]);
      state = std::move(next);
    }
  }
  return z;
}

Eigen::MatrixXd SweepQR::SolveRTranspose(const Eigen::MatrixXd& x) const {
  CHECK_EQ(x.rows(), cols_) << "SweepQR::SolveRTranspose: rows";
  // SolveR's substitution transposed, so in its reverse order: from the last stage back, each
  // stage's rows solved on what the later stages' rows have left of x at its eliminated columns
  // (read directly, as a frontier, or through the states their transitions carried forward), then
  // what they read themselves (frontier columns, x_s) taken off in turn.
  const Eigen::Index m = x.cols();
  Eigen::MatrixXd y(cols_, m);
  Eigen::MatrixXd left = x;           // x less the solved rows' share, by z's columns
  Eigen::MatrixXd state_share(0, m);  // the solved rows' share of x_{s+1}
  for (int s = static_cast<int>(steps_.size()) - 1; s >= 0; --s) {
    const Step& step = steps_[s];
    const Stage& stage = (*stages_)[s];
    const Eigen::Index E = step.eliminated;
    const int d = step.state_size;
    Eigen::MatrixXd on_state = Eigen::MatrixXd::Zero(d, m);
    if (state_share.rows() > 0) {  // x_{s+1} = T_s [x_s; z(columns_s)]
      const Eigen::MatrixXd back = stage.transition.transpose() * state_share;
      on_state = back.topRows(d);
      for (size_t k = 0; k < stage.columns.size(); ++k)
        left.row(stage.columns[k]) -= back.row(d + static_cast<Eigen::Index>(k));
    }
    Eigen::MatrixXd w(E, m);
    for (Eigen::Index i = 0; i < E; ++i) w.row(i) = left.row(step.eliminated_columns[i]);
    if (E > 0)  // (an empty triangular solve reads an empty matrix's first entry)
      step.final_rows.leftCols(E).triangularView<Eigen::Upper>().transpose().solveInPlace(w);
    for (Eigen::Index i = 0; i < E; ++i) y.row(position_[step.eliminated_columns[i]]) = w.row(i);
    for (size_t k = 0; k < step.frontier_columns.size(); ++k)
      left.row(step.frontier_columns[k]).noalias() -=
          step.final_rows.col(E + d + static_cast<Eigen::Index>(k)).transpose() * w;
    state_share = on_state;
    if (d > 0) state_share.noalias() += step.final_rows.middleCols(E, d).transpose() * w;
  }
  return y;
}

Eigen::VectorXd SweepQR::Variances(const std::vector<Combination>& combinations) const {
  const int S = static_cast<int>(steps_.size());
  // Each combination at the last stage (in SolveR's order) that eliminates one of its columns.
  std::vector<int> eliminated_at(cols_, 0);
  for (int s = 0; s < S; ++s)
    for (const Eigen::Index j : steps_[s].eliminated_columns) eliminated_at[j] = s;
  std::vector<std::vector<size_t>> due(S);
  for (size_t c = 0; c < combinations.size(); ++c) {
    int at = 0;
    for (const auto& entry : combinations[c]) at = std::max(at, eliminated_at[entry.first]);
    due[at].push_back(c);
  }
  Eigen::VectorXd variance =
      Eigen::VectorXd::Constant(static_cast<Eigen::Index>(combinations.size()), NAN);
  // The covariance of u_s = [x_s; the frontier's columns], then of w_s = [the eliminated
  // columns; u_s]: z_E = R_E^-1 (y - [R_x R_f] u_s) with y independent of u_s.
  Eigen::MatrixXd u_covariance(0, 0);
  std::vector<Eigen::Index> slot(cols_, -1);  // a column's place in w_s
  for (int s = 0; s < S; ++s) {
    const Step& step = steps_[s];
    const Eigen::Index E = step.eliminated, d = step.state_size,
                       f = static_cast<Eigen::Index>(step.frontier_columns.size()), u = d + f;
    CHECK_EQ(u_covariance.rows(), u) << "SweepQR::Variances: stage " << s << "'s state";
    const auto R_E = step.final_rows.leftCols(E).triangularView<Eigen::Upper>();
    // (Empty solves skipped: Eigen's triangular solve reads an empty matrix's first entry.)
    Eigen::MatrixXd B(E, u), R_E_inverse(E, E);
    if (E > 0 && u > 0) B = R_E.solve(step.final_rows.rightCols(u));
    if (E > 0) R_E_inverse = R_E.solve(Eigen::MatrixXd::Identity(E, E));
    Eigen::MatrixXd w_covariance(E + u, E + u);
    const Eigen::MatrixXd B_covariance = B * u_covariance;
    w_covariance.topLeftCorner(E, E) =
        R_E_inverse * R_E_inverse.transpose() + B_covariance * B.transpose();
    w_covariance.topRightCorner(E, u) = -B_covariance;
    w_covariance.bottomLeftCorner(u, E) = -B_covariance.transpose();
    w_covariance.bottomRightCorner(u, u) = u_covariance;
    for (Eigen::Index i = 0; i < E; ++i) slot[step.eliminated_columns[i]] = i;
    for (Eigen::Index k = 0; k < f; ++k) slot[step.frontier_columns[k]] = E + d + k;
    for (const size_t c : due[s]) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(E + u);
      bool present = true;
      for (const auto& [j, weight] : combinations[c]) {
        present = present && slot[j] >= 0;
        if (slot[j] >= 0) e(slot[j]) += weight;
      }
      if (present) variance(static_cast<Eigen::Index>(c)) = e.dot(w_covariance * e);
    }
    if (s + 1 < S) {
      // u_{s+1} = M w_s: the next state by the transition, the next frontier's columns selected.
      const Stage& stage = (*stages_)[s];
      const Step& next = steps_[s + 1];
      const Eigen::Index next_d = stage.transition.rows(),
                         next_f = static_cast<Eigen::Index>(next.frontier_columns.size());
      Eigen::MatrixXd M = Eigen::MatrixXd::Zero(next_d + next_f, E + u);
      M.block(0, E, next_d, d) = stage.transition.leftCols(d);
      for (size_t k = 0; k < stage.columns.size(); ++k) {
        CHECK_GE(slot[stage.columns[k]], 0) << "SweepQR::Variances: a stage's column unread";
        M.block(0, slot[stage.columns[k]], next_d, 1) += stage.transition.col(d + k);
      }
      for (Eigen::Index k = 0; k < next_f; ++k) {
        CHECK_GE(slot[next.frontier_columns[k]], 0) << "SweepQR::Variances: a frontier column";
        M(next_d + k, slot[next.frontier_columns[k]]) = 1.0;
      }
      u_covariance = M * w_covariance * M.transpose();
    }
    for (const Eigen::Index j : step.eliminated_columns) slot[j] = -1;
    for (const Eigen::Index j : step.frontier_columns) slot[j] = -1;
  }
  return variance;
}

SweepQR::Ordered SweepQR::InColumnOrder() const {
  // R over z in elimination order: each stage's rows with x_s = Psi_s z written out (Psi_s,
  // carried forward, reads only columns eliminated after the stage's own).
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(cols_, cols_);
  Eigen::MatrixXd psi(0, cols_);  // d_s x cols, by position
  for (size_t s = 0; s < steps_.size(); ++s) {
    const Step& step = steps_[s];
    const Stage& stage = (*stages_)[s];
    const Eigen::Index E = step.eliminated;
    const int d = step.state_size;
    for (Eigen::Index i = 0; i < E; ++i) {
      auto out = R.row(position_[step.eliminated_columns[i]]);
      for (Eigen::Index k = 0; k < E; ++k)
        out(position_[step.eliminated_columns[k]]) += step.final_rows(i, k);
      if (d > 0) out += step.final_rows.row(i).segment(E, d) * psi;
      for (size_t k = 0; k < step.frontier_columns.size(); ++k)
        out(position_[step.frontier_columns[k]]) += step.final_rows(i, E + d + k);
    }
    if (s + 1 < steps_.size()) {
      Eigen::MatrixXd next = stage.transition.leftCols(d) * psi;
      for (size_t k = 0; k < stage.columns.size(); ++k)
        next.col(position_[stage.columns[k]]) += stage.transition.col(d + k);
      psi = std::move(next);
    }
  }
  // Its columns put back in z's order, its rows sorted by their first nonzero: a staircase.
  std::vector<Eigen::Index> first(cols_, cols_);
  Ordered ordered;
  ordered.rows.resize(cols_);
  for (Eigen::Index p = 0; p < cols_; ++p)
    for (Eigen::Index q = p; q < cols_; ++q)
      if (R(p, q) != 0.0) first[p] = std::min(first[p], column_at_[q]);
  std::iota(ordered.rows.begin(), ordered.rows.end(), 0);
  std::stable_sort(ordered.rows.begin(), ordered.rows.end(),
                   [&first](Eigen::Index a, Eigen::Index b) { return first[a] < first[b]; });
  std::vector<Eigen::Index> first_column(cols_);
  for (Eigen::Index i = 0; i < cols_; ++i)
    first_column[i] = std::min(first[ordered.rows[i]], cols_ - 1);
  Eigen::MatrixXd& staircase = ordered.qr.Start(cols_, first_column);
  for (Eigen::Index i = 0; i < cols_; ++i)
    for (Eigen::Index j = first_column[i]; j < cols_; ++j)
      staircase(i, j) = R(ordered.rows[i], position_[j]);
  ordered.qr.Factorize();
  return ordered;
}

void SweepQR::Ordered::ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> coordinates) const {
  Eigen::MatrixXd staircase(coordinates.rows(), coordinates.cols());
  for (size_t i = 0; i < rows.size(); ++i) staircase.row(i) = coordinates.row(rows[i]);
  qr.ApplyQTranspose(staircase);
  coordinates = staircase;
}

void SweepQR::Ordered::ApplyQ(Eigen::Ref<Eigen::MatrixXd> coordinates) const {
  Eigen::MatrixXd staircase = coordinates;
  qr.ApplyQ(staircase);
  for (size_t i = 0; i < rows.size(); ++i) coordinates.row(rows[i]) = staircase.row(i);
}

Eigen::MatrixXd SweepQR::UpperR() const {
  return InColumnOrder().qr.RBlock().triangularView<Eigen::Upper>();
}

}  // namespace railvbi
