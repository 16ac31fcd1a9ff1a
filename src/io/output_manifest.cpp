#include "io/output_manifest.hpp"

#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace hgmf::io {
namespace {

constexpr std::string_view header =
    "# hgmf output folder: the command that wrote it and every file and folder it wrote "
    "here.\n# hgmf deletes only these (--force) and refuses while anything else is here; do "
    "not edit.\n";

std::string join(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "/" + name;
}

/// The names in `folder`, sorted; an unreadable folder reads as empty.
std::vector<fs::directory_entry> sorted_entries(const fs::path& folder) {
  std::vector<fs::directory_entry> entries;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
    entries.push_back(*it);
  std::sort(entries.begin(), entries.end(),
            [](const auto& a, const auto& b) { return a.path().filename() < b.path().filename(); });
  return entries;
}

bool is_plain_file(const fs::directory_entry& entry) {
  std::error_code error;
  return entry.symlink_status(error).type() == fs::file_type::regular;
}

bool is_plain_folder(const fs::directory_entry& entry) {
  std::error_code error;
  return entry.symlink_status(error).type() == fs::file_type::directory;
}

/// An atomic write's temporary suffix: "tmp.<pid>.<n>" (io/atomic_file.cpp) or 8 letters,
/// digits or '_' (Python's tempfile, tools/report/make_report.py).
bool is_temporary_suffix(const std::string_view suffix) {
  const auto digits = [](const std::string_view text) {
    return !text.empty() &&
           std::all_of(text.begin(), text.end(), [](const char c) { return c >= '0' && c <= '9'; });
  };
  if (suffix.starts_with("tmp.")) {
    const std::string_view rest = suffix.substr(4);
    const std::size_t dot = rest.find('.');
    return dot != std::string_view::npos && digits(rest.substr(0, dot)) &&
           digits(rest.substr(dot + 1));
  }
  return suffix.size() == 8 && std::all_of(suffix.begin(), suffix.end(), [](const char c) {
           return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
         });
}

/// An atomic write's temporary of a listed file: ".NAME.<temporary suffix>" in the same
/// folder.  A hidden file of yours such as ".history.csv.bak" is not one.
bool is_temporary_of_listed(const std::string& prefix, const std::string& name,
                            const OutputManifest& manifest) {
  if (name.size() < 3 || name[0] != '.') return false;
  for (std::size_t dot = name.find('.', 1); dot != std::string::npos;
       dot = name.find('.', dot + 1)) {
    const std::string base = name.substr(1, dot - 1);
    if (base.empty() || !is_temporary_suffix(std::string_view(name).substr(dot + 1))) continue;
    if (prefix.empty() && base == manifest_file_name) return true;
    if (manifest.files.count(join(prefix, base))) return true;
  }
  return false;
}

/// `prefix`: the path of `folder` relative to the manifest's folder.
std::optional<std::string> foreign_in(const fs::path& folder, const std::string& prefix,
                                      const OutputManifest& manifest) {
  for (const auto& entry : sorted_entries(folder)) {
    const std::string name = entry.path().filename().string();
    const std::string relative = join(prefix, name);
    if (prefix.empty() && name == manifest_file_name && is_plain_file(entry)) continue;
    if (manifest.files.count(relative) && is_plain_file(entry)) continue;
    if (is_plain_file(entry) && is_temporary_of_listed(prefix, name, manifest)) continue;
    if (manifest.folders.count(relative) && is_plain_folder(entry)) {
      // A folder with a manifest of its own answers for its content by it.
      const auto own = read_manifest(entry.path());
      const auto inner =
          own ? foreign_in(entry.path(), {}, *own) : foreign_in(entry.path(), relative, manifest);
      if (inner) return own ? join(relative, *inner) : *inner;
      continue;
    }
    return relative;
  }
  return std::nullopt;
}

void remove_file(const fs::path& file) {
  std::error_code error;
  fs::remove(file, error);
  if (error) throw RunError(fmt::format("cannot remove {}: {}", file.string(), error.message()));
}

void remove_in(const fs::path& folder, const std::string& prefix, const OutputManifest& manifest) {
  for (const auto& entry : sorted_entries(folder)) {
    const std::string name = entry.path().filename().string();
    const std::string relative = join(prefix, name);
    if (prefix.empty() && name == manifest_file_name) continue;  // last
    if (is_plain_file(entry) &&
        (manifest.files.count(relative) || is_temporary_of_listed(prefix, name, manifest))) {
      remove_file(entry.path());
    } else if (manifest.folders.count(relative) && is_plain_folder(entry)) {
      if (const auto own = read_manifest(entry.path()))
        remove_listed_entries(entry.path(), *own);
      else
        remove_in(entry.path(), relative, manifest);
      std::error_code error;
      if (fs::is_empty(entry.path(), error) && !error) fs::remove(entry.path(), error);
    }
  }
}

/// The writer's pid of an atomic-write temporary ".NAME.tmp.<pid>.<n>", or 0.
long temporary_writer_pid(const std::string& name) {
  const std::size_t tmp = name.rfind(".tmp.");
  if (tmp == std::string::npos) return 0;
  const std::string_view rest = std::string_view(name).substr(tmp + 5);
  long pid = 0;
  const auto [end, error] = std::from_chars(rest.data(), rest.data() + rest.size(), pid);
  return error == std::errc{} && end != rest.data() + rest.size() && *end == '.' ? pid : 0;
}

bool process_is_gone(const long pid) {
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

void remove_stale_in(const fs::path& folder, const std::string& prefix,
                     const OutputManifest& manifest) {
  for (const auto& entry : sorted_entries(folder)) {
    const std::string name = entry.path().filename().string();
    const std::string relative = join(prefix, name);
    if (is_plain_file(entry) && is_temporary_of_listed(prefix, name, manifest)) {
      const long pid = temporary_writer_pid(name);
      if (pid > 0 && process_is_gone(pid)) remove_file(entry.path());
    } else if (manifest.folders.count(relative) && is_plain_folder(entry) &&
               !read_manifest(entry.path())) {
      remove_stale_in(entry.path(), relative, manifest);
    }
  }
}

void add_parent_folders(OutputManifest& manifest, const std::string& relative) {
  for (std::size_t slash = relative.find('/'); slash != std::string::npos;
       slash = relative.find('/', slash + 1))
    manifest.folders.insert(relative.substr(0, slash));
}

std::string normalised(const std::string_view relative) {
  const std::string text = fs::path(relative).lexically_normal().generic_string();
  if (text.empty() || text == "." || text.starts_with("../") || text == ".." ||
      fs::path(text).is_absolute())
    throw RunError(fmt::format("not a path inside the output folder: '{}'", relative));
  return text.ends_with('/') ? text.substr(0, text.size() - 1) : text;
}

/// Records `entry` and, for a folder, everything in it.
void record_recursively(OutputManifest& manifest, const fs::directory_entry& entry,
                        const std::string& relative) {
  if (is_plain_file(entry)) {
    manifest.files.insert(relative);
  } else if (is_plain_folder(entry)) {
    manifest.folders.insert(relative);
    for (const auto& inner : sorted_entries(entry.path()))
      record_recursively(manifest, inner, join(relative, inner.path().filename().string()));
  }
  add_parent_folders(manifest, relative);
}

}  // namespace

std::optional<OutputManifest> read_manifest(const fs::path& folder) {
  const fs::path file = folder / manifest_file_name;
  std::error_code error;
  const auto status = fs::symlink_status(file, error);
  if (error || status.type() == fs::file_type::not_found) return std::nullopt;
  if (status.type() != fs::file_type::regular)
    throw InputError(file.string(), 0, {}, "is not a file; the folder's manifest is damaged");
  if (fs::file_size(file, error) > (16U << 20) || error)
    throw InputError(file.string(), 0, {}, "is too large for a manifest; it is damaged");
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw InputError(file.string(), 0, {}, "cannot be read");
  OutputManifest manifest;
  std::string line;
  int number = 0;
  while (std::getline(stream, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::size_t equals = line.find(" = ");
    const std::string kind = equals == std::string::npos ? line : line.substr(0, equals);
    const std::string value = equals == std::string::npos ? "" : line.substr(equals + 3);
    if (value.empty() || (kind != "command" && kind != "file" && kind != "folder"))
      throw InputError(file.string(), number, {},
                       "not a manifest line (command = ..., file = ..., folder = ...); the "
                       "folder's manifest is damaged");
    if (kind == "command")
      manifest.command = value;
    else if (kind == "file")
      manifest.files.insert(value);
    else
      manifest.folders.insert(value);
  }
  if (manifest.command.empty())
    throw InputError(file.string(), 0, {}, "names no command; the folder's manifest is damaged");
  return manifest;
}

void remove_stale_temporaries(const fs::path& folder, const OutputManifest& manifest) {
  remove_stale_in(folder, {}, manifest);
}

void write_manifest(const fs::path& folder, const OutputManifest& manifest) {
  std::string text(header);
  text += fmt::format("command = {}\n", manifest.command);
  for (const auto& name : manifest.folders) text += fmt::format("folder = {}\n", name);
  for (const auto& name : manifest.files) text += fmt::format("file = {}\n", name);
  write_file_atomically(folder / manifest_file_name, text);
}

std::optional<std::string> first_foreign_entry(const fs::path& folder,
                                               const OutputManifest& manifest) {
  return foreign_in(folder, {}, manifest);
}

bool holds_results_without_manifest(const fs::path& folder) {
  std::error_code error;
  if (fs::exists(folder / manifest_file_name, error)) return false;
  for (const char* name :
       {"summary.json", "sweep.csv", "fld.csv", "compression.csv", "compression_fitted.csv",
        "calibration.json", "sensors.csv", "history.csv"})
    if (fs::is_regular_file(folder / name, error)) return true;
  return false;
}

std::set<std::string> folder_entries(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : sorted_entries(folder)) {
    const std::string name = entry.path().filename().string();
    if (name != manifest_file_name) names.insert(name);
  }
  return names;
}

void remove_listed_entries(const fs::path& folder, const OutputManifest& manifest) {
  remove_in(folder, {}, manifest);
  std::error_code error;
  if (fs::symlink_status(folder / manifest_file_name, error).type() == fs::file_type::regular)
    remove_file(folder / manifest_file_name);
}

OutputFolder::OutputFolder(fs::path folder, OutputManifest manifest, const bool write_now)
    : folder_(std::move(folder)), manifest_(std::move(manifest)) {
  if (write_now) save();
}

fs::path OutputFolder::track(const std::string_view relative) {
  const std::string name = normalised(relative);
  if (!manifest_.files.count(name)) {
    manifest_.files.insert(name);
    add_parent_folders(manifest_, name);
    save();
  }
  return folder_ / name;
}

fs::path OutputFolder::track_folder(const std::string_view relative) {
  const std::string name = normalised(relative);
  if (!manifest_.folders.count(name)) {
    manifest_.folders.insert(name);
    add_parent_folders(manifest_, name);
    save();
  }
  return folder_ / name;
}

void OutputFolder::track_new_entries(const std::set<std::string>& before) {
  bool changed = false;
  for (const auto& entry : sorted_entries(folder_)) {
    const std::string name = entry.path().filename().string();
    if (name == manifest_file_name || before.count(name)) continue;
    const std::size_t n_before = manifest_.files.size() + manifest_.folders.size();
    record_recursively(manifest_, entry, name);
    changed = changed || manifest_.files.size() + manifest_.folders.size() != n_before;
  }
  if (changed) save();
}

void OutputFolder::remove_tracked(const std::string_view relative) {
  const std::string name = normalised(relative);
  if (!manifest_.files.count(name)) return;
  std::error_code error;
  if (fs::symlink_status(folder_ / name, error).type() == fs::file_type::regular)
    remove_file(folder_ / name);
  manifest_.files.erase(name);
  save();
}

void OutputFolder::save() { write_manifest(folder_, manifest_); }

}  // namespace hgmf::io
