// A sphere resting on a plane under gravity (the 3D twin of test_resting_overlap.cpp): it
// settles where the contact carries its weight,
//   linear:  m g = k_c delta,  k_c = k_sphere k_wall / (k_sphere + k_wall);
//   Hertz:   m g = 4/3 E* sqrt(r) delta^(3/2)  (R* = r against a plane; Johnson, Contact
//            Mechanics, 1985, ch. 4), so delta = (3 m g / (4 E* sqrt(r)))^(2/3), in N and m.
// Local damping (PFC's 0.7) and a normal dashpot settle it.  The plane is tilted (its normal
// is not an axis) so that all three components of the wall path take part.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

constexpr double g = 9.81;
constexpr double radius = 5e-4;
const Vec3 up = Vec3{1.0, 4.0, 8.0} / 9.0;

struct Rest {
  double overlap_m;
  Vec3 wall_force_N;  ///< what the sphere exerts on the plane
  double weight_N;
};

/// Settles a sphere on the plane through the origin with normal `up`, gravity -g up.
Rest resting_overlap(const ContactModel& model, const SphereWallMaterial& wall) {
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.contact_model = model;
  settings.gravity_m_per_s2 = -g * up;
  settings.damping = {0.7, 0.3, 0.3, true};
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  (void)system.add_wall(make_plane_wall({}, up, wall));
  system.add_sphere(radius * up, radius, m);
  system.step(40000);
  return {radius - plane_distance_m(system.walls()[0], system.spheres().position_m[0]),
          system.walls()[0].force_N, system.spheres().mass_kg[0] * g};
}

TEST(SphereRestingOverlap, LinearIsWeightOverSeriesStiffness) {
  SphereWallMaterial wall = sphere_testing::sphere_wall_material(0.3);
  wall.normal_stiffness_N_per_m = 3e5;  // series(1e5, 3e5) = 7.5e4 N/m
  const double mass = sphere_mass_kg(sphere_testing::sphere_material().density_kg_per_m3, radius);
  const double expected = mass * g / 7.5e4;
  // Settled: the oscillation has decayed by local damping and the dashpot to far below
  // 1e-6 of the overlap.
  const Rest rest = resting_overlap(LinearModel{}, wall);
  EXPECT_NEAR(rest.overlap_m, expected, 1e-6 * expected);
  // The plane reports the sphere's weight pressing on it, along -up.
  EXPECT_NEAR(norm(rest.wall_force_N + rest.weight_N * up), 0.0, 1e-6 * rest.weight_N);
}

TEST(SphereRestingOverlap, HertzFollowsHertzsLaw) {
  const SphereMaterial material = sphere_testing::sphere_material();
  SphereWallMaterial wall = sphere_testing::sphere_wall_material(0.3);
  wall.youngs_modulus_Pa = 200e9;  // a steel wall against the beads
  wall.poisson_ratio = 0.3;
  const double mass = sphere_mass_kg(material.density_kg_per_m3, radius);
  const double modulus =
      hertz_effective_modulus(material.youngs_modulus_Pa, material.poisson_ratio, 200e9, 0.3);
  const double expected = std::pow(3.0 * mass * g / (4.0 * modulus * std::sqrt(radius)), 2.0 / 3.0);
  // Settled as above; 1e-4 covers the slower decay of the soft Hertz start (as in 2D).
  EXPECT_NEAR(resting_overlap(HertzMindlinModel{}, wall).overlap_m, expected, 1e-4 * expected);
}

}  // namespace
}  // namespace hgmf::dem
