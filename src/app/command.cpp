#include "app/command.hpp"

#include <omp.h>

#include <algorithm>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

#include "app/python_tools.hpp"
#include "core/errors.hpp"
#include "core/nearest_name.hpp"

namespace hgmf::app {

void add_common_options(CLI::App& command, CommonOptions& options, const bool writes_results) {
  command.add_option("CASE", options.case_file,
                     "TOML case file (default: the built-in conical-part case)");
  command.add_option("--set", options.overrides,
                     "override a case key, KEY=VALUE with units, e.g. "
                     "--set process.temperature=\"250 degC\" (repeatable)");
  command.add_option("--threads", options.threads, "worker threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  command.add_flag("--quiet", options.quiet, "no progress display");
  if (writes_results) {
    options.out_dir = fmt::format("results/{}", command.get_name());
    command.add_option("--out", options.out_dir, "folder for the results")->capture_default_str();
    auto* force = command.add_flag(
        "--force", options.force,
        "replace the results of hgmf in --out (only hgmf's own files are removed; a folder "
        "that holds anything else is refused)");
    auto* resume = command.add_flag("--resume", options.resume,
                                    "continue the interrupted run (or sweep) in --out from its "
                                    "checkpoint, with the same CASE and --set values");
    force->excludes(resume);
  }
}

void add_bed_cache_option(CLI::App& command, CommonOptions& options) {
  command.add_flag("--no-bed-cache", options.no_bed_cache,
                   "generate the bed and keep it nowhere, instead of taking it from (or adding "
                   "it to) the bed cache ($HGMF_CACHE_DIR, else $XDG_CACHE_HOME/hgmf/beds, "
                   "else ~/.cache/hgmf/beds; docs/bed_cache.md)");
}

void require_runnable_sector_bed(const io::LoadedCase& loaded) {
  if (loaded.resolved.run_sector_refusal) throw *loaded.resolved.run_sector_refusal;
}

io::LoadedCase load_case(const CommonOptions& options) {
  std::optional<std::filesystem::path> file;
  if (!options.case_file.empty()) file = options.case_file;
  io::LoadedCase loaded = io::load_case(file, options.overrides);
  if (!options.to_fracture) return loaded;
  // The limits from the case as the user's --set values leave it (the cone depth and the
  // bed height included), then the --set values once more, so that a --set of one of the
  // limits wins over --to-fracture's.
  std::vector<std::string> overrides = to_fracture_overrides(loaded.spec);
  overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
  return io::load_case(file, overrides);
}

std::vector<std::string> to_fracture_overrides(const io::CaseSpec& spec) {
  // Full precision: the values go through the schema's text form and back.
  return {"process.stop_at_fracture=true",
          fmt::format("process.target_forming_height={:.17g} m", spec.tools.cone_depth_m),
          fmt::format("process.max_stroke={:.17g} m", spec.bed.height_m)};
}

void add_to_fracture_option(CLI::App& command, CommonOptions& options) {
  command.add_flag("--to-fracture", options.to_fracture,
                   "run to the part's limit: until a fracture is predicted, the blank is "
                   "drawn out of the holder (process.stop_at_draw_out), the part is as "
                   "deep as the die cone, the punch force reaches process.max_punch_force "
                   "or the punch reaches the die face (sets process.stop_at_fracture, "
                   "target_forming_height and max_stroke; --set still wins)");
}

void apply_threads(const CommonOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
}

namespace {

namespace fs = std::filesystem;

bool can_resume(const std::string& command) { return command == "run" || command == "sweep"; }

[[noreturn]] void refuse(const fs::path& folder, const std::string& message) {
  throw InputError(folder.string(), 0, "--out", message);
}

}  // namespace

io::OutputFolder prepare_output_folder(const CommonOptions& options, const std::string& command) {
  const fs::path folder = options.out_dir;
  std::error_code error;
  const auto status = fs::status(folder, error);
  const bool exists = !error && status.type() != fs::file_type::not_found;
  if (options.resume && !can_resume(command))
    refuse(folder, fmt::format("hgmf {} keeps no checkpoint, so it cannot --resume; give --force "
                               "to replace its results",
                               command));
  if (exists && status.type() != fs::file_type::directory)
    refuse(folder, "exists and is not a folder");
  if (!exists) {
    if (options.resume) refuse(folder, "does not exist: there is no run to resume");
    fs::create_directories(folder, error);
    if (error) refuse(folder, "cannot create the folder: " + error.message());
    return io::OutputFolder(folder, {command, {}, {}});
  }
  const std::optional<io::OutputManifest> manifest = io::read_manifest(folder);
  const std::set<std::string> entries = io::folder_entries(folder);
  if (!manifest) {
    if (entries.empty()) {
      if (options.resume) refuse(folder, "is empty: there is no run to resume");
      return io::OutputFolder(folder, {command, {}, {}});
    }
    // Not hgmf's: neither --force nor --resume may touch it.
    if (io::holds_results_without_manifest(folder))
      refuse(folder, fmt::format("holds results of an hgmf from before output folders had a "
                                 "manifest ({}), so hgmf cannot tell its files from others "
                                 "there: remove them yourself or choose another --out",
                                 io::manifest_file_name));
    refuse(folder,
           fmt::format("is not empty and holds no hgmf results (it has no {} listing what hgmf "
                       "wrote; it holds '{}' among others); hgmf writes only into a new or "
                       "empty folder or one of its own: choose another --out",
                       io::manifest_file_name, *entries.begin()));
  }
  if (options.resume) {
    if (manifest->command != command)
      refuse(folder, fmt::format("holds the results of hgmf {}, not of an interrupted hgmf {}",
                                 manifest->command, command));
    // A run killed in the middle of a write left its temporary: the resumed run writes the
    // file anew.
    io::remove_stale_temporaries(folder, *manifest);
    return io::OutputFolder(folder, *manifest, false);
  }
  if (options.force) {
    if (const auto foreign = io::first_foreign_entry(folder, *manifest))
      refuse(folder, fmt::format("holds '{}', which hgmf did not write; --force removes only "
                                 "hgmf's own files and refuses while anything else is there: "
                                 "move it away or choose another --out",
                                 *foreign));
    io::remove_listed_entries(folder, *manifest);
    return io::OutputFolder(folder, {command, {}, {}});
  }
  if (entries.empty()) return io::OutputFolder(folder, {command, {}, {}});
  const bool resumable = can_resume(command) && manifest->command == command &&
                         (command != "run" || fs::exists(folder / "checkpoint.bin", error));
  refuse(folder, fmt::format("already holds the results of hgmf {}; give --force to replace "
                             "them{}",
                             manifest->command,
                             resumable ? " or --resume to continue the interrupted run" : ""));
}

std::optional<std::string> unknown_subcommand_message(const CLI::App& app, const int argc,
                                                      const char* const* argv) {
  // The top level has only flags (--help, --version), so the first word that is not an
  // option is where a subcommand must stand.
  for (int i = 1; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word.empty() || word.front() == '-') continue;
    std::vector<std::string> names;
    for (const CLI::App* subcommand : app.get_subcommands({}))
      names.push_back(subcommand->get_name());
    if (std::find(names.begin(), names.end(), word) != names.end()) return std::nullopt;
    const std::vector<std::string_view> candidates(names.begin(), names.end());
    if (const auto nearest = nearest_name(word, candidates))
      return fmt::format("unknown subcommand '{}'; did you mean '{}'?", word, *nearest);
    return fmt::format("unknown subcommand '{}' (`hgmf --help` lists them)", word);
  }
  return std::nullopt;
}

bool run_python_tool_into(io::OutputFolder& folder, const std::string& script,
                          const std::vector<std::string>& arguments) {
  const std::set<std::string> before = io::folder_entries(folder.path());
  const bool ok = run_python_tool(script, arguments) == 0;
  folder.track_new_entries(before);
  return ok;
}

}  // namespace hgmf::app
