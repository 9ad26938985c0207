#ifndef RAILVBI_TESTS_CALIBRATE_RANDOM_SWEEP_PROBLEM_H_
#define RAILVBI_TESTS_CALIBRATE_RANDOM_SWEEP_PROBLEM_H_

// Random least-squares problems in SweepQR's multiple-shooting form, shaped like the output-error
// calibrator's on one crossing: a knot window sliding with the stages and a second one behind it,
// states that grow and shrink, start states entering at later stages with priors of their own,
// knots no stage reads, roughness-like rows on knot triples, the rows numbered out of order.

#include <Eigen/Core>
#include <algorithm>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "railvbi/calibrate/sweep_qr.h"

namespace railvbi {

inline constexpr int kRowsPerStage = 10;
// Start states: kFirstStarts read by stage 0; stages 1 to kEntering add 2 each.
inline constexpr int kFirstStarts = 6, kEntering = 3;

struct SweepProblem {
  Eigen::MatrixXd A;  // in the caller's row numbering
  Eigen::VectorXd b;
  std::vector<SweepQR::Stage> stages;
  std::vector<std::pair<Eigen::Index, std::vector<std::pair<Eigen::Index, double>>>> sparse;
};

inline SweepProblem RandomSweepProblem(int num_stages, int knots, unsigned seed,
                                       int rows_per_stage = kRowsPerStage) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> state(2, 6);
  const Eigen::Index nz = knots + kFirstStarts + 2 * kEntering;
  const Eigen::Index rows =
      rows_per_stage * num_stages + (knots - 2) + (kFirstStarts + 2 * kEntering);
  std::vector<Eigen::Index> number(rows);  // the caller's numbering: a shuffle
  std::iota(number.begin(), number.end(), 0);
  std::shuffle(number.begin(), number.end(), rng);
  SweepProblem p;
  p.A = Eigen::MatrixXd::Zero(rows, nz);
  p.b = Eigen::VectorXd::NullaryExpr(rows, [&] { return normal(rng); });
  Eigen::Index next_row = 0;
  Eigen::MatrixXd psi(0, nz);  // d x_s / d z
  int d = 0;
  for (int s = 0; s < num_stages; ++s) {
    SweepQR::Stage stage;
    stage.state_size = d;
    // Two windows of four knots, 9 apart, moving by 3 a stage; the first 2 knots and the last
    // few are read by no stage.
    const int front = 11 + 3 * s, rear = front - 9;
    for (int k = rear; k < rear + 4; ++k) stage.columns.push_back(k);
    for (int k = std::max(front, rear + 4); k < std::min(front + 4, knots - 3); ++k)
      stage.columns.push_back(k);
    if (s == 0) {
      for (int j = 0; j < kFirstStarts; ++j) stage.columns.push_back(knots + j);
    } else if (s <= kEntering) {
      for (int j = 0; j < 2; ++j) stage.columns.push_back(knots + kFirstStarts + 2 * (s - 1) + j);
    }
    const Eigen::Index width = d + static_cast<Eigen::Index>(stage.columns.size());
    stage.rows = Eigen::MatrixXd::NullaryExpr(rows_per_stage, width, [&] { return normal(rng); });
    const int next = s + 1 < num_stages ? state(rng) : 0;
    stage.transition = Eigen::MatrixXd::NullaryExpr(next, width, [&] { return normal(rng); });
    const auto written_out = [&](const Eigen::MatrixXd& local) {
      Eigen::MatrixXd out = local.leftCols(d) * psi;
      for (size_t k = 0; k < stage.columns.size(); ++k)
        out.col(stage.columns[k]) += local.col(d + k);
      return out;
    };
    const Eigen::MatrixXd written = written_out(stage.rows);
    for (Eigen::Index i = 0; i < rows_per_stage; ++i) {
      stage.row_index.push_back(number[next_row++]);
      p.A.row(stage.row_index.back()) = written.row(i);
    }
    psi = written_out(stage.transition);
    d = next;
    p.stages.push_back(std::move(stage));
  }
  for (int i = 1; i + 1 < knots; ++i) {
    const Eigen::Index at = number[next_row++];
    std::vector<std::pair<Eigen::Index, double>> entries = {
        {i - 1, normal(rng)}, {i, normal(rng)}, {i + 1, normal(rng)}};
    for (const auto& [j, value] : entries) p.A(at, j) = value;
    p.sparse.emplace_back(at, entries);
  }
  for (Eigen::Index j = knots; j < nz; ++j) {
    const Eigen::Index at = number[next_row++];
    p.A(at, j) = 1.0 + std::abs(normal(rng));
    p.sparse.push_back({at, {{j, p.A(at, j)}}});
  }
  return p;
}

}  // namespace railvbi

#endif  // RAILVBI_TESTS_CALIBRATE_RANDOM_SWEEP_PROBLEM_H_
