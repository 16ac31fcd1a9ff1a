// `hgmf run [CASE]`: the coupled DEM-FE simulation of the conical part (docs/outputs.md), into
// summary.json, history.csv, sheet.csv, pressure.csv, contacts/particles per stage, run.log
// and case.toml.  The bed comes from the bed cache when one of the same bed inputs is
// there, and a generated bed goes into it (io/bed_cache.hpp; --no-bed-cache: neither).
// SIGINT and SIGTERM stop the run within a second or two in any phase (the
// bed generation included): it writes the checkpoint of its last record point (before the
// bed is complete: a checkpoint without state, from which a resume generates the bed
// again) and exits with 128 + the signal.  `--resume` continues from the checkpoint, which
// is also written every coupling.checkpoint_interval of wall time so that a killed run can
// resume too; it is refused, with the folder left as it was, when the case differs from
// the checkpoint's (the message names the keys) or the checkpoint is damaged.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "app/command.hpp"
#include "app/interrupts.hpp"
#include "app/progress_display.hpp"
#include "app/python_tools.hpp"
#include "core/build_info.hpp"
#include "core/errors.hpp"
#include "core/version.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/coupled_run.hpp"
#include "coupling/part_limit.hpp"
#include "io/atomic_file.hpp"
#include "io/bed_cache.hpp"
#include "io/bed_from_case.hpp"
#include "io/case_fingerprint.hpp"
#include "io/case_writer.hpp"
#include "io/coupled_from_case.hpp"
#include "io/csv.hpp"
#include "io/flc_from_case.hpp"
#include "io/run_outputs.hpp"
#include "io/run_vtk.hpp"
#include "io/sheet_from_case.hpp"

namespace hgmf::app {
namespace {

std::string read_whole_file(const std::filesystem::path& file) {
  std::ifstream input(file, std::ios::binary);
  std::ostringstream content;
  content << input.rdbuf();
  return content.str();
}

/// The checkpoint of --resume, checked before anything in the folder changes: it exists,
/// it is intact (checksum) and it belongs to this case (every key, the versions).
/// nullopt: the folder holds a finished run.
std::optional<std::string> checkpoint_to_resume(const std::filesystem::path& folder,
                                                const coupling::CheckpointIdentity& identity) {
  const auto file = folder / "checkpoint.bin";
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    if (std::filesystem::is_regular_file(folder / "summary.json", error)) return std::nullopt;
    throw InputError(folder.string(), 0, "--resume",
                     "holds no checkpoint (checkpoint.bin) of an interrupted run: nothing to "
                     "resume");
  }
  std::string bytes = read_whole_file(file);
  coupling::CheckpointIdentity stored;
  try {
    stored = coupling::read_checkpoint_identity(bytes);
  } catch (const InputError& damaged) {
    throw InputError(file.string(), 0, "--resume",
                     fmt::format("{}; start again with --force", damaged.detail()));
  }
  if (stored.fingerprint != identity.fingerprint) {
    const std::vector<std::string> differences =
        io::identity_differences(stored.description, identity.description);
    std::string list;
    constexpr std::size_t shown = 12;
    for (std::size_t k = 0; k < std::min(differences.size(), shown); ++k)
      list += "\n  " + differences[k];
    if (differences.size() > shown)
      list += fmt::format("\n  ... and {} more", differences.size() - shown);
    if (differences.empty()) list = "\n  (the checkpoint's fingerprint differs)";
    throw InputError(file.string(), 0, "--resume",
                     fmt::format("the checkpoint belongs to another case; a resume needs the "
                                 "case and --set values of the interrupted run (its case.toml "
                                 "shows them). Differences:{}",
                                 list));
  }
  return bytes;
}

/// --console-log: the process's standard output and error go to `name` in the folder from
/// here on (appended to on a resume).
void redirect_console(io::OutputFolder& folder, const std::string& name, const bool append) {
  if (name.empty()) return;
  if (name.find('/') != std::string::npos || name == "." || name == "..")
    throw InputError(name, 0, "--console-log", "must be a file name inside --out, not a path");
  const std::string file = folder.track(name).string();
  std::fflush(stdout);
  std::fflush(stderr);
  const int descriptor =
      open(file.c_str(), O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC) | O_CLOEXEC, 0644);
  if (descriptor < 0) throw RunError(fmt::format("cannot open {}: {}", file, std::strerror(errno)));
  dup2(descriptor, STDOUT_FILENO);
  dup2(descriptor, STDERR_FILENO);
  close(descriptor);
}

