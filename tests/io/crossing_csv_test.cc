// A measurements file in other units and names: read into SI by the columns' unit suffixes,
// or through a map of the file's own names.

#include "railvbi/io/crossing_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../scratch_dir.h"
#include "railvbi/core/constants.h"
#include "railvbi/core/input_error.h"

namespace railvbi {
namespace {

namespace fs = std::filesystem;

class CrossingCsv : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing_support::FreshScratchDir("railvbi_crossing_csv"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& text) {
    const fs::path path = dir_ / "crossing.csv";
    std::ofstream(path) << text;
    return path.string();
  }
  fs::path dir_;
};

TEST_F(CrossingCsv, UnitSuffixesAreConvertedToSi) {
  const Crossing c = ReadCrossingCsv(
      Write("t_ms,x_front_km,v_kmh,yc_dd_g,theta_dd_degps2\n0,0,180,0.1,1\n2,0.0001,180,0.2,2\n"));
  EXPECT_DOUBLE_EQ(c.t_s(1), 2e-3);
  EXPECT_DOUBLE_EQ(c.x_front_m(1), 0.1);
  EXPECT_DOUBLE_EQ(c.v_mps(0), 50.0);
  EXPECT_DOUBLE_EQ(c.yc_dd_mps2(1), 0.2 * 9.80665);
  EXPECT_DOUBLE_EQ(c.theta_dd_radps2(0), kPi / 180.0);
}

TEST_F(CrossingCsv, MappedNamesTakeTheirUnitFromTheirSuffix) {
  std::map<std::string, std::string> names = ContractColumnNames();
  names["t_s"] = "clock_ms";
  names["x_front_m"] = "odometer_m";
  names["yc_dd_mps2"] = "body_vert_g";
  names["theta_dd_radps2"] = "pitch_radps2";
  const std::string path = Write(
      "clock_ms,odometer_m,body_vert_g,pitch_radps2,body_vert\n0,5,1,0.5,9\n1,5.05,2,0.25,9\n");
  const Crossing c = ReadCrossingCsv(path, 0.0, names);
  EXPECT_DOUBLE_EQ(c.t_s(1), 1e-3);
  EXPECT_DOUBLE_EQ(c.x_front_m(1), 5.05);
  EXPECT_NEAR(c.v_mps(0), 50.0, 1e-9);  // differentiated from the odometer
  EXPECT_DOUBLE_EQ(c.yc_dd_mps2(0), 9.80665);
  names["yc_dd_mps2"] = "body_vert";  // in the file, but with no unit suffix
  EXPECT_THAT([&] { ReadCrossingCsv(path, 0.0, names); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                  "column 'body_vert' (yc_dd_mps2): expected a unit suffix _mps2, _mmps2, _g")));
  names["yc_dd_mps2"] = "accel_g";  // not in the file
  EXPECT_THAT([&] { ReadCrossingCsv(path, 0.0, names); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                  "measurement.columns.yc_dd_mps2 names a column 'accel_g', which the file does "
                  "not have")));
}

}  // namespace
}  // namespace railvbi
