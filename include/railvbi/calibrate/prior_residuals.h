#ifndef RAILVBI_CALIBRATE_PRIOR_RESIDUALS_H_
#define RAILVBI_CALIBRATE_PRIOR_RESIDUALS_H_

#include <ceres/ceres.h>

#include "railvbi/calibrate/model_parameters.h"

namespace railvbi {

// Roughness prior on the profile: e = (c_{i-1} - 2 c_i + c_{i+1}) / sigma, the second
// difference of neighbouring B-spline coefficients (h^2 R'' at the knot), with sigma its
// expected size for track of the class at hand (docs/calibration.md).
struct RoughnessResidual {
  explicit RoughnessResidual(double sigma_m) : inv_sigma(1.0 / sigma_m) {}

  template <class T>
  bool operator()(const T* left, const T* mid, const T* right, T* e) const {
    e[0] = (left[0] - 2.0 * mid[0] + right[0]) * inv_sigma;
    return true;
  }

  static ceres::CostFunction* Create(double sigma_m) {
    return new ceres::AutoDiffCostFunction<RoughnessResidual, 1, 1, 1, 1>(
        new RoughnessResidual(sigma_m));
  }

  double inv_sigma;
};

// Initial-state prior on the bridge: e = (q_b - q_b0) / sigma for the bridge's modal
// coordinates at one of the first samples. Without it each mode's free vibration is an exact
// solution of the dynamics that the car body barely feels (a span the vehicle has not reached
// yet), a near-null direction of the problem. The car body needs none: it is measured.
struct InitialBridgeStateResidual {
  InitialBridgeStateResidual(const Eigen::VectorXd& q_start, double sigma_m)
      : q0(q_start), inv_sigma(1.0 / sigma_m) {}

  template <class T>
  bool operator()(T const* const* q, T* e) const {
    for (Eigen::Index i = 2; i < q0.size(); ++i) e[i - 2] = (q[0][i] - q0(i)) * inv_sigma;
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::VectorXd& q0, double sigma_m) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<InitialBridgeStateResidual, 8>(
        new InitialBridgeStateResidual(q0, sigma_m));
    cost->AddParameterBlock(static_cast<int>(q0.size()));
    cost->SetNumResiduals(static_cast<int>(q0.size()) - 2);
    return cost;
  }

  Eigen::VectorXd q0;
  double inv_sigma;
};

// Prior on the log-multipliers: e_p = (theta_p - theta0_p) / sigma_p, over a theta block of
// any size (ThetaLayout: the shared block, then each crossing's own).
struct ParameterPriorResidual {
  ParameterPriorResidual(const Eigen::VectorXd& theta_prior, const Eigen::VectorXd& sigma)
      : theta0(theta_prior), inv_sigma(sigma.cwiseInverse()) {}

  template <class T>
  bool operator()(T const* const* theta, T* e) const {
    for (Eigen::Index p = 0; p < theta0.size(); ++p)
      e[p] = (theta[0][p] - theta0(p)) * inv_sigma(p);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::VectorXd& theta0, const Eigen::VectorXd& sigma) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<ParameterPriorResidual, 8>(
        new ParameterPriorResidual(theta0, sigma));
    cost->AddParameterBlock(static_cast<int>(theta0.size()));
    cost->SetNumResiduals(static_cast<int>(theta0.size()));
    return cost;
  }

  Eigen::VectorXd theta0;
  Eigen::VectorXd inv_sigma;
};

// The gauge (MODEL.md 9): accelerations cannot see a constant and a slope of R (at constant
// speed they are a body offset and drift). This pins the mean and the slope of the profile's
// coefficients over the grid to given values: e = [mean(c) - m0, slope(c) - s0] / sigma, with
// the slope the least-squares one over the knot index. Parameter blocks: every coefficient.
struct GaugeResidual {
  GaugeResidual(int num_knots, double mean_target, double slope_target, double sigma_m)
      : n(num_knots), mean0(mean_target), slope0(slope_target), inv_sigma(1.0 / sigma_m) {}

  template <class T>
  bool operator()(T const* const* c, T* e) const {
    const double mid = 0.5 * (n - 1);
    double s2 = 0.0;
    T mean = T(0.0), slope = T(0.0);
    for (int i = 0; i < n; ++i) {
      mean += c[i][0];
      slope += (i - mid) * c[i][0];
      s2 += (i - mid) * (i - mid);
    }
    e[0] = (mean / double(n) - mean0) * inv_sigma;
    e[1] = (slope / s2 - slope0) * inv_sigma * double(n);  // per grid length, in m
    return true;
  }

  static ceres::CostFunction* Create(int num_knots, double mean0, double slope0, double sigma_m) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<GaugeResidual, 8>(
        new GaugeResidual(num_knots, mean0, slope0, sigma_m));
    for (int i = 0; i < num_knots; ++i) cost->AddParameterBlock(1);
    cost->SetNumResiduals(2);
    return cost;
  }

  int n;
  double mean0, slope0, inv_sigma;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_PRIOR_RESIDUALS_H_
