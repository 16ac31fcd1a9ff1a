// Local damping in the cylindrical frame (cylindrical_damping.hpp):
//  - a sphere moving radially into the chamber's cylinder (a frictionless undamped linear
//    contact) comes back with the kinetic energy (1 - alpha) / (1 + alpha) of its approach,
//    still radial: PFC's local damping on a linear spring.  While the sphere moves in,
//    |F| = k x and the damping force alpha k x opposes the motion, a spring of stiffness
//    k (1 + alpha) that stores (1/2) k (1 + alpha) A^2 from the kinetic energy E_0; on the
//    way out it pushes along the motion against the spring's pull, a spring of k (1 - alpha)
//    that gives back (1/2) k (1 - alpha) A^2 (the per-degree-of-freedom law, Itasca PFC
//    manual, local damping; the ratio of a half cycle).  The same through the frame's
//    components at other azimuths and the Cartesian form on a purely radial motion;
//  - the damping force's components, against the closed form per cylindrical component;
//  - on the axis (rho = 0) a sphere falling onto a revolved bottom stays finite and moves as
//    with the Cartesian form (the frame at rho = 0 is phi = 0's, the Cartesian one).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "dem/spheres/cylindrical_damping.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

constexpr double radius = 1.5e-4;
constexpr double chamber = 3e-3;

struct Rebound {
  double energy_ratio;  ///< kinetic energy after the contact over before
  CylindricalForce velocity;
};

Rebound radial_rebound(const double alpha, const double phi, const LocalDampingFrame frame) {
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.damping = {alpha, 0.0, 0.0, true};
  settings.local_damping_frame = frame;
  settings.time_step_safety = 0.01;
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  (void)system.add_revolved_wall(
      make_revolved_wall(make_segment_wall({chamber, -0.01}, {chamber, 0.01}, {}),
                         sphere_testing::sphere_wall_material(0.0)));
  const MeridianPoint at{{0.0, 0.0}, std::cos(phi), std::sin(phi)};
  const double rho = chamber - radius - 1e-8;
  const double speed = 0.05;
  system.add_sphere(from_meridian(at, {rho, 0.0}), radius, m, from_meridian(at, {speed, 0.0}));
  const double before = system.kinetic_energy_J();
  // In, the contact (a quarter period of sqrt(k (1 +- alpha) / m) each way, some 400 steps
  // in all), out: stop once clear of the wall on the way back.
  for (int s = 0; s < 20000; ++s) {
    system.step(1);
    const SphereStore& now = system.spheres();
    const MeridianPoint where = meridian_point(now.position_m[0]);
    if (where.meridian_m.x + radius < chamber &&
        cylindrical_components(where, now.velocity_m_per_s[0]).radial_N < 0.0) {
      break;
    }
  }
  const SphereStore& s = system.spheres();
  return {system.kinetic_energy_J() / before,
          cylindrical_components(meridian_point(s.position_m[0]), s.velocity_m_per_s[0])};
}

TEST(SphereCylindricalDamping, RadialReboundLosesTheLocalDampingShare) {
  for (const double alpha : {0.3, 0.7}) {
    for (const double phi : {0.0, 0.7, 2.5}) {
      for (const LocalDampingFrame frame :
           {LocalDampingFrame::cylindrical, LocalDampingFrame::cartesian}) {
        const Rebound rebound = radial_rebound(alpha, phi, frame);
        const double expected = (1.0 - alpha) / (1.0 + alpha);
        // Measured 7e-6 (alpha 0.3) and 3.6e-4 (0.7) relative: the leapfrog's step at the
        // turning point, where the damping force changes sign.
        EXPECT_NEAR(rebound.energy_ratio, expected, 1e-3 * expected)
            << "alpha " << alpha << " phi " << phi;
        EXPECT_LT(rebound.velocity.radial_N, 0.0);
        EXPECT_NEAR(rebound.velocity.hoop_N, 0.0, 1e-12);
        EXPECT_EQ(rebound.velocity.axial_N, 0.0);
      }
    }
  }
}

TEST(SphereCylindricalDamping, ActsOnEachCylindricalComponent) {
  const double alpha = 0.7;
  const double phi = 1.1;
  const MeridianPoint at{{2e-3, 0.0}, std::cos(phi), std::sin(phi)};
  // Force (radial 2, axial -3, hoop 0.5); velocity (radial -1, axial -2, hoop 4).
  const Vec3 force = from_cylindrical(at, {2.0, -3.0, 0.5});
  const Vec3 velocity = from_cylindrical(at, {-1.0, -2.0, 4.0});
  const CylindricalForce damped =
      cylindrical_components(at, locally_damped_cylindrical(alpha, at, force, velocity));
  // F - alpha |F| sign(v), component by component.
  EXPECT_NEAR(damped.radial_N, 2.0 + alpha * 2.0, 1e-14);
  EXPECT_NEAR(damped.axial_N, -3.0 + alpha * 3.0, 1e-14);
  EXPECT_NEAR(damped.hoop_N, 0.5 - alpha * 0.5, 1e-14);
  // The frame round trip.
  const Vec3 back = from_cylindrical(at, cylindrical_components(at, force));
  EXPECT_NEAR(back.x, force.x, 1e-15);
  EXPECT_NEAR(back.z, force.z, 1e-15);
}

struct Fall {
  SphereStore spheres;
  double lowest_m;
};

Fall fall_on_axis(const LocalDampingFrame frame) {
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.damping = {0.7, 0.0, 0.0, true};
  settings.local_damping_frame = frame;
  settings.gravity_m_per_s2 = {0.0, -9.81, 0.0};
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  (void)system.add_revolved_wall(
      make_revolved_wall(make_segment_wall({0.0, 0.0}, {chamber, 0.0}, {}),
                         sphere_testing::sphere_wall_material(0.0)));
  system.add_sphere({0.0, radius + 1e-6, 0.0}, radius, m, {0.0, -0.05, 0.0}, {3.0, 1.0, -2.0});
  double lowest = system.spheres().position_m[0].y;
  for (int s = 0; s < 3000; ++s) {
    system.step(1);
    lowest = std::min(lowest, system.spheres().position_m[0].y);
  }
  return {system.spheres(), lowest};
}

TEST(SphereCylindricalDamping, OnTheAxisStaysFiniteAndCartesian) {
  const Fall fall = fall_on_axis(LocalDampingFrame::cylindrical);
  const SphereStore& cylindrical = fall.spheres;
  const SphereStore cartesian = fall_on_axis(LocalDampingFrame::cartesian).spheres;
  for (const Vec3 v : {cylindrical.position_m[0], cylindrical.velocity_m_per_s[0],
                       cylindrical.angular_velocity_rad_per_s[0]}) {
    EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
  }
  EXPECT_EQ(cylindrical.position_m[0].x, 0.0);  // stays on the axis
  EXPECT_EQ(cylindrical.position_m[0].z, 0.0);
  EXPECT_LT(fall.lowest_m, radius);  // it struck the bottom
  EXPECT_TRUE(cylindrical.position_m[0] == cartesian.position_m[0]);
  EXPECT_TRUE(cylindrical.velocity_m_per_s[0] == cartesian.velocity_m_per_s[0]);
  EXPECT_TRUE(cylindrical.angular_velocity_rad_per_s[0] == cartesian.angular_velocity_rad_per_s[0]);
}

}  // namespace
}  // namespace hgmf::dem
