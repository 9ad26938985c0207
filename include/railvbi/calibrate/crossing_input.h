#ifndef RAILVBI_CALIBRATE_CROSSING_INPUT_H_
#define RAILVBI_CALIBRATE_CROSSING_INPUT_H_

#include <Eigen/Core>

#include "railvbi/simulate/crossing.h"

namespace railvbi {

// One crossing's initial guess: the filter's states (samples x n, the estimator's coordinates)
// and its profile merged from both axles (x increasing).
struct SmootherStart {
  Eigen::MatrixXd q;
  Eigen::VectorXd profile_x_m, profile_R_m;
};

// One crossing of the problem: its measurements (with their own speed profile), the noise
// covariance of the two car-body channels, and the initial guess.
struct CrossingInput {
  const Crossing* crossing;
  Eigen::Matrix2d measurement_covariance;
  SmootherStart start;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_CROSSING_INPUT_H_
