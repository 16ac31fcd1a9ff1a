// The coupled run's DEM step on the default case's bed (bench/README.md):
//   build/bench/stroke_dem_bench [--threads N] [--steps K] [--cache DIR]
// Takes the default case's generated bed from the bed cache folder DIR (default: the
// environment's HGMF_BENCH_CACHE, else build/bench/bed-cache beside this program; the
// user's own cache is never used), generating and storing it first when it is not there.
// Then starts the stroke as `hgmf run` does (the punch at the default simulated speed, the
// sheet's face copied into the bed's sheet wall before every step) and times K single steps
// of the bed as the concurrent scheme takes them between two records (step_for_loads, the
// last one a step), with no sheet solver in between.  Prints
// the milliseconds per step, the list builds and `stroke_dem_particle_steps_per_s X` last.
// Prints figures; asserts nothing.
#include <fmt/core.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/openmp_wait_policy.hpp"
#include "coupling/process_model.hpp"
#include "coupling/slice_bed.hpp"
#include "io/bed_cache.hpp"
#include "io/case_reader.hpp"

int main(int argc, char** argv) {
  hgmf::restart_with_passive_openmp_wait(argv);  // as hgmf does (core/openmp_wait_policy.hpp)
  int threads = 2;
  long steps = 2000;
  std::filesystem::path folder;
  if (const char* bench_cache = std::getenv("HGMF_BENCH_CACHE")) folder = bench_cache;
  if (folder.empty()) {
    folder = std::filesystem::canonical("/proc/self/exe").parent_path() / "bed-cache";
  }
  bool usable = argc % 2 == 1;  // options come in pairs
  for (int k = 1; usable && k + 1 < argc; k += 2) {
    const std::string argument = argv[k];
    if (argument == "--threads") {
      threads = std::atoi(argv[k + 1]);
    } else if (argument == "--steps") {
      steps = std::atol(argv[k + 1]);
    } else if (argument == "--cache") {
      folder = argv[k + 1];
    } else {
      usable = false;
    }
  }
  if (!usable || threads < 1 || steps < 1) {
    fmt::print(stderr, "usage: stroke_dem_bench [--threads N] [--steps K] [--cache DIR]\n");
    return 2;
  }
  const hgmf::io::LoadedCase loaded = hgmf::io::load_case(std::nullopt, {});
  hgmf::coupling::CoupledSpec spec = loaded.resolved.coupled;
  spec.n_threads = threads;
  std::filesystem::create_directories(folder);
  const hgmf::io::BedCache cache(folder);
  std::string note;
  std::optional<hgmf::coupling::BedState> bed = cache.find(spec, note);
  if (!bed) {
    fmt::print("bed: not in {} ({}); generating it (about a minute)\n", folder.string(),
               note.empty() ? "not stored" : note);
    bed = hgmf::coupling::generate_bed_state(spec);
    fmt::print("bed: {}\n", cache.store(spec, *bed));
  }
  const std::unique_ptr<hgmf::coupling::ProcessModel> model =
      hgmf::coupling::model_from_bed(spec, *bed);
  const hgmf::dem::DemSystem& dem = model->slice_bed().dem;
  model->bed->set_punch_speed(spec.process.simulated_punch_speed_m_per_s);
  model->bed->step(1);  // the first list build, outside the timing
  const std::size_t builds_before = dem.n_list_builds();
  const auto start = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) {
    hgmf::coupling::update_sheet_wall(*model, true);
    if (s + 1 < steps) {
      model->bed->step_for_loads(1);
    } else {
      model->bed->step(1);
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double particle_steps =
      static_cast<double>(dem.particles().size()) * static_cast<double>(steps);
  fmt::print("bed: {} particles, {} thread(s), {} steps of the stroke's start\n",
             dem.particles().size(), threads, steps);
  fmt::print("{:.3f} ms per step, {} list builds, {} wall entries\n",
             1e3 * seconds / static_cast<double>(steps), dem.n_list_builds() - builds_before,
             dem.wall_contacts().n_entries());
  fmt::print("stroke_dem_particle_steps_per_s {:.4g}\n", particle_steps / seconds);
  return 0;
}
