#ifndef RAILVBI_SIMULATE_CROSSING_H_
#define RAILVBI_SIMULATE_CROSSING_H_

#include <Eigen/Core>
#include <vector>

namespace railvbi {

// What the train measured during one crossing, sampled at the measurement rate: the value type
// that flows from the simulator (or a measured file) into the estimators. It never carries the
// truth; see CrossingTruth.
struct Crossing {
  Eigen::VectorXd t_s;
  Eigen::VectorXd x_front_m;
  Eigen::VectorXd v_mps;
  Eigen::VectorXd a_mps2;
  Eigen::VectorXd yc_dd_mps2;       // car-body vertical acceleration (positive down)
  Eigen::VectorXd theta_dd_radps2;  // car-body pitch acceleration (positive front down)
  // Channels for the conventional baselines; empty when not measured.
  Eigen::VectorXd wheel_f_dd_mps2, wheel_r_dd_mps2;  // axle-box accelerations
  Eigen::VectorXd stroke_f_m, stroke_r_m;            // suspension strokes yc + L1 th - y_wf, ...
  // Samples lost in a gap of a measured file (empty: none): their channels hold values
  // interpolated across the gap, which the filter, smoother and calibrator do not use as
  // measurements (LoadMeasuredCrossing).
  std::vector<bool> missing;

  int num_samples() const { return static_cast<int>(t_s.size()); }
  bool observed(int k) const { return missing.empty() || !missing[static_cast<size_t>(k)]; }
  int num_missing() const {
    int n = 0;
    for (bool m : missing) n += m;
    return n;
  }
  bool has_wheel_channels() const { return wheel_f_dd_mps2.size() == t_s.size(); }
};

// The truth beside a simulated crossing, at the same samples.
struct CrossingTruth {
  Eigen::VectorXd R_f_m, R_r_m;  // irregularity under the front and rear axles
  Eigen::MatrixXd q, qd, qdd;    // samples x dofs: [yc, theta, bridge modal coordinates]
  // samples x points: bridge deflection and acceleration at the response points
  Eigen::MatrixXd bridge_response_m, bridge_response_mps2;
};

}  // namespace railvbi

#endif  // RAILVBI_SIMULATE_CROSSING_H_
