// The output-error problem's residuals and robust weights: the whitened measurement residuals,
// the Huber reweighting, the null draws of the model-fit test.

#include "railvbi/calibrate/output_error_problem.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "output_error_linearization.h"

namespace railvbi {
namespace {

// The null draws' seed: fixed, so that the model-fit test of the same data says the same every
// time (its p-values are then a property of the data, not of the draw).
constexpr unsigned kNullDrawsSeed = 20201;

}  // namespace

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
  std::mt19937_64 rng(kNullDrawsSeed);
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
