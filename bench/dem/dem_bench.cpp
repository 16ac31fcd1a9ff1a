// The DEM reference bench (bench/README.md, docs/outputs.md):
//   build/bench/dem_bench [--threads N] [--steps K] [--lammps-data FILE]
// 28,800 disks (0.2925 / 0.3125 / 0.35 mm, 1:2:1, 2600 kg/m^3) packed dense in a 60 mm wide
// box about 44 mm high; contact kn 2.5e8 N/m, ks 1e8 N/m (per metre of depth: the body
// values are twice that, two bodies in series), friction 0.15, normal viscous damping
// ratio 0.2, gravity, the top wall moving down at 0.01 m/s, dt = 1.6e-7 s.  Prints the
// bed's figures, the particle-steps per second and the peak memory per particle; the last
// line is `particle_steps_per_s <value>`.  Without --threads it measures 1 and 2 threads.
// --lammps-data writes the initial state as a LAMMPS data file (bench/lammps/run.sh);
// --final-state writes every disk's final position, velocity and spin (by id, exact
// hexadecimal floats), so that two builds can be compared bit for bit.
#include <fmt/core.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "core/constants.hpp"
#include "core/openmp_wait_policy.hpp"
#include "dem/dem_system.hpp"
#include "reference_bed.hpp"

namespace {

using namespace hgmf;
using namespace hgmf::dem;

constexpr double contact_normal_stiffness = 2.5e8;  // [N/m per m depth]
constexpr double contact_shear_stiffness = 1e8;
constexpr double friction = 0.15;
constexpr double density = 2600.0;
constexpr double damping_ratio = 0.2;
constexpr double time_step = 1.6e-7;
constexpr double skin = 5e-5;  // [m], 0.16 of the mean diameter; LAMMPS gets the same
constexpr double top_speed = 0.01;
constexpr double gravity = 9.81;  // [m/s^2], as in bench/lammps/in.bench

void write_lammps_data(const std::string& path, const bench::ReferenceBed& bed,
                       const bench::ReferenceBedParams& params) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    fmt::print(stderr, "cannot write {}\n", path);
    std::exit(2);
  }
  fmt::print(file, "hgmf dem_bench reference bed (SI units, 2D, per metre of depth)\n\n");
  fmt::print(file, "{} atoms\n1 atom types\n\n", bed.centres_m.size());
  // A little room outside the walls; z is the periodic unit slab of a 2D run.
  fmt::print(file, "{:.10g} {:.10g} xlo xhi\n", -1e-3, params.width_m + 1e-3);
  fmt::print(file, "{:.10g} {:.10g} ylo yhi\n", -1e-3, params.height_m + 2e-3);
  fmt::print(file, "-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n");
  for (std::size_t k = 0; k < bed.centres_m.size(); ++k) {
    // id type diameter density x y z; the density is reset by `set density/disc`.
    fmt::print(file, "{} 1 {:.17g} {:.17g} {:.17g} {:.17g} 0\n", k + 1, 2.0 * bed.radii_m[k],
               density, bed.centres_m[k].x, bed.centres_m[k].y);
  }
  std::fclose(file);
}

/// The bench system: the reference bed in its box, the top wall moving down.
struct BenchSystem {
  DemSystem system;
  WallId top;
};

