#include "railvbi/evaluate/method_style.h"

#include <algorithm>
#include <array>
#include <utility>

namespace railvbi {
namespace {

// The baselines are off by millimetres where the filter, the smoother and the calibrator are off
// by tenths or less: those three take the palette's most distinct colours (blue, vermillion,
// bluish green). The noisy inertial reference is a thin solid line, since a pattern is lost
// in its noise.
const std::array<std::pair<const char*, MethodStyle>, 7> kStyles = {{
    {"truth", {"truth", {0, 0, 0}, LineStyle::kSolid, 2.5}},
    {"filter", {"filter (VBI)", {0, 114, 178}, LineStyle::kSolid, 1.5}},
    {"filter_no_vbi", {"filter without VBI", {230, 159, 0}, LineStyle::kDotted, 2.0}},
    {"inertial", {"inertial reference", {204, 121, 167}, LineStyle::kSolid, 1.0}},
    {"axlebox", {"axle-box integration", {86, 180, 233}, LineStyle::kDashDot, 1.5}},
    {"smoother", {"smoother", {213, 94, 0}, LineStyle::kDashed, 1.5}},
    {"calibrate", {"calibrator", {0, 158, 115}, LineStyle::kSolid, 1.5}},
}};

// For names not in kStyles: colours none of its entries has.
const std::array<MethodStyle, 4> kOtherStyles = {{
    {"", {110, 110, 110}, LineStyle::kDashed, 1.5},
    {"", {140, 81, 10}, LineStyle::kDashed, 1.5},
    {"", {110, 110, 110}, LineStyle::kDotted, 2.0},
    {"", {140, 81, 10}, LineStyle::kDashDot, 1.5},
}};

}  // namespace

std::vector<MethodStyle> MethodStyles(const std::vector<std::string>& methods) {
  std::vector<MethodStyle> styles;
  size_t others = 0;
  for (const std::string& method : methods) {
    const auto known = std::find_if(kStyles.begin(), kStyles.end(),
                                    [&](const auto& entry) { return method == entry.first; });
    if (known != kStyles.end()) {
      styles.push_back(known->second);
      continue;
    }
    MethodStyle other = kOtherStyles[others++ % kOtherStyles.size()];
    other.label = method;
    styles.push_back(other);
  }
  return styles;
}

PlotSeries StyledSeries(const MethodStyle& style, const Eigen::VectorXd& x,
                        const Eigen::VectorXd& y) {
  PlotSeries s;
  s.label = style.label;
  s.x = x;
  s.y = y;
  s.style = style.style;
  s.colour = style.colour;
  s.line_width_px = style.line_width_px;
  return s;
}

}  // namespace railvbi
