#ifndef RAILVBI_EVALUATE_METHOD_STYLE_H_
#define RAILVBI_EVALUATE_METHOD_STYLE_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "railvbi/evaluate/plot.h"

namespace railvbi {

// How one method's line looks, the same in every figure, so that a reader who has learnt it in
// one finds it in the next.
struct MethodStyle {
  std::string label;  // the legend's text
  RgbColour colour;
  LineStyle style = LineStyle::kSolid;
  double line_width_px = 1.5;
};

// The style of each of `methods`, in order. The truth and the methods of metrics.json (filter,
// filter_no_vbi, inertial, axlebox, smoother, calibrate) have their own, wherever they are in
// the list: each its own colour (the Okabe & Ito palette, black for the truth), and methods of
// similar hue (blue and sky blue, vermillion and orange) their own line patterns. Any other name
// (e.g. "filter (out/b)", a second folder's filter in `compare`) is labelled with itself and
// takes the next of four styles in grey and brown that none of those has; beyond four such
// names they repeat.
std::vector<MethodStyle> MethodStyles(const std::vector<std::string>& methods);

// The series of x and y drawn in `style`.
PlotSeries StyledSeries(const MethodStyle& style, const Eigen::VectorXd& x,
                        const Eigen::VectorXd& y);

}  // namespace railvbi

#endif  // RAILVBI_EVALUATE_METHOD_STYLE_H_
