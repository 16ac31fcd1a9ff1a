// The 3D DEM reference bench, the sphere engine against LAMMPS (bench/README.md):
//   build/bench/dem_bench3d [--threads N] [--steps K] [--lammps-data FILE] [--final-state FILE]
// 10,000 equal spheres (0.3125 mm, 2600 kg/m^3) packed dense in a closed box 7.5 x 7.5 mm
// across (sphere_reference_bed.hpp); contact kn 5e4 N/m, kt 2e4 N/m (the body values are
// twice that, two bodies in series), friction 0.15 (spheres and walls), normal viscous
// damping ratio 0.2, no local damping, gravity 9.81 m/s^2 along -y, the top wall moving down
// at 0.01 m/s, dt = 1.6e-7 s, Verlet skin 5e-5 m.  Prints the bed's figures, the
// particle-steps per second, the peak memory per particle, the forces on the top and
// bottom walls and the kinetic energy at the end (bench/lammps/run3d.sh compares them with
// LAMMPS's), and the LAMMPS variables that give LAMMPS the same physics (`lammps_vars`);
// the last line is `particle_steps_per_s <value>`.  Without --threads it measures 1 and 2
// threads.  --lammps-data writes the initial state as a LAMMPS data file; --final-state
// every sphere's final position, velocity and angular velocity (by id, exact hexadecimal
// floats), so that two builds can be compared bit for bit.
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "core/openmp_wait_policy.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "sphere_reference_bed.hpp"

