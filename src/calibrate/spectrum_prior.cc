#include "railvbi/calibrate/spectrum_prior.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <utility>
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

std::optional<SpectrumLevel> FindSpectrumLevel(
    const std::function<std::optional<double>(double)>& spread, double rows, double Av_guess,
    double log_range) {
  CHECK(Av_guess > 0.0 && log_range > 0.0 && rows > 0.0) << "FindSpectrumLevel: bad range";
  const double lo = std::log(Av_guess) - log_range, hi = std::log(Av_guess) + log_range;
  // The root of g(u) = log(spread(u) / rows) - u (the slope's sign reversed and made nearly
  // linear: the fixed point of u <- log(spread(u) / rows), the EM update of the level) lies in
  // [a, b]: g > 0 below it. A failed evaluation (H not positive definite: a prior too weak for
  // the data's null space) counts as above it.
  double a = lo, b = hi;
  bool a_open = true, b_open = true;  // a (b) is the range's edge, not yet evaluated
  bool failed_above = false;          // b is where an evaluation failed
  SpectrumLevel out;
  double u = std::log(Av_guess);
  std::optional<double> g, previous_u, previous_g;
  const auto evaluate = [&](double at) -> std::optional<double> {
    ++out.evaluations;
    const std::optional<double> value = spread(at);
    if (!value || !(*value > 0.0) || !std::isfinite(*value)) return std::nullopt;
    return std::log(*value / rows) - at;
  };
  g = evaluate(u);
  for (;;) {
    double next;
    if (!g) {
      b = u;
      b_open = false;
      failed_above = true;
      next = 0.5 * (a + b);
    } else {
      if (*g > 0.0) {
        a = u;
        a_open = false;
      } else {
        b = u;
        b_open = false;
        failed_above = false;
      }
      // The secant through the last two points, else the EM step (converged when it is below
      // the tolerance), kept to the range; bisection when it leaves the bracket (whose ends
      // count as inside while they are the range's own, unevaluated).
      next = previous_g && *previous_g != *g ? u - *g * (u - *previous_u) / (*g - *previous_g)
                                             : u + *g;
      if (std::abs(next - u) < kSpectrumLevelTolerance) break;
      next = std::clamp(next, lo, hi);
      const bool inside =
          (next > a || (a_open && next == a)) && (next < b || (b_open && next == b));
      if (!inside) next = 0.5 * (a + b);
    }
    if (std::abs(next - u) < kSpectrumLevelTolerance) break;
    CHECK_LT(out.evaluations, kMaxLevelEvaluations) << "FindSpectrumLevel: no convergence";
    if (g) {
      previous_u = u;
      previous_g = g;
    }
    u = next;
    g = evaluate(u);
  }
  if (!g) return std::nullopt;
  out.Av = std::exp(u);
  out.at_bound = u - lo < 1e-2 || hi - u < 1e-2 || (failed_above && b - u < 1e-2);
  return out;
}

std::optional<SpectrumPosterior> PosteriorWithEstimatedLevel(const Eigen::MatrixXd& M,
                                                             const Eigen::VectorXd& h,
                                                             const Eigen::SparseMatrix<double>& G,
                                                             double Av_guess, double log_range) {
  const Eigen::MatrixXd P0 = Eigen::MatrixXd(G.transpose() * G);
  // Each evaluation into `latest`, whose storage is reused (a fresh knots x knots factor each
  // time costs a sixth more); the search ends on the level it returns.
  SpectrumPosterior latest;
  const auto spread = [&](double u) -> std::optional<double> {
    latest.factor.compute(M + std::exp(-u) * P0);
    if (latest.factor.info() != Eigen::Success) return std::nullopt;
    latest.mean = latest.factor.solve(h);
    return (G * latest.mean).squaredNorm() + PosteriorVariances(latest, G).sum();
  };
  const std::optional<SpectrumLevel> level =
      FindSpectrumLevel(spread, static_cast<double>(G.rows()), Av_guess, log_range);
  if (!level) return std::nullopt;
  SpectrumPosterior out = std::move(latest);
  out.Av = level->Av;
  out.at_bound = level->at_bound;
  out.evaluations = level->evaluations;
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
