#pragma once
// What every subcommand shares: the options of docs/outputs.md (CASE, --out, --set,
// --threads, --quiet, --force, --resume) and the case they resolve to.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/case_reader.hpp"
#include "io/output_manifest.hpp"

namespace hgmf::app {

struct CommonOptions {
  std::string case_file;  ///< empty: the built-in default case
  std::vector<std::string> overrides;
  std::string out_dir;
  int threads = 0;  ///< 0: all cores
  bool quiet = false;
  bool force = false;
  bool resume = false;
  /// run and sweep: run until a fracture is predicted or the cone depth, the force limit or
  /// the stroke limit is reached (to_fracture_overrides()).
  bool to_fracture = false;
  /// run and sweep: generate the bed without the bed cache (io/bed_cache.hpp).
  bool no_bed_cache = false;
};

/// Adds CASE, --set, --threads and --quiet to a subcommand; with `writes_results`, also
/// --out (default results/<name>), --force and --resume.
void add_common_options(CLI::App& command, CommonOptions& options, bool writes_results);

/// The case named by the options, checked; with to_fracture, with to_fracture_overrides()
/// applied before the --set values (so that --set still wins).  Throws hgmf::InputError.
[[nodiscard]] io::LoadedCase load_case(const CommonOptions& options);

/// hgmf run and each case of hgmf sweep with bed.geometry = "sector": throws the run's refusal
/// of the sector that resolve_case kept (io::run_sector_refusal: a sector the chamber cannot
/// hold, mirror planes at another angle than the quadrant's 90 deg), an hgmf::InputError
/// naming the keys.
void require_runnable_sector_bed(const io::LoadedCase& loaded);

/// What --to-fracture sets, from the case it applies to: process.stop_at_fracture = true;
/// process.target_forming_height = tools.cone_depth (the part cannot get deeper than the
/// die); process.max_stroke = bed.height (the punch face has reached the die face's level,
/// the geometric end of the stroke).  process.max_punch_force stays the case's (the press).
[[nodiscard]] std::vector<std::string> to_fracture_overrides(const io::CaseSpec& spec);

/// Adds --to-fracture to `command` (run and sweep).
void add_to_fracture_option(CLI::App& command, CommonOptions& options);

/// Adds --no-bed-cache to `command` (run and sweep).
void add_bed_cache_option(CLI::App& command, CommonOptions& options);

/// Sets the OpenMP thread count from --threads.
void apply_threads(const CommonOptions& options);

/// Opens --out for `command` (docs/outputs.md, "Output folders"): a new or empty folder is
/// created or taken; a folder hgmf wrote (it has a manifest, io/output_manifest.hpp) is
/// replaced with --force (only hgmf's entries are removed, and only when it holds nothing
/// else) or continued with --resume (run and sweep); any other folder is refused.  Throws
/// hgmf::InputError (exit status 2) and changes nothing in the folder when it refuses.
/// With --resume the manifest is kept as it is; otherwise a new one names `command`.
io::OutputFolder prepare_output_folder(const CommonOptions& options, const std::string& command);

/// Runs a plot script (python_tools.hpp) that writes into `folder`, and records the files
/// it made there in the folder's manifest.
bool run_python_tool_into(io::OutputFolder& folder, const std::string& script,
                          const std::vector<std::string>& arguments);

/// When the first word of the command line that is not an option names no subcommand of
/// `app`: the message saying so, with the nearest subcommand ("did you mean 'check'?").
[[nodiscard]] std::optional<std::string> unknown_subcommand_message(const CLI::App& app, int argc,
                                                                    const char* const* argv);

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
Command register_summary(CLI::App& parent);
Command register_sweep(CLI::App& parent);
Command register_compress(CLI::App& parent);
Command register_calibrate(CLI::App& parent);
Command register_pressure_test(CLI::App& parent);
Command register_run(CLI::App& parent);

}  // namespace hgmf::app
