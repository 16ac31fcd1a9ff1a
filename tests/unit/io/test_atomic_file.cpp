#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/errors.hpp"

namespace hgmf::io {
namespace {

/// A fresh folder per test, removed afterwards.
class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("hgmf_atomic_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  static std::string read(const std::filesystem::path& path) {
    std::ifstream stream(path, std::ios::binary);
    std::ostringstream content;
    content << stream.rdbuf();
    return content.str();
  }
  /// Number of entries in the folder (a leftover temporary file would show up here).
  std::size_t n_entries() const {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder_)) ++n;
    return n;
  }

  std::filesystem::path folder_;
};

TEST_F(AtomicFile, WritesTheContentExactly) {
  const auto path = folder_ / "history.csv";
  std::string content = "stroke_mm,forming_height_mm\n1,0.5\n";
  content += std::string(1, '\0') + "\xff binary tail";
  write_file_atomically(path, content);
  EXPECT_EQ(read(path), content);
  EXPECT_EQ(n_entries(), 1u);
}

TEST_F(AtomicFile, ReplacesAnExistingFileWhole) {
  const auto path = folder_ / "summary.json";
  write_file_atomically(path, std::string(100000, 'a'));
  write_file_atomically(path, "short");
  EXPECT_EQ(read(path), "short");
  EXPECT_EQ(n_entries(), 1u);
}

TEST_F(AtomicFile, WritesAnEmptyFile) {
  const auto path = folder_ / "empty.txt";
  write_file_atomically(path, "");
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(std::filesystem::file_size(path), 0u);
}

TEST_F(AtomicFile, MissingFolderIsARunErrorNamingThePath) {
  const auto path = folder_ / "no_such_folder" / "sheet.csv";
  try {
    write_file_atomically(path, "x");
    FAIL() << "no RunError";
  } catch (const RunError& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
}

TEST_F(AtomicFile, AFolderInTheWayIsARunErrorAndLeavesNoTemporaryFile) {
  const auto path = folder_ / "stage_0001.vtp";
  std::filesystem::create_directories(path / "inside");
  EXPECT_THROW(write_file_atomically(path, "x"), RunError);
  EXPECT_TRUE(std::filesystem::is_directory(path / "inside"));
  EXPECT_EQ(n_entries(), 1u);
}

TEST_F(AtomicFile, PermissionsFollowTheUmaskLikeAnyNewFile) {
  const auto path = folder_ / "pressure.csv";
  write_file_atomically(path, "x");
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const auto expected = static_cast<std::filesystem::perms>(0666 & ~mask);
  EXPECT_EQ(std::filesystem::status(path).permissions(), expected);
}

TEST_F(AtomicFile, ARelativeFileNameIsWrittenInTheCurrentFolder) {
  const auto previous = std::filesystem::current_path();
  std::filesystem::current_path(folder_);
  write_file_atomically("relative.txt", "here");
  std::filesystem::current_path(previous);
  EXPECT_EQ(read(folder_ / "relative.txt"), "here");
}

}  // namespace
}  // namespace hgmf::io
