#include "railvbi/evaluate/comparison_figures.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "railvbi/core/constants.h"
#include "railvbi/evaluate/method_style.h"
#include "svg_text.h"

namespace railvbi {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr double kX0 = 16.0, kX1 = 64.0;  // the default job's evaluated range

// A band-limited truth (wavelengths 4-60 m, amplitudes of millimetres) from -20 to 100 m.
double Truth(double x) {
  return 3e-3 * std::sin(2.0 * kPi * x / 60.0) + 2e-3 * std::sin(2.0 * kPi * x / 17.0 + 1.0) +
         0.5e-3 * std::sin(2.0 * kPi * x / 4.0 + 2.0);
}

ProfileSeries Sampled(const std::function<double(double)>& f, double a, double b) {
  const int n = static_cast<int>(std::lround((b - a) / 0.01)) + 1;
  ProfileSeries s{Eigen::VectorXd::LinSpaced(n, a, b), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) s.R_m[i] = f(s.x_m[i]);
  return s;
}

ProfileSeries TruthSeries() { return Sampled(Truth, -20.0, 100.0); }

// The truth plus an error of `amplitude_m` (max |error| over the range), as a slow sine.
NamedProfile WithError(const std::string& method, double amplitude_m, double a = 0.0,
                       double b = 80.0) {
  return {method, Sampled(
                      [amplitude_m](double x) {
                        return Truth(x) + amplitude_m * std::sin(2.0 * kPi * (x - kX0) / 24.0);
                      },
                      a, b)};
}

// Two accurate methods (0.02 and 0.04 mm) beside two baselines off by millimetres.
std::vector<NamedProfile> Mixed() {
  return {WithError("inertial", 2e-3), WithError("smoother", 4e-5, -16.0, 80.5),
          WithError("axlebox", 1.5e-3), WithError("calibrate", 2e-5, -16.0, 80.5)};
}

std::vector<std::string> Labels(const PlotPanel& panel) {
  std::vector<std::string> labels;
  for (const PlotSeries& s : panel.series) labels.push_back(s.label);
  return labels;
}

std::string Label(const std::string& method) { return MethodStyles({method}).front().label; }

TEST(ComparisonFigures, TheErrorFigureZoomsInOnTheAccurateMethods) {
  const Figure figure = ProfileErrorFigure(TruthSeries(), Mixed(), kX0, kX1);
  ASSERT_EQ(figure.panels.size(), 2u);
  EXPECT_EQ(Labels(figure.panels[0]),
            (std::vector<std::string>{Label("inertial"), Label("smoother"), Label("axlebox"),
                                      Label("calibrate")}));
  const PlotPanel& zoom = figure.panels[1];
  EXPECT_EQ(Labels(zoom), (std::vector<std::string>{Label("smoother"), Label("calibrate")}));
  EXPECT_THAT(zoom.title, HasSubstr("0.04 mm"));
  EXPECT_THAT(zoom.title, HasSubstr("1.5 mm"));
  // Symmetric about 0, fitted to the accurate errors in the range (0.04 mm).
  ASSERT_TRUE(zoom.y_range.has_value());
  EXPECT_DOUBLE_EQ(zoom.y_range->min, -zoom.y_range->max);
  EXPECT_GT(zoom.y_range->max, 0.04);
  EXPECT_LT(zoom.y_range->max, 0.05);
  // One x window for both panels, over every estimate.
  ASSERT_TRUE(zoom.x_range && figure.panels[0].x_range);
  EXPECT_EQ(zoom.x_range->min, figure.panels[0].x_range->min);
  EXPECT_EQ(zoom.x_range->max, figure.panels[0].x_range->max);
  EXPECT_LT(zoom.x_range->min, -16.0);
  EXPECT_GT(zoom.x_range->max, 80.5);
  // The errors are estimate - truth in mm.
  EXPECT_NEAR(zoom.series[0].y.maxCoeff(), 0.04, 1e-4);
}

TEST(ComparisonFigures, AlikeErrorsShareOnePanel) {
  const std::vector<NamedProfile> estimates = {
      WithError("filter", 1e-3), WithError("inertial", 2e-3), WithError("axlebox", 1.5e-3)};
  EXPECT_EQ(ProfileErrorFigure(TruthSeries(), estimates, kX0, kX1).panels.size(), 1u);
  EXPECT_EQ(ProfileErrorFigure(TruthSeries(), {estimates[0]}, kX0, kX1).panels.size(), 1u);
  EXPECT_EQ(ProfileErrorFigure(TruthSeries(), {}, kX0, kX1).panels.size(), 1u);
}

TEST(ComparisonFigures, TheZoomNeedsOnlyToBeWellBelowTheLargestError) {
  // As on the paper's example 1: the accurate three within 1.3 mm, the baselines 3.6-9.9 mm (a
  // step of 2.8 from the one to the other, smaller ones between the baselines).
  const std::vector<NamedProfile> estimates = {
      WithError("filter_no_vbi", 9.9e-3), WithError("filter", 1.3e-3),
      WithError("inertial", 5.9e-3),      WithError("axlebox", 3.6e-3),
      WithError("smoother", 1.0e-3),      WithError("calibrate", 0.95e-3)};
  const Figure figure = ProfileErrorFigure(TruthSeries(), estimates, kX0, kX1);
  ASSERT_EQ(figure.panels.size(), 2u);
  EXPECT_EQ(Labels(figure.panels[1]),
            (std::vector<std::string>{Label("filter"), Label("smoother"), Label("calibrate")}));
}

// With stds, a last panel shows the most accurate estimate that has them: its error less its
// line over the range (a slow sine plus a trend: the trend goes), inside +-1.96 std, and the
// share of its points held. The smoother's stds are given too, but the calibrator is better.
TEST(ComparisonFigures, TheErrorFigureShowsTheBestEstimatesStdBand) {
  const auto with_stds = [](double level_m, double slope) {
    std::vector<NamedProfile> estimates = Mixed();
    for (NamedProfile& e : estimates) {
      if (e.method != "smoother" && e.method != "calibrate") continue;
      e.profile.R_std_m = Eigen::VectorXd::Constant(e.profile.x_m.size(), 1.5e-5);
      e.profile.R_m.array() += level_m + slope * e.profile.x_m.array();
    }
    return ProfileErrorFigure(TruthSeries(), estimates, kX0, kX1);
  };
  const Figure figure = with_stds(1e-4, 2e-6);  // a level and slope the stds leave out
  ASSERT_EQ(figure.panels.size(), 3u);
  const PlotPanel& band = figure.panels[2];
  EXPECT_THAT(band.title, HasSubstr(Label("calibrate")));
  ASSERT_EQ(band.series.size(), 3u);
  const PlotSeries& error = band.series[0];
  EXPECT_GE(error.x.minCoeff(), kX0);
  EXPECT_LE(error.x.maxCoeff(), kX1);
  // The level and slope are gone: the same error as without them.
  const Figure without_trend = with_stds(0.0, 0.0);
  const PlotSeries& plain = without_trend.panels[2].series[0];
  ASSERT_EQ(plain.y.size(), error.y.size());
  EXPECT_LT((plain.y - error.y).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(error.y.cwiseAbs().maxCoeff(), 0.015);  // mm: the 0.02 mm sine, less its line
  EXPECT_NEAR(band.series[1].y.maxCoeff(), 1.96 * 0.015, 1e-9);
  EXPECT_NEAR(band.series[2].y.minCoeff(), -1.96 * 0.015, 1e-9);
  const double held =
      (error.y.array().abs() <= band.series[1].y.array()).cast<double>().mean() * 100.0;
  EXPECT_THAT(band.title, HasSubstr("holds it at " + std::to_string(std::lround(held)) + "%"));
  // Without stds there is no such panel.
  EXPECT_EQ(ProfileErrorFigure(TruthSeries(), Mixed(), kX0, kX1).panels.size(), 2u);
}

TEST(ComparisonFigures, EveryFigureDrawsEachMethodInItsStyle) {
  const std::vector<NamedProfile> estimates = Mixed();
  const std::vector<Figure> figures = {
      ProfileComparisonFigure(TruthSeries(), estimates, kX0, kX1),
      ProfileErrorFigure(TruthSeries(), estimates, kX0, kX1),
      ProfilePsdFigure(TruthSeries(), estimates, kX0, kX1, 0.05, 2.0)};
  int checked = 0;
  for (const Figure& figure : figures) {
    for (const PlotPanel& panel : figure.panels) {
      for (const PlotSeries& series : panel.series) {
        for (const std::string method : {"truth", "inertial", "smoother", "axlebox", "calibrate"}) {
          const MethodStyle style = MethodStyles({method}).front();
          if (series.label != style.label) continue;
          ASSERT_TRUE(series.colour.has_value()) << figure.title << ": " << method;
          EXPECT_EQ(series.colour->r, style.colour.r) << figure.title << ": " << method;
          EXPECT_EQ(series.colour->g, style.colour.g) << figure.title << ": " << method;
          EXPECT_EQ(series.colour->b, style.colour.b) << figure.title << ": " << method;
          EXPECT_EQ(series.style, style.style) << figure.title << ": " << method;
          ++checked;
        }
      }
    }
  }
  // profile: truth + 4, error: 4 + 2, psd: truth + 4.
  EXPECT_EQ(checked, 16);
}

TEST(ComparisonFigures, ThePsdIsOverWavelengthWithTheBandsAndTheTruthInView) {
  std::vector<NamedProfile> estimates = Mixed();
  // A baseline whose drift puts far more power at long wavelengths than the truth has.
  estimates.push_back(
      {"filter_no_vbi", Sampled([](double x) { return Truth(x) + 0.05 * x; }, 0.0, 80.0)});
  const Figure figure = ProfilePsdFigure(TruthSeries(), estimates, kX0, kX1, 0.05, 2.0);
  ASSERT_EQ(figure.panels.size(), 1u);
  const PlotPanel& panel = figure.panels[0];
  EXPECT_TRUE(panel.log_x && panel.log_y && panel.reverse_x);
  EXPECT_THAT(panel.x_label, HasSubstr("wavelength [m]"));
  ASSERT_TRUE(panel.x_range.has_value());
  EXPECT_DOUBLE_EQ(panel.x_range->min, 1.0);
  EXPECT_DOUBLE_EQ(panel.x_range->max, 105.0);
  ASSERT_EQ(panel.x_spans.size(), 2u);
  EXPECT_EQ(panel.x_spans[0].x_min, 3.0);
  EXPECT_EQ(panel.x_spans[0].x_max, 25.0);
  EXPECT_EQ(panel.x_spans[1].x_min, 25.0);
  EXPECT_EQ(panel.x_spans[1].x_max, 70.0);
  ASSERT_TRUE(panel.x_spans[0].colour && panel.x_spans[1].colour);
  EXPECT_NE(panel.x_spans[0].colour->b, panel.x_spans[1].colour->b);

  // The samples are wavelengths, up to the segment's 2/3 of the 48 m range.
  const PlotSeries& truth = panel.series[0];
  EXPECT_EQ(truth.label, "truth");
  EXPECT_NEAR(truth.x.maxCoeff(), 32.0, 0.1);
  EXPECT_NEAR(truth.x.minCoeff(), 0.1, 1e-3);  // Nyquist on the 0.05 m grid
  double lowest = INFINITY, highest = 0.0;
  for (Eigen::Index k = 0; k < truth.x.size(); ++k) {
    if (truth.x(k) < 2.0) continue;
    lowest = std::min(lowest, truth.y(k));
    highest = std::max(highest, truth.y(k));
  }
  ASSERT_TRUE(panel.y_range.has_value());
  EXPECT_LT(panel.y_range->min, lowest);
  EXPECT_GT(panel.y_range->min, lowest / 20.0);  // not down at the roll-off below 2 m
  EXPECT_LT(truth.y.minCoeff(), panel.y_range->min);
  EXPECT_GT(panel.y_range->max, highest);
  EXPECT_LT(panel.y_range->max, 5.0 * highest);  // not up at the drift
  EXPECT_GT(panel.series.back().y.maxCoeff(), 10.0 * panel.y_range->max);
}

TEST(ComparisonFigures, ThePsdFigureNamesTheBandsAndItsWavelengths) {
  const fs::path path = fs::path(::testing::TempDir()) / "railvbi_comparison_psd.svg";
  WriteFigureSvg(ProfilePsdFigure(TruthSeries(), Mixed(), kX0, kX1, 0.05, 2.0), path.string());
  std::ifstream in(path, std::ios::binary);
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string text = svg_text::VisibleText(svg);
  for (const char* expected : {"EN 13848 D1 (3-25 m)", "EN 13848 D2 (25-70 m)", "\n3\n", "\n25\n",
                               "\n70\n", "long wavelengths on the left"}) {
    EXPECT_THAT(text, HasSubstr(expected));
  }
  EXPECT_LT(svg_text::TextX(svg, "70"), svg_text::TextX(svg, "3"));
}

}  // namespace
}  // namespace railvbi
