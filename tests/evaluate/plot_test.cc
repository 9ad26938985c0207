#include "railvbi/evaluate/plot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "railvbi/core/input_error.h"
#include "svg_text.h"

namespace railvbi {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

using svg_text::VisibleText;

Figure SineAndCosine() {
  const int n = 200;
  const Eigen::VectorXd x_m = Eigen::VectorXd::LinSpaced(n, 0.0, 20.0);
  Eigen::VectorXd sine(n), cosine(n);
  for (int i = 0; i < n; ++i) {
    sine(i) = std::sin(x_m(i));
    cosine(i) = std::cos(x_m(i));
  }
  sine(50) = std::nan("");  // A gap, not a failure.

  PlotPanel linear;
  linear.title = "Sine";
  linear.x_label = "position x [m]";
  linear.y_label = "z [mm]";
  linear.series.push_back({"sin(x)", x_m, sine});
  linear.series.push_back({"half sine", x_m, 0.5 * sine, LineStyle::kDashed});
  linear.x_spans.push_back({"evaluated range", 5.0, 15.0});

  PlotPanel logarithmic;
  logarithmic.title = "Cosine, shifted";
  logarithmic.x_label = "position x [m]";
  logarithmic.y_label = "a_z [m/s²]";
  logarithmic.log_y = true;
  Eigen::VectorXd shifted = (1.2 + cosine.array()).matrix();
  shifted(10) = 0.0;  // Cannot be drawn on a log axis: skipped.
  logarithmic.series.push_back({"1.2 + cos(x)", x_m, shifted});
  logarithmic.series.push_back(
      {"samples", x_m, (2.0 + cosine.array()).matrix(), LineStyle::kPoints});
  logarithmic.x_spans.push_back({"band", 5.0, 15.0, XSpan::Style::kLines});

  Figure figure;
  figure.title = "Two panels";
  figure.panels = {linear, logarithmic};
  return figure;
}

TEST(Plot, WritesSvgWithLegendAndAxisLabels) {
  const fs::path path = fs::path(::testing::TempDir()) / "railvbi_plot_test.svg";
  fs::remove(path);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  WriteFigureSvg(SineAndCosine(), path.string());
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");

  ASSERT_TRUE(fs::is_regular_file(path));
  const std::string svg = ReadFile(path);
  EXPECT_TRUE(svg.rfind("<?xml", 0) == 0 || svg.rfind("<svg", 0) == 0) << svg.substr(0, 100);
  EXPECT_THAT(svg, HasSubstr("</svg>"));
  EXPECT_THAT(svg, HasSubstr("width=\"1000px\""));

  const std::string text = VisibleText(svg);
  for (const char* expected :
       {"Two panels", "Sine", "Cosine, shifted", "position x [m]", "z [mm]", "a_z [m/s²]", "sin(x)",
        "half sine", "evaluated range", "1.2 + cos(x)", "samples", "band"}) {
    EXPECT_THAT(text, HasSubstr(std::string(expected) + "\n")) << expected;
  }
}

TEST(Plot, SameFigureGivesSameBytes) {
  const fs::path a = fs::path(::testing::TempDir()) / "railvbi_plot_test_a.svg";
  const fs::path b = fs::path(::testing::TempDir()) / "railvbi_plot_test_b.svg";
  WriteFigureSvg(SineAndCosine(), a.string());
  WriteFigureSvg(SineAndCosine(), b.string());
  EXPECT_EQ(ReadFile(a), ReadFile(b));
}

TEST(Plot, HashIsLiteralText) {
  Figure figure;
  PlotPanel panel;
  panel.title = "crossing #3";
  panel.series.push_back({"run #1", Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 2.0)});
  figure.panels = {panel};
  const fs::path path = fs::path(::testing::TempDir()) / "railvbi_plot_test_hash.svg";
  WriteFigureSvg(figure, path.string());
  const std::string text = VisibleText(ReadFile(path));
  EXPECT_THAT(text, HasSubstr("crossing #3\n"));
  EXPECT_THAT(text, HasSubstr("run #1\n"));
}

TEST(Plot, UnwritablePathThrowsInputErrorAndLeavesNoFile) {
  const fs::path dir = fs::path(::testing::TempDir()) / "railvbi_plot_test_missing_dir";
  fs::remove_all(dir);
  const fs::path path = dir / "figure.svg";
  try {
    WriteFigureSvg(SineAndCosine(), path.string());
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr(path.string()));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir));
}

TEST(Plot, PathThatIsADirectoryThrowsInputErrorAndLeavesNoTemporary) {
  const fs::path parent = fs::path(::testing::TempDir()) / "railvbi_plot_test_parent";
  fs::remove_all(parent);
  fs::create_directories(parent / "figure.svg");
  EXPECT_THROW(WriteFigureSvg(SineAndCosine(), (parent / "figure.svg").string()), InputError);
  int entries = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(parent)) {
    ++entries;
    EXPECT_THAT(entry.path().filename().string(), Not(HasSubstr(".tmp")));
  }
  EXPECT_EQ(entries, 1);
  EXPECT_TRUE(fs::is_directory(parent / "figure.svg"));
  fs::remove_all(parent);
}

