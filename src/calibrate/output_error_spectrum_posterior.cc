// The output-error problem's reported profile: its posterior at the solution under the track
// spectrum's prior, the level estimated from the data.

#include "railvbi/calibrate/output_error_problem.h"

#include <glog/logging.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "output_error_linearization.h"
#include "railvbi/calibrate/sweep_qr.h"
#include "railvbi/core/triangular_gram.h"

namespace railvbi {

namespace {

// The search's centre: the German low-disturbance level (the data move it by decades).
double LevelSearchCentre() { return GermanSpectrum(TrackSpectrumKind::kGermanLow).Av_m2radpm; }

}  // namespace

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
      PosteriorWithEstimatedLevel(M, h, G, LevelSearchCentre());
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
      FindSpectrumLevel(evaluate, rows, LevelSearchCentre());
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

}  // namespace railvbi
