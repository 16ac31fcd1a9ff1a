// The sphere engine's results do not depend on the number of threads (style R6): some two
// thousand spheres poured into a box with friction, dashpots, local damping and walls are
// continued from one state with 1 and with 2 threads through several list rebuilds; every
// sphere's position, velocity and spin must end bit-identical.  The pour before (one
// thread, the same for both) makes the state contact-rich; the spheres are reordered for
// locality at every rebuild.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "dem/random.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"
#include "verification/dem/state_by_id.hpp"

namespace hgmf::dem {
namespace {

SphereSystem poured_box() {
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.n_threads = 1;
  settings.min_spheres_for_threads = 0;  // really use the threads on this small bed
  settings.neighbour_skin_m = 1.5e-5;    // a thin skin: many list rebuilds
  settings.damping = {0.3, 0.2, 0.2, true};
  settings.gravity_m_per_s2 = {0.0, -2e4, 0.0};  // strong gravity: a dense bed quickly
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  const SphereWallMaterial wall = sphere_testing::sphere_wall_material(0.3);
  const int n_side = 12;
  const double spacing = 3.1e-4;
  const double side = n_side * spacing;
  for (const Vec3 normal : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
    system.add_wall(make_plane_wall({}, normal, wall));
    system.add_wall(make_plane_wall(side * Vec3{1, 1, 1} + Vec3{0, side, 0}, -normal, wall));
  }
  Random random(5);
  for (int j = 0; j < 14; ++j) {
    for (int k = 0; k < n_side; ++k) {
      for (int i = 0; i < n_side; ++i) {
        system.add_sphere(
            {spacing * (i + 0.5), spacing * (j + 0.5), spacing * (k + 0.5)},
            random.uniform(1.3e-4, 1.5e-4), m,
            {random.uniform(-0.1, 0.1), random.uniform(-0.1, 0.1), random.uniform(-0.1, 0.1)});
      }
    }
  }
  system.step(6000);  // falling and packing: over a thousand contacts, lists still rebuilt
  return system;
}

auto run(SphereSystem system, const int n_threads) {
  system.set_n_threads(n_threads);
  const std::size_t builds_before = system.n_list_builds();
  system.step(300);
  EXPECT_GT(system.n_list_builds(), builds_before + 2);
  std::size_t touching = 0;
  for (const double f : system.pair_contacts().normal_force_N) touching += f > 0.0;
  EXPECT_GT(touching, 1000U);  // a frictional, contact-rich state, not a dilute gas
  return determinism::state_by_id(system.spheres());
}

TEST(SphereDeterminism, OneAndTwoThreadsGiveTheSameBits) {
  const SphereSystem poured = poured_box();
  ASSERT_EQ(poured.spheres().size(), 2016U);
  const auto one = run(poured, 1);
  const auto two = run(poured, 2);
  ASSERT_EQ(one.position.size(), two.position.size());
  EXPECT_EQ(determinism::n_differing(one, two), 0U);
}

}  // namespace
}  // namespace hgmf::dem
