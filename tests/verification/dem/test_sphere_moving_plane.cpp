// A sphere at rest on a plane that starts moving along itself at speed U (a belt), with
// friction mu: the belt slides under the sphere, whose friction mu m g drives it forward,
// v = mu g t, and spins it, r w = (5/2) mu g t (I = (2/5) m r^2), until the contact point
// moves with the belt, v + r w = U, at t* = U / (3.5 mu g).  From then on it rolls on the
// belt with no force: v = 2 U / 7, r w = 5 U / 7.  This checks a moving wall's velocity in
// the contact kinematics and the wall's motion.  The plane is y = 0 moving along +x; the
// spin is about +z.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

TEST(SphereMovingPlane, BeltBringsTheSphereToRollingAtTwoSeventhsOfItsSpeed) {
  const double g = 9.81;
  const double mu = 0.3;
  const double belt_speed = 0.01;
  const double radius = 5e-4;
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.gravity_m_per_s2 = {0.0, -g, 0.0};
  // Dashpots damp the normal start and the spring's ring after sticking; both act on the
  // contact point's relative velocity, zero once it rolls (and the shear one is off while
  // sliding), so the final state is the closed form's.
  settings.damping.normal_damping_ratio = 0.7;
  settings.damping.shear_damping_ratio = 0.7;
  SphereSystem system(settings);
  const SphereMaterial material = sphere_testing::sphere_material();
  const MaterialIndex m = system.add_material(material);
  PlaneWall belt = make_plane_wall({}, {0.0, 1.0, 0.0}, sphere_testing::sphere_wall_material(mu));
  belt.velocity_m_per_s = {belt_speed, 0.0, 0.0};
  (void)system.add_wall(belt);
  const double mass = sphere_mass_kg(material.density_kg_per_m3, radius);
  const double k =
      series_stiffness(material.normal_stiffness_N_per_m,
                       sphere_testing::sphere_wall_material(mu).normal_stiffness_N_per_m);
  system.add_sphere({0.0, radius - mass * g / k, 0.0}, radius, m);  // at the static overlap
  const double stick_time = belt_speed / (3.5 * mu * g);
  const double duration = 5.0 * stick_time;
  const auto n_steps = static_cast<std::size_t>(duration / system.recommended_time_step_s(0.2));
  system.set_time_step(duration / static_cast<double>(n_steps));
  system.step(n_steps);
  const SphereStore& s = system.spheres();
  // The belt has moved by U t.
  EXPECT_NEAR(system.walls()[0].point_m.x, belt_speed * duration, 1e-9 * belt_speed * duration);
  // The end state does not depend on how the sliding ends: the friction acts at the
  // contact point, so the angular momentum about it is kept, and with v + r w = U that fixes
  // v = 2U/7 (whatever mu).  What is left is the spring's ring after sticking (period
  // 3e-5 s, damped by e^(-2 pi 0.7) a period over 4 t* = 4e-3 s): measured 4e-7 relative;
  // 1e-4 bounds it.
  EXPECT_NEAR(s.velocity_m_per_s[0].x, 2.0 / 7.0 * belt_speed, 1e-4 * 2.0 / 7.0 * belt_speed);
  EXPECT_NEAR(s.angular_velocity_rad_per_s[0].z * radius, 5.0 / 7.0 * belt_speed,
              1e-4 * 5.0 / 7.0 * belt_speed);
}

}  // namespace
}  // namespace hgmf::dem
