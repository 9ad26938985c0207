// The experiment runner's files: results tables as CSV, and the per-case record.

#include "railvbi/io/experiment_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../scratch_dir.h"
#include "railvbi/core/input_error.h"

namespace railvbi {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class ExperimentFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing_support::FreshScratchDir("experiment_files"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

TEST_F(ExperimentFiles, ResultTableRoundTripsThroughCsvWithQuotedCells) {
  ResultTable table;
  table.columns = {"case", "filter.methods", "error"};
  table.rows = {{"case-0001", "[vbi, no_vbi]", ""},
                {"case-0002", "[vbi]", "exit 2: \"x\" is bad,\nsee log"}};
  const std::string csv = ResultTableCsv(table);
  EXPECT_THAT(csv, HasSubstr("\"[vbi, no_vbi]\""));
  const ResultTable back = ReadResultTableCsv(Write("r.csv", csv));
  EXPECT_EQ(back.columns, table.columns);
  EXPECT_EQ(back.rows, table.rows);
  EXPECT_EQ(back.Column("error"), 2);
  EXPECT_EQ(back.Column("nope"), -1);
}

TEST_F(ExperimentFiles, MalformedResultsAreLocated) {
  try {
    ReadResultTableCsv(Write("bad.csv", "a,b\n1,2\n3\n"));
    FAIL() << "a short row was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("row 2: expected 2 fields, found 1"));
  }
  EXPECT_THROW(ReadResultTableCsv(Write("open.csv", "a,b\n\"1,2\n")), InputError);
  EXPECT_THROW(ReadResultTableCsv(Write("empty.csv", "")), InputError);
}

TEST_F(ExperimentFiles, CaseRecordRoundTripsAndACutRecordIsNone) {
  CaseRecord r;
  r.ok = false;
  r.exit_code = 1;
  r.message = "exit 1: did not \"converge\"";
  r.wall_s = 12.5;
  const std::string path = Write("case.json", CaseRecordJson(r));
  const auto back = ReadCaseRecord(path);
  ASSERT_TRUE(back.has_value());
  EXPECT_FALSE(back->ok);
  EXPECT_EQ(back->exit_code, 1);
  EXPECT_EQ(back->message, r.message);
  EXPECT_EQ(back->wall_s, 12.5);
  EXPECT_FALSE(ReadCaseRecord(Write("cut.json", "{\"ok\": true, \"exit")).has_value());
  EXPECT_FALSE(ReadCaseRecord((dir_ / "missing.json").string()).has_value());
}

TEST_F(ExperimentFiles, ReadsMetricsAndParametersAsTheCommandsWriteThem) {
  const auto metrics = ReadMethodMetrics(
      Write("metrics.json",
            "{\n  \"evaluated_range_m\": [16, 64],\n  \"truth\": {\"d1_std_mm\": 1.2},\n"
            "  \"filter\": {\"peak_error_pct\": 2.5, \"correlation\": null},\n"
            "  \"calibrate\": {\"peak_error_pct\": 0.1}\n}\n"));
  ASSERT_EQ(metrics.size(), 2u);  // the truth is not a method
  EXPECT_EQ(metrics[0].first, "filter");
  ASSERT_EQ(metrics[0].second.size(), 2u);
  EXPECT_EQ(metrics[0].second[0], (std::pair<std::string, std::string>("peak_error_pct", "2.5")));
  EXPECT_EQ(metrics[0].second[1].second, "");  // null: undefined
  const ParameterFields p = ReadParameterFields(
      Write("parameters.json",
            "{\"parameters\": [{\"name\": \"k\", \"estimate\": 1.18e+06, \"std\": 9000, \"true\": "
            "1.18e6}], \"identifiability\": {\"verdict\": \"all determined\"}}\n"));
  ASSERT_EQ(p.parameters.size(), 1u);
  EXPECT_EQ(p.parameters[0].first, "k");
  EXPECT_EQ(p.parameters[0].second[0].second, "1.18e+06");
  EXPECT_EQ(p.verdict, "all determined");
  EXPECT_THROW(ReadMethodMetrics(Write("bad.json", "{\"a\": [1,")), InputError);
}

}  // namespace
}  // namespace railvbi
