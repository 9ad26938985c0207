// The spectrum-shaped profile prior: its rows whiten a profile of the German spectrum at the
// level the spectrum's formula gives, and its level estimated from data drawn from the prior is
// the level that drew them, with posterior stds that hold the truth as often as they promise.

#include "railvbi/calibrate/spectrum_prior.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <random>

#include "railvbi/core/constants.h"
#include "railvbi/track/spectrum_profile.h"

namespace railvbi {
namespace {

constexpr double kGermanLowAv = 4.032e-7;  // m^2 rad/m

// The mean square of the rows over one repeat length of a German-low profile (2-300 m at
// 0.25 m) against the spectrum's integral through the central differences' response:
//   E[row^2] = h / (pi Oc^2) * int |Hd(W)|^2 S(W) dW,  S = Av Oc^2 / ((W^2 + Or^2)(W^2 + Oc^2)),
//   Hd(W) = Or Oc - (2 - 2 cos W h) / h^2 + i (Or + Oc) sin(W h) / h.
// In the long-wave limit Hd -> (iW + Or)(iW + Oc) and the integrand tends to Av: a row over the
// whole band [0, pi / h] has variance Av.
TEST(SpectrumPrior, RowsWhitenTheGermanSpectrumAtItsLevel) {
  SpectrumProfileOptions options;
  options.spectrum = TrackSpectrumKind::kGermanLow;
  options.min_wavelength_m = 2.0;
  options.max_wavelength_m = 300.0;
  options.seed = 11;
  const SpectrumProfile profile(options);
  const double h = 0.25, length = 3000.0;  // the profile's repeat length (L = 10 x 300 m)
  const int knots = static_cast<int>(length / h) + 1;
  Eigen::VectorXd values(knots);
  for (int i = 0; i < knots; ++i) values(i) = profile.At(i * h).R_m;
  const SpectrumShape shape;
  const Eigen::VectorXd rows = SpectrumPriorRows(knots, h, shape) * values;
  const double mean_square = rows.squaredNorm() / rows.size();

  const double a = shape.Or_radpm, c = shape.Oc_radpm;
  const double w1 = 2.0 * kPi / 300.0, w2 = 2.0 * kPi / 2.0;
  const int steps = 200000;
  double integral = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double w = w1 + (k + 0.5) * (w2 - w1) / steps;
    const double re = a * c - (2.0 - 2.0 * std::cos(w * h)) / (h * h);
    const double im = (a + c) * std::sin(w * h) / h;
    const double S = kGermanLowAv * c * c / ((w * w + a * a) * (w * w + c * c));
    integral += (re * re + im * im) * S * (w2 - w1) / steps;
  }
  const double expected = h / (kPi * c * c) * integral;
  EXPECT_NEAR(mean_square / expected, 1.0, 0.02) << mean_square << " vs " << expected;
  // About a quarter of the whole band's Av: the band ends at a quarter of the knots' Nyquist.
  EXPECT_NEAR(expected / kGermanLowAv, 0.25, 0.02);
}

// The slope in u = log Av of -2 log p(data | Av), H = M + e^-u G^T G, x = H^-1 h:
//   rows(G) - e^-u (|G x|^2 + tr(H^-1 G^T G)),  tr(H^-1 G^T G) = |L^-1 G^T|_F^2  (H = L L^T).
double LevelSlope(const Eigen::MatrixXd& M, const Eigen::VectorXd& h,
                  const Eigen::SparseMatrix<double>& G, double u) {
  const Eigen::LLT<Eigen::MatrixXd> llt(M + std::exp(-u) * Eigen::MatrixXd(G.transpose() * G));
  const Eigen::VectorXd x = llt.solve(h);
  const Eigen::MatrixXd W = llt.matrixL().solve(Eigen::MatrixXd(G.transpose()));
  return G.rows() - std::exp(-u) * ((G * x).squaredNorm() + W.squaredNorm());
}

// A level search's evaluation for a spread given as a function of u: the value (-2 log p up to a
// constant) its slope's integral, rows u - integral of e^-u spread (by the trapezium rule on a
// fine grid from the range's lower end; only differences matter).
std::function<std::optional<SpectrumLevelPoint>(double)> FromSpread(
    std::function<std::optional<double>(double)> spread, double rows, double lo) {
  return [spread, rows, lo](double u) -> std::optional<SpectrumLevelPoint> {
    const std::optional<double> at = spread(u);
    if (!at) return std::nullopt;
    const int steps = 4000;
    double integral = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double v0 = lo + (u - lo) * k / steps, v1 = lo + (u - lo) * (k + 1) / steps;
      const std::optional<double> s0 = spread(v0), s1 = spread(v1);
      if (!s0 || !s1) return std::nullopt;
      integral += 0.5 * (std::exp(-v0) * *s0 + std::exp(-v1) * *s1) * (v1 - v0);
    }
    return SpectrumLevelPoint{*at, rows * u - integral};
  };
}

