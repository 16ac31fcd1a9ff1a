// `hgmf pressure-test [CASE]`: the bed's pressure-transfer test (docs/dem.md): the
// indenter loads the bed to each pressure; radial sensors on the wall and axial sensors on
// the bottom are read (sensors.csv), with the force balance (stages.csv) and, for the
// slice, the contact network at each load (contacts_stage<N>.csv).  bed.geometry =
// "sector" runs it in the round chamber (a sector of spheres).
#include <cmath>
#include <memory>
#include <string_view>

#include <fmt/format.h>

#include "app/command.hpp"
#include "app/progress_display.hpp"
#include "app/python_tools.hpp"
#include "core/constants.hpp"
#include "io/atomic_file.hpp"
#include "io/bed_from_case.hpp"
#include "io/case_reader.hpp"
#include "io/case_writer.hpp"
#include "io/csv.hpp"
#include "io/dem_outputs.hpp"

namespace hgmf::app {
namespace {

/// The bed generation's stages: steps, list builds, wall-clock time, settling ratio at the end.
void print_bed_stages(const dem::BedReport& bed) {
  double seconds = 0.0;
  for (const dem::BedStageRecord& stage : bed.stages) {
    fmt::print(
        "  bed layer {:2d} {:<14} {:6d} particles {:8d} steps {:5d} list builds {:7.1f} s, ratio "
        "{:.2e}\n",
        stage.layer, dem::stage_name(stage.kind), stage.n_particles, stage.n_steps,
        stage.n_list_builds, stage.seconds, stage.settling_ratio);
    seconds += stage.seconds;
  }
  fmt::print("bed generation: {} steps, {:.1f} s\n", bed.n_steps, seconds);
}

/// The round chamber's test (bed.geometry = "sector"): the same sensors.csv; stages.csv with
/// the whole ring's forces [N].
int run_sector_pressure_test(const CommonOptions& options, const io::LoadedCase& loaded) {
  dem::SectorPressureTransferParams params = loaded.resolved.sector_pressure_test->runnable();
  params.bed.settings.n_threads = options.threads;
  io::OutputFolder folder = prepare_output_folder(options, "pressure-test");
  const auto& out = folder.path();
  io::write_file_atomically(folder.track("case.toml"), io::resolved_case_toml(loaded.spec));
  ProgressDisplay progress(options.quiet, "pressure-test");
  const dem::SectorPressureTransferResult result = dem::run_sector_pressure_transfer(
      params,
      [&](const double fraction, const std::string_view what) { progress.update(fraction, what); });
  progress.finish();

  io::write_sensors_csv(folder.track("sensors.csv"), result.sensors);
  // Force balance per load, the ring's (the sector's forces times 2 pi / Theta): the
  // indenter's force and the bed's weight equal the floor's reaction plus the chamber
  // wall's frictional support.
  io::CsvTable stages({"load_MPa", "indenter_pressure_MPa", "indenter_force_N", "bottom_force_N",
                       "wall_support_N", "bed_weight_N", "balance_error", "settling_ratio",
                       "steps"});
  for (const dem::SectorLoadStage& stage : result.stages) {
    const double balance_error = (stage.bottom_force_N + stage.wall_support_N - stage.bed_weight_N -
                                  stage.indenter_force_N) /
                                 stage.indenter_force_N;
    stages.add_row({stage.load_Pa * 1e-6, stage.indenter_pressure_Pa * 1e-6, stage.indenter_force_N,
                    stage.bottom_force_N, stage.wall_support_N, stage.bed_weight_N, balance_error,
                    stage.settling_ratio, static_cast<std::int64_t>(stage.n_steps)});
    if (!options.quiet)
      fmt::print(
          "load {:6.2f} MPa: indenter {:.3f} MPa; force balance (the ring): indenter {:.2f} N = "
          "bottom {:.2f} + wall {:.2f} - weight {:.3g} (error {:+.2e})\n",
          stage.load_Pa * 1e-6, stage.indenter_pressure_Pa * 1e-6, stage.indenter_force_N,
          stage.bottom_force_N, stage.wall_support_N, stage.bed_weight_N, balance_error);
  }
  stages.write(folder.track("stages.csv"));
  if (!options.quiet) {
    fmt::print(
        "bed: {} spheres in a sector of {:.4g} deg, height {:.2f} mm, porosity {:.4f} by volume "
        "(spread over height {:.4f}); wrote {}\n",
        result.n_particles, params.bed.sector_angle_rad * 180.0 / pi, result.bed_height_m * 1e3,
        result.bed.porosity, result.bed.porosity_spread, (out / "sensors.csv").string());
    print_bed_stages(result.bed);
  }
  run_python_tool_into(folder, "plots/plot_sensors.py",
                       {(out / "sensors.csv").string(), "--out", out.string(), "--diameter-mm",
                        fmt::format("{}", loaded.spec.pressure_test.cylinder_diameter_m * 1e3)});
  return 0;
}

int run_pressure_test(const CommonOptions& options) {
  apply_threads(options);
  const io::LoadedCase loaded = load_case(options);
  if (loaded.spec.bed.geometry == "sector") return run_sector_pressure_test(options, loaded);
  dem::PressureTransferParams params = loaded.resolved.pressure_test;
  params.box.dem.n_threads = options.threads;
  io::OutputFolder folder = prepare_output_folder(options, "pressure-test");
  const auto& out = folder.path();
  io::write_file_atomically(folder.track("case.toml"), io::resolved_case_toml(loaded.spec));
  ProgressDisplay progress(options.quiet, "pressure-test");
  const dem::PressureTransferResult result = dem::run_pressure_transfer(
      params,
      [&](const double fraction, const std::string_view what) { progress.update(fraction, what); });
  progress.finish();

  io::write_sensors_csv(folder.track("sensors.csv"), result.sensors);
  // Force balance per load: the indenter's force equals the bottom's reaction plus the side
  // walls' frictional support, less the bed's weight.
  io::CsvTable stages({"load_MPa", "indenter_pressure_MPa", "indenter_force_N_per_m",
                       "bottom_force_N_per_m", "wall_support_N_per_m", "bed_weight_N_per_m",
                       "balance_error", "settling_ratio", "steps"});
  for (std::size_t i = 0; i < result.stages.size(); ++i) {
    const auto& stage = result.stages[i];
    const double balance_error = (stage.bottom_force_N_per_m + stage.side_wall_support_N_per_m -
                                  stage.bed_weight_N_per_m - stage.indenter_force_N_per_m) /
                                 stage.indenter_force_N_per_m;
    stages.add_row({stage.load_Pa * 1e-6, stage.indenter_pressure_Pa * 1e-6,
                    stage.indenter_force_N_per_m, stage.bottom_force_N_per_m,
                    stage.side_wall_support_N_per_m, stage.bed_weight_N_per_m, balance_error,
                    stage.settling_ratio, static_cast<std::int64_t>(stage.n_steps)});
    if (!stage.contacts.empty())
      io::write_contacts_csv(folder.track(fmt::format("contacts_stage{}.csv", i + 1)),
                             stage.contacts);
    if (!options.quiet)
      fmt::print(
          "load {:6.2f} MPa: indenter {:.3f} MPa; force balance: indenter {:.1f} N/m = "
          "bottom {:.1f} + walls {:.1f} - weight {:.2f} (error {:+.2e})\n",
          stage.load_Pa * 1e-6, stage.indenter_pressure_Pa * 1e-6, stage.indenter_force_N_per_m,
          stage.bottom_force_N_per_m, stage.side_wall_support_N_per_m, stage.bed_weight_N_per_m,
          balance_error);
  }
  stages.write(folder.track("stages.csv"));
  if (!options.quiet)
    fmt::print(
        "bed: {} particles, height {:.2f} mm, porosity {:.4f} (spread over height {:.4f}); wrote "
        "{}\n",
        result.n_particles, result.bed_height_m * 1e3, result.bed.porosity,
        result.bed.porosity_spread, (out / "sensors.csv").string());
  if (!options.quiet) print_bed_stages(result.bed);
  run_python_tool_into(folder, "plots/plot_sensors.py",
                       {(out / "sensors.csv").string(), "--out", out.string(), "--diameter-mm",
                        fmt::format("{}", loaded.spec.pressure_test.cylinder_diameter_m * 1e3)});
  run_python_tool_into(folder, "plots/plot_run.py", {out.string()});  // the force chains per load
  return 0;
}

}  // namespace

Command register_pressure_test(CLI::App& parent) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = parent.add_subcommand(
      "pressure-test", "DEM: the bed's pressure-transfer test (wall and bottom pressure sensors)");
  add_common_options(*command, *options, true);
  command->footer("Keys: pressure_test.* and bed.* (hgmf show-default).");
  return {command, [options]() { return run_pressure_test(*options); }};
}

}  // namespace hgmf::app
