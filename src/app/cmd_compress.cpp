// `hgmf compress [CASE]`: confined uniaxial compression of the bed in a rigid cylinder
// (compression.csv), and `hgmf calibrate [CASE] --measured FILE`: kn and ks fitted to a
// measured curve (calibration.json and the fitted curve).
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/command.hpp"
#include "app/progress_display.hpp"
#include "app/python_tools.hpp"
#include "core/errors.hpp"
#include "dem/scenarios/sector_compression.hpp"
#include "io/atomic_file.hpp"
#include "io/bed_from_case.hpp"
#include "io/case_writer.hpp"
#include "io/csv.hpp"
#include "io/dem_outputs.hpp"

namespace hgmf::app {
namespace {

void print_bed(const dem::BedReport& bed) {
  fmt::print("bed: {} particles, porosity {:.4f} (spread over height {:.4f}), top at {:.2f} mm\n",
             bed.n_particles, bed.porosity, bed.porosity_spread, bed.bed_top_m * 1e3);
  if (!bed.bulk_porosity_by_inset.empty()) {
    std::string insets;
    for (std::size_t i = 0; i < bed.bulk_porosity_by_inset.size(); ++i) {
      insets += fmt::format("{}{}: {:.4f}", i == 0 ? "" : ", ", i, bed.bulk_porosity_by_inset[i]);
    }
    fmt::print(
        "bulk porosity at an inset of n largest diameters from the walls, axis and top: {}\n",
        insets);
  }
}

int run_compress(const CommonOptions& options) {
  apply_threads(options);
  const io::LoadedCase loaded = load_case(options);
  dem::ConfinedCompressionParams params = loaded.resolved.compression;
  params.box.dem.n_threads = options.threads;
  // The round bed (bed.geometry = "sector"): refused, if its cylinder cannot hold the sector,
  // before anything is written.
  std::optional<dem::SectorCompressionParams> sector;
  if (loaded.resolved.sector_compression) sector = loaded.resolved.sector_compression->runnable();
  io::OutputFolder folder = prepare_output_folder(options, "compress");
  const auto& out = folder.path();
  io::write_file_atomically(folder.track("case.toml"), io::resolved_case_toml(loaded.spec));
  ProgressDisplay progress(options.quiet, "compress");
  const auto shown = [&](const double fraction, const std::string_view what) {
    progress.update(fraction, what);
  };
  dem::ConfinedCompressionResult result;
  if (sector) {
    sector->bed.settings.n_threads = options.threads;
    result = dem::run_sector_compression(*sector, shown);
  } else {
    result = dem::run_confined_compression(params, shown);
  }
  progress.finish();
  io::write_compression_csv(folder.track("compression.csv"), result.curve);
  if (!options.quiet) {
    print_bed(result.bed);
    const auto& last = result.curve.back();
    fmt::print(
        "compressed to axial strain {:.4f}: axial stress {:.3f} MPa, porosity {:.4f}; wrote {}\n",
        last.axial_strain, last.axial_stress_Pa * 1e-6, last.porosity,
        (out / "compression.csv").string());
  }
  run_python_tool_into(folder, "plots/plot_compression.py",
                       {(out / "compression.csv").string(), "--out", out.string()});
  return 0;
}

struct CalibrateOptions {
  CommonOptions common;
  std::string measured_file;
};

int run_calibrate(const CalibrateOptions& options) {
  apply_threads(options.common);
  const io::LoadedCase loaded = load_case(options.common);
  dem::CalibrationParams params = loaded.resolved.calibration;
  params.compression.box.dem.n_threads = options.common.threads;
  // The round bed: refused, if its cylinder cannot hold the sector, before anything is read.
  std::optional<dem::SectorCompressionParams> sector_compression;
  if (loaded.resolved.sector_compression)
    sector_compression = loaded.resolved.sector_compression->runnable();
  const io::CsvColumns measured_table =
      io::read_csv_table(options.measured_file, {"axial_strain", "axial_stress_MPa"});
  std::vector<dem::MeasuredPoint> measured(measured_table.n_rows);
  const auto& strain = measured_table.column("axial_strain");
  const auto& stress = measured_table.column("axial_stress_MPa");
  for (std::size_t i = 0; i < measured.size(); ++i) {
    if (strain[i] < 0.0 || strain[i] > 0.5)
      throw InputError(options.measured_file, static_cast<int>(i + 2), "axial_strain",
                       fmt::format("{} is not an axial strain in [0, 0.5]", strain[i]));
    measured[i] = {strain[i], stress[i] * 1e6};
  }
  // The simulated test goes as far as the measured curve does.
  double largest_strain = 0.0;
  for (const auto& point : measured) largest_strain = std::max(largest_strain, point.axial_strain);
  params.compression.max_axial_strain = std::max(largest_strain, 1e-6);

  io::OutputFolder folder = prepare_output_folder(options.common, "calibrate");
  const auto& out = folder.path();
  io::write_file_atomically(folder.track("case.toml"), io::resolved_case_toml(loaded.spec));
  ProgressDisplay progress(options.common.quiet, "calibrate");
  const auto shown = [&](const double fraction, const std::string_view what) {
    progress.update(fraction, what);
  };
  const bool sector = sector_compression.has_value();
  dem::CalibrationResult result;
  if (sector) {
    // The round bed: the sphere kn searched a decade either side of the case's
    // bed.sphere_normal_stiffness (the initial guess), ks/kn over the case's ratio range.
    dem::SectorCompressionParams& compression = *sector_compression;
    compression.bed.settings.n_threads = options.common.threads;
    const double kn = compression.bed.material.normal_stiffness_N_per_m;
    const dem::StiffnessSearch search{0.1 * kn,
                                      10.0 * kn,
                                      params.fit_shear_stiffness,
                                      params.shear_ratio_min,
                                      params.shear_ratio_max,
                                      params.n_search_steps,
                                      params.n_rounds};
    result = dem::calibrate_sector_stiffness(compression, search, measured, shown);
  } else {
    result = dem::calibrate_stiffness(params, measured, shown);
  }
  progress.finish();

  io::write_compression_csv(folder.track("compression_fitted.csv"), result.fitted_curve);
  // A sector's stiffnesses are the spheres' [N/m] (the result's fields hold them).
  const std::string unit = sector ? "N_per_m" : "N_per_m2";
  nlohmann::json report = {
      {"normal_stiffness_" + unit, result.normal_stiffness_N_per_m2},
      {"shear_stiffness_" + unit, result.shear_stiffness_N_per_m2},
      {"shear_to_normal_ratio", result.shear_stiffness_N_per_m2 / result.normal_stiffness_N_per_m2},
      {"rms_error_MPa", result.rms_error_Pa * 1e-6},
      {"relative_rms_error", result.relative_rms_error},
      {"simulations", result.n_simulations},
      {"measured_file", options.measured_file},
      {"measured_points", measured.size()},
      {"fitted_curve", "compression_fitted.csv"}};
  report["geometry"] = loaded.spec.bed.geometry;
  io::write_file_atomically(folder.track("calibration.json"), report.dump(2) + "\n");
  if (!options.common.quiet)
    fmt::print(
        "fitted kn = {:.4g} {}, ks = {:.4g} {} (ks/kn = {:.3f}); rms error {:.4f} MPa "
        "({:.2f} % of the measured stresses), {} simulations; wrote {}\n",
        result.normal_stiffness_N_per_m2, sector ? "N/m" : "N/m^2", result.shear_stiffness_N_per_m2,
        sector ? "N/m" : "N/m^2",
        result.shear_stiffness_N_per_m2 / result.normal_stiffness_N_per_m2,
        result.rms_error_Pa * 1e-6, 100.0 * result.relative_rms_error, result.n_simulations,
        (out / "calibration.json").string());
  run_python_tool_into(folder, "plots/plot_compression.py",
                       {(out / "compression_fitted.csv").string(), "--measured",
                        options.measured_file, "--out", out.string()});
  return 0;
}

}  // namespace

Command register_compress(CLI::App& parent) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = parent.add_subcommand(
      "compress", "DEM: confined uniaxial compression of the bed in a rigid cylinder");
  add_common_options(*command, *options, true);
  command->footer("Keys: compression.* and bed.* (hgmf show-default).");
  return {command, [options]() { return run_compress(*options); }};
}

Command register_calibrate(CLI::App& parent) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* command = parent.add_subcommand(
      "calibrate",
      "DEM: fit kn and ks to a measured confined-compression curve (with bed.geometry = "
      "\"sector\" the spheres' kn and ks, in N/m)");
  add_common_options(*command, options->common, true);
  command
      ->add_option("--measured", options->measured_file,
                   "CSV with columns axial_strain,axial_stress_MPa")
      ->required();
  command->footer("Keys: compression.* (search ranges) and bed.* (hgmf show-default).");
  return {command, [options]() { return run_calibrate(*options); }};
}

}  // namespace hgmf::app
