// The spectrum-shaped profile prior: its rows whiten a profile of the German spectrum at the
// level the spectrum's formula gives, and its level estimated from data drawn from the prior is
// the level that drew them, with posterior stds that hold the truth as often as they promise.

#include "railvbi/calibrate/spectrum_prior.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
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

// Profiles drawn from the prior itself (white noise of level Av through the rows' inverse, the
// first two knots at zero), observed with white noise: the level that maximizes the marginal
// likelihood is the one that drew them, and the posterior's 95% band holds about 95% of the
// knots.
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
    const std::optional<SpectrumPosterior> p =
        PosteriorWithEstimatedLevel(M, y / (noise * noise), G, kGermanLowAv);
    ASSERT_TRUE(p.has_value());
    EXPECT_FALSE(p->at_bound);
    std::printf("drawn Av %.3g, estimated %.3g\n", Av, p->Av);
    EXPECT_NEAR(std::log(p->Av / Av), 0.0, 0.2) << "drawn " << Av << ", estimated " << p->Av;
    // The posterior mean is the regularized least-squares solution at that level.
    const Eigen::MatrixXd H = M + Eigen::MatrixXd(G.transpose() * G) / p->Av;
    const Eigen::VectorXd direct = H.ldlt().solve(y / (noise * noise));
    EXPECT_LT((p->mean - direct).cwiseAbs().maxCoeff(), 1e-9 * truth.cwiseAbs().maxCoeff());
    for (int i = 0; i < n; ++i, ++total)
      held += std::abs(p->mean(i) - truth(i)) <= 1.96 * std::sqrt(p->covariance(i, i));
  }
  EXPECT_NEAR(static_cast<double>(held) / total, 0.95, 0.03);
}

}  // namespace
}  // namespace railvbi
