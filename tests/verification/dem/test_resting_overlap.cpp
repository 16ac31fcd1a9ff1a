// Series stiffness in a whole system: a disk resting on a wall under gravity settles at
// the overlap m g / k_c, k_c = k_particle k_wall / (k_particle + k_wall) (spec section 2).
#include <gtest/gtest.h>

#include "dem/dem_system.hpp"

namespace hgmf::dem {
namespace {

TEST(RestingOverlap, IsWeightOverSeriesStiffness) {
  DemSettings settings;  // local damping 0.7 settles the disk
  DemSystem system(settings);
  Material material;
  material.normal_stiffness_N_per_m2 = 2e8;
  const MaterialIndex m = system.add_material(material);
  WallMaterial wall_material;
  wall_material.normal_stiffness_N_per_m2 = 6e8;
  system.add_wall(make_segment_wall({-1e-3, 0.0}, {1e-3, 0.0}, wall_material));
  const double radius = 1.5e-4;
  system.add_particle({0.0, radius}, radius, m);
  system.step(20000);
  const double mass = system.particles().mass_kg_per_m[0];
  const double expected = mass * 9.81 / 1.5e8;  // series(2e8, 6e8) = 1.5e8
  const double overlap = radius - system.particles().position_m[0].y;
  // Settled: the residual oscillation decays by local damping to far below 1e-6 of it.
  EXPECT_NEAR(overlap, expected, 1e-6 * expected);
  EXPECT_LT(system.settling_ratio(), 1e-6);
}

}  // namespace
}  // namespace hgmf::dem