// The search on spreads whose fixed point is known: log(spread / rows) - u linear (the secant's
// second step is exact), and spread = rows (e^c + e^u / 2), fixed point c + log 2, found from
// either side; a fixed point beyond the range gives its edge, flagged; evaluations that fail
// above a level are bisected away from, and a fixed point beyond where they start gives that
// edge, flagged too, wherever it is.
TEST(SpectrumPrior, LevelSearchFindsTheFixedPointAndFlagsTheEdges) {
  const double rows = 500.0, guess = 4e-7, centre = std::log(guess), lo = centre - 12.0;
  const auto linear = [&](double c) {
    return FromSpread([rows, c](double u) -> std::optional<double> {
      return rows * std::exp(c + 0.3 * (u - c));
    }, rows, lo);
  };
  const auto curved = [&](double c) {
    return FromSpread([rows, c](double u) -> std::optional<double> {
      return rows * (std::exp(c) + 0.5 * std::exp(u));
    }, rows, lo);
  };
  for (const double c : {centre - 5.0, centre - 0.1, centre + 3.0}) {
    for (const bool is_linear : {true, false}) {
      const std::optional<SpectrumLevel> level =
          FindSpectrumLevel(is_linear ? linear(c) : curved(c), rows, guess);
      ASSERT_TRUE(level.has_value());
      const double root = is_linear ? c : c + std::log(2.0);
      EXPECT_NEAR(std::log(level->Av), root, kSpectrumLevelTolerance) << c - centre;
      EXPECT_FALSE(level->at_bound);
      // The curved spread is flat far above its fixed point (the EM step stalls at -log 2, the
      // secant overshoots): still fewer evaluations than Brent's minimization took (13-14).
      EXPECT_LE(level->evaluations, is_linear ? 4 : 12) << c - centre << " " << is_linear;
    }
  }
  for (const double beyond : {-20.0, 20.0}) {
    const std::optional<SpectrumLevel> level = FindSpectrumLevel(linear(centre + beyond), rows,
                                                                 guess, 12.0);
    ASSERT_TRUE(level.has_value());
    EXPECT_NEAR(std::log(level->Av), centre + std::copysign(12.0, beyond), 1e-2);
    EXPECT_TRUE(level->at_bound);
  }
  for (int k = 0; k < 40; ++k) {
    const double fails_above = centre + 0.05 + 0.125 * k;
    const auto failing = [&](double c) {
      return FromSpread([rows, c, fails_above](double u) -> std::optional<double> {
        if (u > fails_above) return std::nullopt;
        return rows * std::exp(c + 0.3 * (u - c));
      }, rows, lo);
    };
    const double inside = fails_above - 0.3;
    const std::optional<SpectrumLevel> below = FindSpectrumLevel(failing(inside), rows, guess);
    ASSERT_TRUE(below.has_value()) << fails_above - centre;
    EXPECT_NEAR(std::log(below->Av), inside, kSpectrumLevelTolerance) << fails_above - centre;
    EXPECT_FALSE(below->at_bound) << fails_above - centre;
    const std::optional<SpectrumLevel> beyond =
        FindSpectrumLevel(failing(fails_above + 1.0 + 0.1 * k), rows, guess);
    ASSERT_TRUE(beyond.has_value()) << fails_above - centre;
    EXPECT_NEAR(std::log(beyond->Av), fails_above, 1e-2) << fails_above - centre;
    EXPECT_TRUE(beyond->at_bound) << fails_above - centre;
  }
}

