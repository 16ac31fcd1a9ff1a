#include "app/command.hpp"

#include <omp.h>

#include <system_error>

#include <fmt/format.h>

#include "core/errors.hpp"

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
    command.add_flag("--force", options.force, "replace results already in --out");
    command.add_flag("--resume", options.resume, "continue an interrupted run in --out");
  }
}

io::LoadedCase load_case(const CommonOptions& options) {
  std::optional<std::filesystem::path> file;
  if (!options.case_file.empty()) file = options.case_file;
  return io::load_case(file, options.overrides);
}

void apply_threads(const CommonOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
}

std::filesystem::path prepare_output_folder(const CommonOptions& options) {
  const std::filesystem::path folder = options.out_dir;
  std::error_code error;
  if (std::filesystem::exists(folder, error)) {
    if (!std::filesystem::is_directory(folder, error))
      throw InputError(folder.string(), 0, "--out", "exists and is not a folder");
    const bool empty = std::filesystem::is_empty(folder, error);
    if (!empty && !options.force && !options.resume)
      throw InputError(folder.string(), 0, "--out",
                       "already holds results; give --force to replace them or --resume to "
                       "continue the run");
    if (!empty && options.force) {
      for (const auto& entry : std::filesystem::directory_iterator(folder))
        std::filesystem::remove_all(entry.path());
    }
  }
  std::filesystem::create_directories(folder, error);
  if (error)
    throw InputError(folder.string(), 0, "--out", "cannot create the folder: " + error.message());
  return folder;
}

}  // namespace hgmf::app
