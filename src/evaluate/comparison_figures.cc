#include "railvbi/evaluate/comparison_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <utility>

#include "railvbi/core/interpolation.h"
#include "railvbi/evaluate/method_style.h"
#include "railvbi/evaluate/welch_psd.h"

namespace railvbi {
namespace {

// The error figure zooms in on the accurate methods when their largest max |error| is at least
// this factor below the largest of all (they would fill less than a third of the first panel).
constexpr double kErrorZoomFactor = 3.0;

// The PSD figure's wavelength window, relative to the band-limit (the shortest wavelength of the
// track spectra) and to D2's longest wavelength, so that both ends of the bands have room.
constexpr double kShortestShownFactor = 0.5;
constexpr double kLongestShownFactor = 1.5;
// Its y window, around the truth's PSD: a decade below its lowest value (so that an estimate's
// noise floor a little above it shows) and half a decade above its highest.
constexpr double kPsdBelowTruth = 10.0;
constexpr double kPsdAboveTruth = 3.0;
// The wavelengths named on the PSD figure's axis: the bands' edges and round values between.
constexpr double kPsdAxisWavelengths_m[] = {1.0, 2.0, 3.0, 5.0, 10.0, 25.0, 50.0, 70.0, 100.0};

// Light tints for the D1 and D2 bands: neutral and warm, told apart also by colour-blind readers.
constexpr RgbColour kD1Tint{228, 228, 228};
constexpr RgbColour kD2Tint{252, 234, 206};

std::string Format(const char* format, double a, double b = 0.0) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}

XSpan EvaluatedRange(double x0_m, double x1_m) {
  return {"evaluated range", x0_m, x1_m, XSpan::Style::kShaded};
}

MethodStyle TruthStyle() { return MethodStyles({"truth"}).front(); }

std::vector<MethodStyle> StylesOf(const std::vector<NamedProfile>& estimates) {
  std::vector<std::string> methods;
  for (const NamedProfile& e : estimates) methods.push_back(e.method);
  return MethodStyles(methods);
}

Eigen::VectorXd FromStd(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

PlotSeries TruthSeries(const ProfileSeries& truth, double x_min, double x_max) {
  // Only the stretch the estimates cover, so the axes are not stretched by the approach.
  std::vector<double> x, y;
  for (Eigen::Index i = 0; i < truth.x_m.size(); ++i) {
    if (truth.x_m(i) >= x_min && truth.x_m(i) <= x_max) {
      x.push_back(truth.x_m(i));
      y.push_back(truth.R_m(i) * 1e3);
    }
  }
  return StyledSeries(TruthStyle(), FromStd(x), FromStd(y));
}

// The largest |y| at the x in [x0, x1] (NaN samples skipped; 0 when there is none).
double MaxAbsInRange(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double x0, double x1) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (x(i) >= x0 && x(i) <= x1 && std::isfinite(y(i)))
      largest = std::max(largest, std::abs(y(i)));
  }
  return largest;
}

// The x extent of the evaluated range and all the estimates.
std::pair<double, double> Extent(const std::vector<NamedProfile>& estimates, double x0_m,
                                 double x1_m) {
  double x_min = x0_m, x_max = x1_m;
  for (const NamedProfile& e : estimates) {
    x_min = std::min(x_min, e.profile.x_m.minCoeff());
    x_max = std::max(x_max, e.profile.x_m.maxCoeff());
  }
  return {x_min, x_max};
}

// Two neighbours among the methods' max |errors| in ascending order.
struct ErrorGap {
  double below_mm, above_mm;
};

// The widest step (by ratio) between consecutive max |errors| in ascending order: the methods
// at or below it are the accurate ones. None when there are fewer than two or all are 0.
std::optional<ErrorGap> WidestErrorGap(std::vector<double> max_abs_mm) {
  std::sort(max_abs_mm.begin(), max_abs_mm.end());
  std::optional<ErrorGap> widest;
  for (size_t k = 0; k + 1 < max_abs_mm.size(); ++k) {
    const ErrorGap gap{max_abs_mm[k], max_abs_mm[k + 1]};
    if (!(gap.above_mm > 0.0)) continue;
    // above / below > widest's, without dividing by a zero error.
    if (!widest || gap.above_mm * widest->below_mm > widest->above_mm * gap.below_mm) {
      widest = gap;
    }
  }
  return widest;
}

}  // namespace

Figure ProfileComparisonFigure(const ProfileSeries& truth,
                               const std::vector<NamedProfile>& estimates, double x0_m,
                               double x1_m) {
  PlotPanel panel;
  panel.title = "identified and true irregularity (front axle)";
  panel.x_label = "x along the track [m]";
  panel.y_label = "R [mm] (positive down)";
  const auto [x_min, x_max] = Extent(estimates, x0_m, x1_m);
  panel.series.push_back(TruthSeries(truth, x_min, x_max));
  const std::vector<MethodStyle> styles = StylesOf(estimates);
  for (size_t i = 0; i < estimates.size(); ++i) {
    const ProfileSeries& p = estimates[i].profile;
    panel.series.push_back(StyledSeries(styles[i], p.x_m, p.R_m * 1e3));
  }
  panel.x_spans.push_back(EvaluatedRange(x0_m, x1_m));
  return {"Track irregularity", {panel}, 1100, 420};
}

