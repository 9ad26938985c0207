#include "railvbi/core/interpolation.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "railvbi/core/input_error.h"

namespace railvbi {

Eigen::VectorXd InterpolateLinear(const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                                  const Eigen::VectorXd& x_query, OutsideRange outside) {
  CHECK_EQ(x.size(), y.size());
  CHECK_GE(x.size(), 1);
  const Eigen::Index n = x.size();
  for (Eigen::Index i = 1; i < n; ++i) {
    if (!(x[i] > x[i - 1])) {
      std::ostringstream msg;
      msg << "linear interpolation: expected strictly increasing x, found x[" << i << "] = " << x[i]
          << " after x[" << i - 1 << "] = " << x[i - 1];
      throw InputError(msg.str());
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double tolerance = 1e-9 * (1.0 + std::abs(x[n - 1] - x[0]));
  const double* begin = x.data();
  const double* end = x.data() + n;
  Eigen::VectorXd out(x_query.size());
  for (Eigen::Index k = 0; k < x_query.size(); ++k) {
    const double q = x_query[k];
    if (std::isnan(q)) {
      out[k] = nan;
    } else if (q <= x[0]) {
      out[k] = q >= x[0] - tolerance || outside == OutsideRange::kHoldEnds ? y[0] : nan;
    } else if (q >= x[n - 1]) {
      out[k] = q <= x[n - 1] + tolerance || outside == OutsideRange::kHoldEnds ? y[n - 1] : nan;
    } else {
      // x[0] < q < x[n-1]: the interval [x[i-1], x[i]) that holds q, 1 <= i <= n-1.
      const Eigen::Index i = std::upper_bound(begin, end, q) - begin;
      const double w = (q - x[i - 1]) / (x[i] - x[i - 1]);
      out[k] = (1.0 - w) * y[i - 1] + w * y[i];
    }
  }
  return out;
}

Eigen::VectorXd FillNonFiniteLinearly(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  CHECK_EQ(x.size(), y.size());
  std::vector<Eigen::Index> finite;
  for (Eigen::Index i = 0; i < y.size(); ++i)
    if (std::isfinite(y(i))) finite.push_back(i);
  CHECK(!finite.empty()) << "FillNonFiniteLinearly: no finite value";
  if (static_cast<Eigen::Index>(finite.size()) == y.size()) return y;
  const Eigen::VectorXd filled =
      InterpolateLinear(x(finite), y(finite), x, OutsideRange::kHoldEnds);
  Eigen::VectorXd out = y;
  for (Eigen::Index i = 0; i < y.size(); ++i)
    if (!std::isfinite(y(i))) out(i) = filled(i);
  return out;
}

Eigen::VectorXd UniformGridSpanning(double x0, double x1, double max_spacing) {
  if (!std::isfinite(x0) || !std::isfinite(x1) || !(x1 >= x0)) {
    std::ostringstream msg;
    msg << "uniform grid: expected a finite range [x0, x1] with x1 >= x0, found [" << x0 << ", "
        << x1 << "]";
    throw InputError(msg.str());
  }
  if (!std::isfinite(max_spacing) || !(max_spacing > 0.0)) {
    std::ostringstream msg;
    msg << "uniform grid: expected a finite spacing > 0, found " << max_spacing;
    throw InputError(msg.str());
  }
  if (x1 == x0) return Eigen::VectorXd::Constant(1, x0);
  // The 1e-9 keeps a range that is a whole number of spacings from getting an extra point.
  const double steps = std::ceil((x1 - x0) / max_spacing - 1e-9);
  if (steps > 1e8) {
    std::ostringstream msg;
    msg << "uniform grid: [" << x0 << ", " << x1 << "] at a spacing of " << max_spacing
        << " would need more than 1e8 points; expected a coarser spacing";
    throw InputError(msg.str());
  }
  const Eigen::Index n = static_cast<Eigen::Index>(std::max(1.0, steps)) + 1;
  Eigen::VectorXd grid = Eigen::VectorXd::LinSpaced(n, x0, x1);
  grid[n - 1] = x1;
  return grid;
}

}  // namespace railvbi
