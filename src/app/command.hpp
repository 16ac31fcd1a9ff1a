#pragma once
// What every subcommand shares: the options of interface.md (CASE, --out, --set,
// --threads, --quiet, --force, --resume) and the case they resolve to.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/case_reader.hpp"

namespace hgmf::app {

struct CommonOptions {
  std::string case_file;  ///< empty: the built-in default case
  std::vector<std::string> overrides;
  std::string out_dir;
  int threads = 0;  ///< 0: all cores
  bool quiet = false;
  bool force = false;
  bool resume = false;
};

/// Adds CASE, --set, --threads and --quiet to a subcommand; with `writes_results`, also
/// --out (default results/<name>), --force and --resume.
void add_common_options(CLI::App& command, CommonOptions& options, bool writes_results);

/// The case named by the options, checked.  Throws hgmf::InputError.
[[nodiscard]] io::LoadedCase load_case(const CommonOptions& options);

/// Sets the OpenMP thread count from --threads.
void apply_threads(const CommonOptions& options);

/// Creates the output folder.  An existing folder that already holds results is an input
/// error unless --force (its contents are replaced) or --resume is given.
std::filesystem::path prepare_output_folder(const CommonOptions& options);

/// One subcommand: registers itself on the top-level app and returns the action to run
/// when it was chosen (the action returns the exit status).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command register_check(CLI::App& parent);
Command register_show_default(CLI::App& parent);
Command register_fld(CLI::App& parent);
Command register_bulge(CLI::App& parent);
Command register_report(CLI::App& parent);
Command register_sweep(CLI::App& parent);
Command register_compress(CLI::App& parent);
Command register_calibrate(CLI::App& parent);
Command register_pressure_test(CLI::App& parent);
Command register_run(CLI::App& parent);

}  // namespace hgmf::app
