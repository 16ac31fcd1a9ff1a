#pragma once
// The manifest of an output folder (.hgmf-manifest): which command wrote the folder and
// every file and folder hgmf wrote there.  It decides what hgmf may delete: --force
// removes the listed entries and nothing else, and refuses while the folder holds an
// entry the manifest does not list.  Entries are recorded before they are written, so a
// run that is killed leaves no file of its own unlisted (the plot scripts' figures are
// recorded just after they appear).  An atomic write's temporary beside a listed NAME
// (".NAME.tmp.<pid>.<n>", or ".NAME.<8 characters>" of Python's tempfile) is hgmf's too.  A listed
// folder that holds a manifest of its own (a sweep's case) answers for its content by that
// manifest.  Links are never followed; a link is never hgmf's.
//
// The file is plain text, one entry a line, so that tools/report/make_report.py adds
// report.html to it the same way:
//     # hgmf output folder ...
//     command = run
//     folder = particles
//     file = particles/stage_1.vtp
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace hgmf::io {

inline constexpr std::string_view manifest_file_name = ".hgmf-manifest";

struct OutputManifest {
  std::string command;            ///< the subcommand that wrote the folder ("run", "sweep")
  std::set<std::string> files;    ///< relative to the folder, '/'-separated
  std::set<std::string> folders;  ///< folders hgmf created, relative, '/'-separated
};

/// The folder's manifest; nullopt when it has none.  Throws hgmf::InputError when the
/// manifest cannot be read or is not one.
[[nodiscard]] std::optional<OutputManifest> read_manifest(const std::filesystem::path& folder);

/// Writes the manifest atomically (io/atomic_file.hpp).  Throws hgmf::RunError.
void write_manifest(const std::filesystem::path& folder, const OutputManifest& manifest);

/// The first entry below `folder` (depth first, in name order) that is not hgmf's by
/// `manifest`, relative to `folder` ("notes.txt", ".git", "particles/mine.vtp"); nullopt
/// when every entry is hgmf's.
[[nodiscard]] std::optional<std::string> first_foreign_entry(const std::filesystem::path& folder,
                                                             const OutputManifest& manifest);

/// Whether `folder` holds a result file of one of the commands (summary.json, sweep.csv,
/// fld.csv, ...) without a manifest: the results of an hgmf from before manifests.
[[nodiscard]] bool holds_results_without_manifest(const std::filesystem::path& folder);

/// The entries directly in `folder` other than the manifest (names, in order).
[[nodiscard]] std::set<std::string> folder_entries(const std::filesystem::path& folder);

/// Removes the listed files (with their atomic-write temporaries), then the listed folders
/// once empty (a folder with its own manifest by that manifest, and the manifest), then
/// this manifest.  Leaves every other entry where it is.  Throws hgmf::RunError naming an
/// entry that cannot be removed.
void remove_listed_entries(const std::filesystem::path& folder, const OutputManifest& manifest);

/// Removes the atomic-write temporaries of listed files (".NAME.tmp.<pid>.<n>", also in
/// listed sub-folders) whose writing process is gone: what a run killed in the middle of a
/// write leaves behind.  A resume calls it, so that the resumed folder holds what an
/// uninterrupted run's does.  Temporaries of a process still alive are left alone.
void remove_stale_temporaries(const std::filesystem::path& folder, const OutputManifest& manifest);

/// An output folder in use: what a command writes is recorded in the manifest before it is
/// written.
class OutputFolder {
 public:
  /// `manifest` is written now when `write_now` (a folder taken for new results), else
  /// only with the first entry recorded (a folder to resume: a resume that is then
  /// refused changes nothing).  The folder must exist.
  OutputFolder(std::filesystem::path folder, OutputManifest manifest, bool write_now = true);

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return folder_; }
  [[nodiscard]] const OutputManifest& manifest() const noexcept { return manifest_; }

  /// Records the file `relative` ("sheet.csv", "particles/stage_3.vtp": its folders too)
  /// and returns path() / relative.
  std::filesystem::path track(std::string_view relative);
  /// Records the folder `relative` (and its parents) and returns path() / relative.
  std::filesystem::path track_folder(std::string_view relative);
  /// Records every entry directly in the folder that is not in `before` (a plot script's
  /// figures): files as files, folders as folders (their content is not looked into).
  void track_new_entries(const std::set<std::string>& before);
  /// Removes the file `relative` if this folder's manifest lists it (a plain file, not a
  /// link or folder), and drops it from the manifest; anything else is left alone.
  void remove_tracked(std::string_view relative);

 private:
  void save();
  std::filesystem::path folder_;
  OutputManifest manifest_;
};

}  // namespace hgmf::io
