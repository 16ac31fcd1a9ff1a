// `hgmf run [CASE]`: the coupled DEM-FE simulation of the conical part (interface.md), into
// summary.json, history.csv, sheet.csv, pressure.csv, contacts/particles per stage, run.log
// and case.toml.  SIGINT and SIGTERM ask the run to checkpoint at its next record point and
// stop (exit 1); `--resume` continues from the checkpoint, which is also written every
// coupling.checkpoint_interval of wall time so that a killed run can resume too.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include <unistd.h>

#include "app/command.hpp"
#include "app/python_tools.hpp"
#include "core/errors.hpp"
#include "coupling/coupled_run.hpp"
#include "io/atomic_file.hpp"
#include "io/case_writer.hpp"
#include "io/coupled_from_case.hpp"
#include "io/csv.hpp"
#include "io/flc_from_case.hpp"
#include "io/run_outputs.hpp"
#include "io/run_vtk.hpp"
#include "io/sheet_from_case.hpp"

namespace hgmf::app {
namespace {

volatile std::sig_atomic_t stop_requested = 0;

extern "C" void request_stop(const int /*signal*/) { stop_requested = 1; }

std::string read_whole_file(const std::filesystem::path& file) {
  std::ifstream input(file, std::ios::binary);
  std::ostringstream content;
  content << input.rdbuf();
  return content.str();
}

int run_run(const CommonOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  apply_threads(options);
  const io::LoadedCase loaded = load_case(options);
  const coupling::CoupledSpec spec = io::make_coupled_spec(loaded.spec, options.threads);
  const material::SheetMaterial material = io::make_sheet_material(loaded.spec);
  material::check_at_temperature(material, spec.process.temperature_C);
  const auto out = prepare_output_folder(options);
  const auto checkpoint_file = out / "checkpoint.bin";
  std::optional<std::string> checkpoint;
  std::string log_text;
  if (options.resume) {
    if (std::filesystem::exists(checkpoint_file)) {
      checkpoint = read_whole_file(checkpoint_file);
      if (std::filesystem::exists(out / "run.log")) log_text = read_whole_file(out / "run.log");
    } else if (std::filesystem::exists(out / "summary.json")) {
      if (!options.quiet) fmt::print("{} holds a finished run; nothing to resume\n", out.string());
      return 0;
    }
  }
  io::write_file_atomically(out / "case.toml", io::resolved_case_toml(loaded.spec));

  const flc::FormingLimitCurve flc =
      io::make_forming_limit_curves(loaded.spec, material, {spec.process.temperature_C})
          .at_temperature(spec.process.temperature_C);

  stop_requested = 0;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);

  coupling::RunCallbacks callbacks;
  callbacks.log = [&](const std::string_view line) {
    log_text.append(line);
    log_text.push_back('\n');
  };
  // Progress: one line rewritten in place on a terminal, a plain line every 10 s otherwise.
  const bool terminal = isatty(STDERR_FILENO) != 0;
  auto last_plain_line = std::chrono::steady_clock::now() - std::chrono::hours(1);
  callbacks.progress = [&](const std::string_view line) {
    if (options.quiet) return;
    if (terminal) {
      fmt::print(stderr, "\r\x1b[2K{}", line);
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_plain_line < std::chrono::seconds(10)) return;
    last_plain_line = now;
    fmt::print(stderr, "{}\n", line);
  };
  io::RunVtkSeries vtk_series(out, spec);
  callbacks.on_record = [&](const coupling::RunRecord& record) {
    io::write_history_csv(out / "history.csv", record);
    io::write_file_atomically(out / "run.log", log_text);
  };
  callbacks.on_stage = [&](const coupling::RunRecord& record, const coupling::Stage& stage,
                           const coupling::StageSnapshot& snapshot) {
    io::write_sheet_csv(out / "sheet.csv", record, spec.tooling.sheet_thickness_m);
    io::write_pressure_csv(out / "pressure.csv", record);
    io::write_stage_snapshot(out, stage, snapshot);
    vtk_series.write_stage(stage, snapshot);
  };
  callbacks.on_checkpoint = [&](const std::string& bytes) {
    io::write_file_atomically(checkpoint_file, bytes);
  };
  callbacks.interrupt_requested = []() { return stop_requested != 0; };

  const coupling::RunOutcome outcome = coupling::run_coupled(spec, flc, callbacks, checkpoint);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!options.quiet && terminal) fmt::print(stderr, "\n");
  io::write_history_csv(out / "history.csv", outcome.record);
  io::write_file_atomically(out / "run.log", log_text);
  if (outcome.status == coupling::RunStatus::interrupted) {
    fmt::print(stderr,
               "hgmf run: interrupted at stroke {:.3f} mm; the checkpoint is in {}; continue "
               "with the same command and --resume\n",
               outcome.record.stroke_m * 1e3, checkpoint_file.string());
    return 1;
  }
  // Wall time over all invocations: the split is accumulated in the record.
  const coupling::RunRecord& r = outcome.record;
  const double this_run_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double total_s =
      checkpoint ? r.bed_seconds + r.dem_seconds + r.fe_seconds + r.other_seconds : this_run_s;
  io::write_file_atomically(out / "summary.json", io::summary_json(outcome, spec, total_s));
  std::filesystem::remove(checkpoint_file);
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
    fmt::print(
        "{} particles in the {} section, {} elements; wall time {:.1f} s (bed {:.1f}, DEM {:.1f}, "
        "FE {:.1f}, other {:.1f}); max inertial number {:.2e}; max force-balance error {:.3f}\n",
        outcome.n_particles, spec.bed.section == coupling::SliceSection::full ? "full" : "half",
        outcome.n_elements, total_s, r.bed_seconds, r.dem_seconds, r.fe_seconds, r.other_seconds,
        r.max_inertial_number, r.max_balance_error);
    fmt::print("wrote {}\n", (out / "summary.json").string());
  }
  // The FLC at the process temperature beside the results, for the FLD plot.
  io::CsvTable flc_table({"temperature_C", "path_ratio", "minor_strain", "major_strain"});
  for (const auto& point : flc.points())
    flc_table.add_row({flc.temperature_C(), point.minor_strain / point.major_strain,
                       point.minor_strain, point.major_strain});
  flc_table.write(out / "fld.csv");
  run_python_tool("plots/plot_run.py", {out.string()});
  run_python_tool("report/make_report.py", {out.string()});
  if (!options.quiet) fmt::print("plots and {}\n", (out / "report.html").string());
  return 0;
}

}  // namespace

Command register_run(CLI::App& parent) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = parent.add_subcommand(
      "run", "the coupled DEM-FE simulation of the conical part (the main job)");
  add_common_options(*command, *options, true);
  return {command, [options]() { return run_run(*options); }};
}

}  // namespace hgmf::app
