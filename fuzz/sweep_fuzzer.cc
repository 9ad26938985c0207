// The sweep reader on arbitrary bytes: it either returns a Sweep or throws InputError.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input_file.h"
#include "railvbi/core/input_error.h"
#include "railvbi/io/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static railvbi::fuzzing::FuzzInputFile file("sweep.yaml");
  const std::string& path = file.Write(data, size);
  try {
    railvbi::LoadSweep(path);
  } catch (const railvbi::InputError&) {
  }
  return 0;
}
