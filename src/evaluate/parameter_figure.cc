#include "railvbi/evaluate/parameter_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "railvbi/core/input_error.h"
#include "railvbi/evaluate/method_style.h"

namespace railvbi {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Half-widths of the marks, in columns: the nominal's shorter than the truth's so that both
// show where they coincide (an uncalibrated parameter's nominal is its truth).
constexpr double kTruthHalfWidth = 0.32;
constexpr double kNominalHalfWidth = 0.22;
constexpr double kCapHalfWidth = 0.08;
constexpr double kProfileOffset = 0.14;  // the profile-likelihood bar's, right of the column

const RgbColour kNominalColour{110, 110, 110};

// One vector of the figure's data: as many values as names, each passing `ok`.
void CheckValues(const CalibratedParameters& p, const char* what, const std::vector<double>& values,
                 const char* expected, bool (*ok)(double)) {
  std::ostringstream msg;
  msg << "parameter figure: ";
  if (values.size() != p.names.size()) {
    msg << "expected one " << what << " per name (" << p.names.size() << "), found "
        << values.size();
    throw InputError(msg.str());
  }
  for (size_t i = 0; i < values.size(); ++i) {
    if (ok(values[i])) continue;
    msg << p.names[i] << ": expected " << expected << " " << what << ", found " << values[i];
    throw InputError(msg.str());
  }
}

void Check(const CalibratedParameters& p) {
  if (p.names.empty()) {
    throw InputError("parameter figure: expected at least one parameter, found none");
  }
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  CheckValues(p, "estimate", p.estimate, "a finite, positive", positive);
  CheckValues(p, "estimate_std", p.estimate_std, "a finite, non-negative", non_negative);
  CheckValues(p, "nominal", p.nominal, "a finite, positive", positive);
  if (p.truth) CheckValues(p, "truth", *p.truth, "a finite, positive", positive);
  if (!p.interval95.empty() && p.interval95.size() != p.names.size()) {
    throw InputError("parameter figure: expected one interval95 per name (" +
                     std::to_string(p.names.size()) + "), found " +
                     std::to_string(p.interval95.size()));
  }
}

std::string Format(const char* format, double a, double b = 0.0) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}

// One series of disjoint straight pieces, broken by NaN samples.
struct Pieces {
  std::vector<double> x, y;
  void Add(double x0, double y0, double x1, double y1) {
    if (!x.empty()) {
      x.push_back(kNaN);
      y.push_back(kNaN);
    }
    x.insert(x.end(), {x0, x1});
    y.insert(y.end(), {y0, y1});
  }
  PlotSeries Series(std::string label, LineStyle style, RgbColour colour, double width) const {
    PlotSeries s;
    s.label = std::move(label);
    s.x = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
    s.y = Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
    s.style = style;
    s.colour = colour;
    s.line_width_px = width;
    return s;
  }
};

PlotSeries Point(std::string label, double x, double y, RgbColour colour) {
  PlotSeries s;
  s.label = std::move(label);
  s.x = Eigen::VectorXd::Constant(1, x);
  s.y = Eigen::VectorXd::Constant(1, y);
  s.style = LineStyle::kPoints;
  s.colour = colour;
  s.line_width_px = 5.0;
  return s;
}

// Palette colours without its black, which marks the truth.
RgbColour ColumnColour(size_t i) { return PaletteColour(static_cast<int>(i % 6)); }

// Columns 1..n with room for the marks, and at least three columns wide so that one or two
// parameters do not get marks as wide as the figure.
AxisRange ColumnRange(size_t n) {
  const double centre = 0.5 * (n + 1.0);
  const double half = 0.5 * std::max(n + 0.2, 3.2);
  return {centre - half, centre + half};
}

// Each column named by its parameter on the x axis.
std::vector<XTick> ColumnNames(const std::vector<std::string>& names) {
  std::vector<XTick> ticks;
  for (size_t i = 0; i < names.size(); ++i) ticks.push_back({i + 1.0, names[i]});
  return ticks;
}

// How far the worst estimate is from its truth, or (no truth) the largest 2 sigma relative to
// its estimate.
std::string Title(const CalibratedParameters& p) {
  const size_t n = p.names.size();
  if (!p.truth) {
    size_t widest = 0;
    for (size_t i = 1; i < n; ++i) {
      if (p.estimate_std[i] / p.estimate[i] > p.estimate_std[widest] / p.estimate[widest]) {
        widest = i;
      }
    }
    return "Calibrated parameters (truth unknown): largest 2σ " + p.names[widest] + ", ±" +
           Format("%.2g%%", 200.0 * p.estimate_std[widest] / p.estimate[widest]) +
           " of its estimate";
  }
  size_t worst = 0;
  double worst_sigmas = -1.0;
  for (size_t i = 0; i < n; ++i) {
    const double off = std::abs(p.estimate[i] - (*p.truth)[i]);
    const double sigmas = off == 0.0 ? 0.0 : off / p.estimate_std[i];  // inf when std is 0
    if (sigmas > worst_sigmas) {
      worst = i;
      worst_sigmas = sigmas;
    }
  }
  const double pct = 100.0 * (p.estimate[worst] / (*p.truth)[worst] - 1.0);
  const std::string sigmas =
      std::isfinite(worst_sigmas) ? Format("%.2f σ", worst_sigmas) : "its std is 0";
  const std::string verdict = worst_sigmas <= 2.0 ? "all within 2σ" : "outside 2σ";
  return "Calibrated parameters: furthest from the truth " + p.names[worst] + ", " +
         Format("%+.2f%%", pct) + " = " + sigmas + " (" + verdict + ")";
}

}  // namespace