// A likelihood with a plateau towards the lower edge and a maximum between it and an interior
// minimum, the guess near the maximum on the plateau's side: the first search runs to the lower
// edge, the second, from the upper end, finds the interior minimum, whose value is lower.
TEST(SpectrumPrior, LevelSearchLooksBeyondAnEdgeForALowerMinimum) {
  const double rows = 100.0, guess = 4e-7, centre = std::log(guess), lo = centre - 12.0;
  // g(u) = log(spread / rows) - u: positive (descending) on (centre - 0.5, centre + 4),
  // negative below centre - 0.5 (towards the plateau) and above centre + 4.
  const auto g = [centre](double u) {
    const double x = u - centre;
    return -0.02 * (x + 0.5) * (x - 4.0) * (x < -0.5 ? std::exp(x + 0.5) : 1.0);
  };
  const auto evaluate = FromSpread(
      [rows, g](double u) -> std::optional<double> { return rows * std::exp(u + g(u)); }, rows,
      lo);
  const std::optional<SpectrumLevel> level = FindSpectrumLevel(evaluate, rows, guess * 0.5);
  ASSERT_TRUE(level.has_value());
  EXPECT_NEAR(std::log(level->Av), centre + 4.0, kSpectrumLevelTolerance);
  EXPECT_FALSE(level->at_bound);
}

// A likelihood flat to the last digit of g on the way from the guess to its minimum (g rounds
// to the same number at every level there): the steps double across it instead of crawling.
TEST(SpectrumPrior, LevelSearchCrossesAFlatStretch) {
  const double rows = 100.0, guess = 4e-7, centre = std::log(guess), lo = centre - 12.0;
  const auto g = [centre](double u) { return u < centre + 2.0 ? 1e-15 : centre + 3.0 - u; };
  const auto evaluate = FromSpread(
      [rows, g](double u) -> std::optional<double> { return rows * std::exp(u + g(u)); }, rows,
      lo);
  const std::optional<SpectrumLevel> level = FindSpectrumLevel(evaluate, rows, guess);
  ASSERT_TRUE(level.has_value());
  EXPECT_NEAR(std::log(level->Av), centre + 3.0, kSpectrumLevelTolerance);
  EXPECT_FALSE(level->at_bound);
  EXPECT_LE(level->evaluations, 20);
}

// Data with nothing but noise put the level at the range's lower edge, after the scan and a
// second search have evaluated elsewhere: the posterior returned is still the one at the
// returned level (its mean and factor those of a fresh factorization there).
TEST(SpectrumPrior, AnEdgeLevelKeepsItsOwnFactorization) {
  const int n = 300;
  const double noise = 5e-5;
  const Eigen::SparseMatrix<double> G = SpectrumPriorRows(n, 0.25, SpectrumShape());
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) y(i) = noise * normal(rng);
  const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(n, n) / (noise * noise);
  const Eigen::VectorXd rhs = y / (noise * noise);
  const std::optional<SpectrumPosterior> p = PosteriorWithEstimatedLevel(M, rhs, G, kGermanLowAv);
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(p->at_bound);
  EXPECT_GT(p->evaluations, 13);  // the scan ran
  const Eigen::MatrixXd H = M + Eigen::MatrixXd(G.transpose() * G) / p->Av;
  const Eigen::LLT<Eigen::MatrixXd> fresh(H);
  const Eigen::MatrixXd L = fresh.matrixL(), kept = p->factor.matrixL();
  EXPECT_LT((kept - L).cwiseAbs().maxCoeff(), 1e-9 * L.cwiseAbs().maxCoeff());
  const Eigen::VectorXd direct = fresh.solve(rhs);
  EXPECT_LT((p->mean - direct).cwiseAbs().maxCoeff(), 1e-9 * direct.cwiseAbs().maxCoeff());
}

