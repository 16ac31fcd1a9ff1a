// The manifest of an output folder (io/output_manifest.hpp): what hgmf may delete.  --force
// used to remove every entry of --out, whoever wrote it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "io/output_manifest.hpp"

namespace fs = std::filesystem;

namespace hgmf::io {
namespace {

class OutputManifestTest : public testing::Test {
 protected:
  void SetUp() override {
    folder_ =
        fs::temp_directory_path() / ("hgmf_manifest_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  void write(const std::string& relative, const std::string& text = "x\n") const {
    fs::create_directories((folder_ / relative).parent_path());
    std::ofstream(folder_ / relative) << text;
  }
  fs::path folder_;
};

TEST_F(OutputManifestTest, TracksWhatIsWrittenAndFindsEverythingElse) {
  OutputFolder out(folder_, {"run", {}, {}});
  write(out.track("history.csv").lexically_relative(folder_).string());
  write(out.track("particles/stage_1.vtp").lexically_relative(folder_).string());
  EXPECT_EQ(first_foreign_entry(folder_, out.manifest()), std::nullopt);
  const auto read = read_manifest(folder_);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->command, "run");
  EXPECT_TRUE(read->files.count("particles/stage_1.vtp"));
  EXPECT_TRUE(read->folders.count("particles"));

  write("notes.txt");
  EXPECT_EQ(first_foreign_entry(folder_, *read), "notes.txt");
  fs::remove(folder_ / "notes.txt");
  write("particles/mine.vtp");
  EXPECT_EQ(first_foreign_entry(folder_, *read), "particles/mine.vtp");
  fs::remove(folder_ / "particles/mine.vtp");
  fs::create_directories(folder_ / ".git" / "objects");
  EXPECT_EQ(first_foreign_entry(folder_, *read), ".git");
}

TEST_F(OutputManifestTest, AtomicWriteTemporariesOfListedFilesAreHgmfs) {
  OutputFolder out(folder_, {"run", {}, {}});
  out.track("history.csv");
  write(".history.csv.tmp.1234.0");  // io/atomic_file.cpp, killed mid-write
  write(".history.csv.a1b2_c3d");    // Python's tempfile (make_report.py)
  write(".report.html.x8k2_a9z");    // make_report.py's, of an unlisted file
  write(".history.csv.bak");         // yours
  write("..hgmf-manifest.tmp.99.1");
  EXPECT_EQ(first_foreign_entry(folder_, out.manifest()), ".history.csv.bak");
  fs::remove(folder_ / ".history.csv.bak");
  EXPECT_EQ(first_foreign_entry(folder_, out.manifest()), ".report.html.x8k2_a9z");
  remove_listed_entries(folder_, out.manifest());
  EXPECT_TRUE(fs::exists(folder_ / ".report.html.x8k2_a9z"));
  EXPECT_FALSE(fs::exists(folder_ / ".history.csv.a1b2_c3d"));
  EXPECT_FALSE(fs::exists(folder_ / ".history.csv.tmp.1234.0"));
  EXPECT_FALSE(fs::exists(folder_ / "..hgmf-manifest.tmp.99.1"));
}

// A run killed in the middle of an atomic write leaves ".NAME.tmp.<pid>.<n>": a resume
// used to keep it, so the resumed folder held a file the uninterrupted run's does not.
TEST_F(OutputManifestTest, AResumeRemovesTheTemporariesOfGoneWritersOnly) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);  // gone
  OutputFolder out(folder_, {"run", {}, {}});
  out.track("run.log");
  out.track("sheet/stage_1.vtp");
  const std::string gone = std::to_string(child);
  const std::string alive = std::to_string(::getpid());
  write(".run.log.tmp." + gone + ".29");
  write("sheet/.stage_1.vtp.tmp." + gone + ".3");
  write(".run.log.tmp." + alive + ".1");   // a writer still at work
  write(".run.log.a1b2_c3d");              // Python's tempfile: no pid to tell
  write(".notes.txt.tmp." + gone + ".0");  // not of a listed file
  remove_stale_temporaries(folder_, out.manifest());
  EXPECT_FALSE(fs::exists(folder_ / (".run.log.tmp." + gone + ".29")));
  EXPECT_FALSE(fs::exists(folder_ / "sheet" / (".stage_1.vtp.tmp." + gone + ".3")));
  EXPECT_TRUE(fs::exists(folder_ / (".run.log.tmp." + alive + ".1")));
  EXPECT_TRUE(fs::exists(folder_ / ".run.log.a1b2_c3d"));
  EXPECT_TRUE(fs::exists(folder_ / (".notes.txt.tmp." + gone + ".0")));
}

