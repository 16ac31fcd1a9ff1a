// The round bed's container walls are one-sided (revolved_wall.hpp, ProfileSide): a sphere
// driven into the frictionless core of a narrow periodic sector, or into the chamber's
// cylinder, is thrown back however deep it goes, never pushed on through.
//
// A sphere of mass m thrown along the wall's normal at v onto an undamped linear contact of
// stiffness k_c (the series stiffness of sphere and wall) reaches the overlap
// delta = v sqrt(m / k_c) (all its kinetic energy in the spring, 1/2 m v^2 = 1/2 k_c delta^2)
// and leaves at v.  Let v* = r sqrt(k_c / m), the speed that reaches delta = r.  A wall that
// took the overlap as r - distance flips its normal once the centre passes the profile
// (delta > r) and lets the sphere through: at v = 1.2 v* and 2 v* the sphere then ends inside
// the core (rho < r_core; in the periodic sector it comes within reach of its own image and
// the step throws) or outside the chamber.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/constants.hpp"
#include "dem/spheres/sphere_bed_generation.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

struct Throw {
  double max_overlap_m = 0.0;  ///< the deepest overlap with the wall thrown at
  double rho_end_m = 0.0;
  double radial_speed_end_m_per_s = 0.0;  ///< + outward
};

constexpr double radius = 1.75e-4;  // the largest bead of the default mix amplified 2.5 times
constexpr double theta = 20.0 * pi / 180.0;

/// The contact's series stiffness k_c: a sphere and a wall of the same kn take half of each.
double series_stiffness() {
  const double sphere = sphere_testing::sphere_material().normal_stiffness_N_per_m;
  const double wall = sphere_testing::sphere_wall_material(0.0).normal_stiffness_N_per_m;
  return sphere * wall / (sphere + wall);
}

/// One sphere at mid-sector, three radii from the core (at_core) or the chamber, thrown at it
/// along the radius at speed_ratio v*, in the container add_sector_container builds
/// (frictionless walls, no gravity, no damping), stepped until it is back where it started
/// or for 4,000 steps (about 250 contact durations).
Throw throw_at_wall(const bool at_core, const double speed_ratio) {
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.periodic_sector_rad = theta;
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  const SectorContainer container =
      make_sector_container(4e-3, 0.0, 0.02, theta, SectorAxis::core, 2.0 * radius);
  (void)add_sector_container(system, container, sphere_testing::sphere_wall_material(0.0),
                             sphere_testing::sphere_wall_material(0.0));
  const double phi = 0.5 * theta;
  const Vec3 e_rho{std::cos(phi), 0.0, std::sin(phi)};
  const double rho0 =
      at_core ? container.core_radius_m + 3.0 * radius : container.radius_m - 3.0 * radius;
  (void)system.add_sphere(rho0 * e_rho + Vec3{0.0, 0.01, 0.0}, radius, m);
  const double mass = system.spheres().mass_kg[0];
  const double speed = speed_ratio * radius * std::sqrt(series_stiffness() / mass);
  system.edit_spheres().velocity_m_per_s[0] = (at_core ? -speed : speed) * e_rho;
  Throw result;
  for (int k = 0; k < 4000; ++k) {
    system.step(1);
    const Vec3 p = system.spheres().position_m[0];
    const double rho = std::hypot(p.x, p.z);
    const double overlap =
        at_core ? container.core_radius_m + radius - rho : rho + radius - container.radius_m;
    result.max_overlap_m = std::max(result.max_overlap_m, overlap);
    result.rho_end_m = rho;
    const Vec3 v = system.spheres().velocity_m_per_s[0];
    result.radial_speed_end_m_per_s = (v.x * p.x + v.z * p.z) / rho;
    if (at_core ? rho > rho0 : rho < rho0) break;
  }
  const double expected_overlap = speed_ratio * radius;
  std::printf(
      "%s, v = %.2f v* = %.4g m/s: deepest overlap %.5f r (closed form %.2f r), back at "
      "%.4f of v\n",
      at_core ? "core" : "chamber", speed_ratio, speed, result.max_overlap_m / radius,
      expected_overlap / radius, std::abs(result.radial_speed_end_m_per_s) / speed);
  // Within 1 % of the closed form and of the approach speed: the leapfrog's error over a
  // contact of some 16 steps (safety 0.2) is a few 1e-3.
  EXPECT_NEAR(result.max_overlap_m, expected_overlap, 1e-2 * expected_overlap);
  if (at_core) {
    EXPECT_GT(result.rho_end_m, container.core_radius_m);
    EXPECT_NEAR(result.radial_speed_end_m_per_s, speed, 1e-2 * speed);
  } else {
    EXPECT_LT(result.rho_end_m, container.radius_m);
    EXPECT_NEAR(result.radial_speed_end_m_per_s, -speed, 1e-2 * speed);
  }
  return result;
}

TEST(SphereOneSidedWall, CoreThrowsBackASphereBelowAndBeyondOneRadiusOfOverlap) {
  for (const double ratio : {0.5, 0.9, 1.2, 2.0}) {
    SCOPED_TRACE(ratio);
    EXPECT_NO_THROW((void)throw_at_wall(true, ratio));
  }
}

TEST(SphereOneSidedWall, ChamberThrowsBackASphereBelowAndBeyondOneRadiusOfOverlap) {
  for (const double ratio : {0.5, 0.9, 1.2, 2.0}) {
    SCOPED_TRACE(ratio);
    EXPECT_NO_THROW((void)throw_at_wall(false, ratio));
  }
}

}  // namespace
}  // namespace hgmf::dem
