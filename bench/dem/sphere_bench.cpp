// The sphere engine's speed and memory (docs/dem.md, "The sphere engine"): a box of spheres
// (radii 0.13-0.15 mm, 2600 kg/m^3, body stiffnesses 1e5 / 4e4 N/m, friction 0.15, walls
// 0.3), poured under strong gravity (2e4 m/s^2, to be dense in few steps) with local
// damping 0.3 and dashpots 0.2, then timed over K steps.  A first bench of the 3D core, not
// the LAMMPS comparison (that needs the round bed's own geometry).
//   build/bench/sphere_bench [--side N] [--layers L] [--steps K] [--threads T]
// N x N spheres a layer, L layers (12 x 12 x 14 = 2016 by default).
#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "core/openmp_wait_policy.hpp"
#include "dem/random.hpp"
#include "dem/spheres/sphere_system.hpp"

namespace {

using namespace hgmf;
using namespace hgmf::dem;

double peak_rss_kB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss);
}

}  // namespace

int main(int argc, char** argv) {
  hgmf::restart_with_passive_openmp_wait(argv);  // as hgmf does (core/openmp_wait_policy.hpp)
  int side = 12;
  int layers = 14;
  std::size_t steps = 2000;
  int threads = 1;
  for (int k = 1; k < argc; ++k) {
    const std::string argument = argv[k];
    if (argument == "--side" && k + 1 < argc) {
      side = std::atoi(argv[++k]);
    } else if (argument == "--layers" && k + 1 < argc) {
      layers = std::atoi(argv[++k]);
    } else if (argument == "--steps" && k + 1 < argc) {
      steps = static_cast<std::size_t>(std::atol(argv[++k]));
    } else if (argument == "--threads" && k + 1 < argc) {
      threads = std::atoi(argv[++k]);
    } else {
      fmt::print(stderr, "usage: sphere_bench [--side N] [--layers L] [--steps K] [--threads T]\n");
      return 2;
    }
  }
  if (side < 1 || layers < 1 || steps < 1 || threads < 1) {
    fmt::print(stderr, "sphere_bench: every count must be at least 1\n");
    return 2;
  }
  const double rss_at_start = peak_rss_kB();
  SphereSettings settings;
  settings.damping = {0.3, 0.2, 0.2, true};
  settings.gravity_m_per_s2 = {0.0, -2e4, 0.0};
  settings.time_step_safety = 0.2;
  settings.neighbour_skin_m = 1.5e-5;
  settings.n_threads = threads;
  settings.min_spheres_for_threads = 0;
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material({1e5, 4e4, 0.15, 2600.0, 5e10, 0.25});
  const SphereWallMaterial wall{1e5, 4e4, 0.3, 5e10, 0.25};
  const double spacing = 3.1e-4;
  const double width = side * spacing;
  for (const Vec3 normal : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
    (void)system.add_wall(make_plane_wall({}, normal, wall));
    (void)system.add_wall(
        make_plane_wall(width * Vec3{1, 1, 1} + Vec3{0, layers * spacing, 0}, -normal, wall));
  }
  Random random(5);
  for (int j = 0; j < layers; ++j) {
    for (int k = 0; k < side; ++k) {
      for (int i = 0; i < side; ++i) {
        system.add_sphere(
            {spacing * (i + 0.5), spacing * (j + 0.5), spacing * (k + 0.5)},
            random.uniform(1.3e-4, 1.5e-4), m,
            {random.uniform(-0.1, 0.1), random.uniform(-0.1, 0.1), random.uniform(-0.1, 0.1)});
      }
    }
  }
  system.step(6000);  // the pour
  const std::size_t builds_before = system.n_list_builds();
  const auto start = std::chrono::steady_clock::now();
  system.step(steps);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t touching = 0;
  for (const double f : system.pair_contacts().normal_force_N) touching += f > 0.0;
  const auto n = static_cast<double>(system.spheres().size());
  fmt::print("spheres {}  pair entries {}  touching {}  list builds {}  threads {}\n",
             system.spheres().size(), system.pair_contacts().n_entries(), touching,
             system.n_list_builds() - builds_before, threads);
  fmt::print("ms_per_step {:.3f}\n", 1e3 * seconds / static_cast<double>(steps));
  fmt::print("us_per_sphere_step {:.4f}\n", 1e6 * seconds / static_cast<double>(steps) / n);
  fmt::print("peak_rss_growth_kB {:.0f}\n", peak_rss_kB() - rss_at_start);
  return 0;
}
