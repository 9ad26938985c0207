// The output-error problem's row order and layout: the sweeps' stages, the choice between the
// factorizations, and where each row of the inner problem goes.

#include "railvbi/calibrate/output_error_problem.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "output_error_linearization.h"

namespace railvbi {
namespace {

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

}  // namespace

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
  stage_begin_ = SweepStageBegins(factorization_);
  stage_knots_ = StageKnots(stage_begin_);
  if (factorization_ == InnerFactorization::kJointSweep) {
    OrderRowsInOneSweep();
  } else {
    OrderRowsInEachCrossingsSweep();
  }
  // The knots the sweep that carries the gauge reads at each stage (GaugeStages): the joint
  // sweep's every crossing's, otherwise the first crossing's.
  std::vector<std::vector<int>> gauge_knots = stage_knots_[0];
  for (int c = 1; c < num_crossings() && factorization_ == InnerFactorization::kJointSweep; ++c) {
    for (size_t s = 0; s < gauge_knots.size(); ++s) {
      std::vector<int>& knots = gauge_knots[s];
      knots.insert(knots.end(), stage_knots_[c][s].begin(), stage_knots_[c][s].end());
      std::sort(knots.begin(), knots.end());
      knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
    }
  }
  gauge_stages_ = GaugeStages(gauge_knots);
}

void OutputErrorProblem::OrderRowsInOneSweep() {
  const int C = num_crossings();
  // One sweep on all of z, its rows numbered in Linearize's order.
  std::vector<Eigen::Index> all(nz_);
  std::iota(all.begin(), all.end(), Eigen::Index{0});
  groups_.assign(1, {});
  groups_[0].columns = all;
  sweep_column_.assign(C, all);
  group_row0_.assign(C, 0);
  row_position_.resize(rows_);
  std::iota(row_position_.begin(), row_position_.end(), Eigen::Index{0});
}

void OutputErrorProblem::OrderRowsInEachCrossingsSweep() {
  const int C = num_crossings(), K = num_coefficients_;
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
}

}  // namespace railvbi