namespace {

// The most accurate estimate that has stds: its detrended error over the evaluated range with
// its 95% interval (+-1.96 R_std_m), as metrics.json's std_coverage95 judges them. Nothing when
// no estimate has stds.
std::optional<PlotPanel> StdBandPanel(const ProfileSeries& truth,
                                      const std::vector<NamedProfile>& estimates,
                                      const std::vector<MethodStyle>& styles,
                                      const std::vector<double>& max_abs_mm, double x0_m,
                                      double x1_m) {
  std::optional<size_t> best;
  DetrendedError e;
  for (size_t i = 0; i < estimates.size(); ++i) {
    DetrendedError candidate = DetrendedErrorWithStd(estimates[i].profile, truth, x0_m, x1_m);
    if (candidate.x_m.size() == 0 || (best && max_abs_mm[i] >= max_abs_mm[*best])) continue;
    best = i;
    e = std::move(candidate);
  }
  if (!best) return std::nullopt;
  const double held = ((e.error_m.array().abs() <= 1.96 * e.std_m.array()).cast<double>()).mean();
  PlotPanel panel;
  panel.title = styles[*best].label + ": error less its line over the range, and its 95% interval" +
                Format(" (holds it at %.0f%% of the knots)", 100.0 * held);
  panel.x_label = "x along the track [m]";
  panel.y_label = "detrended error [mm]";
  panel.x_spans.push_back(EvaluatedRange(x0_m, x1_m));
  panel.series.push_back(StyledSeries(styles[*best], e.x_m, e.error_m * 1e3));
  MethodStyle bounds = styles[*best];
  bounds.style = LineStyle::kDashed;
  bounds.line_width_px = 1.0;
  bounds.label = "±1.96 R_std_m";
  panel.series.push_back(StyledSeries(bounds, e.x_m, 1.96e3 * e.std_m));
  bounds.label.clear();
  panel.series.push_back(StyledSeries(bounds, e.x_m, -1.96e3 * e.std_m));
  return panel;
}

}  // namespace

Figure ProfileErrorFigure(const ProfileSeries& truth, const std::vector<NamedProfile>& estimates,
                          double x0_m, double x1_m) {
  PlotPanel all;
  all.title = "error of the identified irregularity (estimate - truth), every method";
  all.x_label = "x along the track [m]";
  all.y_label = "error [mm]";
  all.x_spans.push_back(EvaluatedRange(x0_m, x1_m));
  const std::vector<MethodStyle> styles = StylesOf(estimates);
  std::vector<double> max_abs_mm;  // per method, over the evaluated range
  for (size_t i = 0; i < estimates.size(); ++i) {
    const ProfileSeries& p = estimates[i].profile;
    const Eigen::VectorXd error_mm =
        (p.R_m - InterpolateLinear(truth.x_m, truth.R_m, p.x_m, OutsideRange::kNaN)) * 1e3;
    all.series.push_back(StyledSeries(styles[i], p.x_m, error_mm));
    max_abs_mm.push_back(MaxAbsInRange(p.x_m, error_mm, x0_m, x1_m));
  }
  Figure figure{"Identification error", {all}, 1100, 400};
  const auto [x_min, x_max] = Extent(estimates, x0_m, x1_m);
  const double margin = 0.02 * (x_max - x_min);
  figure.panels[0].x_range = AxisRange{x_min - margin, x_max + margin};
  const std::optional<ErrorGap> gap = WidestErrorGap(max_abs_mm);
  const double largest_mm =
      max_abs_mm.empty() ? 0.0 : *std::max_element(max_abs_mm.begin(), max_abs_mm.end());
  if (gap && kErrorZoomFactor * gap->below_mm <= largest_mm) {  // else alike: no zoom
    PlotPanel close = all;
    close.series.clear();
    for (size_t i = 0; i < estimates.size(); ++i) {
      if (max_abs_mm[i] <= gap->below_mm) close.series.push_back(all.series[i]);
    }
    close.title = "zoom: max |error| ≤ " + Format("%.2g mm in the range (the others ≥ %.2g mm)",
                                                  gap->below_mm, gap->above_mm);
    // Symmetric about 0 over the evaluated range (the errors outside it are clipped), and the
    // same x window as the first panel, so that the two read together.
    if (gap->below_mm > 0.0) close.y_range = AxisRange{-1.15 * gap->below_mm, 1.15 * gap->below_mm};
    close.x_range = figure.panels[0].x_range;
    figure.panels.push_back(close);
  }
  if (std::optional<PlotPanel> band =
          StdBandPanel(truth, estimates, styles, max_abs_mm, x0_m, x1_m)) {
    band->x_range = figure.panels[0].x_range;
    figure.panels.push_back(*band);
  }
  return figure;
}

