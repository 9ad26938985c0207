#include "railvbi/evaluate/plot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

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
