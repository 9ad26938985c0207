// The CSV reader on files as other tools write them: CRLF line ends, a UTF-8 byte-order mark,
// blank lines, spaces around fields, and NaN only where it is allowed.

#include "railvbi/io/csv_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../scratch_dir.h"
#include "railvbi/core/input_error.h"

namespace railvbi {
namespace {

namespace fs = std::filesystem;

class CsvReader : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing_support::FreshScratchDir("railvbi_csv_reader"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& bytes) {
    const fs::path path = dir_ / "table.csv";
    std::ofstream(path, std::ios::binary) << bytes;
    return path.string();
  }
  fs::path dir_;
};

TEST_F(CsvReader, ReadsCrlfABomBlankLinesAndSpaces) {
  const CsvTable t =
      CsvTable::Read(Write("\xEF\xBB\xBFt_s, R_m\r\n0, 1.5\r\n\r\n 0.001 ,2e-3\r\n"));
  ASSERT_EQ(t.num_rows(), 2);
  EXPECT_EQ(t.header(), (std::vector<std::string>{"t_s", "R_m"}));
  EXPECT_DOUBLE_EQ(t.Column("t_s")(1), 0.001);
  EXPECT_DOUBLE_EQ(t.Column("R_m")(0), 1.5);
  EXPECT_DOUBLE_EQ(t.Column("R_m")(1), 2e-3);
}

TEST_F(CsvReader, NanOnlyWhereAllowed) {
  const std::string path = Write("x_m,R_m,R_std_m\n0,1,nan\n1,2,0.5\n");
  EXPECT_TRUE(std::isnan(CsvTable::Read(path, {"R_std_m"}).Column("R_std_m")(0)));
  try {
    CsvTable::Read(path);
    FAIL() << "NaN accepted where it is not allowed";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(":2: column 'R_std_m': expected a finite number, "
                                               "found 'nan'"));
  }
}

}  // namespace
}  // namespace railvbi