// Profiles drawn from the prior itself (white noise of level Av through the rows' inverse, the
// first two knots at zero), observed with white noise: the level that maximizes the marginal
// likelihood is the one that drew them, found to the search's tolerance (the likelihood's slope
// changes sign within it) in fewer evaluations than golden sections need (27 for this range and
// tolerance; the secant from the EM step takes 3-5), and the posterior's 95% band holds about
// 95% of the knots.
TEST(SpectrumPrior, EstimatedLevelIsTheDrawnOneAndTheStdsHold) {
  const int n = 800;
  const double h = 0.25, noise = 5e-5;
  const SpectrumShape shape;
  const Eigen::SparseMatrix<double> G = SpectrumPriorRows(n, h, shape);
  Eigen::MatrixXd square = Eigen::MatrixXd::Zero(n, n);
  square.topRows(n - 2) = G;
  square(n - 2, 0) = 1.0;
  square(n - 1, 1) = 1.0;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(square);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  int held = 0, total = 0;
  for (const double Av : {1e-7, 4e-7, 2e-6}) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n - 2; ++i) w(i) = std::sqrt(Av) * normal(rng);
    const Eigen::VectorXd truth = lu.solve(w);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) y(i) = truth(i) + noise * normal(rng);
    const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(n, n) / (noise * noise);
    const Eigen::VectorXd rhs = y / (noise * noise);
    const std::optional<SpectrumPosterior> p = PosteriorWithEstimatedLevel(M, rhs, G, kGermanLowAv);
    ASSERT_TRUE(p.has_value());
    EXPECT_FALSE(p->at_bound);
    std::printf("drawn Av %.3g, estimated %.3g in %d evaluations\n", Av, p->Av, p->evaluations);
    EXPECT_NEAR(std::log(p->Av / Av), 0.0, 0.2) << "drawn " << Av << ", estimated " << p->Av;
    EXPECT_LT(LevelSlope(M, rhs, G, std::log(p->Av) - kSpectrumLevelTolerance), 0.0);
    EXPECT_GT(LevelSlope(M, rhs, G, std::log(p->Av) + kSpectrumLevelTolerance), 0.0);
    EXPECT_LE(p->evaluations, 8);
    // The posterior mean is the regularized least-squares solution at that level.
    const Eigen::MatrixXd H = M + Eigen::MatrixXd(G.transpose() * G) / p->Av;
    const Eigen::VectorXd direct = H.ldlt().solve(rhs);
    EXPECT_LT((p->mean - direct).cwiseAbs().maxCoeff(), 1e-9 * truth.cwiseAbs().maxCoeff());
    Eigen::SparseMatrix<double> identity(n, n);
    identity.setIdentity();
    const Eigen::VectorXd variance = PosteriorVariances(*p, identity);
    for (int i = 0; i < n; ++i, ++total)
      held += std::abs(p->mean(i) - truth(i)) <= 1.96 * std::sqrt(variance(i));
  }
  EXPECT_NEAR(static_cast<double>(held) / total, 0.95, 0.03);
}

// The variances of A x from the factor, solved only below each row's first nonzero, against the
// dense inverse: for a banded A whose rows start out of order and include a row of zeros, over
// more rows than one block of the solves.
TEST(SpectrumPrior, PosteriorVariancesEqualTheInverses) {
  const int n = 150;
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, n);
  const Eigen::MatrixXd H = B * B.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  SpectrumPosterior p;
  p.factor.compute(H);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + 1, n);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - 1); j <= std::min(n - 1, i + 1); ++j) A(i, j) = 1.0 + i + 0.5 * j;
  A.row(40).setZero();
  A.row(70).swap(A.row(10));
  A(n, 0) = 1.0;  // the last row reaches back to the first column
  const Eigen::VectorXd expected = (A * H.inverse() * A.transpose()).diagonal();
  const Eigen::VectorXd variance = PosteriorVariances(p, A.sparseView());
  EXPECT_LT((variance - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
  EXPECT_EQ(variance(40), 0.0);
}

}  // namespace
}  // namespace railvbi
