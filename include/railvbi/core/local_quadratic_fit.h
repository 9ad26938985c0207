#ifndef RAILVBI_CORE_LOCAL_QUADRATIC_FIT_H_
#define RAILVBI_CORE_LOCAL_QUADRATIC_FIT_H_

#include <Eigen/Core>

namespace railvbi {

// A signal and its first two derivatives from local quadratic least-squares fits (a
// Savitzky-Golay smoother for any spacing of t).
struct LocalQuadraticFit {
  Eigen::VectorXd value, slope, curvature;  // y, dy/dt, d2y/dt2 at every t_i
};

// At each t_i, the quadratic in (t - t_i) that fits y in least squares over the samples within
// a window of `window` (time units) centred on t_i, or, near an end of the record, over the
// window of that length that starts or ends there (so the ends are not fitted on fewer samples),
// the whole record when it is shorter. Exact for a quadratic. For a position counted in steps
// q (an odometer's wheel pulses) sampled M times over the window, the slope's noise is about
// q / sqrt(12) * sqrt(12 / M) / window. CHECKs sizes (equal, at least 3), t increasing and
// window > 0.
LocalQuadraticFit FitLocalQuadratics(const Eigen::VectorXd& t, const Eigen::VectorXd& y,
                                     double window);

}  // namespace railvbi

#endif  // RAILVBI_CORE_LOCAL_QUADRATIC_FIT_H_
