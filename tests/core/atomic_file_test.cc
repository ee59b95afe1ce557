#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/status.h"

namespace omniumi::core {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("atomic_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  [[nodiscard]] long Entries() const {
    return std::distance(fs::directory_iterator(dir_), fs::directory_iterator());
  }
  fs::path dir_;
};

TEST_F(AtomicFile, ReplacesTheFileWholeThroughATemporaryBesideIt) {
  const std::string path = (dir_ / "out.txt").string();
  EXPECT_EQ(TemporaryBeside(path), path + ".tmp." + std::to_string(::getpid()));
  WriteAtomically(path, "--out", [&](const std::string& tmp) {
    EXPECT_EQ(tmp, TemporaryBeside(path));
    EXPECT_FALSE(fs::exists(path));  // nothing is visible until the end
    std::ofstream(tmp) << "new";
  });
  EXPECT_EQ(Read(path), "new");
  EXPECT_EQ(Entries(), 1);
}

TEST_F(AtomicFile, AFailedWriteKeepsTheOldFileAndLeavesNoTemporary) {
  const std::string path = (dir_ / "out.txt").string();
  std::ofstream(path) << "old";
  EXPECT_THROW(WriteAtomically(path, "--out",
                               [&](const std::string& tmp) {
                                 std::ofstream(tmp) << "half";
                                 throw std::runtime_error("disk full");
                               }),
               std::runtime_error);
  EXPECT_EQ(Read(path), "old");
  EXPECT_EQ(Entries(), 1);
}

TEST_F(AtomicFile, AFailedRenameIsAUserErrorNamingTheFileAndLeavesNoTemporary) {
  const fs::path target = dir_ / "a_directory";
  fs::create_directories(target / "inside");  // a non-empty directory cannot be replaced
  try {
    WriteAtomically(target.string(), "--csv",
                    [](const std::string& tmp) { std::ofstream(tmp) << "x"; });
    FAIL() << "the rename over a directory succeeded";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--csv: cannot write " + target.string(), 0), 0u)
        << e.what();
  }
  EXPECT_EQ(Entries(), 1);
  std::string why;
  std::ofstream((dir_ / "t").string()) << "x";
  EXPECT_FALSE(CommitTemporary((dir_ / "t").string(), target.string(), &why));
  EXPECT_FALSE(why.empty());
  EXPECT_FALSE(fs::exists(dir_ / "t"));
}

TEST_F(AtomicFile, WritesBytesWholeAndNamesAnUnwritablePath) {
  const std::string path = (dir_ / "bytes.bin").string();
  const std::string bytes("a\0b\n", 4);
  WriteFileAtomically(path, "--out", bytes);
  EXPECT_EQ(Read(path), bytes);
  EXPECT_EQ(Entries(), 1);
  const std::string bad = (dir_ / "missing" / "x.txt").string();
  try {
    WriteFileAtomically(bad, "--json", "x");
    FAIL() << "wrote into a missing directory";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), "--json: cannot write " + bad);
  }
  EXPECT_EQ(Entries(), 1);
}

}  // namespace
}  // namespace omniumi::core
