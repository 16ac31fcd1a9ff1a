// The bed of the default case (bench/README.md): build/bench/bed_bench [--seed S]
// [--threads N] [--set KEY=VALUE ...].  Builds the coupled model of the built-in default
// case (io::default_case with the overrides, the bed by multi-layer under-compaction,
// 27,954 particles) and prints the bed's figures: the porosity and its spread over height as
// the coupled run reports them (summary.json) and as the generation measures them (exact
// disk-band areas, BedReport, with each band's porosity), each stage's steps, list builds and
// seconds, and the generation's wall-clock time.  The last line is `bed_seconds <value>`.  Prints
// figures; asserts nothing.
#include <fmt/core.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/openmp_wait_policy.hpp"
#include "coupling/process_model.hpp"
#include "io/case_reader.hpp"

int main(int argc, char** argv) {
  hgmf::restart_with_passive_openmp_wait(argv);  // as hgmf does (core/openmp_wait_policy.hpp)
  std::vector<std::string> overrides;
  std::vector<std::string> knobs;  // NAME=VALUE: the generation's numerical knobs
  int threads = 2;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string argument = argv[k];
    if (argument == "--seed") {
      overrides.push_back(std::string("bed.seed=") + argv[k + 1]);
    } else if (argument == "--threads") {
      threads = std::atoi(argv[k + 1]);
    } else if (argument == "--set") {
      overrides.emplace_back(argv[k + 1]);
    } else if (argument == "--knob") {
      knobs.emplace_back(argv[k + 1]);
    } else {
      fmt::print(stderr,
                 "usage: bed_bench [--seed S] [--threads N] [--set KEY=VALUE ...] [--knob "
                 "NAME=VALUE ...]\n");
      return 2;
    }
  }
  const hgmf::io::LoadedCase loaded = hgmf::io::load_case(std::nullopt, overrides);
  hgmf::coupling::CoupledSpec spec = loaded.resolved.coupled;
  spec.n_threads = threads;
  hgmf::dem::BedGenerationParams& g = spec.bed.bed_generation;
  for (const std::string& knob : knobs) {
    const auto equals = knob.find('=');
    const std::string name = knob.substr(0, equals);
    const double value = equals == std::string::npos ? 0.0 : std::atof(knob.c_str() + equals + 1);
    if (name == "platen_speed") {
      g.platen_speed_m_per_s = value;
    } else if (name == "max_hold_periods") {
      g.max_hold_periods = value;
    } else if (name == "max_final_settle_periods") {
      g.max_final_settle_periods = value;
    } else if (name == "placement_solid_fraction") {
      g.placement_solid_fraction = value;
    } else {
      fmt::print(stderr, "bed_bench: unknown knob {}\n", name);
      return 2;
    }
    fmt::print("knob {} = {}\n", name, value);
  }
  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<hgmf::coupling::ProcessModel> model =
      hgmf::coupling::build_process_model(spec);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  fmt::print("bed: {} particles, seed {}, {} thread(s)\n",
             model->slice_bed().dem.particles().size(), spec.bed.bed_generation.seed, threads);
  fmt::print("porosity {:.4f}, spread over height {:.4f} (the coupled run's measure)\n",
             model->porosity, model->porosity_spread);
  if (model->bed_report) {
    const hgmf::dem::BedReport& report = *model->bed_report;
    fmt::print("porosity {:.5f}, spread {:.5f} over {} bands (the generation's measure)\n",
               report.porosity, report.porosity_spread, report.band_porosity.size());
    fmt::print("band porosities, bottom to top:");
    for (const double band : report.band_porosity) fmt::print(" {:.5f}", band);
    fmt::print("\n");
    double particle_steps = 0.0;  // the generation's work, whatever the machine's load
    for (const hgmf::dem::BedStageRecord& stage : report.stages)
      particle_steps += static_cast<double>(stage.n_particles) * static_cast<double>(stage.n_steps);
    fmt::print(
        "particle-steps {:.4g}, final settling ratio {:.3g}, weight carried by the walls {:.3f}\n",
        particle_steps, report.final_settling_ratio, report.weight_carried_fraction);
    for (const hgmf::dem::BedStageRecord& stage : report.stages) {
      fmt::print(
          "  layer {} {:<14} {:>6} particles {:>7} steps {:>5} builds {:>7.2f} s  ratio "
          "{:.3g}\n",
          stage.layer, hgmf::dem::stage_name(stage.kind), stage.n_particles, stage.n_steps,
          stage.n_list_builds, stage.seconds, stage.settling_ratio);
    }
  }
  fmt::print("steps {}, {}\n", model->settling_steps,
             model->bed_settled ? "settled" : "not settled");
  fmt::print("bed_seconds {:.2f}\n", elapsed.count());
  return 0;
}
