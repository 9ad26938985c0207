#ifndef RAILVBI_ESTIMATE_UNKNOWN_INPUT_FILTER_H_
#define RAILVBI_ESTIMATE_UNKNOWN_INPUT_FILTER_H_

#include <Eigen/Core>
#include <string>

#include "railvbi/model/vbi_model.h"
#include "railvbi/simulate/crossing.h"

namespace railvbi {

// How the state update reads the paper's Eq. 39.
enum class Innovation {
  // xHat = xPred + L* W (y - H xPred - G f) with W = I - D D+: the innovation projected off the
  // unknown input, as the paper's own derivation (Eqs. 38-44) requires. With two channels and
  // two unknown inputs D is square, W = 0 and there is no update: R is recovered by inverting
  // the model, and the states follow the filter's zero dynamics.
  kProjected,
  // xHat = xPred + L* (y - H xPred - G f), Eq. 39 with the gain of Eq. 45 as printed. The
  // innovation still holds D R, which the update feeds into the states; the identified
  // irregularity is then driven towards zero (docs/filter.md).
  kLiteral,
};

enum class FilterStart {
  kPaper,   // xHat_0 = 0, PHat_0 = I (the paper)
  kStatic,  // the model's static equilibrium under the axle loads at the start position (R = 0)
};

struct UnknownInputFilterOptions {
  Innovation innovation = Innovation::kProjected;
  FilterStart start = FilterStart::kStatic;
  // Q = process_noise * I (states in m, rad, m/s, rad/s). The paper gives no Q. In the
  // projected reading with square D it changes only the covariances, not the estimates.
  double process_noise = 1e-12;
  // PHat_0 = initial_covariance * I for the static start (the paper's start uses I).
  double initial_covariance = 1e-6;
  // P: the covariance of the noise on [yc'', theta''].
  Eigen::Matrix2d measurement_covariance = Eigen::Matrix2d::Identity();
  // Record the smallest eigenvalue and the asymmetry of every PHat (for tests; costs an
  // eigen-decomposition per step).
  bool check_covariance = false;

  bool IsValid(std::string* why) const;
};

// The filter's output at every measurement sample.
struct FilterEstimate {
  Eigen::VectorXd R_f_m, R_r_m;  // identified irregularity under the front and rear axles
  Eigen::MatrixXd x;             // samples x 2n: the estimated states [q; q']
  // With check_covariance: min eigenvalue and max |P - P^T| of PHat per sample.
  Eigen::VectorXd covariance_min_eigenvalue, covariance_asymmetry;
};

// The paper's Kalman filter with unknown inputs (Eqs. 32-50, MODEL.md 7), run forward over a
// crossing on `model` (the VBI model, or the vehicle alone for the "no VBI" variant). The
// matrices are re-assembled at every sample from the measured position, speed and
// acceleration and discretized by zero-order hold over each sample interval.
// At fidelity full the dampers feel the rate of the irregularity, and the spring and damper
// routes together act as k_j (e - G) u_j with u_j = R_j + (c_j / k_j) dR_j/dt: that u is the
// input the filter identifies, and R is recovered from it by RemoveDamperLag (only the wheels'
// inertia terms, m_w (v^2 R'' + a R'), stay out of the filter's model).
// Lost samples (Crossing::missing) are not read: the filter runs through a gap on a quadratic fitted
// to the car body's 10 samples either side of it (the car body moves slowly against a gap of
// tens of milliseconds), and its R there is what that implies. The filter's zero dynamics do
// not forget the car body's velocity, so the bridge's error stays as a drift of R after the gap
// (1-3x the error without a gap over the following second in the test): the smoother and the
// calibrator, which leave the lost samples out, remove it.
FilterEstimate RunUnknownInputFilter(const VbiModel& model, const Crossing& crossing,
                                     const UnknownInputFilterOptions& options);

// Solves tau dR/dt + R = u for R (trapezoidal rule, unconditionally stable, second order) from
// R(t_0) = u(t_0).
Eigen::VectorXd RemoveDamperLag(const Eigen::VectorXd& t_s, const Eigen::VectorXd& u, double tau_s);

}  // namespace railvbi

#endif  // RAILVBI_ESTIMATE_UNKNOWN_INPUT_FILTER_H_
