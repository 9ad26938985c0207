#include "railvbi/core/brent_minimum.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>

namespace railvbi {

ScalarMinimum MinimizeByBrent(const std::function<double(double)>& f, double lo, double hi,
                              double tolerance) {
  CHECK(lo < hi && tolerance > 0.0) << "MinimizeByBrent: bad range or tolerance";
  const double golden = 0.5 * (3.0 - std::sqrt(5.0));  // the smaller golden fraction
  // The shortest step: two points closer than this cannot be told apart at this tolerance.
  const double shortest = 0.5 * tolerance;
  ScalarMinimum out;
  const auto evaluate = [&](double u) {
    ++out.evaluations;
    return f(u);
  };
  // The minimum stays in [a, b]; x is the lowest point so far, w the second lowest and v the
  // third (the three the parabola goes through).
  double a = lo, b = hi;
  double x = a + golden * (b - a), w = x, v = x;
  double fx = evaluate(x), fw = fx, fv = fx;
  double step = 0.0, earlier = 0.0;  // the last step and the one before it
  while (std::max(x - a, b - x) > tolerance) {
    const double middle = 0.5 * (a + b);
    bool parabolic = false;
    if (std::abs(earlier) > shortest) {
      // The vertex of the parabola through x, w and v, as x + p / q with q >= 0.
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      // Taken if it lies inside the bracket and moves less than half the step before last
      // (the steps must shrink, or the parabola is cycling); NaN from infinite values fails.
      if (std::abs(p) < std::abs(0.5 * q * earlier) && p > q * (a - x) && p < q * (b - x)) {
        earlier = step;
        step = p / q;
        // Not nearer an end than the tolerance: a point there says nothing new.
        if (x + step - a < tolerance || b - (x + step) < tolerance)
          step = x < middle ? shortest : -shortest;
        parabolic = true;
      }
    }
    if (!parabolic) {  // a golden section of the larger side
      earlier = x < middle ? b - x : a - x;
      step = golden * earlier;
    }
    const double u = std::abs(step) >= shortest ? x + step : x + std::copysign(shortest, step);
    const double fu = evaluate(u);
    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w, fv = fw;
      w = x, fw = fx;
      x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw;
        w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  out.x = x;
  out.value = fx;
  return out;
}

}  // namespace railvbi