Figure ProfilePsdFigure(const ProfileSeries& truth, const std::vector<NamedProfile>& estimates,
                        double x0_m, double x1_m, double grid_spacing_m,
                        double shortest_wavelength_m) {
  const Eigen::VectorXd grid = UniformGridSpanning(x0_m, x1_m, grid_spacing_m);
  const double dx = grid.size() > 1 ? grid(1) - grid(0) : grid_spacing_m;
  WelchOptions welch;  // two half-overlapping segments (the header says why)
  welch.segment_length_m = 2.0 / 3.0 * (x1_m - x0_m);
  // PSD of a profile over the evaluated range against wavelength (f = 0 dropped), in
  // mm^2/(cycle/m).
  const auto psd_of = [&](const ProfileSeries& p) {
    const SpatialPsd psd =
        WelchPsd(InterpolateLinear(p.x_m, p.R_m, grid, OutsideRange::kHoldEnds), dx, welch);
    const Eigen::Index n = psd.f_cpm.size() - 1;
    return std::pair<Eigen::VectorXd, Eigen::VectorXd>(psd.f_cpm.tail(n).cwiseInverse(),
                                                       psd.S_m2pcpm.tail(n) * 1e6);
  };
  PlotPanel panel;
  panel.title = "PSD over the evaluated range " + Format("%.0f-%.0f m", x0_m, x1_m) + " (Welch, " +
                Format("%.3g", welch.segment_length_m) + " m segments)";
  panel.x_label = "wavelength [m] (long wavelengths on the left)";
  panel.y_label = "PSD [mm²/(cycle/m)]";
  panel.log_x = panel.log_y = panel.reverse_x = true;
  const double shortest_shown_m = kShortestShownFactor * shortest_wavelength_m;
  const double longest_shown_m = kLongestShownFactor * kD2LongestWavelength_m;
  panel.x_range = AxisRange{shortest_shown_m, longest_shown_m};
  for (const double wavelength_m : kPsdAxisWavelengths_m) {
    panel.x_ticks.push_back({wavelength_m, Format("%g", wavelength_m)});
  }
  panel.x_spans.push_back({"EN 13848 D1 (3-25 m)", kD1ShortestWavelength_m, kD1LongestWavelength_m,
                           XSpan::Style::kShaded, kD1Tint});
  panel.x_spans.push_back({"EN 13848 D2 (25-70 m)", kD2ShortestWavelength_m, kD2LongestWavelength_m,
                           XSpan::Style::kShaded, kD2Tint});

  const auto [truth_wavelength, truth_psd] = psd_of(truth);
  panel.series.push_back(StyledSeries(TruthStyle(), truth_wavelength, truth_psd));
  const std::vector<MethodStyle> styles = StylesOf(estimates);
  for (size_t i = 0; i < estimates.size(); ++i) {
    const auto [wavelength, S] = psd_of(estimates[i].profile);
    panel.series.push_back(StyledSeries(styles[i], wavelength, S));
  }
  // The y window covers the truth where it has content (beyond the band-limit), not a
  // baseline's drift far above it or the truth's own roll-off below the band-limit.
  double lowest = std::numeric_limits<double>::infinity(), highest = 0.0;
  for (Eigen::Index k = 0; k < truth_psd.size(); ++k) {
    const double wavelength_m = truth_wavelength(k);
    if (wavelength_m < shortest_wavelength_m || wavelength_m > longest_shown_m) continue;
    if (!(truth_psd(k) > 0.0)) continue;
    lowest = std::min(lowest, truth_psd(k));
    highest = std::max(highest, truth_psd(k));
  }
  if (lowest < highest) {
    panel.y_range = AxisRange{lowest / kPsdBelowTruth, highest * kPsdAboveTruth};
  }
  return {"Spectra of the identified irregularity", {panel}, 1100, 480};
}

Figure MeasurementsFigure(const Crossing& m) {
  PlotPanel bounce, pitch;
  bounce.title = "car-body vertical acceleration (measured)";
  bounce.x_label = "t [s]";
  bounce.y_label = "yc'' [m/s^2]";
  bounce.series.push_back({"yc_dd", m.t_s, m.yc_dd_mps2, LineStyle::kSolid, PaletteColour(0), 1.0});
  pitch.title = "car-body pitch acceleration (measured)";
  pitch.x_label = "t [s]";
  pitch.y_label = "theta'' [rad/s^2]";
  pitch.series.push_back(
      {"theta_dd", m.t_s, m.theta_dd_radps2, LineStyle::kSolid, PaletteColour(1), 1.0});
  return {"Measurements", {bounce, pitch}, 1100, 320};
}

}  // namespace railvbi