/// The answer of --to-fracture: how deep the part can be formed, where and how it tears.
void print_part_limit(const coupling::PartLimit& limit) {
  if (limit.limited_by == "drawn_out") {
    fmt::print(
        "limit: H_max = {:.2f} mm; the blank is drawn out of the holder (its rim has passed the "
        "holder's inner edge: no flange is left and the bed is no longer sealed)\n",
        limit.forming_height_m * 1e3);
    return;
  }
  if (!limit.lower_bound) {
    fmt::print(
        "limit: H_max = {:.2f} mm; it tears in the {} (initial radius {:.2f} mm) "
        "under {} (minor/major strain {:.2f})\n",
        limit.forming_height_m * 1e3, limit.zone, limit.initial_radius_m * 1e3, limit.strain_path,
        limit.strain_ratio);
    return;
  }
  const std::string why =
      limit.limited_by == "cone_depth"        ? "the part is as deep as the die cone"
      : limit.limited_by == "max_punch_force" ? "the punch force reached process.max_punch_force"
      : limit.limited_by == "max_stroke"      ? "the punch reached process.max_stroke"
                                              : "the run stopped (" + limit.limited_by + ")";
  fmt::print("limit: no fracture up to H = {:.2f} mm, where {}: H_max is at least that\n",
             limit.forming_height_m * 1e3, why);
}

/// case_input.toml: the case as the user gave it (the file's text as written, the --set
/// values) with the program and the command line, for the report and for repeating the run.
/// case.toml beside it holds the same case resolved.
std::string case_input_text(const CommonOptions& options) {
  std::string text = fmt::format(
      "# The case as given to hgmf run; case.toml holds it resolved (every key, SI units).\n"
      "# program: {}\n# command line: {}\n",
      program_identity(), full_command_line());
  if (options.case_file.empty()) {
    text += "# case file: none, the built-in default case (hgmf show-default prints it)\n";
  } else {
    text += fmt::format("# case file: {}\n", options.case_file);
  }
  if (options.to_fracture) text += "# --to-fracture (its limits come before the --set values)\n";
  if (!options.overrides.empty()) {
    text += "# --set values, in order (they override the case file):\n";
    for (const std::string& assignment : options.overrides) {
      text += fmt::format("#   --set {}\n", shell_quoted(assignment));
    }
  }
  if (!options.case_file.empty()) {
    text += "\n" + read_whole_file(options.case_file);
    if (!text.ends_with('\n')) text += '\n';
  }
  return text;
}