Figure ParameterFigure(const CalibratedParameters& p) {
  Check(p);
  const size_t n = p.names.size();
  const std::vector<double>& reference = p.truth ? *p.truth : p.nominal;
  const std::string reference_name = p.truth ? "truth" : "nominal";

  PlotPanel ratios;
  ratios.title = "estimate / " + reference_name + " with 2σ error bars";
  ratios.x_label = "parameter";
  ratios.x_ticks = ColumnNames(p.names);
  ratios.y_label = "estimate / " + reference_name;
  ratios.x_range = ColumnRange(n);
  Pieces truth_marks, nominal_marks;
  for (size_t i = 0; i < n; ++i) {
    const double x = i + 1.0;
    if (p.truth) {
      const double t = (*p.truth)[i] / reference[i];
      truth_marks.Add(x - kTruthHalfWidth, t, x + kTruthHalfWidth, t);
    }
    const double v = p.nominal[i] / reference[i];
    nominal_marks.Add(x - kNominalHalfWidth, v, x + kNominalHalfWidth, v);
  }
  if (p.truth) {
    const MethodStyle truth = MethodStyles({"truth"}).front();
    ratios.series.push_back(
        truth_marks.Series(truth.label, truth.style, truth.colour, truth.line_width_px));
  }
  ratios.series.push_back(
      nominal_marks.Series("nominal (prior)", LineStyle::kDashed, kNominalColour, 2.0));
  for (size_t i = 0; i < n; ++i) {
    const double x = i + 1.0;
    const double ratio = p.estimate[i] / reference[i];
    const double two_sigma = 2.0 * p.estimate_std[i] / reference[i];
    Pieces bar;
    bar.Add(x, ratio - two_sigma, x, ratio + two_sigma);
    bar.Add(x - kCapHalfWidth, ratio - two_sigma, x + kCapHalfWidth, ratio - two_sigma);
    bar.Add(x - kCapHalfWidth, ratio + two_sigma, x + kCapHalfWidth, ratio + two_sigma);
    ratios.series.push_back(bar.Series("", LineStyle::kSolid, ColumnColour(i), 2.0));
    ratios.series.push_back(Point(p.names[i] + " = " + Format("%.4f ± %.4f (2σ)", ratio, two_sigma),
                                  x, ratio, ColumnColour(i)));
    if (i < p.interval95.size() && std::isfinite(p.interval95[i][0]) &&
        std::isfinite(p.interval95[i][1])) {
      const double lo = p.interval95[i][0] / reference[i], hi = p.interval95[i][1] / reference[i];
      Pieces profile;
      const double px = x + kProfileOffset;
      profile.Add(px, lo, px, hi);
      profile.Add(px - 0.5 * kCapHalfWidth, lo, px + 0.5 * kCapHalfWidth, lo);
      profile.Add(px - 0.5 * kCapHalfWidth, hi, px + 0.5 * kCapHalfWidth, hi);
      ratios.series.push_back(profile.Series(i == 0 ? "profile likelihood 95%" : "",
                                             LineStyle::kDashed, ColumnColour(i), 1.5));
    }
  }

  Figure figure{Title(p), {ratios}, 1000, 400};
  if (!p.truth) return figure;

  // The same columns in sigmas, where the bars are all the same size.
  PlotPanel sigmas;
  sigmas.title = "(estimate - truth) / std";
  sigmas.x_label = ratios.x_label;
  sigmas.x_ticks = ratios.x_ticks;
  sigmas.y_label = "error [σ]";
  sigmas.x_range = ratios.x_range;
  const AxisRange columns = *ratios.x_range;
  Pieces zero, bounds;
  zero.Add(columns.min, 0.0, columns.max, 0.0);
  bounds.Add(columns.min, -2.0, columns.max, -2.0);
  bounds.Add(columns.min, 2.0, columns.max, 2.0);
  sigmas.series.push_back(zero.Series("", LineStyle::kSolid, {0, 0, 0}, 1.0));
  sigmas.series.push_back(bounds.Series("±2σ", LineStyle::kDashed, kNominalColour, 1.5));
  double largest = 3.0;
  for (size_t i = 0; i < n; ++i) {
    const double off = p.estimate[i] - (*p.truth)[i];
    const double s = off == 0.0 ? 0.0 : off / p.estimate_std[i];  // not drawn when inf
    if (std::isfinite(s)) largest = std::max(largest, 1.15 * std::abs(s));
    sigmas.series.push_back(Point("", i + 1.0, s, ColumnColour(i)));
  }
  sigmas.y_range = AxisRange{-largest, largest};
  figure.panels.push_back(sigmas);
  return figure;
}

}  // namespace railvbi
