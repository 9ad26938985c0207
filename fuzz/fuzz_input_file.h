#ifndef RAILVBI_FUZZ_FUZZ_INPUT_FILE_H_
#define RAILVBI_FUZZ_FUZZ_INPUT_FILE_H_

// The readers take a path, so a fuzz target writes each input to a file first: one file per
// process, in a folder of its own (mkdtemp: libFuzzer's -jobs processes must not share it),
// rewritten for every input and removed at a normal exit.

#include <glog/logging.h>
#include <stdlib.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace railvbi::fuzzing {

class FuzzInputFile {
 public:
  // `name`: the file's name, which the readers' messages show.
  explicit FuzzInputFile(const std::string& name) {
    std::string dir = (std::filesystem::temp_directory_path() / "railvbi_fuzz_XXXXXX").string();
    CHECK(mkdtemp(dir.data()) != nullptr) << "cannot create a folder " << dir;
    dir_ = dir;
    path_ = (dir_ / name).string();
  }
  ~FuzzInputFile() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  FuzzInputFile(const FuzzInputFile&) = delete;
  FuzzInputFile& operator=(const FuzzInputFile&) = delete;

  // Replaces the file's contents by the input; returns its path.
  const std::string& Write(const uint8_t* data, size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    CHECK(out) << "cannot write " << path_;
    return path_;
  }

 private:
  std::filesystem::path dir_;
  std::string path_;
};

}  // namespace railvbi::fuzzing

#endif  // RAILVBI_FUZZ_FUZZ_INPUT_FILE_H_