// A finished run removes its checkpoint through the manifest: only a file hgmf listed, and
// the manifest no longer names it.
TEST_F(OutputManifestTest, RemoveTrackedTouchesOnlyListedFiles) {
  OutputFolder out(folder_, {"run", {}, {}});
  write(out.track("checkpoint.bin").lexically_relative(folder_).string());
  write("notes.bin");
  out.remove_tracked("checkpoint.bin");
  out.remove_tracked("notes.bin");  // not hgmf's
  EXPECT_FALSE(fs::exists(folder_ / "checkpoint.bin"));
  EXPECT_TRUE(fs::exists(folder_ / "notes.bin"));
  EXPECT_FALSE(read_manifest(folder_)->files.count("checkpoint.bin"));
}

TEST_F(OutputManifestTest, RemovesOnlyListedEntries) {
  OutputFolder out(folder_, {"run", {}, {}});
  write(out.track("summary.json").lexically_relative(folder_).string());
  write(out.track("sheet/stage_1.vtp").lexically_relative(folder_).string());
  write("precious.txt");
  write("sheet/mine.txt");
  remove_listed_entries(folder_, out.manifest());
  EXPECT_TRUE(fs::exists(folder_ / "precious.txt"));
  EXPECT_TRUE(fs::exists(folder_ / "sheet" / "mine.txt"));  // its folder stays for it
  EXPECT_FALSE(fs::exists(folder_ / "summary.json"));
  EXPECT_FALSE(fs::exists(folder_ / "sheet" / "stage_1.vtp"));
  EXPECT_FALSE(fs::exists(folder_ / std::string(manifest_file_name)));
}

TEST_F(OutputManifestTest, ASubFolderWithItsOwnManifestAnswersByIt) {
  OutputFolder sweep(folder_, {"sweep", {}, {}});
  sweep.track("sweep.csv");
  write("sweep.csv");
  const fs::path case_folder = sweep.track_folder("000_case");
  fs::create_directories(case_folder);
  OutputFolder run(case_folder, {"run", {}, {}});
  write(run.track("summary.json").lexically_relative(folder_).string());
  EXPECT_EQ(first_foreign_entry(folder_, sweep.manifest()), std::nullopt);
  write("000_case/mine.csv");
  EXPECT_EQ(first_foreign_entry(folder_, sweep.manifest()), "000_case/mine.csv");
  fs::remove(folder_ / "000_case/mine.csv");
  remove_listed_entries(folder_, sweep.manifest());
  EXPECT_TRUE(fs::is_empty(folder_));
}

TEST_F(OutputManifestTest, LinksAreNeverHgmfsAndNeverFollowed) {
  const fs::path outside = folder_.string() + "_outside";
  fs::create_directories(outside);
  std::ofstream(outside / "keep.txt") << "keep\n";
  OutputFolder out(folder_, {"run", {}, {}});
  out.track_folder("particles");
  out.track("summary.json");
  fs::create_directory_symlink(outside, folder_ / "particles");
  fs::create_symlink(outside / "keep.txt", folder_ / "summary.json");
  EXPECT_TRUE(first_foreign_entry(folder_, out.manifest()).has_value());
  remove_listed_entries(folder_, out.manifest());
  EXPECT_TRUE(fs::exists(outside / "keep.txt"));
  fs::remove_all(outside);
}

TEST_F(OutputManifestTest, NewEntriesOfAScriptAreRecorded) {
  OutputFolder out(folder_, {"run", {}, {}});
  write("mine.txt");
  const auto before = folder_entries(folder_);
  write("history.png");
  write("figures/a.png");
  out.track_new_entries(before);
  EXPECT_TRUE(out.manifest().files.count("history.png"));
  EXPECT_TRUE(out.manifest().files.count("figures/a.png"));
  EXPECT_FALSE(out.manifest().files.count("mine.txt"));
}

TEST_F(OutputManifestTest, ADamagedManifestIsAnInputError) {
  write(std::string(manifest_file_name), "command = run\nthis is not a manifest line\n");
  EXPECT_THROW((void)read_manifest(folder_), InputError);
  write(std::string(manifest_file_name), "file = a.csv\n");
  EXPECT_THROW((void)read_manifest(folder_), InputError);  // no command
  EXPECT_EQ(read_manifest(folder_ / "none"), std::nullopt);
}

TEST_F(OutputManifestTest, PathsOutsideTheFolderAreRefused) {
  OutputFolder out(folder_, {"run", {}, {}});
  EXPECT_THROW(out.track("../escape.csv"), RunError);
  EXPECT_THROW(out.track("/etc/passwd"), RunError);
  EXPECT_THROW(out.track(""), RunError);
}

}  // namespace
}  // namespace hgmf::io
