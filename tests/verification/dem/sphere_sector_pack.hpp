#pragma once
// A loaded pack in a periodic sector, shared by the sector's symmetry, determinism and
// resume tests: spheres of one radius in rings between a frictionless core
// (r_core = 2 d / Theta) and the chamber, on a flat bottom, layered in columns, each ring's
// chords 1e-5 d shorter than a diameter (the contacts across the faces are as loaded as the
// others) and the layers 1e-5 r closer, under gravity, with a random jiggle and a spin about
// the axis, all turned by alpha.
#include <cmath>

#include "dem/random.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem::sphere_testing {

inline constexpr double pack_radius_m = 1.5e-4;

struct SectorPackOptions {
  double alpha_rad = 0.0;  ///< the whole pack turned about the axis by this
  int n_threads = 1;
  double spin_about_axis_rad_per_s = 20.0;
  /// No local damping by default: the dashpots act along the contact, which a turn keeps.
  double local_damping = 0.0;
  LocalDampingFrame local_damping_frame = LocalDampingFrame::cartesian;
  /// A lid: a plane normal to the axis this far above the top layer, moving down at
  /// lid_speed (none when <= 0).
  double lid_gap_m = 0.0;
  double lid_speed_m_per_s = 0.0;
};

[[nodiscard]] inline SphereSystem sector_pack(const double theta,
                                              const SectorPackOptions& options = {}) {
  const double radius = pack_radius_m;
  const double d = 2.0 * radius;
  const double core = sector_core_radius_m(make_periodic_sector(theta), d);
  const double chamber = 3.2e-3;
  constexpr int n_layers = 5;
  SphereSettings settings = quiet_settings();
  settings.periodic_sector_rad = theta;
  settings.n_threads = options.n_threads;
  settings.min_spheres_for_threads = 0;
  settings.neighbour_skin_m = 1.5e-5;
  settings.damping = {options.local_damping, 0.2, 0.2, true};
  settings.local_damping_frame = options.local_damping_frame;
  settings.gravity_m_per_s2 = {0.0, -2e4, 0.0};
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_material());
  const SphereWallMaterial walls = sphere_wall_material(0.3);
  SphereWallMaterial frictionless = walls;
  frictionless.friction = 0.0;
  (void)system.add_revolved_wall(
      make_revolved_wall(make_segment_wall({0.0, 0.0}, {chamber, 0.0}, {}), walls));
  (void)system.add_revolved_wall(
      make_revolved_wall(make_segment_wall({chamber, 0.0}, {chamber, 0.01}, {}), walls));
  (void)system.add_revolved_wall(
      make_revolved_wall(make_segment_wall({core, 0.0}, {core, 0.01}, {}), frictionless));
  if (options.lid_gap_m > 0.0) {
    PlaneWall lid =
        make_plane_wall({0.0, radius * (2.0 + 1.99998 * (n_layers - 1)) + options.lid_gap_m, 0.0},
                        {0.0, -1.0, 0.0}, walls);
    lid.velocity_m_per_s = {0.0, -options.lid_speed_m_per_s, 0.0};
    (void)system.add_wall(lid);
  }
  const AxialTurn turn = AxialTurn::by(options.alpha_rad);
  const auto at = [](const double rho, const double phi, const double y) {
    return Vec3{rho * std::cos(phi), y, rho * std::sin(phi)};
  };
  Random random(11);
  // Ring after ring outwards, each 5e-4 d clear of the last (rings touch only through the
  // layers above and below).
  for (double rho = core + radius + 2e-6;;) {
    // n spheres whose chords, 2 ring sin(Theta / 2n), are exactly 0.99999 d.
    const int n = static_cast<int>(std::ceil(theta / (2.0 * std::asin(0.99999 * d / (2.0 * rho)))));
    const double ring = 0.99999 * d / (2.0 * std::sin(theta / (2.0 * n)));
    if (ring + radius > chamber) break;
    rho = ring + 1.0005 * d;
    for (int layer = 0; layer < n_layers; ++layer) {
      for (int j = 0; j < n; ++j) {
        const Vec3 x = at(ring, (j + 0.5) * theta / n, radius * (1.0 + 1.99998 * layer));
        const Vec3 jiggle{random.uniform(-1e-4, 1e-4), random.uniform(-1e-4, 1e-4),
                          random.uniform(-1e-4, 1e-4)};
        const Vec3 v = cross(Vec3{0.0, options.spin_about_axis_rad_per_s, 0.0}, x) + jiggle;
        system.add_sphere(turn(x), radius, m, turn(v));
      }
    }
  }
  return system;
}

}  // namespace hgmf::dem::sphere_testing
