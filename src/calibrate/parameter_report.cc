#include "railvbi/calibrate/parameter_report.h"

#include <glog/logging.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

namespace railvbi {
namespace {

std::string Verdict(const std::vector<std::string>& warnings) {
  return warnings.empty() ? "all determined"
                          : std::to_string(warnings.size()) + " problem(s): see warnings";
}

}  // namespace

ParameterReport MakeParameterReport(const std::vector<CalibratedParameter>& calibrated,
                                    const Eigen::VectorXd& theta, const Eigen::MatrixXd& covariance,
                                    const Eigen::VectorXd& prior) {
  const int m = static_cast<int>(calibrated.size());
  CHECK_EQ(theta.size(), m);
  CHECK_EQ(covariance.rows(), m);
  CHECK_EQ(covariance.cols(), m);
  CHECK_EQ(prior.size(), m);
  ParameterReport r;
  r.calibrated = calibrated;
  r.theta = theta;
  const Eigen::MatrixXd& cov = covariance;
  r.theta_std = cov.diagonal().cwiseMax(0.0).cwiseSqrt();
  r.correlation = cov;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) r.correlation(i, j) = cov(i, j) / (r.theta_std(i) * r.theta_std(j));
  }
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      if (std::abs(r.correlation(i, j)) > 0.95) {
        char line[160];
        std::snprintf(
            line, sizeof(line), "%s and %s are not separately determined (correlation %.3f)",
            calibrated[i].Name().c_str(), calibrated[j].Name().c_str(), r.correlation(i, j));
        r.warnings.push_back(line);
      }
    }
  }
  // Directions in units of the prior, so that "determined" compares like with like.
  const Eigen::MatrixXd scaled =
      prior.cwiseInverse().asDiagonal() * cov * prior.cwiseInverse().asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  for (int k = m - 1; k >= 0; --k) {
    IdentifiabilityDirection d;
    d.weights = eig.eigenvectors().col(k);
    if (d.weights.cwiseAbs().maxCoeff() != d.weights.maxCoeff()) d.weights = -d.weights;
    d.std = std::sqrt(std::max(eig.eigenvalues()(k), 0.0));  // in units of the prior's sigma
    d.determined = d.std < 0.5;
    if (!d.determined) {
      std::string line = "a direction the data do not determine (posterior/prior sigma " +
                         std::to_string(d.std).substr(0, 5) + "):";
      for (int i = 0; i < m; ++i) {
        char term[64];
        std::snprintf(term, sizeof(term), " %+.2f %s", d.weights(i), calibrated[i].Name().c_str());
        line += term;
      }
      r.warnings.push_back(line);
    }
    r.directions.push_back(d);
  }
  r.verdict = Verdict(r.warnings);
  return r;
}

IntervalValues ValuesOf(const LikelihoodInterval& in, double estimate) {
  return {estimate * std::exp(in.lower68), estimate * std::exp(in.upper68),
          estimate * std::exp(in.lower95), estimate * std::exp(in.upper95)};
}

void AddLikelihoodIntervals(std::vector<LikelihoodInterval> intervals, ParameterReport* report) {
  CHECK_EQ(intervals.size(), report->calibrated.size());
  for (size_t i = 0; i < intervals.size(); ++i) {
    const LikelihoodInterval& in = intervals[i];
    if (!in.another_minimum) continue;
    char line[160];
    std::snprintf(line, sizeof(line),
                  "%s: the profile likelihood has more than one minimum (the scan met a lower or "
                  "falling cost at %+.3g%% of the estimate)",
                  report->calibrated[i].Name().c_str(),
                  100.0 * (std::exp(in.another_minimum_offset) - 1.0));
    report->warnings.push_back(line);
  }
  report->intervals = std::move(intervals);
  report->verdict = Verdict(report->warnings);
}

}  // namespace railvbi
