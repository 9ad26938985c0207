// Issue 8: every method is scored on one common grid, so that the truth's D1/D2 line above the
// metrics table holds for every row.

#include "railvbi/pipeline/compare_stage.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "railvbi/core/constants.h"
#include "railvbi/io/json_text.h"

namespace railvbi {
namespace {

using ::testing::HasSubstr;

// Long waves, in D2 and beyond, whose band-passed std depends on how far the grid extends.
double Truth(double x) {
  return 3e-3 * std::sin(2.0 * kPi * x / 40.0) + 2e-3 * std::sin(2.0 * kPi * x / 90.0 + 1.0) +
         1e-3 * std::sin(2.0 * kPi * x / 9.0);
}

ProfileSeries Sampled(const std::function<double(double)>& f, double a, double b) {
  const int n = static_cast<int>(std::lround((b - a) / 0.01)) + 1;
  ProfileSeries s{Eigen::VectorXd::LinSpaced(n, a, b), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) s.R_m[i] = f(s.x_m[i]);
  return s;
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

TEST(CompareStage, TheTruthLineHoldsForEveryRow) {
  Config config;
  config.evaluate.range_m = {16.0, 64.0};
  // As on the default job: the filters cover the front axle's [0, 80] m, the smoother and the
  // calibrator 16 m more on the left (where the rear axle was).
  const std::vector<NamedProfile> estimates = {
      {"filter", Sampled([](double x) { return Truth(x) + 1e-4 * std::sin(x); }, 0.0, 80.0)},
      {"smoother", Sampled(Truth, -16.25, 80.5)},
      {"calibrate", Sampled([](double x) { return Truth(x) + 2e-5; }, -16.25, 80.5)}};
  const ComparisonReport report =
      CompareWithTruth(config, Sampled(Truth, -20.0, 100.0), nullptr, estimates);

  ASSERT_EQ(report.metrics.size(), 3u);
  const ProfileMetrics& first = report.metrics.front().second;
  for (const auto& [method, m] : report.metrics) {
    EXPECT_EQ(m.truth_d1_std_mm, first.truth_d1_std_mm) << method;
    EXPECT_EQ(m.truth_d2_std_mm, first.truth_d2_std_mm) << method;
    EXPECT_EQ(m.bandlimited.truth_d2_std_mm, first.bandlimited.truth_d2_std_mm) << method;
  }
  // The smoother is the truth: its D2 is the truth's, as printed.
  EXPECT_NEAR(report.metrics[1].second.d2_std_mm, first.truth_d2_std_mm, 1e-9);

  const std::string md = MetricsMarkdown(report.metrics);
  EXPECT_THAT(md, HasSubstr("D1 (3-25 m) std " + JsonNumber(first.truth_d1_std_mm) +
                            " mm, D2 (25-70 m) std " + JsonNumber(first.truth_d2_std_mm) + " mm"));
  const std::string json = MetricsJson(report.metrics);
  EXPECT_THAT(json, HasSubstr("\"truth\": {\"d1_std_mm\": " + JsonNumber(first.truth_d1_std_mm) +
                              ", \"d2_std_mm\": " + JsonNumber(first.truth_d2_std_mm) + "}"));
  EXPECT_EQ(Count(json, "\"truth_d2_std_mm\": " + JsonNumber(first.truth_d2_std_mm)), 3u);

  std::vector<std::string> names;
  for (const auto& [name, figure] : report.figures) names.push_back(name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"plots/profile.svg", "plots/error.svg", "plots/psd.svg"}));
}

}  // namespace
}  // namespace railvbi
