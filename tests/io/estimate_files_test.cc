// A method folder's profile.csv read back as `compare --estimates` reads it.

#include "railvbi/io/estimate_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../scratch_dir.h"
#include "railvbi/core/input_error.h"
#include "railvbi/io/csv_writer.h"

namespace railvbi {
namespace {

// The smoother's and calibrator's profile.csv, R_std_m NaN where it was not computed
// (calibration.profile_std: false), reads back; NaN anywhere else is still refused.
TEST(ProfileCsv, ReadsTheStandardDeviationsAndTheirNaN) {
  const auto dir = testing_support::FreshScratchDir("profile_csv");
  Eigen::VectorXd x(3), R(3), std_m(3);
  x << 0.0, 0.25, 0.5;
  R << 1e-3, 2e-3, -1e-3;
  std_m << 1e-4, NAN, 2e-4;
  const std::string path = (dir / "profile.csv").string();
  {
    std::ofstream out(path);
    WriteCsv({{"x_m", x}, {"R_m", R}, {"R_std_m", std_m}}, out);
  }
  const ProfileFile file = ReadProfileCsv(path);
  ASSERT_EQ(file.R_std_m.size(), 3);
  EXPECT_EQ(file.R_std_m(0), 1e-4);
  EXPECT_TRUE(std::isnan(file.R_std_m(1)));
  EXPECT_EQ(file.R_m(2), -1e-3);

  R(1) = NAN;
  {
    std::ofstream out(path);
    WriteCsv({{"x_m", x}, {"R_m", R}}, out);
  }
  try {
    ReadProfileCsv(path);
    FAIL() << "a NaN profile value was read";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::AllOf(::testing::HasSubstr("profile.csv:3"),
                                           ::testing::HasSubstr("column 'R_m'"),
                                           ::testing::HasSubstr("found 'nan'")));
  }
  R(1) = 2e-3;
  {
    std::ofstream out(path);
    WriteCsv({{"x_m", x}, {"R_m", R}}, out);
  }
  EXPECT_EQ(ReadProfileCsv(path).R_std_m.size(), 0);  // a filter's: no std column
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace railvbi
