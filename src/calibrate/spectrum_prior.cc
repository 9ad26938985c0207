#include "railvbi/calibrate/spectrum_prior.h"

#include <glog/logging.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <vector>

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

LevelEvaluation Evaluate(const Eigen::MatrixXd& M, const Eigen::MatrixXd& P0,
                         const Eigen::VectorXd& h, double rows, double log_Av) {
  LevelEvaluation e;
  e.llt.compute(M + std::exp(-log_Av) * P0);
  if (e.llt.info() != Eigen::Success) return e;
  const Eigen::VectorXd x = e.llt.solve(h);
  const double log_det = 2.0 * e.llt.matrixLLT().diagonal().array().log().sum();
  e.value = -h.dot(x) + log_det + rows * log_Av;
  if (!std::isfinite(e.value)) e.value = INFINITY;
  return e;
}

}  // namespace

std::optional<SpectrumPosterior> PosteriorWithEstimatedLevel(const Eigen::MatrixXd& M,
                                                             const Eigen::VectorXd& h,
                                                             const Eigen::SparseMatrix<double>& G,
                                                             double Av_guess, double log_range) {
  CHECK(Av_guess > 0.0 && log_range > 0.0) << "PosteriorWithEstimatedLevel: bad search range";
  const Eigen::MatrixXd P0 = Eigen::MatrixXd(G.transpose() * G);
  const double rows = static_cast<double>(G.rows());
  SpectrumPosterior out;
  const auto f = [&](double u) {
    ++out.evaluations;
    return Evaluate(M, P0, h, rows, u).value;
  };
  // Golden sections on u = log Av to a width of 1e-3 (0.1% in Av).
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  const double lo0 = std::log(Av_guess) - log_range, hi0 = std::log(Av_guess) + log_range;
  double lo = lo0, hi = hi0;
  double u1 = hi - ratio * (hi - lo), u2 = lo + ratio * (hi - lo);
  double f1 = f(u1), f2 = f(u2);
  while (hi - lo > 1e-3) {
    if (f1 <= f2) {
      hi = u2;
      u2 = u1;
      f2 = f1;
      u1 = hi - ratio * (hi - lo);
      f1 = f(u1);
    } else {
      lo = u1;
      u1 = u2;
      f1 = f2;
      u2 = lo + ratio * (hi - lo);
      f2 = f(u2);
    }
  }
  const double u = 0.5 * (lo + hi);
  LevelEvaluation best = Evaluate(M, P0, h, rows, u);
  if (!std::isfinite(best.value)) return std::nullopt;
  out.Av = std::exp(u);
  out.at_bound = u - lo0 < 1e-2 || hi0 - u < 1e-2;
  out.mean = best.llt.solve(h);
  out.covariance = best.llt.solve(Eigen::MatrixXd::Identity(M.rows(), M.cols()));
  return out;
}

}  // namespace railvbi
