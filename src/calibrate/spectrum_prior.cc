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

namespace {

// Where one search ended: on a level it evaluated last (or nothing when none of its evaluations
// succeeded, or it did not converge).
struct SearchEnd {
  double u = 0.0;
  double value = 0.0;
  bool at_bound = false;
};

// The root of g(u) = log(spread(u) / rows) - u (the slope's sign reversed and made nearly
// linear: the fixed point of u <- log(spread(u) / rows), the EM update of the level) from
// `start`, kept in the bracket [a, b] (g > 0 below the root) within [lo, hi]: the EM step first,
// then the secant through the last two points, converged when a secant step is below the
// tolerance (an EM step alone underestimates the distance when the data are weak; on a flat
// stretch, where g repeats itself to the last digit, the steps double instead); bisection
// when a step leaves the bracket (whose ends count as inside while they are the range's own,
// unevaluated) or, the bracket closed, is not below half the step before last (Brent's
// safeguard: the steps must shrink). A failed evaluation (H not positive definite: a prior too
// weak for the data's null space) counts as above the root.
std::optional<SearchEnd> SearchFrom(
    double start, double lo, double hi, double rows,
    const std::function<std::optional<SpectrumLevelPoint>(double)>& evaluate, int* evaluations) {
  double a = lo, b = hi;
  bool a_open = true, b_open = true, failed_above = false, converged = false;
  int own_evaluations = 0;  // this search's, against kMaxLevelEvaluations
  double latest_step = INFINITY, earlier_step = INFINITY;
  std::optional<double> previous_u, previous_g;
  double u = start;
  const auto at = [&](double level) {
    ++*evaluations;
    ++own_evaluations;
    std::optional<SpectrumLevelPoint> point = evaluate(level);
    if (point && !(point->spread > 0.0 && std::isfinite(point->spread) &&
                   std::isfinite(point->value)))
      point.reset();
    return point;
  };
  std::optional<SpectrumLevelPoint> point = at(u);
  for (;;) {
    double next;
    if (!point) {
      b = u;
      b_open = false;
      failed_above = true;
      next = 0.5 * (a + b);
    } else {
      const double g = std::log(point->spread / rows) - u;
      if (g > 0.0) {
        a = u;
        a_open = false;
      } else {
        b = u;
        b_open = false;
        failed_above = false;
      }
      const bool secant = previous_g && *previous_g != g;
      const double shortest =
          previous_u ? 2.0 * std::abs(u - *previous_u) : 10.0 * kSpectrumLevelTolerance;
      next = secant ? u - g * (u - *previous_u) / (g - *previous_g)
                    : u + std::copysign(std::max(std::abs(g), shortest), g);
      if (secant && std::abs(next - u) < kSpectrumLevelTolerance) {
        converged = true;
        break;
      }
      next = std::clamp(next, lo, hi);
      const bool inside =
          (next > a || (a_open && next == a)) && (next < b || (b_open && next == b));
      const bool shrinking = a_open || b_open || std::abs(next - u) < 0.5 * earlier_step;
      if (!inside || !shrinking) next = 0.5 * (a + b);
      previous_u = u;
      previous_g = g;
    }
    earlier_step = latest_step;
    latest_step = std::abs(next - u);
    if (b - a < kSpectrumLevelTolerance) break;
    if (own_evaluations >= kMaxLevelEvaluations) return std::nullopt;
    u = next;
    point = at(u);
  }
  if (!point) {  // ended on a failure: the level is the bracket's lower end, evaluated again
    if (a_open) return std::nullopt;
    u = a;
    point = at(u);
    if (!point) return std::nullopt;
  }
  // At the factorizable region's edge unless a secant step converged there (a genuine root).
  return SearchEnd{u, point->value,
                   u - lo < 1e-2 || hi - u < 1e-2 || (failed_above && !converged && b - u < 1e-2)};
}

}  // namespace

std::optional<SpectrumLevel> FindSpectrumLevel(
    const std::function<std::optional<SpectrumLevelPoint>(double)>& evaluate, double rows,
    double Av_guess, double log_range) {
  CHECK(Av_guess > 0.0 && log_range > 0.0 && rows > 0.0) << "FindSpectrumLevel: bad range";
  const double centre = std::log(Av_guess), lo = centre - log_range, hi = centre + log_range;
  SpectrumLevel out;
  double last = NAN;  // the level evaluated last
  const auto evaluate_at = [&](double u) {
    last = u;
    return evaluate(u);
  };
  std::optional<SearchEnd> end = SearchFrom(centre, lo, hi, rows, evaluate_at, &out.evaluations);
  // Ended at an edge (of the range or of where H can be factorized): the likelihood may have a
  // lower interior minimum the search did not reach (a plateau towards the edge, a maximum
  // between). The value scanned over the range, and a search from the scan's lowest point when
  // that is below the edge's; the lower of the two ends kept.
  if (!end || end->at_bound) {
    std::optional<double> best_u, best_value;
    for (double u = lo; u <= hi + 1e-9; u += kLevelScanStep) {
      ++out.evaluations;
      const std::optional<SpectrumLevelPoint> point = evaluate_at(u);
      if (point && std::isfinite(point->value) && (!best_value || point->value < *best_value)) {
        best_u = u;
        best_value = point->value;
      }
    }
    if (best_value && (!end || *best_value < end->value)) {
      const std::optional<SearchEnd> second =
          SearchFrom(*best_u, lo, hi, rows, evaluate_at, &out.evaluations);
      if (second && (!end || second->value < end->value)) end = second;
    }
    // The caller keeps what the last evaluation computed: the chosen level's again.
    if (end && last != end->u) {
      ++out.evaluations;
      if (!evaluate_at(end->u)) return std::nullopt;
    }
  }
  if (!end) return std::nullopt;
  out.Av = std::exp(end->u);
  out.at_bound = end->at_bound;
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
  const double rows = static_cast<double>(G.rows());
  const auto evaluate = [&](double u) -> std::optional<SpectrumLevelPoint> {
    latest.factor.compute(M + std::exp(-u) * P0);
    if (latest.factor.info() != Eigen::Success) return std::nullopt;
    latest.mean = latest.factor.solve(h);
    const double log_det = 2.0 * latest.factor.matrixLLT().diagonal().array().log().sum();
    return SpectrumLevelPoint{
        (G * latest.mean).squaredNorm() + PosteriorVariances(latest, G).sum(),
        -h.dot(latest.mean) + log_det + rows * u};
  };
  const std::optional<SpectrumLevel> level = FindSpectrumLevel(evaluate, rows, Av_guess, log_range);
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
