// The slice's walls are one-sided (wall.hpp, particle_side): a disk driven into a wall past
// one radius of overlap is thrown back, never pushed on through.
//
// A disk of mass m thrown along a wall's normal at v onto an undamped linear contact of
// stiffness k_c (the series stiffness of disk and wall) reaches the overlap
// delta = v sqrt(m / k_c) (1/2 m v^2 = 1/2 k_c delta^2) and leaves at v.  Let
// v* = r sqrt(k_c / m), the speed that reaches delta = r.  A two-sided wall takes the overlap
// as r - distance, so its normal flips once the centre passes the line (delta > r) and it
// lets the disk through: at 1.2 v* and 2 v* the disk ends on the wall's other side.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dem/dem_system.hpp"
#include "support/dem_defaults.hpp"

namespace hgmf::dem {
namespace {

struct Throw {
  double max_overlap_m = 0.0;
  double end_y_m = 0.0;          ///< the centre's height over the wall's line at the end
  double end_speed_m_per_s = 0;  ///< + away from the wall
};

constexpr double radius = 1.5e-4;

/// One disk three radii above a horizontal segment (walked from x = -1 to x = +1 m, the disk
/// on its left; `side`: the wall's particle_side), thrown down at speed_ratio v*, no gravity,
/// no damping, stepped until it is back where it started or for 4,000 steps.
Throw throw_at_wall(const ProfileSide side, const double speed_ratio) {
  DemSettings settings = hgmf::testing::dem_settings();
  settings.gravity_m_per_s2 = {0.0, 0.0};
  settings.damping.local_damping = 0.0;
  settings.damping.normal_damping_ratio = 0.0;
  settings.damping.shear_damping_ratio = 0.0;
  DemSystem system(settings);
  const Material material = hgmf::testing::bead_material();
  const MaterialIndex m = system.add_material(material);
  WallMaterial wall_material = hgmf::testing::chamber_wall_material();
  wall_material.friction = 0.0;
  Wall wall = make_segment_wall({-1.0, 0.0}, {1.0, 0.0}, wall_material);
  wall.particle_side = side;
  system.add_wall(wall);
  const double y0 = 3.0 * radius;
  system.add_particle({0.0, y0}, radius, m);
  const double mass = disk_mass_kg_per_m(material.density_kg_per_m3, radius);
  const double k_c =
      series_stiffness(material.normal_stiffness_N_per_m2, wall_material.normal_stiffness_N_per_m2);
  const double speed = speed_ratio * radius * std::sqrt(k_c / mass);
  system.edit_particles().velocity_m_per_s[0] = {0.0, -speed};
  system.set_time_step(system.recommended_time_step_s(0.2));
  Throw result;
  for (int k = 0; k < 4000; ++k) {
    system.step(1);
    const double y = system.particles().position_m[0].y;
    result.max_overlap_m = std::max(result.max_overlap_m, radius - y);
    result.end_y_m = y;
    result.end_speed_m_per_s = system.particles().velocity_m_per_s[0].y;
    if (y > y0 || y < -y0) break;
  }
  result.end_speed_m_per_s /= speed;
  return result;
}

TEST(OneSidedWall, ThrowsBackADiskBelowAndBeyondOneRadiusOfOverlap) {
  for (const double ratio : {0.5, 0.9, 1.2, 2.0}) {
    SCOPED_TRACE(ratio);
    const Throw t = throw_at_wall(ProfileSide::left, ratio);
    // Within 1 % of the closed form and of the approach speed (the leapfrog's error over a
    // contact of some 16 steps at safety 0.2 is a few 1e-3).
    EXPECT_NEAR(t.max_overlap_m, ratio * radius, 1e-2 * ratio * radius);
    EXPECT_GT(t.end_y_m, 0.0);
    EXPECT_NEAR(t.end_speed_m_per_s, 1.0, 1e-2);
  }
}

TEST(OneSidedWall, TwoSidedWallLetsADiskThroughPastOneRadius) {
  // Below one radius the two kinds are the same wall; beyond it the two-sided one flips.
  const Throw below = throw_at_wall(ProfileSide::both, 0.9);
  EXPECT_NEAR(below.max_overlap_m, 0.9 * radius, 1e-2 * 0.9 * radius);
  EXPECT_GT(below.end_y_m, 0.0);
  for (const double ratio : {1.2, 2.0}) {
    SCOPED_TRACE(ratio);
    EXPECT_LT(throw_at_wall(ProfileSide::both, ratio).end_y_m, 0.0);
  }
}

TEST(OneSidedWall, TheWrongSideIsBehindTheWall) {
  // Declared on its right, the disk above the line is behind the wall from the first touch:
  // it is pushed down through it (which is why a run must name each wall's side right).
  EXPECT_LT(throw_at_wall(ProfileSide::right, 0.5).end_y_m, 0.0);
}

}  // namespace
}  // namespace hgmf::dem
