#include "railvbi/evaluate/parameter_figure.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../scratch_dir.h"
#include "railvbi/core/input_error.h"
#include "svg_text.h"

namespace railvbi {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

// Estimates of k, mc, E (SI) as `calibrate` reports them, mc's nominal 25% off its truth.
CalibratedParameters KMcE() {
  CalibratedParameters p;
  p.names = {"k", "mc", "E"};
  p.estimate = {1.183e6, 4.171e4, 3.47e10};
  p.estimate_std = {6.3e3, 1.4e2, 1.64e8};
  p.nominal = {1.18e6, 0.75 * 4.18e4, 3.45e10};
  p.truth = std::vector<double>{1.18e6, 4.18e4, 3.45e10};
  return p;
}

using svg_text::VisibleText;

class ParameterFigureFile : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing_support::FreshScratchDir("railvbi_parameter_figure"); }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const Figure& figure) {
    const fs::path path = dir_ / "parameters.svg";
    WriteFigureSvg(figure, path.string());
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  fs::path dir_;
};

TEST_F(ParameterFigureFile, WithATruthItIsAnSvgThatNamesEveryParameter) {
  const Figure figure = ParameterFigure(KMcE());
  ASSERT_EQ(figure.panels.size(), 2u);  // ratios, and errors in sigmas
  // k 0.48 sigma, mc 0.64 sigma, E 1.22 sigma: E is the furthest.
  EXPECT_THAT(figure.title, HasSubstr("E, +0.58% = 1.22 σ (all within 2σ)"));
  EXPECT_EQ(figure.panels[0].y_label, "estimate / truth");

  const std::string svg = Write(figure);
  EXPECT_THAT(svg, StartsWith("<?xml"));
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(svg, HasSubstr("</svg>"));
  const std::string text = VisibleText(svg);
  // Each column named on the x axis of both panels, in order.
  for (const char* name : {"\nk\n", "\nmc\n", "\nE\n"}) EXPECT_THAT(text, HasSubstr(name));
  EXPECT_LT(svg_text::TextX(svg, "k"), svg_text::TextX(svg, "mc"));
  EXPECT_LT(svg_text::TextX(svg, "mc"), svg_text::TextX(svg, "E"));
  for (const PlotPanel& panel : figure.panels) EXPECT_EQ(panel.x_ticks.size(), 3u);
  EXPECT_THAT(text, HasSubstr("mc = 0.9978 ± 0.0067 (2σ)"));  // the error bar is 2 sigma
  EXPECT_THAT(text, HasSubstr("nominal (prior)"));
  EXPECT_THAT(text, HasSubstr("truth"));
}

TEST_F(ParameterFigureFile, WithoutATruthTheNominalIsTheReference) {
  CalibratedParameters p = KMcE();
  p.truth.reset();
  const Figure figure = ParameterFigure(p);
  ASSERT_EQ(figure.panels.size(), 1u);
  EXPECT_EQ(figure.panels[0].y_label, "estimate / nominal");
  EXPECT_THAT(figure.title, HasSubstr("truth unknown"));
  EXPECT_THAT(figure.title, HasSubstr("k, ±1.1% of its estimate"));  // 2 x 6.3e3 / 1.183e6
  const std::string text = VisibleText(Write(figure));
  EXPECT_THAT(text, HasSubstr("mc = 1.3305"));  // 4.171e4 / (0.75 x 4.18e4)
  EXPECT_THAT(text, Not(HasSubstr("truth\n")));
}

TEST_F(ParameterFigureFile, FarFromTheTruthTheTitleSaysSo) {
  CalibratedParameters p = KMcE();
  p.estimate[1] = 0.95 * 4.18e4;  // 5% off = 15 sigma
  EXPECT_THAT(ParameterFigure(p).title, HasSubstr("mc, -5.00% = 14.93 σ (outside 2σ)"));
}

void ExpectRejected(const CalibratedParameters& p, const std::string& message) {
  try {
    ParameterFigure(p);
    ADD_FAILURE() << "accepted; expected: " << message;
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(ParameterFigure, RejectsBadInputWithAMessage) {
  CalibratedParameters p = KMcE();
  p.estimate_std.pop_back();
  ExpectRejected(p, "expected one estimate_std per name (3), found 2");
  p = KMcE();
  p.truth->push_back(1.0);
  ExpectRejected(p, "expected one truth per name (3), found 4");
  p = KMcE();
  p.nominal[2] = 0.0;
  ExpectRejected(p, "E: expected a finite, positive nominal, found 0");
  p = KMcE();
  p.estimate_std[0] = -1.0;
  ExpectRejected(p, "k: expected a finite, non-negative estimate_std, found -1");
  p = KMcE();
  p.estimate[1] = std::nan("");
  ExpectRejected(p, "mc: expected a finite, positive estimate, found nan");
  p = KMcE();
  p.estimate[0] = -1.0;
  ExpectRejected(p, "k: expected a finite, positive estimate, found -1");
  ExpectRejected(CalibratedParameters{}, "expected at least one parameter, found none");
}

}  // namespace
}  // namespace railvbi
