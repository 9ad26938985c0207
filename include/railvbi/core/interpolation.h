#ifndef RAILVBI_CORE_INTERPOLATION_H_
#define RAILVBI_CORE_INTERPOLATION_H_

#include <Eigen/Core>

namespace railvbi {

// What InterpolateLinear returns at a query outside [x_0, x_last]. There is no default: every
// call site states what it wants, so extrapolation never happens by accident.
enum class OutsideRange {
  kNaN,       // quiet NaN, which poisons whatever is computed from it
  kHoldEnds,  // y_0 left of x_0, y_last right of x_last
};

// The piecewise-linear interpolant of the nodes (x_i, y_i) at each query (any order). Queries
// within 1e-9 * (1 + |x_last - x_0|) of an end count as on that end (so a grid computed as
// x_0 + i dx does not lose its last point to rounding); a NaN query gives NaN. x must be
// strictly increasing (throws InputError naming the first offending index); x and y must have
// the same size, at least 1 (CHECK).
Eigen::VectorXd InterpolateLinear(const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                                  const Eigen::VectorXd& x_query, OutsideRange outside);

// y with every non-finite value replaced by the piecewise-linear interpolant of its finite
// values over x (the ends held): a gap's samples bridged. CHECKs that y has a finite value.
Eigen::VectorXd FillNonFiniteLinearly(const Eigen::VectorXd& x, const Eigen::VectorXd& y);

// The equally spaced grid from x0 to x1, both included, with the fewest points whose spacing
// is at most max_spacing: n = ceil((x1 - x0) / max_spacing) + 1 points, spacing
// (x1 - x0) / (n - 1) (one point when x1 == x0). Throws InputError unless max_spacing > 0 and
// x1 >= x0, all finite.
Eigen::VectorXd UniformGridSpanning(double x0, double x1, double max_spacing);

}  // namespace railvbi

#endif  // RAILVBI_CORE_INTERPOLATION_H_
