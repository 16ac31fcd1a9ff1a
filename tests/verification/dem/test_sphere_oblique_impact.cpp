// A sphere striking a plane obliquely, fast along it: it slides through the whole contact
// (Maw, Barber & Fawcett 1976, the gross-sliding regime; Johnson, Contact Mechanics, 1985,
// sec. 11.4).  Then the tangential impulse is mu times the normal one, and without damping
// the normal impulse is 2 m v_n (the linear spring gives it all back), so
//   v_t' = v_t - 2 mu v_n,   w' = (2 mu m v_n) r / I = 5 mu v_n / r   (I = (2/5) m r^2),
// and v_n' = v_n.  The incremental shear spring reaches the Coulomb cap in the first step
// when ks v_t > mu kn v_n (the cap grows by mu kn v_n dt a step, the spring by ks v_t dt):
// here ks / kn = 0.4, v_t / v_n = 10, mu = 0.1.  The plane is y = 0; the sphere comes in
// along +x and down, and the friction spins it about -z.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

TEST(SphereObliqueImpact, GrossSlidingGivesTheCoulombImpulse) {
  const double mu = 0.1;
  const double normal_speed = 0.1;
  const double tangential_speed = 1.0;
  const double radius = 1.5e-4;
  SphereSettings settings = sphere_testing::quiet_settings();
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  (void)system.add_wall(
      make_plane_wall({}, {0.0, 1.0, 0.0}, sphere_testing::sphere_wall_material(mu)));
  system.add_sphere({0.0, radius + 1e-9, 0.0}, radius, m, {tangential_speed, -normal_speed, 0.0});
  const SphereMaterial material = sphere_testing::sphere_material();
  const double mass = sphere_mass_kg(material.density_kg_per_m3, radius);
  const double k =
      series_stiffness(material.normal_stiffness_N_per_m,
                       sphere_testing::sphere_wall_material(mu).normal_stiffness_N_per_m);
  const double contact_time = pi * std::sqrt(mass / k);
  system.set_time_step(contact_time / 2000.0);
  system.step(3000);  // the contact and some flight after it
  const SphereStore& s = system.spheres();
  ASSERT_GT(s.position_m[0].y, radius);  // it has left the plane
  const Vec3 v = s.velocity_m_per_s[0];
  const Vec3 w = s.angular_velocity_rad_per_s[0];
  // Sliding all through, each step's tangential force is mu times its normal force: the
  // impulses are in ratio mu to rounding (measured 2e-11 relative), 1e-6 bounds it.
  const double expected_change = 2.0 * mu * normal_speed;
  EXPECT_NEAR(tangential_speed - v.x, expected_change, 1e-6 * expected_change);
  // The spin's lever arm is r - delta/2 with delta <= v_n sqrt(m/k) = 6e-4 r: short by up
  // to 3e-4 of r (measured 2.2e-4 on the spin); 1e-3.
  const double expected_spin = 5.0 * mu * normal_speed / radius;
  EXPECT_NEAR(-w.z, expected_spin, 1e-3 * expected_spin);
  // The undamped linear spring gives the normal speed back (the leapfrog is
  // time-reversible; measured 4e-11 relative).
  EXPECT_NEAR(v.y, normal_speed, 1e-6 * normal_speed);
  EXPECT_NEAR(v.z, 0.0, 1e-15);
  EXPECT_NEAR(w.x, 0.0, 1e-9);
  EXPECT_NEAR(w.y, 0.0, 1e-9);
}

}  // namespace
}  // namespace hgmf::dem
