#include "railvbi/calibrate/model_fit.h"

#include <glog/logging.h>

#include <cmath>
#include <cstdio>

namespace railvbi {
namespace {

// The Ljung-Box statistic of one series over `lags` lags.
double LjungBox(const Eigen::VectorXd& e, int lags) {
  const Eigen::Index n = e.size();
  const Eigen::VectorXd centred = e.array() - e.mean();
  const double c0 = centred.squaredNorm();
  if (!(c0 > 0.0)) return 0.0;
  double q = 0.0;
  for (int h = 1; h <= lags && h < n; ++h) {
    const double rho = centred.head(n - h).dot(centred.tail(n - h)) / c0;
    q += rho * rho / static_cast<double>(n - h);
  }
  return static_cast<double>(n) * static_cast<double>(n + 2) * q;
}

// One channel's sum of squares and Ljung-Box statistic over every crossing.
struct ChannelStatistics {
  double sum_squares = 0.0, ljung_box = 0.0;
  int samples = 0, series = 0;
};
ChannelStatistics Statistics(const std::vector<Eigen::MatrixX2d>& residuals, int d, int lags) {
  ChannelStatistics s;
  for (const Eigen::MatrixX2d& r : residuals) {
    if (r.rows() <= lags) continue;
    s.sum_squares += r.col(d).squaredNorm();
    s.samples += static_cast<int>(r.rows());
    s.ljung_box += LjungBox(r.col(d), lags);
    ++s.series;
  }
  return s;
}

}  // namespace

bool ModelFitOptions::IsValid(std::string* why) const {
  if (lags < 1) {
    *why = "model fit: lags must be >= 1, found " + std::to_string(lags);
    return false;
  }
  if (!(max_reduced_chi_square > 0.0) || !(min_p > 0.0 && min_p < 1.0)) {
    *why = "model fit: expected max_reduced_chi_square > 0 and 0 < min_p < 1";
    return false;
  }
  return true;
}

double ChiSquareSurvival(double q, double dof) {
  // Q(a, x) with a = dof / 2, x = q / 2: the series of P for x < a + 1, else Lentz's continued
  // fraction (Numerical Recipes' gammp / gammq).
  const double a = 0.5 * dof, x = 0.5 * q;
  if (!(x > 0.0)) return 1.0;
  const double log_prefix = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 1000 && std::abs(term) > 1e-15 * std::abs(sum); ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return std::max(0.0, 1.0 - sum * std::exp(log_prefix));
  }
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return std::exp(log_prefix) * h;
}

ModelFit AssessModelFit(const std::vector<Eigen::MatrixX2d>& residuals,
                        const std::vector<std::vector<Eigen::MatrixX2d>>& null_residuals,
                        const ModelFitOptions& options) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  ModelFit fit;
  const char* const names[2] = {"yc_dd_mps2", "theta_dd_radps2"};
  for (int d = 0; d < 2; ++d) {
    const ChannelStatistics s = Statistics(residuals, d, options.lags);
    if (s.samples == 0) continue;
    ChannelFit c;
    c.channel = names[d];
    c.lags = options.lags;
    c.samples = s.samples;
    c.ljung_box = s.ljung_box;
    c.degrees_of_freedom = s.samples;
    double q_dof = static_cast<double>(options.lags * s.series);
    if (!null_residuals.empty()) {
      // A right model's chi-square has the null draws' mean (its degrees of freedom); its Q is
      // matched by a scaled chi-square with the draws' mean and variance.
      double ss = 0.0, q = 0.0, qq = 0.0;
      for (const auto& draw : null_residuals) {
        const ChannelStatistics n = Statistics(draw, d, options.lags);
        ss += n.sum_squares;
        q += n.ljung_box;
        qq += n.ljung_box * n.ljung_box;
      }
      const double draws = static_cast<double>(null_residuals.size());
      c.degrees_of_freedom = ss / draws;
      const double mean = q / draws, variance = std::max(qq / draws - mean * mean, 1e-12);
      const double scale = variance / (2.0 * mean);  // Q ~ scale * chi-square(mean / scale)
      c.ljung_box_p = ChiSquareSurvival(c.ljung_box / scale, mean / scale);
    } else {
      c.ljung_box_p = ChiSquareSurvival(c.ljung_box, q_dof);
    }
    c.reduced_chi_square = s.sum_squares / c.degrees_of_freedom;
    fit.channels.push_back(c);
  }
  for (const ChannelFit& c : fit.channels) {
    char text[200];
    const double chi_square_p =
        ChiSquareSurvival(c.reduced_chi_square * c.degrees_of_freedom, c.degrees_of_freedom);
    if (c.reduced_chi_square > options.max_reduced_chi_square || chi_square_p < options.min_p) {
      std::snprintf(
          text, sizeof text,
          "%s: reduced chi-square %.3g (%.0f degrees of freedom, p %.2g) above the noise's",
          c.channel.c_str(), c.reduced_chi_square, c.degrees_of_freedom, chi_square_p);
    } else if (c.ljung_box_p < options.min_p) {
      std::snprintf(text, sizeof text, "%s: residuals not white (Ljung-Box p %.2g < %.2g)",
                    c.channel.c_str(), c.ljung_box_p, options.min_p);
    } else {
      continue;
    }
    fit.reason += (fit.reason.empty() ? "" : "; ") + std::string(text);
  }
  fit.verdict = fit.channels.empty() ? "unknown"
                : fit.reason.empty() ? "consistent"
                                     : "inconsistent";
  return fit;
}

}  // namespace railvbi
