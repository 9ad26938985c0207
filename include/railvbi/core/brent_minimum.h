#ifndef RAILVBI_CORE_BRENT_MINIMUM_H_
#define RAILVBI_CORE_BRENT_MINIMUM_H_

#include <functional>

namespace railvbi {

// The minimum of a function of one variable over an interval.
struct ScalarMinimum {
  double x = 0.0;      // the lowest point evaluated (the latest of equal ones)
  double value = 0.0;  // f(x)
  int evaluations = 0;
};

// Minimizes f over (lo, hi) by Brent's method: a parabola through the three lowest points so
// far, and a golden section wherever its vertex falls outside the bracket or the steps stop
// halving, so that a smooth minimum is found superlinearly and any other no slower than by
// golden sections alone, give or take a few steps. For a unimodal f the minimum lies within
// `tolerance` of x (at an end of the range, x comes within `tolerance` of it). f is evaluated
// only inside (lo, hi), and may return INFINITY where it is undefined. CHECKs lo < hi and
// tolerance > 0.
ScalarMinimum MinimizeByBrent(const std::function<double(double)>& f, double lo, double hi,
                              double tolerance);

}  // namespace railvbi

#endif  // RAILVBI_CORE_BRENT_MINIMUM_H_
