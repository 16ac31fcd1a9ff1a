// A sphere's mass and moment of inertia, and what the store keeps of them.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "dem/spheres/sphere_store.hpp"

namespace hgmf::dem {
namespace {

TEST(SphereStore, MassAndInertiaOfASolidSphere) {
  // m = (4/3) pi r^3 rho: r = 1 mm, rho = 3000 kg/m^3 -> 4 pi 1e-6 kg.
  EXPECT_NEAR(sphere_mass_kg(3000.0, 1e-3), 4.0 * pi * 1e-6, 1e-15 * 4.0 * pi * 1e-6);
  // I = (2/5) m r^2 (a solid sphere about a diameter): m = 2 kg, r = 0.5 m -> 0.2 kg m^2.
  EXPECT_DOUBLE_EQ(sphere_inertia_kg_m2(2.0, 0.5), 0.2);
  // Mass grows as r^3, inertia as r^5.
  EXPECT_NEAR(sphere_mass_kg(2600.0, 2e-4) / sphere_mass_kg(2600.0, 1e-4), 8.0, 1e-12);
  const double inertia_ratio = sphere_inertia_kg_m2(sphere_mass_kg(2600.0, 2e-4), 2e-4) /
                               sphere_inertia_kg_m2(sphere_mass_kg(2600.0, 1e-4), 1e-4);
  EXPECT_NEAR(inertia_ratio, 32.0, 1e-12);
}

TEST(SphereStore, AddKeepsTheInverses) {
  SphereStore store;
  const ParticleId first = store.add({1, 2, 3}, 1e-3, 2600.0, 0, {0.1, 0, 0}, {0, 0, 5});
  const ParticleId second = store.add({4, 5, 6}, 2e-3, 2600.0, 1, {}, {});
  EXPECT_EQ(first, 0U);
  EXPECT_EQ(second, 1U);
  ASSERT_EQ(store.size(), 2U);
  const double mass = sphere_mass_kg(2600.0, 2e-3);
  EXPECT_DOUBLE_EQ(store.mass_kg[1], mass);
  EXPECT_DOUBLE_EQ(store.inv_mass_per_kg[1] * mass, 1.0);
  EXPECT_DOUBLE_EQ(store.inv_inertia_per_kg_m2[1] * 0.4 * mass * 4e-6, 1.0);
  EXPECT_EQ(store.angular_velocity_rad_per_s[0], (Vec3{0, 0, 5}));
  EXPECT_EQ(store.material[1], 1U);
  EXPECT_EQ(store.index_of_id[1], 1U);
}

}  // namespace
}  // namespace hgmf::dem