std::string WriteAndRead(const Figure& figure, const std::string& name) {
  const fs::path path = fs::path(::testing::TempDir()) / name;
  WriteFigureSvg(figure, path.string());
  return ReadFile(path);
}

// A panel with two lines over x in [1, 9] and y in [10, 20].
PlotPanel TwoLines() {
  PlotPanel panel;
  panel.series.push_back({"rising", Eigen::Vector2d(1.0, 9.0), Eigen::Vector2d(10.0, 20.0)});
  panel.series.push_back({"falling", Eigen::Vector2d(1.0, 9.0), Eigen::Vector2d(20.0, 10.0)});
  panel.x_range = AxisRange{0.5, 9.5};
  panel.y_range = AxisRange{10.0, 20.0};
  return panel;
}

TEST(Plot, NamedTicksReplaceTheNumbersOfTheXAxis) {
  Figure figure;
  figure.panels = {TwoLines()};
  const std::string numbered = VisibleText(WriteAndRead(figure, "railvbi_plot_numbered.svg"));
  EXPECT_THAT(numbered, HasSubstr("\n4\n"));  // PLplot's numbers 2, 4, 6, 8
  figure.panels[0].x_ticks = {{1.0, "k"}, {5.0, "mc"}, {9.0, "E"}, {20.0, "outside"}};
  const std::string svg = WriteAndRead(figure, "railvbi_plot_named.svg");
  const std::string text = VisibleText(svg);
  for (const char* name : {"\nk\n", "\nmc\n", "\nE\n"}) EXPECT_THAT(text, HasSubstr(name));
  EXPECT_THAT(text, Not(HasSubstr("\n4\n")));
  EXPECT_THAT(text, Not(HasSubstr("outside")));
  EXPECT_LT(svg_text::TextX(svg, "k"), svg_text::TextX(svg, "mc"));
  EXPECT_LT(svg_text::TextX(svg, "mc"), svg_text::TextX(svg, "E"));
}

TEST(Plot, AReversedXAxisHasItsLargestValueOnTheLeft) {
  Figure figure;
  figure.panels = {TwoLines()};
  figure.panels[0].x_ticks = {{1.0, "one"}, {9.0, "nine"}};
  const std::string forward = WriteAndRead(figure, "railvbi_plot_forward.svg");
  EXPECT_LT(svg_text::TextX(forward, "one"), svg_text::TextX(forward, "nine"));
  figure.panels[0].reverse_x = true;
  const std::string reversed = WriteAndRead(figure, "railvbi_plot_reversed.svg");
  // 1 and 9 lie symmetrically in [0.5, 9.5]: reversed, each is where the other was.
  EXPECT_NEAR(svg_text::TextX(reversed, "one"), svg_text::TextX(forward, "nine"), 0.5);
  EXPECT_NEAR(svg_text::TextX(reversed, "nine"), svg_text::TextX(forward, "one"), 0.5);
  figure.panels[0].log_x = true;
  const std::string log = WriteAndRead(figure, "railvbi_plot_reversed_log.svg");
  EXPECT_GT(svg_text::TextX(log, "one"), svg_text::TextX(log, "nine"));
}

TEST(Plot, EachLinePatternDrawsDifferently) {
  std::vector<std::string> svgs;
  for (const LineStyle style :
       {LineStyle::kSolid, LineStyle::kDashed, LineStyle::kDotted, LineStyle::kDashDot}) {
    Figure figure;
    figure.panels = {TwoLines()};
    figure.panels[0].series[0].style = style;
    svgs.push_back(WriteAndRead(figure, "railvbi_plot_pattern.svg"));
  }
  for (size_t a = 0; a < svgs.size(); ++a) {
    for (size_t b = a + 1; b < svgs.size(); ++b) EXPECT_NE(svgs[a], svgs[b]) << a << " " << b;
  }
}

TEST(Plot, SpansHaveTheirOwnColours) {
  Figure figure;
  figure.panels = {TwoLines()};
  figure.panels[0].x_spans = {{"D1", 2.0, 4.0, XSpan::Style::kShaded, RgbColour{252, 234, 206}},
                              {"plain", 5.0, 6.0},
                              {"lines", 7.0, 8.0, XSpan::Style::kLines, RgbColour{0, 114, 178}}};
  const std::string svg = WriteAndRead(figure, "railvbi_plot_spans.svg");
  EXPECT_THAT(svg, HasSubstr("fill=\"#FCEACE\""));
  EXPECT_THAT(svg, HasSubstr("fill=\"#E8E8E8\""));  // the default light grey
  EXPECT_THAT(svg, HasSubstr("stroke=\"#0072B2\""));
  const std::string text = VisibleText(svg);
  for (const char* label : {"D1\n", "plain\n", "lines\n"}) EXPECT_THAT(text, HasSubstr(label));
}

TEST(Plot, PaletteCyclesThroughDistinctColours) {
  const RgbColour first = PaletteColour(0);
  const RgbColour second = PaletteColour(1);
  EXPECT_FALSE(first.r == second.r && first.g == second.g && first.b == second.b);
  const RgbColour wrapped = PaletteColour(7);
  EXPECT_EQ(wrapped.r, first.r);
  EXPECT_EQ(wrapped.g, first.g);
  EXPECT_EQ(wrapped.b, first.b);
}

}  // namespace
}  // namespace railvbi
