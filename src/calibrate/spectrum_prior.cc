#include "railvbi/calibrate/spectrum_prior.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "railvbi/core/brent_minimum.h"
#include "railvbi/core/constants.h"

namespace railvbi {

Eigen::SparseMatrix<double> SpectrumPriorRows(int num_knots, double spacing_m,
                                              const SpectrumShape& shape) {
  CHECK_GE(num_knots, 3) << "SpectrumPriorRows: fewer than 3 knots";
  const double h = spacing_m, a = shape.Or_radpm, b = shape.Oc_radpm;
  // Unit Av: the white noise's intensity is pi Oc^2; averaged over h its variance is that / h.
  const double scale = std::sqrt(h / kPi) / b;
  const double second = 1.0 / (h * h), first = (a + b) / (2.0 * h), zeroth = a * b;
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 1; i + 1 < num_knots; ++i) {
    entries.emplace_back(i - 1, i - 1, scale * (second - first));
    entries.emplace_back(i - 1, i, scale * (zeroth - 2.0 * second));
    entries.emplace_back(i - 1, i + 1, scale * (second + first));
  }
  Eigen::SparseMatrix<double> G(num_knots - 2, num_knots);
  G.setFromTriplets(entries.begin(), entries.end());
  return G;
}

namespace {

// -2 log p(data | Av) up to a constant, and the factor it came from.
struct LevelEvaluation {
  double value = INFINITY;
  Eigen::LLT<Eigen::MatrixXd> llt;
};

// Into *e, whose storage is reused (a fresh knots x knots factor each time costs a sixth more).
void Evaluate(const Eigen::MatrixXd& M, const Eigen::MatrixXd& P0, const Eigen::VectorXd& h,
              double rows, double log_Av, LevelEvaluation* e) {
  e->value = INFINITY;
  e->llt.compute(M + std::exp(-log_Av) * P0);
  if (e->llt.info() != Eigen::Success) return;
  const double log_det = 2.0 * e->llt.matrixLLT().diagonal().array().log().sum();
  e->value = -e->llt.matrixL().solve(h).squaredNorm() + log_det + rows * log_Av;  // h^T H^-1 h
  if (!std::isfinite(e->value)) e->value = INFINITY;
}

}  // namespace

std::optional<SpectrumPosterior> PosteriorWithEstimatedLevel(const Eigen::MatrixXd& M,
                                                             const Eigen::VectorXd& h,
                                                             const Eigen::SparseMatrix<double>& G,
                                                             double Av_guess, double log_range) {
  CHECK(Av_guess > 0.0 && log_range > 0.0) << "PosteriorWithEstimatedLevel: bad search range";
  const Eigen::MatrixXd P0 = Eigen::MatrixXd(G.transpose() * G);
  const double rows = static_cast<double>(G.rows());
  // The search keeps the lowest evaluation's factor (the latest of equal ones, as the search's
  // point is), so the posterior needs no factorization of its own.
  LevelEvaluation best, trial;
  double best_u = 0.0;
  const auto f = [&](double u) {
    Evaluate(M, P0, h, rows, u, &trial);
    const double value = trial.value;
    if (value <= best.value) {
      std::swap(best, trial);
      best_u = u;
    }
    return value;
  };
  const double lo = std::log(Av_guess) - log_range, hi = std::log(Av_guess) + log_range;
  const ScalarMinimum minimum = MinimizeByBrent(f, lo, hi, kSpectrumLevelTolerance);
  if (!std::isfinite(best.value)) return std::nullopt;
  CHECK_EQ(best_u, minimum.x)
      << "PosteriorWithEstimatedLevel: the kept factor is not the minimum's";
  SpectrumPosterior out;
  out.Av = std::exp(minimum.x);
  out.at_bound = minimum.x - lo < 1e-2 || hi - minimum.x < 1e-2;
  out.factor = std::move(best.llt);
  out.mean = out.factor.solve(h);
  out.evaluations = minimum.evaluations;
  return out;
}

Eigen::VectorXd PosteriorVariances(const SpectrumPosterior& posterior,
                                   const Eigen::SparseMatrix<double>& A) {
  const Eigen::MatrixXd& L = posterior.factor.matrixLLT();  // L in the lower triangle
  const Eigen::Index n = L.rows();
  CHECK_EQ(A.cols(), n) << "PosteriorVariances: columns";
  // L^-1 a is zero above a's first nonzero (L is lower triangular), so a block of A's rows is
  // solved on L's trailing block from the earliest of their first nonzeros on.
  const Eigen::SparseMatrix<double, Eigen::RowMajor> by_row = A;
  constexpr Eigen::Index kBlock = 32;
  Eigen::VectorXd variance = Eigen::VectorXd::Zero(A.rows());
  for (Eigen::Index i0 = 0; i0 < A.rows(); i0 += kBlock) {
    const Eigen::Index count = std::min(kBlock, A.rows() - i0);
    Eigen::Index start = n;
    for (Eigen::Index i = i0; i < i0 + count; ++i)
      if (by_row.outerIndexPtr()[i] < by_row.outerIndexPtr()[i + 1])
        start = std::min<Eigen::Index>(start, by_row.innerIndexPtr()[by_row.outerIndexPtr()[i]]);
    if (start == n) continue;  // rows of zeros
    Eigen::MatrixXd W =
        Eigen::MatrixXd(by_row.middleRows(i0, count).transpose()).bottomRows(n - start);
    L.bottomRightCorner(n - start, n - start).triangularView<Eigen::Lower>().solveInPlace(W);
    variance.segment(i0, count) = W.colwise().squaredNorm().transpose();
  }
  return variance;
}

}  // namespace railvbi
