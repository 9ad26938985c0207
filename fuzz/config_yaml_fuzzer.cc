// The YAML config reader on arbitrary bytes: it either returns a Config or throws InputError.
// Each input line "#set KEY=VALUE" is also passed as a --set override: a YAML comment, so the
// file reads the same with or without it.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_input_file.h"
#include "railvbi/core/input_error.h"
#include "railvbi/io/config_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static railvbi::fuzzing::FuzzInputFile file("config.yaml");
  std::vector<std::string> overrides;
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#set ", 0) == 0) overrides.push_back(line.substr(5));
  }
  try {
    railvbi::LoadConfig(file.Write(data, size), overrides);
  } catch (const railvbi::InputError&) {
  }
  return 0;
}