namespace {

using namespace hgmf;
using namespace hgmf::dem;

constexpr double contact_normal_stiffness = 5e4;  // [N/m], the contact's (series) value
constexpr double contact_shear_stiffness = 2e4;   // [N/m]
constexpr double friction = 0.15;
constexpr double density = 2600.0;
constexpr double damping_ratio = 0.2;
constexpr double time_step = 1.6e-7;  // [s], 0.18 sqrt(m / kn), as the 2D bench's 0.18
constexpr double skin = 5e-5;         // [m], 0.16 of the diameter, as in 2D; LAMMPS the same
constexpr double top_speed = 0.01;    // [m/s]
constexpr double gravity = 9.81;      // [m/s^2]

/// The bench system: the bed in its box of six plane walls, the top one last (moving down
/// at top_speed_m_per_s from the first step on; LAMMPS: a region moving from time 0).
struct BenchSystem {
  SphereSystem system;
  std::size_t bottom = 0;
  std::size_t top = 0;
};

BenchSystem make_system(const bench::SphereReferenceBed& bed,
                        const bench::SphereReferenceBedParams& params, const double sphere_friction,
                        const DampingParams& damping, const Vec3 gravity_m_per_s2,
                        const double top_speed_m_per_s) {
  // The bench's own parameters, the same as LAMMPS's input (not the case's).
  SphereSettings settings;
  settings.damping = damping;
  settings.gravity_m_per_s2 = gravity_m_per_s2;
  settings.time_step_s = time_step;
  settings.neighbour_skin_m = skin;
  BenchSystem bench_system{SphereSystem(settings)};
  SphereSystem& system = bench_system.system;
  // Two bodies in series make the contact's stiffness: each body gets twice it.  Young's
  // modulus and Poisson's ratio only satisfy the material checks (the linear law is used).
  const MaterialIndex m =
      system.add_material({2.0 * contact_normal_stiffness, 2.0 * contact_shear_stiffness,
                           sphere_friction, density, 1e9, 0.25});
  const SphereWallMaterial wall{2.0 * contact_normal_stiffness, 2.0 * contact_shear_stiffness,
                                sphere_friction, 1e9, 0.25};
  const double w = params.width_m;
  const double h = params.height_m();
  (void)system.add_wall(make_plane_wall({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, wall));
  (void)system.add_wall(make_plane_wall({w, 0.0, 0.0}, {-1.0, 0.0, 0.0}, wall));
  (void)system.add_wall(make_plane_wall({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, wall));
  (void)system.add_wall(make_plane_wall({0.0, 0.0, w}, {0.0, 0.0, -1.0}, wall));
  bench_system.bottom = system.add_wall(make_plane_wall({0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, wall));
  PlaneWall top = make_plane_wall({0.0, h, 0.0}, {0.0, -1.0, 0.0}, wall);
  top.velocity_m_per_s = {0.0, -top_speed_m_per_s, 0.0};
  bench_system.top = system.add_wall(top);
  for (const Vec3 centre : bed.centres_m) system.add_sphere(centre, bed.radius_m, m);
  return bench_system;
}

/// Mean unbalanced force over the mean contact force (as DemSystem::settling_ratio).
double settling_ratio(const SphereSystem& system) {
  double unbalanced = 0.0;
  for (const Vec3 force : system.spheres().force_N) unbalanced += norm(force);
  double contact = 0.0;
  std::size_t n_contacts = 0;
  const SpherePairList& pairs = system.pair_contacts();
  for (std::size_t e = 0; e < pairs.n_entries(); ++e) {
    if (pairs.normal_force_N[e] > 0.0) {
      contact += norm(pairs.force_N[e]);
      ++n_contacts;
    }
  }
  if (n_contacts == 0) return std::numeric_limits<double>::infinity();
  return (unbalanced / static_cast<double>(system.spheres().size())) /
         (contact / static_cast<double>(n_contacts));
}

/// The geometric packing is jammed but not in force balance.  As in 2D it finds its balance
/// in the closed box, frictionless (no shear history is left that LAMMPS could not be
/// given), without gravity and with PFC local damping, until the settling ratio is below
/// 1e-3; the bench then starts from these positions at rest in both codes.  Returns the
/// steps taken.
std::size_t relax_bed(bench::SphereReferenceBed& bed, const bench::SphereReferenceBedParams& params,
                      const int n_threads) {
  BenchSystem relaxing =
      make_system(bed, params, 0.0, DampingParams{0.7, damping_ratio, 0.0, false}, {}, 0.0);
  relaxing.system.set_n_threads(n_threads);
  std::size_t steps = 0;
  const std::size_t chunk = 200;
  do {
    relaxing.system.step(chunk);
    steps += chunk;
  } while (settling_ratio(relaxing.system) > 1e-3 && steps < 20000);
  const SphereStore& s = relaxing.system.spheres();
  for (std::size_t k = 0; k < s.size(); ++k) bed.centres_m[s.id[k]] = s.position_m[k];
  return steps;
}

std::string cache_tag(const bench::SphereReferenceBedParams& params) {
  return fmt::format("hgmf-dem-bench3d-bed v1 {} {:.17g} {:.17g} {:.17g} {} {}", params.n_spheres,
                     params.diameter_m, params.width_m, params.solid_fraction, params.seed,
                     params.n_sweeps);
}

/// The relaxed bed, from the cache beside the executable or made (and then cached).
bench::SphereReferenceBed relaxed_bed(const bench::SphereReferenceBedParams& params,
                                      const std::string& cache_path, const int n_threads,
                                      std::string& how) {
  bench::SphereReferenceBed bed{std::vector<Vec3>(params.n_spheres), 0.5 * params.diameter_m};
  std::vector<double> rows(3 * params.n_spheres);
  if (bench::read_cached_rows(cache_path, cache_tag(params), rows)) {
    for (std::size_t k = 0; k < params.n_spheres; ++k) {
      bed.centres_m[k] = {rows[3 * k], rows[3 * k + 1], rows[3 * k + 2]};
    }
    how = fmt::format("bed read from {}", cache_path);
    return bed;
  }
  const auto start = std::chrono::steady_clock::now();
  bed = bench::make_sphere_reference_bed(params);
  const std::size_t steps = relax_bed(bed, params, n_threads);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  for (std::size_t k = 0; k < params.n_spheres; ++k) {
    rows[3 * k] = bed.centres_m[k].x;
    rows[3 * k + 1] = bed.centres_m[k].y;
    rows[3 * k + 2] = bed.centres_m[k].z;
  }
  bench::write_cached_rows(cache_path, cache_tag(params), 3, rows);
  how = fmt::format("bed packed and relaxed ({} steps) in {:.1f} s", steps, elapsed.count());
  return bed;
}

void write_lammps_data(const std::string& path, const SphereStore& spheres,
                       const bench::SphereReferenceBedParams& params) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    fmt::print(stderr, "cannot write {}\n", path);
    std::exit(2);
  }
  fmt::print(file, "hgmf dem_bench3d reference bed (SI units, 3D)\n\n");
  fmt::print(file, "{} atoms\n1 atom types\n\n", spheres.size());
  // A little room outside the walls (the box is not periodic; the walls are fixes).
  fmt::print(file, "{:.10g} {:.10g} xlo xhi\n", -1e-3, params.width_m + 1e-3);
  fmt::print(file, "{:.10g} {:.10g} ylo yhi\n", -1e-3, params.height_m() + 1e-3);
  fmt::print(file, "{:.10g} {:.10g} zlo zhi\n\nAtoms # sphere\n\n", -1e-3, params.width_m + 1e-3);
  // id type diameter density x y z; LAMMPS's mass is then (4/3) pi r^3 rho, as ours.
  for (std::size_t id = 0; id < spheres.size(); ++id) {
    const std::size_t k = spheres.index_of_id[id];
    const Vec3 x = spheres.position_m[k];
    fmt::print(file, "{} 1 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", id + 1,
               2.0 * spheres.radius_m[k], density, x.x, x.y, x.z);
  }
  // id vx vy vz wx wy wz: the velocities the bench starts with (at rest).
  fmt::print(file, "\nVelocities\n\n");
  for (std::size_t id = 0; id < spheres.size(); ++id) {
    const std::size_t k = spheres.index_of_id[id];
    const Vec3 v = spheres.velocity_m_per_s[k];
    const Vec3 w = spheres.angular_velocity_rad_per_s[k];
    fmt::print(file, "{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", id + 1, v.x, v.y, v.z,
               w.x, w.y, w.z);
  }
  std::fclose(file);
}

void write_final_state(const std::string& path, const SphereStore& spheres) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    fmt::print(stderr, "cannot write {}\n", path);
    std::exit(2);
  }
  for (std::size_t id = 0; id < spheres.size(); ++id) {
    const std::size_t k = spheres.index_of_id[id];
    const Vec3 x = spheres.position_m[k];
    const Vec3 v = spheres.velocity_m_per_s[k];
    const Vec3 w = spheres.angular_velocity_rad_per_s[k];
    std::fprintf(file, "%a %a %a %a %a %a %a %a %a\n", x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z);
  }
  std::fclose(file);
}

