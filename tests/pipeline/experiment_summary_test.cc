// The experiment summaries: coverage statistics of the calibrated parameters, results.md.

#include "railvbi/pipeline/experiment_summary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace railvbi {
namespace {

using ::testing::HasSubstr;

// A table of calibrate rows whose k has the given z = (estimate - truth) / std (std 1% of a
// truth of 100), at two grid points of run.speed_kmh.
ResultTable TableWithZ(const std::vector<double>& z) {
  ResultTable t;
  t.columns = {"case",       "run.speed_kmh", "repeat", "method", "rms_error_mm_detrended",
               "k_estimate", "k_std",         "k_true", "error",  "wall_s"};
  for (size_t i = 0; i < z.size(); ++i) {
    t.rows.push_back({"case-" + std::to_string(i + 1), i % 2 ? "250" : "200",
                      std::to_string(i / 2 + 1), "calibrate", i % 2 ? "0.02" : "0.04",
                      std::to_string(100.0 + z[i]), "1", "100", "", "1.0"});
  }
  return t;
}

TEST(ExperimentSummary, CoverageCountsTheIntervalsThatHoldTheTruth) {
  const std::vector<double> z = {-2.5, -1.5, -0.5, 0.5, 1.5, 0.0, 0.9, -0.9, 3.0, 5.0};
  const ResultTable t = TableWithZ(z);
  std::vector<size_t> rows(z.size());
  for (size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  const std::vector<CoverageSummary> s = SummarizeCoverage(t, rows);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].parameter, "k");
  EXPECT_EQ(s[0].cases, 10);
  EXPECT_DOUBLE_EQ(s[0].coverage68, 0.5);  // -0.5, 0.5, 0, 0.9, -0.9
  EXPECT_DOUBLE_EQ(s[0].coverage95, 0.7);  // and -1.5, 1.5
  EXPECT_EQ(s[0].beyond4, 1);
  EXPECT_EQ(s[0].worst_case, "case-10");
  EXPECT_NEAR(s[0].worst_z, 5.0, 1e-9);
  double mean = 0.0;
  for (const double v : z) mean += v / z.size();
  EXPECT_NEAR(s[0].mean_z, mean, 1e-9);
  double ss = 0.0;
  for (const double v : z) ss += (v - mean) * (v - mean);
  EXPECT_NEAR(s[0].std_z, std::sqrt(ss / 9.0), 1e-9);
  EXPECT_NEAR(s[0].spread_pct, std::sqrt(ss / 9.0), 1e-9);  // std is 1% of the truth
  EXPECT_NEAR(s[0].median_abs_error_pct, 1.2, 1e-9);        // |z| sorted: ... 0.9, 1.5 ...
}

TEST(ExperimentSummary, ResultsMarkdownHasAGridRowPerPointAndTheCoverage) {
  const ResultTable t = TableWithZ({0.5, -0.5, 1.0, 3.0});
  const Sweep sweep = ParseSweep(
      "base: c.yaml\nmethods: [calibrate]\nrepeat: 2\naxes: {run.speed_kmh: [200, 250]}\n",
      "s.yaml", "");
  const std::string md = ResultsMarkdown(sweep, t);
  EXPECT_THAT(md, HasSubstr("4 cases (2 grid points x 2 repetitions), 0 failed"));
  EXPECT_THAT(md, HasSubstr("| 200 | 0.04 |"));
  EXPECT_THAT(md, HasSubstr("| 250 | 0.02 |"));
  // At 250 km/h z is -0.5 and 3.0: one of two 95% intervals held the truth.
  EXPECT_THAT(md, HasSubstr("| 250 | k | 2 |"));
  EXPECT_THAT(md, HasSubstr("| 50% | 50% | 0 | case-4 (+3.00) |"));
}

TEST(ExperimentSummary, OneCasePerGridPointGivesEachCasesErrors) {
  const ResultTable t = TableWithZ({0.5, -2.0});
  const Sweep sweep = ParseSweep(
      "base: c.yaml\nmethods: [calibrate]\naxes: {run.speed_kmh: [200, 250]}\n", "s.yaml", "");
  const std::string md = ResultsMarkdown(sweep, t);
  EXPECT_THAT(md, HasSubstr("| run.speed_kmh | k error % | k error / std |"));
  EXPECT_THAT(md, HasSubstr("| 250 | -2.00 | -2.00 |"));  // a 2% error with a 1% std
  EXPECT_THAT(md, ::testing::Not(HasSubstr("68% held")));
}

TEST(ExperimentSummary, FiguresForEachMetricTheParametersAndTheCoverage) {
  const ResultTable t = TableWithZ({0.5, -0.5, 1.0, 3.0});
  const Sweep sweep = ParseSweep(
      "base: c.yaml\nmethods: [calibrate]\nrepeat: 2\naxes: {run.speed_kmh: [200, 250]}\n",
      "s.yaml", "");
  std::vector<std::string> names;
  for (const auto& [name, figure] : ExperimentFigures(sweep, t)) names.push_back(name);
  EXPECT_THAT(names, ::testing::ElementsAre("plots/rms_error_mm_detrended.svg",
                                            "plots/parameters.svg", "plots/coverage.svg"));
}

}  // namespace
}  // namespace railvbi
