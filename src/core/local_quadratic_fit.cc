#include "railvbi/core/local_quadratic_fit.h"

#include <glog/logging.h>

#include <Eigen/Cholesky>
#include <algorithm>

namespace railvbi {

LocalQuadraticFit FitLocalQuadratics(const Eigen::VectorXd& t, const Eigen::VectorXd& y,
                                     double window) {
  const Eigen::Index n = t.size();
  CHECK_EQ(y.size(), n);
  CHECK_GE(n, 3);
  CHECK_GT(window, 0.0);
  LocalQuadraticFit out;
  out.value.resize(n);
  out.slope.resize(n);
  out.curvature.resize(n);
  const double span = std::min(window, t(n - 1) - t(0));
  Eigen::Index lo = 0, hi = 0;  // the window's samples: [lo, hi)
  for (Eigen::Index i = 0; i < n; ++i) {
    CHECK(i == 0 || t(i) > t(i - 1)) << "t must increase (at " << i << ")";
    const double start = std::clamp(t(i) - 0.5 * span, t(0), t(n - 1) - span);
    while (t(lo) < start - 1e-12 * span) ++lo;
    hi = std::max(hi, lo);
    while (hi < n && t(hi) <= start + span + 1e-12 * span) ++hi;
    while (hi - lo < 3) (hi < n ? hi : lo) += hi < n ? 1 : -1;  // a window narrower than 3 samples
    // Normal equations in s = (t - t_i) / span (well scaled: |s| <= 1).
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (Eigen::Index j = lo; j < hi; ++j) {
      const double s = (t(j) - t(i)) / span;
      const Eigen::Vector3d basis(1.0, s, s * s);
      normal.noalias() += basis * basis.transpose();
      rhs += basis * y(j);
    }
    const Eigen::Vector3d c = normal.ldlt().solve(rhs);
    out.value(i) = c(0);
    out.slope(i) = c(1) / span;
    out.curvature(i) = 2.0 * c(2) / (span * span);
  }
  return out;
}

}  // namespace railvbi