/// LAMMPS's gran/hooke/history normal dashpot is gamma_n times the effective mass, ours
/// 2 zeta sqrt(kn m_eff): gamma_n = 2 zeta sqrt(kn / m_eff), with m_eff = m/2 for two equal
/// spheres and m against a wall (LAMMPS takes a wall's mass as infinite, as we do).  [1/s]
double lammps_gamma_n(const double effective_mass_kg) {
  return 2.0 * damping_ratio * std::sqrt(contact_normal_stiffness / effective_mass_kg);
}

/// Kinetic energy of translation and of rotation [J] (LAMMPS's ke and erotate/sphere).
struct KineticEnergy {
  double translation_J = 0.0;
  double rotation_J = 0.0;
};
KineticEnergy kinetic_energy(const SphereStore& s) {
  KineticEnergy energy;
  for (std::size_t k = 0; k < s.size(); ++k) {
    energy.translation_J += 0.5 * s.mass_kg[k] * norm2(s.velocity_m_per_s[k]);
    energy.rotation_J += 0.5 / s.inv_inertia_per_kg_m2[k] * norm2(s.angular_velocity_rad_per_s[k]);
  }
  return energy;
}

}  // namespace

int main(int argc, char** argv) {
  hgmf::restart_with_passive_openmp_wait(argv);  // as hgmf does (core/openmp_wait_policy.hpp)
  const std::optional<bench::BenchOptions> options =
      bench::parse_bench_options(argc, argv, "dem_bench3d");
  if (!options) return 2;
  bench::print_openmp_wait_policy();
  const double rss_at_start = bench::peak_rss_kB();
  const bench::SphereReferenceBedParams params;
  std::string how;
  const bench::SphereReferenceBed bed =
      relaxed_bed(params, bench::beside_executable(argv[0], "dem_bench3d_bed.cache"),
                  options->threads > 0 ? options->threads : 2, how);

  // LAMMPS has no local damping and lets the dashpot pull (no limit_damping): the same here.
  BenchSystem bench_system =
      make_system(bed, params, friction, DampingParams{0.0, damping_ratio, 0.0, false},
                  {0.0, -gravity, 0.0}, top_speed);
  SphereSystem& system = bench_system.system;
  const std::size_t top = bench_system.top;
  const std::size_t bottom = bench_system.bottom;
  if (!options->lammps_data.empty()) {
    write_lammps_data(options->lammps_data, system.spheres(), params);
  }
  const double w = params.width_m;
  const double h = params.height_m();
  const auto n = static_cast<double>(bed.centres_m.size());
  const double sphere_mass = sphere_mass_kg(density, bed.radius_m);
  fmt::print("dem_bench3d: {} spheres of {:.4g} mm, box {:.2f} x {:.3f} x {:.2f} mm, {}\n",
             bed.centres_m.size(), 2e3 * bed.radius_m, 1e3 * w, 1e3 * h, 1e3 * w, how);
  fmt::print(
      "kn {:.3g} N/m, kt {:.3g} N/m per contact, mu {}, damping ratio {}, dt {:.3g} s, "
      "skin {:.3g} m, top wall {} m/s, {} steps\n",
      contact_normal_stiffness, contact_shear_stiffness, friction, damping_ratio, time_step, skin,
      top_speed, options->steps);
  // The same numbers for LAMMPS (bench/lammps/in.bench3d reads them as variables).
  fmt::print(
      "lammps_vars -var kn {:.17g} -var kt {:.17g} -var mu {:.17g} -var gamman {:.17g} "
      "-var gamman_wall {:.17g} -var dt {:.17g} -var skin {:.17g} -var gravity {:.17g} "
      "-var width {:.17g} -var top {:.17g} -var top_speed {:.17g}\n",
      contact_normal_stiffness, contact_shear_stiffness, friction,
      lammps_gamma_n(0.5 * sphere_mass), lammps_gamma_n(sphere_mass), time_step, skin, gravity, w,
      h, top_speed);

  const double last = bench::time_thread_counts(
      {[&](const int count) { system.set_n_threads(count); },
       [&](const std::size_t count) { system.step(count); }, bed.centres_m.size()},
      *options);

  std::size_t touching = 0;
  double mean_overlap = 0.0;
  const SpherePairList& pairs = system.pair_contacts();
  for (std::size_t e = 0; e < pairs.n_entries(); ++e) {
    if (pairs.normal_force_N[e] > 0.0) {
      ++touching;
      const SphereStore& s = system.spheres();
      mean_overlap +=
          2.0 * bed.radius_m - norm(s.position_m[pairs.partner[e]] - s.position_m[pairs.owner[e]]);
    }
  }
  mean_overlap /= static_cast<double>(std::max<std::size_t>(touching, 1));
  const double solid_fraction = n * pi / 6.0 * std::pow(2.0 * bed.radius_m, 3) / (w * w * h);
  fmt::print(
      "solid fraction {:.4f}, contacts per particle {:.2f} ({:.2f} listed pairs per particle), "
      "mean overlap {:.3g} of the diameter, list builds {}, settling ratio {:.3g}\n",
      solid_fraction, 2.0 * static_cast<double>(touching) / n,
      static_cast<double>(pairs.n_entries()) / n, mean_overlap / (2.0 * bed.radius_m),
      system.n_list_builds(), settling_ratio(system));
  bench::print_peak_memory(rss_at_start, bed.centres_m.size());
  // What the physics check compares (run3d.sh): the spheres' push on the top wall (up) and
  // on the bottom (down) in the last step [N], and the kinetic energy [J].
  const KineticEnergy energy = kinetic_energy(system.spheres());
  fmt::print("steps_done {}\n", static_cast<std::size_t>(std::lround(system.time_s() / time_step)));
  fmt::print("top_wall_force_N {:.9g}\n", system.walls()[top].force_N.y);
  fmt::print("bottom_wall_force_N {:.9g}\n", -system.walls()[bottom].force_N.y);
  fmt::print("kinetic_energy_J {:.9g} (translation {:.9g}, rotation {:.9g})\n",
             energy.translation_J + energy.rotation_J, energy.translation_J, energy.rotation_J);
  if (!options->final_state.empty()) write_final_state(options->final_state, system.spheres());
  fmt::print("particle_steps_per_s {:.6g}\n", last);
  return 0;
}
