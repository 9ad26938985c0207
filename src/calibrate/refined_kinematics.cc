#include "railvbi/calibrate/refined_kinematics.h"

#include <glog/logging.h>

namespace railvbi {

Crossing RefinedKinematics(const Crossing& c, int substeps) {
  CHECK_GE(substeps, 1);
  const int N = c.num_samples();
  CHECK_GE(N, 2);
  const Eigen::Index J = static_cast<Eigen::Index>(substeps) * (N - 1) + 1;
  Crossing out;
  out.t_s.resize(J);
  out.x_front_m.resize(J);
  out.v_mps.resize(J);
  out.a_mps2.resize(J);
  for (Eigen::Index j = 0; j < J; ++j) {
    const Eigen::Index k = std::min<Eigen::Index>(j / substeps, N - 2);  // interval [k, k+1]
    const double h = c.t_s(k + 1) - c.t_s(k);
    const double s = static_cast<double>(j - k * substeps) / substeps;  // 0..1 within it
    // Cubic Hermite basis and its derivative in s.
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
    const double d00 = 6 * s * (s - 1), d10 = (1 - s) * (1 - 3 * s);
    const double d01 = -d00, d11 = s * (3 * s - 2);
    out.t_s(j) = c.t_s(k) + s * h;
    out.x_front_m(j) = h00 * c.x_front_m(k) + h10 * h * c.v_mps(k) + h01 * c.x_front_m(k + 1) +
                       h11 * h * c.v_mps(k + 1);
    out.v_mps(j) = (d00 * c.x_front_m(k) + d01 * c.x_front_m(k + 1)) / h + d10 * c.v_mps(k) +
                   d11 * c.v_mps(k + 1);
    out.a_mps2(j) = (1 - s) * c.a_mps2(k) + s * c.a_mps2(k + 1);
  }
  return out;
}

}  // namespace railvbi
