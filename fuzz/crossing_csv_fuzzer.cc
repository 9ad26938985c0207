// The measurements CSV readers on arbitrary bytes: each either returns or throws InputError.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "fuzz_input_file.h"
#include "railvbi/core/input_error.h"
#include "railvbi/io/crossing_csv.h"
#include "railvbi/io/csv_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static railvbi::fuzzing::FuzzInputFile file("measurements.csv");
  // docs/measured-data.md's example of measurement.columns: the mapped names' code path.
  static const std::map<std::string, std::string> kMappedNames = {
      {"t_s", "clock_ms"},
      {"x_front_m", "odometer_m"},
      {"yc_dd_mps2", "body_vert_g"},
      {"theta_dd_radps2", "body_pitch_degps2"}};
  const std::string& path = file.Write(data, size);
  try {
    railvbi::CsvTable::Read(path, {"R_std_m"});  // as ReadProfileCsv: one column may hold NaN
  } catch (const railvbi::InputError&) {
  }
  try {
    railvbi::ReadCrossingCsv(path);
  } catch (const railvbi::InputError&) {
  }
  try {
    railvbi::ReadCrossingCsv(path, 0.0, {}, /*gaps_allowed=*/true);
  } catch (const railvbi::InputError&) {
  }
  try {
    railvbi::ReadCrossingCsv(path, 0.0, kMappedNames);
  } catch (const railvbi::InputError&) {
  }
  return 0;
}
