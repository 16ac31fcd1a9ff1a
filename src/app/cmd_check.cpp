// `hgmf check [CASE]`: validate a case (every check any command makes) and print it
// resolved, every key in SI, after the estimated size of its beds and the commands that
// refuse it (or, with --json, the case or the error as JSON).
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "app/command.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/dem_system.hpp"
#include "io/case_json.hpp"
#include "io/case_writer.hpp"

namespace hgmf::app {
namespace {

/// The refusals as TOML comments, one line each.
std::string refusal_lines(const std::vector<io::CommandRefusal>& refusals) {
  std::string lines;
  for (const io::CommandRefusal& refusal : refusals)
    lines +=
        fmt::format("# hgmf {} refuses this case: {}\n", refusal.commands, refusal.error.what());
  return lines;
}

/// bed.geometry = "sector": the round bed's sphere counts and memory (none in a chamber that
/// cannot hold the sector).
std::string sector_estimates(const io::LoadedCase& loaded) {
  if (loaded.spec.bed.geometry != "sector") return {};
  const io::ResolvedCase& resolved = loaded.resolved;
  const std::string chamber =
      resolved.run_sector_refusal
          ? std::string()
          : fmt::format(
                "about {:.0f} spheres and {:.0f} MB in the run's chamber (bed.height; "
                "bed.generation {}); ",
                resolved.sector_chamber_estimate.n_spheres,
                resolved.sector_chamber_estimate.memory_bytes * 1e-6,
                loaded.spec.bed.generation == "lattice"
                    ? "lattice: its sites"
                    : "under_compaction: at bed.sphere_target_porosity");
  return fmt::format(
      "# sector bed ({:.4g} deg, axis closed by {}): {}hgmf compress: {:.0f} spheres, about "
      "{:.0f} MB; hgmf pressure-test: {:.0f} spheres, about {:.0f} MB\n",
      loaded.spec.bed.sector_angle_rad * 180.0 / pi,
      loaded.spec.bed.sector_axis == "core" ? "periodic faces and a core" : "mirror planes",
      chamber, resolved.sector_compression_estimate.n_spheres,
      resolved.sector_compression_estimate.memory_bytes * 1e-6,
      resolved.sector_pressure_test_estimate.n_spheres,
      resolved.sector_pressure_test_estimate.memory_bytes * 1e-6);
}

/// The beds the commands would make, as TOML comments: their particle counts and memory.
std::string bed_estimates(const io::LoadedCase& loaded) {
  const io::ResolvedCase& resolved = loaded.resolved;
  const auto memory = [](const double n_particles) {
    return n_particles * dem::estimated_bytes_per_particle() * 1e-6;
  };
  const double run_particles = static_cast<double>(resolved.bed_estimate.n_particles);
  const double compression = static_cast<double>(resolved.compression.box.bed.n_particles);
  const double pressure = static_cast<double>(resolved.pressure_test.box.bed.n_particles);
  const std::string run_bed =
      resolved.run_sector_refusal
          ? std::string("# bed of hgmf run: none (hgmf run refuses the sector, below)\n")
          : fmt::format(
                "# bed of hgmf run: about {:.0f} particles in the {} section, about {:.0f} MB "
                "of memory (bed.max_particles = {})\n",
                run_particles,
                loaded.spec.bed.geometry == "sector" ? "sphere sector" : loaded.spec.bed.slice,
                resolved.bed_estimate.memory_bytes * 1e-6, loaded.spec.bed.max_particles);
  return run_bed +
         fmt::format(
             "# beds of hgmf compress / calibrate: {:.0f} particles, about {:.0f} MB; "
             "pressure-test: "
             "{:.0f} particles, about {:.0f} MB\n",
             compression, memory(compression), pressure, memory(pressure)) +
         sector_estimates(loaded) + refusal_lines(io::command_refusals(resolved));
}

}  // namespace

Command register_check(CLI::App& parent) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = parent.add_subcommand(
      "check",
      "validate a case file (every check of every command) and print it fully resolved, "
      "defaults filled in, SI units, with the particle count and memory of its beds");
  add_common_options(*command, *options, false);
  command->get_option("--quiet")->description(
      "print nothing but errors (the exit status says whether the case is valid)");
  auto json = std::make_shared<bool>(false);
  command->add_flag("--json", *json,
                    "print the resolved case (every key: value in SI, unit, where it was set) "
                    "or the error as JSON on standard output");
  return {command, [options, json]() {
            if (*json) {
              try {
                const io::LoadedCase loaded = load_case(*options);
                if (!options->quiet) fmt::print("{}", io::case_json(loaded));
                return 0;
              } catch (const InputError& error) {
                fmt::print("{}", io::input_error_json(error));
                return 2;
              }
            }
            // load_case resolves the case: every check of every command has passed here but
            // those that refuse one command's bed (a sector too narrow for its chamber or
            // cylinder), which the case keeps as that command's refusal: the report names
            // them, and the commands that run the case are not held up by another's cylinder.
            const io::LoadedCase loaded = load_case(*options);
            // --quiet: only the exit status says that the case is valid (errors still print).
            if (options->quiet) return 0;
            fmt::print("# case: {}\n{}{}", loaded.label, bed_estimates(loaded),
                       io::resolved_case_toml(loaded.spec));
            return 0;
          }};
}

Command register_show_default(CLI::App& parent) {
  CLI::App* command = parent.add_subcommand(
      "show-default", "print the built-in default case (the conical part of the source study)");
  // Every command takes --quiet; show-default prints nothing but its result anyway.
  auto quiet = std::make_shared<bool>(false);
  command->add_flag("--quiet", *quiet, "accepted like every command's (the case is the output)");
  return {command, [quiet]() {
            fmt::print("{}", io::default_case_toml());
            return 0;
          }};
}

}  // namespace hgmf::app
