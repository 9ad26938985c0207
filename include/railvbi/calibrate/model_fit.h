#ifndef RAILVBI_CALIBRATE_MODEL_FIT_H_
#define RAILVBI_CALIBRATE_MODEL_FIT_H_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace railvbi {

// How well one measured channel's whitened residuals look like the white unit noise the
// solve assumed.
struct ChannelFit {
  std::string channel;  // yc_dd_mps2, theta_dd_radps2
  int samples = 0;      // residuals over every crossing
  // chi-square / its degrees of freedom: the sum of the squared whitened residuals over what a
  // right model leaves of the noise (the samples less what the fit absorbs); 1 when right.
  double reduced_chi_square = 0;
  double degrees_of_freedom = 0;
  int lags = 0;
  // Q = n (n + 2) sum_h rho_h^2 / (n - h), h = 1..lags, summed over the crossings, and the
  // probability of a larger Q from a right model: small when the residuals carry structure.
  double ljung_box = 0;
  double ljung_box_p = 0;
};

// The model's adequacy at a solution (MODEL.md 9): a model that explains the data leaves
// residuals at the noise's level and white; a wrong one (an unmodelled mechanism, a wrong
// fidelity) leaves structure. `verdict` is "consistent" or "inconsistent", `reason` says
// which test failed.
struct ModelFit {
  std::vector<ChannelFit> channels;
  std::string verdict;
  std::string reason;
};

struct ModelFitOptions {
  int lags = 20;  // Ljung-Box lags (samples)
  // A channel is inconsistent when its reduced chi-square exceeds this, or its chi-square or
  // its Ljung-Box statistic is larger than a right model gives with a probability below min_p
  // (docs/calibration.md, Model adequacy).
  double max_reduced_chi_square = 1.5;
  double min_p = 1e-6;

  bool IsValid(std::string* why) const;
};

// From the whitened residuals of every crossing, (samples x 2) each, columns yc'' and theta''.
// `null_residuals`: what the same fit leaves of pure unit noise, a few draws (each one matrix per
// crossing). A fit absorbs part of the noise (the profile's and the initial states' degrees of
// freedom), so a right model's residuals are neither of unit size nor quite white: the draws
// give the statistics' distribution under a right model. Without them the residuals are compared
// with white unit noise (chi-square with `samples` and `lags` degrees of freedom).
ModelFit AssessModelFit(const std::vector<Eigen::MatrixX2d>& residuals,
                        const std::vector<std::vector<Eigen::MatrixX2d>>& null_residuals = {},
                        const ModelFitOptions& options = {});

// P(X > q) for X chi-square with `dof` degrees of freedom (regularized upper incomplete gamma).
double ChiSquareSurvival(double q, double dof);

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_MODEL_FIT_H_
