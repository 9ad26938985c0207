#include "railvbi/evaluate/plot.h"

#include <glog/logging.h>
#include <plplot.h>
#include <plstream.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <mutex>
#include <system_error>
#include <utility>

#include "railvbi/core/input_error.h"

namespace railvbi {
namespace {

namespace fs = std::filesystem;

// PLplot's svg device works in points (1/72 inch); the SVG it writes is patched to declare
// the same numbers as pixels, so one page unit is one output pixel.
constexpr double kMmPerPx = 25.4 / 72.0;

// Font heights in px as rendered (the svg device writes font-size = 3.67 x PLplot's character
// height in mm; schr() takes the latter).
constexpr double kSvgFontPxPerCharMm = 22.0 / 5.99713;
constexpr double kTickFontPx = 15.0;
constexpr double kLegendTextScale = 1.0;  // Relative to kTickFontPx.
constexpr double kLabelTextScale = 1.1;
constexpr double kTitleTextScale = 1.2;
constexpr double kFigureTitleTextScale = 1.4;
// PLplot's character height (scale 1), which mtex offsets and legend spacings are counted in.
constexpr double kCharHeightMm = kTickFontPx / kSvgFontPxPerCharMm;
constexpr double kCharHeightPx = kCharHeightMm / kMmPerPx;

// Where plbox puts its numbers, in character heights from the axis.
constexpr double kXNumbersOffset = 1.5;
constexpr double kYNumbersOffset = 0.5;

// Layout, in px.
constexpr double kFigureTitlePx = 44.0;
constexpr double kMarginTopPx = 34.0;
constexpr double kMarginBottomPx = 58.0;
constexpr double kMarginLeftPx = 100.0;
constexpr double kMarginRightPx = 30.0;
constexpr double kLegendGapPx = 14.0;
constexpr double kLegendSamplePx = 44.0;
constexpr double kLegendRowSpacing = 2.0;  // In character heights.
constexpr double kLegendTextOffset = 0.5;  // From the line sample, in character widths.
constexpr double kAverageCharWidthEm =
    0.62;  // A generous average for DejaVu-like sans-serif fonts.

// Colour map 0 layout: the fixed colours, then per panel its series' colours and then its
// spans'.
constexpr int kWhite = 0;
constexpr int kBlack = 1;
constexpr int kMajorGrid = 2;
constexpr int kMinorGrid = 3;
constexpr int kFirstSeriesColour = 4;

constexpr RgbColour kSpanFill{232, 232, 232};
constexpr RgbColour kSpanLine{80, 80, 80};

// PLplot's built-in line patterns (pllsty), which its legend also uses.
constexpr int kSolidPattern = 1;
constexpr int kDottedPattern = 2;   // 1 mm marks, 1 mm gaps.
constexpr int kDashedPattern = 4;   // 2 mm marks, 1 mm gaps.
constexpr int kDashDotPattern = 5;  // 2.5 mm and 1 mm marks, 1 mm gaps.

// PLplot's default length of a major tick (plsmaj).
constexpr double kMajorTickMm = 3.0;

constexpr const char* kPointSymbol = "•";

constexpr std::array<RgbColour, 7> kPalette = {{
    {0, 114, 178},    // blue
    {213, 94, 0},     // vermillion
    {0, 158, 115},    // bluish green
    {204, 121, 167},  // reddish purple
    {230, 159, 0},    // orange
    {86, 180, 233},   // sky blue
    {0, 0, 0},        // black
}};

// PLplot interprets '#' as the start of an escape sequence; "##" is a literal '#'.
std::string Literal(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    out += c;
    if (c == '#') out += '#';
  }
  return out;
}

PLINT Pattern(LineStyle style) {
  switch (style) {
    case LineStyle::kDashed:
      return kDashedPattern;
    case LineStyle::kDotted:
      return kDottedPattern;
    case LineStyle::kDashDot:
      return kDashDotPattern;
    case LineStyle::kSolid:
    case LineStyle::kPoints:
      break;
  }
  return kSolidPattern;
}

PLINT SeriesColourIndex(size_t series) { return kFirstSeriesColour + static_cast<PLINT>(series); }

PLINT SpanColourIndex(const PlotPanel& panel, size_t span) {
  return kFirstSeriesColour + static_cast<PLINT>(panel.series.size() + span);
}

int CodePoints(const std::string& text) {
  return static_cast<int>(
      std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

double EstimatedTextWidthPx(const std::string& text, double font_px) {
  return CodePoints(text) * kAverageCharWidthEm * font_px;
}

struct LegendEntry {
  std::string text;
  PLINT opt = PL_LEGEND_LINE;
  PLINT colour = kBlack;
  PLINT line_style = kSolidPattern;
  PLFLT line_width = 1.0;
  PLFLT symbol_scale = 1.0;
};

// The legend entries of a panel: its labelled spans, then its labelled series.
std::vector<LegendEntry> LegendEntries(const PlotPanel& panel) {
  std::vector<LegendEntry> entries;
  for (size_t j = 0; j < panel.x_spans.size(); ++j) {
    const XSpan& span = panel.x_spans[j];
    if (span.label.empty()) continue;
    LegendEntry entry;
    entry.text = span.label;
    entry.colour = SpanColourIndex(panel, j);
    if (span.style == XSpan::Style::kShaded) {
      entry.opt = PL_LEGEND_COLOR_BOX;
    } else {
      entry.line_style = kDashedPattern;
      entry.line_width = 1.5;
    }
    entries.push_back(entry);
  }
  for (size_t i = 0; i < panel.series.size(); ++i) {
    const PlotSeries& series = panel.series[i];
    if (series.label.empty()) continue;
    LegendEntry entry;
    entry.text = series.label;
    entry.colour = SeriesColourIndex(i);
    entry.line_width = series.line_width_px;
    entry.line_style = Pattern(series.style);
    if (series.style == LineStyle::kPoints) {
      entry.opt = PL_LEGEND_SYMBOL;
      entry.symbol_scale = series.line_width_px / 2.0;
    }
    entries.push_back(entry);
  }
  return entries;
}

double LegendWidthPx(const PlotPanel& panel) {
  double text_px = 0.0;
  for (const LegendEntry& entry : LegendEntries(panel)) {
    text_px = std::max(text_px, EstimatedTextWidthPx(entry.text, kTickFontPx * kLegendTextScale));
  }
  if (text_px == 0.0) return 0.0;
  // pllegend pads the sample by about 12 px on the left and kLegendTextOffset (about 16 px) on
  // the right.
  return kLegendGapPx + 12.0 + kLegendSamplePx + 16.0 + text_px;
}

// The value drawn for a sample: log10 on a log axis, NaN where there is nothing to draw.
double Transform(double v, bool log) {
  if (!std::isfinite(v)) return std::numeric_limits<double>::quiet_NaN();
  if (!log) return v;
  return v > 0.0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN();
}

// The drawn (possibly log10) window of one axis of a panel.
std::pair<double, double> AxisWindow(const PlotPanel& panel, bool is_x) {
  const bool log = is_x ? panel.log_x : panel.log_y;
  const std::optional<AxisRange>& given = is_x ? panel.x_range : panel.y_range;
  if (given) return {Transform(given->min, log), Transform(given->max, log)};
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const PlotSeries& series : panel.series) {
    for (Eigen::Index i = 0; i < series.x.size(); ++i) {
      const double u = Transform(series.x(i), panel.log_x);
      const double v = Transform(series.y(i), panel.log_y);
      if (std::isnan(u) || std::isnan(v)) continue;
      const double w = is_x ? u : v;
      lo = std::min(lo, w);
      hi = std::max(hi, w);
    }
  }
  if (!(lo <= hi)) return {0.0, 1.0};                            // No drawable sample.
  if (hi - lo <= 1e-9 * std::max(std::abs(lo), std::abs(hi))) {  // Constant data.
    const double half = log ? 0.5 : (lo != 0.0 ? 0.1 * std::abs(lo) : 1.0);
    return {lo - half, hi + half};
  }
  const double margin = (is_x ? 0.02 : 0.05) * (hi - lo);
  return {lo - margin, hi + margin};
}

// Draws the samples of one series, broken into runs of drawable samples.
void DrawSeries(plstream& pls, const PlotPanel& panel, const PlotSeries& series) {
  std::vector<PLFLT> u, v;
  u.reserve(series.x.size());
  v.reserve(series.x.size());
  const auto flush = [&]() {
    if (series.style == LineStyle::kPoints) {
      if (!u.empty()) pls.string(static_cast<PLINT>(u.size()), u.data(), v.data(), kPointSymbol);
    } else if (u.size() >= 2) {
      pls.line(static_cast<PLINT>(u.size()), u.data(), v.data());
    }
    u.clear();
    v.clear();
  };
  for (Eigen::Index i = 0; i < series.x.size(); ++i) {
    const double a = Transform(series.x(i), panel.log_x);
    const double b = Transform(series.y(i), panel.log_y);
    if (std::isnan(a) || std::isnan(b)) {
      flush();
      continue;
    }
    u.push_back(a);
    v.push_back(b);
  }
  flush();
}

// PLplot labels a log axis only at powers of ten, which leaves an axis spanning less than two
// decades with one label or none. For such a window (log10 units) this returns the values
// m 10^k (m = 1, 2, 5, or all of 1..9 if that is too sparse) inside it to label instead; for
// wider windows it returns nothing and PLplot's labels stay.
std::vector<double> SparseLogAxisLabels(double lo, double hi) {
  if (std::floor(hi) - std::ceil(lo) + 1.0 >= 2.0) return {};
  for (const std::vector<int>& mantissas :
       {std::vector<int>{1, 2, 5}, {1, 2, 3, 4, 5, 6, 7, 8, 9}}) {
    std::vector<double> values;
    for (int k = static_cast<int>(std::floor(lo)); k <= static_cast<int>(std::ceil(hi)); ++k) {
      for (const int m : mantissas) {
        const double v = std::log10(m) + k;
        if (v >= lo && v <= hi) values.push_back(v);
      }
    }
    if (values.size() >= 3) return values;
  }
  return {};
}

// m 10^k in plain decimals where short, else with a superscript power (a PLplot escape).
std::string LogLabelText(double log10_value) {
  const int k = static_cast<int>(std::floor(log10_value + 1e-9));
  const int m = static_cast<int>(std::lround(std::pow(10.0, log10_value - k)));
  if (k >= 0 && k <= 3) return std::to_string(m) + std::string(k, '0');
  if (k < 0 && k >= -3) return "0." + std::string(-k - 1, '0') + std::to_string(m);
  const std::string power = "10#u" + std::to_string(k) + "#d";
  return m == 1 ? power : std::to_string(m) + "×" + power;
}

struct PanelBox {
  double left, right, bottom, top;  // Normalised page coordinates, y up.
};

void DrawPanel(plstream& pls, const PlotPanel& panel, const PanelBox& box, double width_px,
               double height_px) {
  const auto [x0, x1] = AxisWindow(panel, /*is_x=*/true);
  const auto [y0, y1] = AxisWindow(panel, /*is_x=*/false);
  // The x window's values at the left and right edges of the axes.
  const double x_left = panel.reverse_x ? x1 : x0;
  const double x_right = panel.reverse_x ? x0 : x1;
  pls.vpor(box.left, box.right, box.bottom, box.top);
  pls.wind(x_left, x_right, y0, y1);

  for (size_t i = 0; i < panel.series.size(); ++i) {
    const RgbColour c = panel.series[i].colour.value_or(PaletteColour(static_cast<int>(i)));
    pls.scol0(SeriesColourIndex(i), c.r, c.g, c.b);
  }
  for (size_t j = 0; j < panel.x_spans.size(); ++j) {
    const XSpan& span = panel.x_spans[j];
    const RgbColour c =
        span.colour.value_or(span.style == XSpan::Style::kShaded ? kSpanFill : kSpanLine);
    pls.scol0(SpanColourIndex(panel, j), c.r, c.g, c.b);
  }

  // Spans under everything else.
  for (size_t j = 0; j < panel.x_spans.size(); ++j) {
    const XSpan& span = panel.x_spans[j];
    const double a = Transform(span.x_min, panel.log_x);
    const double b = Transform(span.x_max, panel.log_x);
    if (std::isnan(a) || std::isnan(b)) continue;
    if (span.style == XSpan::Style::kShaded) {
      const PLFLT xs[4] = {a, b, b, a};
      const PLFLT ys[4] = {y0, y0, y1, y1};
      pls.col0(SpanColourIndex(panel, j));
      pls.psty(0);
      pls.fill(4, xs, ys);
    }
  }

  // Named ticks (at window positions: log10 on a log axis) replace the x axis' own ticks, grid
  // and numbers.
  std::vector<XTick> ticks;
  for (const XTick& tick : panel.x_ticks) {
    const double x = Transform(tick.x, panel.log_x);
    if (x >= x0 && x <= x1) ticks.push_back({x, tick.text});
  }
  const bool named_x = !panel.x_ticks.empty();
  const std::string x_log = panel.log_x ? "l" : "";
  const std::string y_log = panel.log_y ? "l" : "";
  const std::vector<double> x_labels =
      panel.log_x && !named_x ? SparseLogAxisLabels(x0, x1) : std::vector<double>();
  const std::vector<double> y_labels =
      panel.log_y ? SparseLogAxisLabels(y0, y1) : std::vector<double>();
  pls.lsty(kSolidPattern);
  pls.width(1.0);
  pls.col0(kMinorGrid);
  pls.box((named_x ? "" : "h" + x_log).c_str(), 0.0, 0, ("h" + y_log).c_str(), 0.0, 0);
  pls.col0(kMajorGrid);
  pls.box((named_x ? "" : "g" + x_log).c_str(), 0.0, 0, ("g" + y_log).c_str(), 0.0, 0);
  for (const double x : x_labels) pls.join(x, y0, x, y1);
  for (const XTick& tick : ticks) pls.join(tick.x, y0, tick.x, y1);
  for (const double y : y_labels) pls.join(x0, y, x1, y);

  for (size_t j = 0; j < panel.x_spans.size(); ++j) {
    const XSpan& span = panel.x_spans[j];
    if (span.style != XSpan::Style::kLines) continue;
    pls.col0(SpanColourIndex(panel, j));
    pls.lsty(kDashedPattern);
    pls.width(1.5);
    for (const double x : {span.x_min, span.x_max}) {
      const double a = Transform(x, panel.log_x);
      if (!std::isnan(a)) pls.join(a, y0, a, y1);
    }
  }

  for (size_t i = 0; i < panel.series.size(); ++i) {
    const PlotSeries& series = panel.series[i];
    pls.col0(SeriesColourIndex(i));
    pls.width(series.line_width_px);
    pls.lsty(Pattern(series.style));
    if (series.style == LineStyle::kPoints) {
      pls.schr(0.0, kLegendTextScale * series.line_width_px / 2.0);
      DrawSeries(pls, panel, series);
      pls.schr(0.0, 1.0);
    } else {
      DrawSeries(pls, panel, series);
    }
  }

  // Axes, ticks and numbers on top of the data.
  pls.col0(kBlack);
  pls.lsty(kSolidPattern);
  pls.width(1.0);
  const std::string x_axis = named_x ? "bc" : "bcst" + std::string(x_labels.empty() ? "n" : "");
  const std::string y_numbers = y_labels.empty() ? "n" : "";
  pls.box((x_axis + x_log).c_str(), 0.0, 0, ("bcstv" + y_numbers + y_log).c_str(), 0.0, 0);
  const auto x_fraction = [&](double x) { return (x - x_left) / (x_right - x_left); };
  for (const double x : x_labels) {
    pls.mtex("b", kXNumbersOffset, x_fraction(x), 0.5, LogLabelText(x).c_str());
  }
  const double tick_height =
      kMajorTickMm / ((box.top - box.bottom) * height_px * kMmPerPx) * (y1 - y0);
  for (const XTick& tick : ticks) {
    pls.join(tick.x, y0, tick.x, y0 + tick_height);
    pls.join(tick.x, y1, tick.x, y1 - tick_height);
    pls.mtex("b", kXNumbersOffset, x_fraction(tick.x), 0.5, Literal(tick.text).c_str());
  }
  for (const double y : y_labels) {
    pls.mtex("lv", kYNumbersOffset, (y - y0) / (y1 - y0), 1.0, LogLabelText(y).c_str());
  }

  // Offsets of the text's mid-height from the axes, in px.
  const auto label = [&pls](const char* side, double offset_px, double scale,
                            const std::string& text) {
    if (text.empty()) return;
    pls.schr(0.0, scale);
    pls.mtex(side, offset_px / (kCharHeightPx * scale), 0.5, 0.5, Literal(text).c_str());
    pls.schr(0.0, 1.0);
  };
  label("b", 38.0, kLabelTextScale, panel.x_label);
  label("l", 80.0, kLabelTextScale, panel.y_label);
  label("t", 12.0, kTitleTextScale, panel.title);

  const std::vector<LegendEntry> entries = LegendEntries(panel);
  if (entries.empty()) return;
  const int n = static_cast<int>(entries.size());
  std::vector<PLINT> opts(n), colours(n), styles(n), text_colours(n, kBlack), patterns(n, 0);
  std::vector<PLFLT> widths(n), symbol_scales(n), box_scales(n, 0.9), box_widths(n, 1.0);
  std::vector<PLINT> symbol_numbers(n, 1);
  std::vector<std::string> texts(n);
  std::vector<const char*> text_ptrs(n), symbol_ptrs(n, kPointSymbol);
  for (int i = 0; i < n; ++i) {
    opts[i] = entries[i].opt;
    colours[i] = entries[i].colour;
    styles[i] = entries[i].line_style;
    widths[i] = entries[i].line_width;
    symbol_scales[i] = entries[i].symbol_scale;
    texts[i] = Literal(entries[i].text);
    text_ptrs[i] = texts[i].c_str();
  }
  const double viewport_width_px = (box.right - box.left) * width_px;
  const double viewport_height_px = (box.top - box.bottom) * height_px;
  // PL_POSITION_OUTSIDE | PL_POSITION_TOP puts the legend's bottom at the top of the viewport;
  // shift it down by its height (rows of kLegendRowSpacing character heights) to align tops.
  const double legend_height_px = n * kLegendRowSpacing * kLegendTextScale * kCharHeightPx;
  PLFLT legend_width = 0.0, legend_height = 0.0;
  pls.legend(&legend_width, &legend_height, PL_LEGEND_BACKGROUND,
             PL_POSITION_OUTSIDE | PL_POSITION_RIGHT | PL_POSITION_TOP,
             kLegendGapPx / viewport_width_px, -legend_height_px / viewport_height_px,
             kLegendSamplePx / viewport_width_px, kWhite, kBlack, kSolidPattern, 0, 0, n,
             opts.data(), kLegendTextOffset, kLegendTextScale, kLegendRowSpacing, 0.0,
             text_colours.data(), text_ptrs.data(), colours.data(), patterns.data(),
             box_scales.data(), box_widths.data(), colours.data(), styles.data(), widths.data(),
             colours.data(), symbol_scales.data(), symbol_numbers.data(), symbol_ptrs.data());
}

// The svg device declares its size in points; declare it in pixels instead, so the figure
// renders at width_px wide and fonts at their nominal pixel sizes.
void DeclarePixels(std::string* svg) {
  const size_t end = svg->find("viewBox");
  for (const char* attribute : {"width=\"", "height=\""}) {
    const size_t start = svg->find(attribute);
    if (start == std::string::npos || start > end) continue;
    const size_t unit = svg->find("pt\"", start);
    if (unit != std::string::npos && unit < end) svg->replace(unit, 2, "px");
  }
}

void CheckFigure(const Figure& figure) {
  CHECK(!figure.panels.empty());
  CHECK_GT(figure.width_px, 0);
  CHECK_GT(figure.height_px_per_panel, 0);
  for (const PlotPanel& panel : figure.panels) {
    for (const PlotSeries& series : panel.series) {
      CHECK_EQ(series.x.size(), series.y.size()) << panel.title << ": " << series.label;
      CHECK_GT(series.line_width_px, 0.0) << panel.title << ": " << series.label;
    }
    for (const XSpan& span : panel.x_spans) {
      CHECK_LE(span.x_min, span.x_max) << panel.title << ": " << span.label;
    }
    for (const auto& [range, log] :
         {std::pair(panel.x_range, panel.log_x), std::pair(panel.y_range, panel.log_y)}) {
      if (!range) continue;
      CHECK_LT(range->min, range->max) << panel.title;
      if (log) CHECK_GT(range->min, 0.0) << panel.title;
    }
  }
}

// Draws the figure into `file` with PLplot's svg device.
void Render(const Figure& figure, const std::string& file) {
  const double title_px = figure.title.empty() ? 0.0 : kFigureTitlePx;
  const double width_px = figure.width_px;
  const double height_px = title_px + figure.height_px_per_panel * figure.panels.size();
  // One horizontal placement for all panels, so that their x axes line up.
  double legend_px = 0.0;
  size_t max_colours = 0;  // Per panel: its series' and its spans'.
  for (const PlotPanel& panel : figure.panels) {
    legend_px = std::max(legend_px, LegendWidthPx(panel));
    max_colours = std::max(max_colours, panel.series.size() + panel.x_spans.size());
  }
  const double left = kMarginLeftPx / width_px;
  const double right = std::max(left + 0.2, 1.0 - (kMarginRightPx + legend_px) / width_px);

  plstream pls;  // Its destructor ends the stream and closes the file.
  pls.sdev("svg");
  pls.sfnam(file.c_str());
  pls.spage(0.0, 0.0, figure.width_px, static_cast<PLINT>(std::lround(height_px)), 0, 0);
  pls.scmap0n(kFirstSeriesColour + static_cast<PLINT>(max_colours));
  pls.scolbg(255, 255, 255);
  pls.init();
  pls.scol0(kBlack, 0, 0, 0);
  pls.scol0(kMajorGrid, 205, 205, 205);
  pls.scol0(kMinorGrid, 235, 235, 235);
  pls.schr(kCharHeightMm, 1.0);
  pls.adv(0);

  if (!figure.title.empty()) {
    pls.vpor(0.0, 1.0, 1.0 - title_px / height_px, 1.0);
    pls.wind(0.0, 1.0, 0.0, 1.0);
    pls.col0(kBlack);
    pls.schr(0.0, kFigureTitleTextScale);
    pls.ptex(0.5, 0.45, 1.0, 0.0, 0.5, Literal(figure.title).c_str());
    pls.schr(0.0, 1.0);
  }
  for (size_t k = 0; k < figure.panels.size(); ++k) {
    const double top_px = title_px + k * figure.height_px_per_panel;
    const double bottom_px = top_px + figure.height_px_per_panel;
    const PanelBox box{left, right, 1.0 - (bottom_px - kMarginBottomPx) / height_px,
                       1.0 - (top_px + kMarginTopPx) / height_px};
    DrawPanel(pls, figure.panels[k], box, width_px, height_px);
  }
}

}  // namespace

RgbColour PaletteColour(int index) {
  CHECK_GE(index, 0);
  return kPalette[index % kPalette.size()];
}

void WriteFigureSvg(const Figure& figure, const std::string& path) {
  CheckFigure(figure);
  if (fs::path(path).filename().empty()) {
    throw InputError(path + ": expected a file name for the figure");
  }
  // PLplot keeps global state.
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);

  // PLplot exits the process if it cannot open its output file, so make sure it can.
  {
    std::ofstream probe(path, std::ios::binary | std::ios::trunc);
    if (!probe) {
      throw InputError(path + ": cannot create the figure file (" + std::strerror(errno) + ")");
    }
  }
  struct RemoveUnlessDone {
    std::string file;
    bool done = false;
    ~RemoveUnlessDone() {
      std::error_code ignored;
      if (!done) fs::remove(file, ignored);
    }
  } cleanup{path};

  Render(figure, path);
  std::string svg;
  {
    std::ifstream in(path, std::ios::binary);
    svg.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(path + ": cannot read the figure back");
  }
  DeclarePixels(&svg);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << svg;
  out.flush();
  if (!out) throw InputError(path + ": writing the figure failed (disk full?)");
  cleanup.done = true;
}

}  // namespace railvbi
