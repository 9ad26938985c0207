#ifndef RAILVBI_TESTS_SCRATCH_DIR_H_
#define RAILVBI_TESTS_SCRATCH_DIR_H_

// A scratch folder of the running test's own. ctest runs every test of an executable as a
// process of its own and two at a time, so a folder name shared by two tests of one fixture
// lets one test's TearDown delete the other's files mid-test.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace railvbi::testing_support {

// <TempDir>/<prefix>_<suite>_<test>_<pid>, emptied and created.
inline std::filesystem::path FreshScratchDir(const std::string& prefix) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    (prefix + "_" + test->test_suite_name() + "_" + test->name() +
                                     "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace railvbi::testing_support

#endif  // RAILVBI_TESTS_SCRATCH_DIR_H_
