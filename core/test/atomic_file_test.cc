#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace seekbench {
namespace {
namespace fs = std::filesystem;

std::string Slurp(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

TEST(AtomicFileTest, TheTemporaryNameKeepsEveryExtension) {
  EXPECT_EQ(AtomicTempPath("out/report.md"), "out/report.tmp.md");
  EXPECT_EQ(AtomicTempPath("m/recognizer.yml.gz"), "m/recognizer.tmp.yml.gz");
  EXPECT_EQ(AtomicTempPath("a.b/README"), "a.b/README.tmp");
  EXPECT_EQ(AtomicTempPath(".hidden"), ".hidden.tmp");
}

TEST(AtomicFileTest, TheTargetHoldsTheOldBytesUntilCommit) {
  const std::string dir = ::testing::TempDir() + "/atomic_file";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = dir + "/store.json";
  WriteFileAtomically(path, "old");
  {
    AtomicFile file(path);
    std::ofstream(file.temp_path()) << "new, half";
    EXPECT_EQ(Slurp(path), "old");
    // Destroyed uncommitted (an exception on the way): the old bytes stay, no temporary is left.
  }
  EXPECT_EQ(Slurp(path), "old");
  EXPECT_FALSE(fs::exists(AtomicTempPath(path)));
  {
    AtomicFile file(path);
    std::ofstream(file.temp_path()) << "new";
    file.Commit();
  }
  EXPECT_EQ(Slurp(path), "new");
  EXPECT_FALSE(fs::exists(AtomicTempPath(path)));
  // Nothing written to the temporary name: Commit says so and keeps the target.
  AtomicFile nothing(path);
  EXPECT_THROW(nothing.Commit(), std::runtime_error);
  EXPECT_EQ(Slurp(path), "new");
  EXPECT_THROW(WriteFileAtomically(dir + "/no/such/folder/x", "x"), std::runtime_error);
}

TEST(AtomicFileTest, AFolderIsReplacedWholeByItsStagedCopy) {
  const std::string dir = ::testing::TempDir() + "/replace_folder";
  fs::remove_all(dir);
  fs::create_directories(dir + "/staging/sub");
  WriteFileAtomically(dir + "/staging/sub/new.txt", "new");
  // No target yet: the staging folder is renamed.
  ReplaceFolder(dir + "/staging", dir + "/out");
  EXPECT_EQ(Slurp(dir + "/out/sub/new.txt"), "new");
  EXPECT_FALSE(fs::exists(dir + "/staging"));
  // A target: exchanged, and the old one is gone with every file only it had.
  fs::create_directories(dir + "/staging");
  WriteFileAtomically(dir + "/staging/newer.txt", "newer");
  ReplaceFolder(dir + "/staging", dir + "/out");
  EXPECT_EQ(Slurp(dir + "/out/newer.txt"), "newer");
  EXPECT_FALSE(fs::exists(dir + "/out/sub"));
  EXPECT_FALSE(fs::exists(dir + "/staging"));
  EXPECT_THROW(ReplaceFolder(dir + "/no_such_staging", dir + "/out"), std::runtime_error);
  EXPECT_EQ(Slurp(dir + "/out/newer.txt"), "newer");
}

}  // namespace
}  // namespace seekbench
