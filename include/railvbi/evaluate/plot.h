#ifndef RAILVBI_EVALUATE_PLOT_H_
#define RAILVBI_EVALUATE_PLOT_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace railvbi {

// How a series is drawn: a line in one of four patterns, or unconnected markers.
enum class LineStyle { kSolid, kDashed, kDotted, kDashDot, kPoints };

// An sRGB colour, 0..255 per channel.
struct RgbColour {
  std::uint8_t r = 0, g = 0, b = 0;
};

// The colour-blind-friendly palette (Okabe & Ito, without its yellow, which is invisible on
// white) that series without an explicit colour cycle through: index 0 is blue, then
// vermillion, bluish green, reddish purple, orange, sky blue, black.
RgbColour PaletteColour(int index);

// One curve. Samples whose x or y is not finite (or not positive on a log axis) are skipped,
// and a line is broken there rather than drawn across the gap.
struct PlotSeries {
  std::string label;  // Legend entry; a series with an empty label gets none.
  Eigen::VectorXd x, y;
  LineStyle style = LineStyle::kSolid;
  // Unset: PaletteColour(the series' index in its panel).
  std::optional<RgbColour> colour{};
  double line_width_px = 2.0;  // Also scales the markers of kPoints.
};

// A closed interval of an axis, in data units (so positive on a log axis).
struct AxisRange {
  double min = 0.0, max = 1.0;
};

// Marks an x interval over the full height of a panel, e.g. the evaluated range of a bridge.
struct XSpan {
  enum class Style { kShaded, kLines };  // A shaded band, or two vertical dashed lines.
  std::string label;                     // Legend entry; none if empty.
  double x_min = 0.0, x_max = 0.0;
  Style style = Style::kShaded;
  // The band's or the lines' colour. Unset: light grey (kShaded), dark grey (kLines). Give
  // adjacent bands their own light tints so that both read as bands.
  std::optional<RgbColour> colour{};
};

// A named position on the x axis, e.g. a parameter's column.
struct XTick {
  double x = 0.0;
  std::string text;
};

// One set of axes. Text is literal UTF-8 (no PLplot escape sequences), so put units in the
// labels as they should read, e.g. "position x [m]" or "a_z [m/s²]".
struct PlotPanel {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  // The x axis runs from its largest value on the left to its smallest on the right (e.g.
  // wavelengths, so that a spectrum reads as it does over frequency).
  bool reverse_x = false;
  std::vector<PlotSeries> series;
  // Unset: the finite data of all series plus a small margin.
  std::optional<AxisRange> x_range{}, y_range{};
  std::vector<XSpan> x_spans{};
  // When any, the x axis has a tick, a grid line and the text at each of these (those inside
  // the range) instead of numbers.
  std::vector<XTick> x_ticks{};
};

// Panels stacked vertically, all sharing the same horizontal placement so their x axes line
// up, each with its legend outside the axes on the right.
struct Figure {
  std::string title;  // In a 44 px strip above the first panel; none if empty.
  std::vector<PlotPanel> panels;
  int width_px = 1000;
  int height_px_per_panel = 350;
};

// Renders the figure with PLplot's svg device into `path` (width_px wide; the SVG declares its
// size in px); on a failure the file is removed. Outputs go through OutputFolder::WriteFile,
// which gives `path` as its temporary and renames it into place on Commit, so a command never
// leaves a partial figure. The same figure gives the same bytes. Throws InputError if the file cannot be
// created or written. Calls are serialised (PLplot keeps global state) and PLplot prints
// nothing. No panels, a series whose x and y differ in length, a reversed span and an empty,
// reversed or (on a log axis) non-positive range are programmer errors (CHECK). A panel
// without series is drawn as empty axes.
void WriteFigureSvg(const Figure& figure, const std::string& path);

}  // namespace railvbi

#endif  // RAILVBI_EVALUATE_PLOT_H_