BenchSystem make_system(const bench::ReferenceBed& bed, const bench::ReferenceBedParams& params,
                        const double particle_friction, const DampingParams& damping) {
  // The bench's own parameters, the same as LAMMPS's input (not the case's).
  DemSettings settings;
  settings.damping = damping;
  settings.gravity_m_per_s2 = {0.0, -gravity};
  settings.time_step_s = time_step;
  settings.neighbour_skin_m = skin;
  BenchSystem bench_system{DemSystem(settings), 0};
  DemSystem& system = bench_system.system;
  Material material;
  material.normal_stiffness_N_per_m2 = 2.0 * contact_normal_stiffness;  // two in series
  material.shear_stiffness_N_per_m2 = 2.0 * contact_shear_stiffness;
  material.friction = particle_friction;
  material.density_kg_per_m3 = density;
  const MaterialIndex m = system.add_material(material);
  WallMaterial wall_material;
  wall_material.normal_stiffness_N_per_m2 = 2.0 * contact_normal_stiffness;
  wall_material.shear_stiffness_N_per_m2 = 2.0 * contact_shear_stiffness;
  wall_material.friction = particle_friction;
  const double w = params.width_m;
  const double h = params.height_m;
  system.add_wall(make_segment_wall({-1e-3, 0.0}, {w + 1e-3, 0.0}, wall_material));
  system.add_wall(make_segment_wall({0.0, -1e-3}, {0.0, h + 1e-3}, wall_material));
  system.add_wall(make_segment_wall({w, -1e-3}, {w, h + 1e-3}, wall_material));
  bench_system.top = system.add_wall(make_segment_wall({-1e-3, h}, {w + 1e-3, h}, wall_material));
  for (std::size_t k = 0; k < bed.centres_m.size(); ++k) {
    system.add_particle(bed.centres_m[k], bed.radii_m[k], m);
  }
  return bench_system;
}

/// The geometric packing is jammed but not in force balance.  Let it find its balance in
/// the closed box, frictionless (so no shear history is left that LAMMPS could not be
/// handed) and with PFC local damping, until the settling ratio is below 1e-3; the bench
/// then starts from these positions at rest in both codes.  Returns the steps taken.
std::size_t relax_bed(bench::ReferenceBed& bed, const bench::ReferenceBedParams& params,
                      const int n_threads) {
  BenchSystem relaxing =
      make_system(bed, params, 0.0, DampingParams{0.7, damping_ratio, 0.0, false});
  relaxing.system.set_n_threads(n_threads);
  relaxing.system.set_gravity({});
  std::size_t steps = 0;
  const std::size_t chunk = 200;
  do {
    relaxing.system.step(chunk);
    steps += chunk;
  } while (relaxing.system.settling_ratio() > 1e-3 && steps < 20000);
  const ParticleStore& p = relaxing.system.particles();
  for (std::size_t k = 0; k < p.size(); ++k) bed.centres_m[p.id[k]] = p.position_m[k];
  return steps;
}

/// The cache's tag: what the relaxed bed was made from (bench_common.hpp).
std::string cache_tag(const bench::ReferenceBedParams& params) {
  return fmt::format("hgmf-dem-bench-bed v1 {} {:.17g} {:.17g} {} {}", params.n_particles,
                     params.width_m, params.height_m, params.seed, params.n_sweeps);
}

bool read_cached_bed(const std::string& path, const bench::ReferenceBedParams& params,
                     bench::ReferenceBed& bed) {
  std::vector<double> rows(3 * bed.centres_m.size());
  if (!bench::read_cached_rows(path, cache_tag(params), rows)) return false;
  for (std::size_t k = 0; k < bed.centres_m.size(); ++k) {
    bed.centres_m[k] = {rows[3 * k], rows[3 * k + 1]};
    bed.radii_m[k] = rows[3 * k + 2];
  }
  return true;
}

void write_cached_bed(const std::string& path, const bench::ReferenceBedParams& params,
                      const bench::ReferenceBed& bed) {
  std::vector<double> rows;
  for (std::size_t k = 0; k < bed.centres_m.size(); ++k) {
    rows.insert(rows.end(), {bed.centres_m[k].x, bed.centres_m[k].y, bed.radii_m[k]});
  }
  bench::write_cached_rows(path, cache_tag(params), 3, rows);
}

void write_final_state(const std::string& path, const ParticleStore& particles) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    fmt::print(stderr, "cannot write {}\n", path);
    std::exit(2);
  }
  for (std::size_t id = 0; id < particles.size(); ++id) {
    const std::size_t k = particles.index_of_id[id];
    std::fprintf(file, "%a %a %a %a %a\n", particles.position_m[k].x, particles.position_m[k].y,
                 particles.velocity_m_per_s[k].x, particles.velocity_m_per_s[k].y,
                 particles.spin_rad_per_s[k]);
  }
  std::fclose(file);
}

}  // namespace

