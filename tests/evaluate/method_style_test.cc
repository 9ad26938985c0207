#include "railvbi/evaluate/method_style.h"

#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

namespace railvbi {
namespace {

const std::vector<std::string> kMethods = {"truth",   "filter",   "filter_no_vbi", "inertial",
                                           "axlebox", "smoother", "calibrate"};

bool SameColour(const RgbColour& a, const RgbColour& b) {
  return std::tie(a.r, a.g, a.b) == std::tie(b.r, b.g, b.b);
}

TEST(MethodStyle, EveryMethodHasItsOwnColourAndLabel) {
  const std::vector<MethodStyle> styles = MethodStyles(kMethods);
  ASSERT_EQ(styles.size(), kMethods.size());
  for (size_t a = 0; a < styles.size(); ++a) {
    EXPECT_FALSE(styles[a].label.empty()) << kMethods[a];
    EXPECT_GT(styles[a].line_width_px, 0.0) << kMethods[a];
    EXPECT_NE(styles[a].style, LineStyle::kPoints) << kMethods[a];
    for (size_t b = a + 1; b < styles.size(); ++b) {
      EXPECT_FALSE(SameColour(styles[a].colour, styles[b].colour))
          << kMethods[a] << " and " << kMethods[b];
      EXPECT_NE(styles[a].label, styles[b].label) << kMethods[a] << " and " << kMethods[b];
    }
  }
}

TEST(MethodStyle, MethodsOfSimilarHueHaveTheirOwnPatterns) {
  const std::vector<MethodStyle> s =
      MethodStyles({"filter", "axlebox", "smoother", "filter_no_vbi", "truth"});
  EXPECT_NE(s[0].style, s[1].style);  // blue, sky blue
  EXPECT_NE(s[2].style, s[3].style);  // vermillion, orange: once both dashed orange
  EXPECT_EQ(s[4].style, LineStyle::kSolid);
  EXPECT_TRUE(SameColour(s[4].colour, RgbColour{0, 0, 0}));
  EXPECT_GT(s[4].line_width_px, s[0].line_width_px);  // the truth stands out
}

TEST(MethodStyle, AMethodLooksTheSameWhateverElseIsDrawn) {
  const std::vector<MethodStyle> all = MethodStyles(kMethods);
  for (size_t i = 0; i < kMethods.size(); ++i) {
    const MethodStyle alone = MethodStyles({kMethods[i]}).front();
    const MethodStyle after_others = MethodStyles({"filter (out/b)", "x", kMethods[i]}).back();
    for (const MethodStyle& s : {alone, after_others}) {
      EXPECT_EQ(s.label, all[i].label);
      EXPECT_TRUE(SameColour(s.colour, all[i].colour)) << kMethods[i];
      EXPECT_EQ(s.style, all[i].style) << kMethods[i];
      EXPECT_EQ(s.line_width_px, all[i].line_width_px) << kMethods[i];
    }
  }
}

TEST(MethodStyle, OtherNamesAreLabelledWithThemselvesAndLookLikeNoMethod) {
  const std::vector<MethodStyle> known = MethodStyles(kMethods);
  const std::vector<std::string> others = {"filter (out/b)", "smoother (out/b)", "mine", "yours"};
  const std::vector<MethodStyle> styles = MethodStyles(others);
  for (size_t a = 0; a < styles.size(); ++a) {
    EXPECT_EQ(styles[a].label, others[a]);
    for (const MethodStyle& k : known) {
      EXPECT_FALSE(SameColour(styles[a].colour, k.colour)) << others[a] << " as " << k.label;
    }
    for (size_t b = a + 1; b < styles.size(); ++b) {
      EXPECT_FALSE(SameColour(styles[a].colour, styles[b].colour) &&
                   styles[a].style == styles[b].style)
          << others[a] << " and " << others[b];
    }
  }
}

TEST(MethodStyle, StyledSeriesCarriesTheStyle) {
  const MethodStyle smoother = MethodStyles({"smoother"}).front();
  const PlotSeries s = StyledSeries(smoother, Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(2.0, 3.0));
  EXPECT_EQ(s.label, smoother.label);
  ASSERT_TRUE(s.colour.has_value());
  EXPECT_TRUE(SameColour(*s.colour, smoother.colour));
  EXPECT_EQ(s.style, smoother.style);
  EXPECT_EQ(s.line_width_px, smoother.line_width_px);
  EXPECT_EQ(s.x, Eigen::Vector2d(0.0, 1.0));
  EXPECT_EQ(s.y, Eigen::Vector2d(2.0, 3.0));
}

}  // namespace
}  // namespace railvbi