int run_run(const CommonOptions& options, const std::string& console_log) {
  const auto start = std::chrono::steady_clock::now();
  apply_threads(options);
  const io::LoadedCase loaded = load_case(options);
  require_runnable_sector_bed(loaded);
  coupling::CoupledSpec spec = loaded.resolved.coupled;
  spec.n_threads = options.threads;
  const material::SheetMaterial& material = spec.sheet.material;
  const coupling::CheckpointIdentity identity = io::checkpoint_identity(loaded.spec);
  const flc::FormingLimitCurve flc =
      io::make_forming_limit_curves(loaded, material, {spec.process.temperature_C})
          .at_temperature(spec.process.temperature_C);

  io::OutputFolder folder = prepare_output_folder(options, "run");
  const auto& out = folder.path();
  std::optional<std::string> checkpoint;
  std::string log_text;
  if (options.resume) {
    checkpoint = checkpoint_to_resume(out, identity);
    if (!checkpoint) {
      if (!options.quiet) fmt::print("{} holds a finished run; nothing to resume\n", out.string());
      return 0;
    }
    if (std::filesystem::exists(out / "run.log")) log_text = read_whole_file(out / "run.log");
  }
  redirect_console(folder, console_log, options.resume);

  coupling::RunCallbacks callbacks;
  callbacks.log = [&](const std::string_view line) {
    log_text.append(line);
    log_text.push_back('\n');
  };
  const io::OutputSpec& outputs = loaded.spec.output;
  const double pressure_window_m =
      outputs.pressure_window_beads * io::mean_simulated_bead_diameter_m(loaded.spec.bed);
  // Nothing is written before the run has accepted the checkpoint (or starts afresh).
  std::optional<io::RunVtkSeries> vtk_series;
  const bool sphere_bed = spec.bed_geometry == coupling::BedGeometry::sector;
  callbacks.on_start = [&]() {
    io::write_file_atomically(folder.track("case.toml"), io::resolved_case_toml(loaded.spec));
    // A resume keeps the first invocation's (its command line is the run's).
    if (!options.resume || !std::filesystem::exists(out / "case_input.toml")) {
      io::write_file_atomically(folder.track("case_input.toml"), case_input_text(options));
    }
    if (outputs.vtk) {
      for (const std::string& name : io::RunVtkSeries::folders(outputs.contacts, sphere_bed))
        folder.track_folder(name);
      for (const std::string& name : io::RunVtkSeries::collections(outputs.contacts, sphere_bed))
        folder.track(name);
      vtk_series.emplace(out, spec, outputs.contacts, pressure_window_m);
    }
  };
  ProgressDisplay bed_display(options.quiet, "bed");
  ProgressDisplay run_display(options.quiet, "run");
  callbacks.bed_progress = [&](const double fraction, const std::string_view what) {
    bed_display.update(fraction, what);
  };
  callbacks.progress = [&](const double fraction, const std::string_view what) {
    bed_display.finish();
    run_display.update(fraction, what);
  };
  callbacks.on_record = [&](const coupling::RunRecord& record) {
    io::write_history_csv(folder.track("history.csv"), record);
    io::write_file_atomically(folder.track("run.log"), log_text);
  };
  // A stage's contacts and ParaView files, as [output] asks: the ParaView files of stage 0
  // (the settled bed) and of every output.vtk_every_stage-th stage.
  const auto write_stage_files = [&](const coupling::Stage& stage,
                                     const coupling::StageSnapshot& snapshot) {
    if (outputs.contacts) {
      for (const std::string& name : io::stage_snapshot_files(stage.index)) folder.track(name);
      io::write_stage_snapshot(out, stage, snapshot);
    }
    if (outputs.vtk && stage.index % outputs.vtk_every_stage == 0) {
      for (const std::string& name :
           io::RunVtkSeries::stage_files(stage.index, outputs.contacts, sphere_bed))
        folder.track(name);
      vtk_series->write_stage(stage, snapshot);
    }
  };
  callbacks.on_settled = write_stage_files;
  callbacks.on_stage = [&](const coupling::RunRecord& record, const coupling::Stage& stage,
                           const coupling::StageSnapshot& snapshot) {
    io::write_sheet_csv(folder.track("sheet.csv"), record, spec.tooling.sheet_thickness_m);
    io::write_pressure_csv(folder.track("pressure.csv"), record, pressure_window_m);
    write_stage_files(stage, snapshot);
  };
  callbacks.on_checkpoint = [&](const std::string& bytes) {
    io::write_file_atomically(folder.track("checkpoint.bin"), bytes);
  };
  callbacks.interrupt_requested = []() { return interrupt_requested(); };
  const io::BedCache bed_cache(options.no_bed_cache ? std::filesystem::path()
                                                    : io::default_bed_cache_folder());
  if (!bed_cache.folder().empty()) {
    callbacks.find_bed = [&](std::string& note) { return bed_cache.find(spec, note); };
    callbacks.store_bed = [&](const coupling::BedState& bed) { return bed_cache.store(spec, bed); };
  }

  // SIGINT and SIGTERM stop the run cleanly; afterwards (the plots) they end the program.
  const coupling::RunOutcome outcome = [&]() {
    const InterruptGuard interrupts;
    return coupling::run_coupled(spec, flc, callbacks, checkpoint, identity);
  }();
  bed_display.finish();
  run_display.finish();
  io::write_history_csv(folder.track("history.csv"), outcome.record);
  io::write_file_atomically(folder.track("run.log"), log_text);
  if (outcome.status == coupling::RunStatus::interrupted) {
    fmt::print(stderr,
               "hgmf run: interrupted {}; the checkpoint in {} continues from {}; resume "
               "with:\n  {}\n",
               outcome.interrupted_during, (out / "checkpoint.bin").string(),
               outcome.resume_stroke_m > 0.0
                   ? fmt::format("stroke {:.3f} mm", outcome.resume_stroke_m * 1e3)
                   : std::string("the start (the bed is generated again)"),
               resume_command_line());
    return interrupted_exit_status();
  }
  // Wall time over all invocations: the split is accumulated in the record.
  const coupling::RunRecord& r = outcome.record;
  const double this_run_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double total_s =
      checkpoint ? r.bed_seconds + r.dem_seconds + r.fe_seconds + r.other_seconds : this_run_s;
  io::write_file_atomically(
      folder.track("summary.json"),
      io::summary_json(outcome, spec, total_s, {program_version, program_commit()}));
  folder.remove_tracked("checkpoint.bin");  // the run is complete: nothing to resume
  if (!options.quiet) {
    const coupling::HistoryRow last = r.history.empty() ? coupling::HistoryRow{} : r.history.back();
    fmt::print("stopped: {}\n", r.stop_reason);
    fmt::print(
        "forming height {:.2f} mm at stroke {:.2f} mm; punch force max {:.2f} kN; flange "
        "D_w/D0 {:.4f}\n",
        last.forming_height_m * 1e3, last.stroke_m * 1e3, r.punch_force_max_N * 1e-3,
        last.flange_diameter_ratio);
    if (r.fracture.predicted) {
      fmt::print("fracture predicted at H = {:.2f} mm, initial radius {:.2f} mm, zone {}\n",
                 r.fracture.forming_height_m * 1e3, r.fracture.initial_radius_m * 1e3,
                 r.fracture.zone);
    } else {
      fmt::print("no fracture predicted (max FLC ratio {:.3f})\n", last.max_flc_ratio);
    }
    if (options.to_fracture) print_part_limit(coupling::part_limit(r, spec));
    fmt::print(
        "{} particles in the {} section, {} elements; wall time {:.1f} s (bed {:.1f}, DEM {:.1f}, "
        "FE {:.1f}, other {:.1f}); max inertial number {:.2e}; max force-balance error {:.3f}\n",
        outcome.n_particles,
        spec.bed_geometry == coupling::BedGeometry::sector
            ? "sphere sector"
            : (spec.bed.section == coupling::SliceSection::full ? "full" : "half"),
        outcome.n_elements, total_s, r.bed_seconds, r.dem_seconds, r.fe_seconds, r.other_seconds,
        r.max_inertial_number, r.max_balance_error);
    fmt::print("wrote {}\n", (out / "summary.json").string());
  }
  // The FLC at the process temperature beside the results, for the FLD plot.
  io::CsvTable flc_table({"temperature_C", "path_ratio", "minor_strain", "major_strain"});
  for (const auto& point : flc.points())
    flc_table.add_row({flc.temperature_C(), point.minor_strain / point.major_strain,
                       point.minor_strain, point.major_strain});
  flc_table.write(folder.track("fld.csv"));
  run_python_tool_into(folder, "plots/plot_run.py", {out.string()});
  folder.track("report.html");
  run_python_tool_into(folder, "report/make_report.py", {out.string()});
  if (!options.quiet) fmt::print("plots and {}\n", (out / "report.html").string());
  return 0;
}

}  // namespace

Command register_run(CLI::App& parent) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = parent.add_subcommand(
      "run", "the coupled DEM-FE simulation of the conical part (the main job)");
  add_common_options(*command, *options, true);
  add_to_fracture_option(*command, *options);
  add_bed_cache_option(*command, *options);
  auto console_log = std::make_shared<std::string>();
  command->add_option("--console-log", *console_log,
                      "write the console output into this file in --out (as a sweep's cases "
                      "do), once the folder is accepted");
  return {command, [options, console_log]() { return run_run(*options, *console_log); }};
}

}  // namespace hgmf::app