int main(int argc, char** argv) {
  hgmf::restart_with_passive_openmp_wait(argv);  // as hgmf does (core/openmp_wait_policy.hpp)
  const std::optional<bench::BenchOptions> options =
      bench::parse_bench_options(argc, argv, "dem_bench");
  if (!options) return 2;
  const int threads = options->threads;
  const std::size_t steps = options->steps;
  bench::print_openmp_wait_policy();
  const double rss_at_start = bench::peak_rss_kB();
  const bench::ReferenceBedParams params;
  const std::string cache_path = bench::beside_executable(argv[0], "dem_bench_bed.cache");
  bench::ReferenceBed relaxed{std::vector<Vec2>(params.n_particles),
                              std::vector<double>(params.n_particles)};
  const auto build_start = std::chrono::steady_clock::now();
  std::size_t relax_steps = 0;
  const bool cached = read_cached_bed(cache_path, params, relaxed);
  if (!cached) {
    relaxed = bench::make_reference_bed(params);
    relax_steps = relax_bed(relaxed, params, threads > 0 ? threads : 2);
    write_cached_bed(cache_path, params, relaxed);
  }
  const std::chrono::duration<double> build_time = std::chrono::steady_clock::now() - build_start;
  if (!options->lammps_data.empty()) write_lammps_data(options->lammps_data, relaxed, params);

  // LAMMPS has no local damping and lets the dashpot pull (no limit_damping): the same here.
  BenchSystem bench_system =
      make_system(relaxed, params, friction, DampingParams{0.0, damping_ratio, 0.0, false});
  DemSystem& system = bench_system.system;
  const WallId top_id = bench_system.top;
  system.wall(top_id).drive = WallDrive::velocity;
  system.wall(top_id).velocity_m_per_s = {0.0, -top_speed};
  const double w = params.width_m;
  const double h = params.height_m;
  double solid_area = 0.0;
  for (const double r : relaxed.radii_m) solid_area += pi * r * r;
  system.step(1);
  std::size_t contacts = 0;
  for (const double f : system.pair_contacts().normal_force_N_per_m) contacts += f > 0.0;
  const double n = static_cast<double>(relaxed.centres_m.size());
  fmt::print("dem_bench: {} disks, box {:.1f} x {:.1f} mm, {}\n", relaxed.centres_m.size(), 1e3 * w,
             1e3 * h,
             cached ? fmt::format("bed read from {}", cache_path)
                    : fmt::format("bed packed and relaxed ({} steps) in {:.1f} s", relax_steps,
                                  build_time.count()));
  fmt::print(
      "porosity {:.4f}, contacts per particle {:.2f} ({:.2f} listed pairs per particle, at most "
      "{} per particle), mean vertical stress on top {:.2f} MPa\n",
      1.0 - solid_area / (w * h), 2.0 * static_cast<double>(contacts) / n,
      static_cast<double>(system.pair_contacts().n_entries()) / n,
      system.pair_contacts().slots_per_particle,
      1e-6 * system.wall(top_id).pushing_force_N_per_m({0.0, -1.0}) / w);
  fmt::print(
      "kn {:.3g} N/m, ks {:.3g} N/m per contact, mu {}, damping ratio {}, dt {:.3g} s, "
      "skin {:.3g} m, {} steps\n",
      contact_normal_stiffness, contact_shear_stiffness, friction, damping_ratio, time_step, skin,
      steps);
  const double last = bench::time_thread_counts(
      {[&](const int count) { system.set_n_threads(count); },
       [&](const std::size_t count) { system.step(count); }, relaxed.centres_m.size()},
      *options);
  fmt::print("list builds {}, settling ratio {:.3g}, top wall stress {:.2f} MPa\n",
             system.n_list_builds(), system.settling_ratio(),
             1e-6 * system.wall(top_id).pushing_force_N_per_m({0.0, -1.0}) / w);
  bench::print_peak_memory(rss_at_start, relaxed.centres_m.size());
  if (!options->final_state.empty()) write_final_state(options->final_state, system.particles());
  fmt::print("particle_steps_per_s {:.6g}\n", last);
  return 0;
}
