#include "railvbi/io/output_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "../scratch_dir.h"
#include "railvbi/core/input_error.h"

namespace railvbi {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // The folder itself must not exist at the start: OutputFolder creates it.
    dir_ = testing_support::FreshScratchDir("railvbi_output_folder");
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(OutputFolderTest, FilesAppearOnlyOnCommit) {
  OutputFolder folder(dir_.string(), {"a.csv"}, false);
  folder.Write("a.csv", [](std::ostream& out) { out << "x\n1\n"; });
  EXPECT_FALSE(fs::exists(dir_ / "a.csv"));
  folder.Commit();
  EXPECT_EQ(Read(dir_ / "a.csv"), "x\n1\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(OutputFolderTest, AFailureHalfWayLeavesTheOldFilesAndNoTemporaries) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "a.csv") << "old";
  try {
    OutputFolder folder(dir_.string(), {"a.csv", "b.csv"}, true);
    folder.Write("a.csv", [](std::ostream& out) { out << "new"; });
    folder.Write("b.csv", [](std::ostream&) { throw std::runtime_error("solver failed"); });
    folder.Commit();
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(Read(dir_ / "a.csv"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(OutputFolderTest, ACommitRemovesTheEarlierFilesItDidNotWrite) {
  fs::create_directories(dir_ / "plots");
  std::ofstream(dir_ / "a.csv") << "old";
  std::ofstream(dir_ / "plots" / "b.svg") << "old";
  std::ofstream(dir_ / "notes.txt") << "the user's";  // not an output: stays
  OutputFolder folder(dir_.string(), {"a.csv", "plots/b.svg"}, true);
  folder.Write("a.csv", [](std::ostream& out) { out << "new"; });
  folder.Commit();
  EXPECT_EQ(Read(dir_ / "a.csv"), "new");
  EXPECT_FALSE(fs::exists(dir_ / "plots"));  // emptied by the removal
  EXPECT_EQ(Read(dir_ / "notes.txt"), "the user's");
}

TEST_F(OutputFolderTest, AnUnwrittenFolderCommitsToNothing) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "a.csv") << "old";
  OutputFolder written((dir_ / "written").string(), {"a.csv"}, true);
  OutputFolder unwritten(dir_.string(), {"a.csv"}, true);
  written.Write("a.csv", [](std::ostream& out) { out << "new"; });
  CommitAll({&written, &unwritten});
  EXPECT_EQ(Read(dir_ / "written" / "a.csv"), "new");
  EXPECT_FALSE(fs::exists(dir_ / "a.csv"));
}

TEST_F(OutputFolderTest, RefusesToReplaceWithoutForce) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "a.csv") << "old";
  EXPECT_THROW(OutputFolder(dir_.string(), {"a.csv"}, false), InputError);
  EXPECT_NO_THROW(OutputFolder(dir_.string(), {"a.csv"}, true));
}

TEST_F(OutputFolderTest, AFileInPlaceOfTheFolderIsAnInputError) {
  std::ofstream(dir_.string()) << "not a folder";
  EXPECT_THROW(OutputFolder(dir_.string(), {"a.csv"}, false), InputError);
  fs::remove(dir_);
}

}  // namespace
}  // namespace railvbi
