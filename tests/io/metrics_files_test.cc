#include "railvbi/io/metrics_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace railvbi {
namespace {

using ::testing::HasSubstr;

ProfileMetrics Row(double truth_d2_std_mm) {
  ProfileMetrics m;
  m.x0_m = 16.0;
  m.x1_m = 64.0;
  m.truth_d1_std_mm = 1.19;
  m.truth_d2_std_mm = truth_d2_std_mm;
  m.d2_std_mm = 1.2;
  return m;
}

TEST(MetricsFiles, TheTruthIsStatedOnceForAllRows) {
  const MethodMetrics metrics = {{"filter", Row(1.01)}, {"smoother", Row(1.01)}};
  EXPECT_THAT(MetricsMarkdown(metrics),
              HasSubstr("16.00 - 64.00 m. Truth: D1 (3-25 m) std 1.19 mm, D2 (25-70 m) std "
                        "1.01 mm.\n"));
  EXPECT_THAT(MetricsJson(metrics), HasSubstr("\"truth\": {\"d1_std_mm\": 1.19, \"d2_std_mm\": "
                                              "1.01}"));
}

TEST(MetricsFilesDeathTest, RowsScoredOnOtherGridsAreAProgrammerError) {
  // The smoother scored on its own extent: a truth D2 the header would not hold for.
  const MethodMetrics metrics = {{"filter", Row(1.01)}, {"smoother", Row(1.35)}};
  EXPECT_DEATH(MetricsMarkdown(metrics), "smoother was scored on another range or grid");
  EXPECT_DEATH(MetricsJson(metrics), "smoother was scored on another range or grid");
}

}  // namespace
}  // namespace railvbi
