// A sphere on a plane tilted by theta, with friction mu (Coulomb), from rest.  Rolling
// without slipping needs the friction force F = (2/7) m g sin(theta) (from m a = m g sin(theta)
// - F, I alpha = F r, a = alpha r, I = (2/5) m r^2), so
//   tan(theta) <= (7/2) mu:  it rolls, a = (5/7) g sin(theta), spin w = v / r;
//   tan(theta) >  (7/2) mu:  it slides, a = g (sin(theta) - mu cos(theta)), and the friction
//                            mu m g cos(theta) spins it up, dw/dt = (5/2) mu g cos(theta) / r.
// (Any dynamics text, e.g. Goldstein, Classical Mechanics.)  Both sides of the transition
// tan(theta) = 3.5 mu are checked.  Tilting the plane is the same as tilting gravity: the
// plane is y = 0 and gravity g (sin(theta), -cos(theta), 0), so the sphere moves along +x
// and spins about -z.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

constexpr double g = 9.81;
constexpr double radius = 5e-4;
constexpr double duration = 0.02;  // [s], some 700 periods of the tangential contact mode

struct Motion {
  double speed_m_per_s;   ///< centre's speed along the slope at the end
  double spin_rad_per_s;  ///< about -z (positive when rolling down the slope)
};

Motion run_on_slope(const double tan_theta, const double friction) {
  const double theta = std::atan(tan_theta);
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.gravity_m_per_s2 = {g * std::sin(theta), -g * std::cos(theta), 0.0};
  // Dashpots damp the contact's start-up transients; they act on the contact point's
  // relative velocity, which is zero in steady rolling, and the shear one is off while
  // sliding (PFC), so the steady accelerations are those of the closed forms.
  settings.damping.normal_damping_ratio = 0.7;
  settings.damping.shear_damping_ratio = 0.7;
  SphereSystem system(settings);
  const SphereMaterial material = sphere_testing::sphere_material();
  const MaterialIndex m = system.add_material(material);
  const SphereWallMaterial wall_material = sphere_testing::sphere_wall_material(friction);
  system.add_wall(make_plane_wall({}, {0.0, 1.0, 0.0}, wall_material));
  // Start at the static overlap m g cos(theta) / k: no normal bounce.
  const double mass = sphere_mass_kg(material.density_kg_per_m3, radius);
  const double k =
      series_stiffness(material.normal_stiffness_N_per_m, wall_material.normal_stiffness_N_per_m);
  system.add_sphere({0.0, radius - mass * g * std::cos(theta) / k, 0.0}, radius, m);
  const auto n_steps = static_cast<std::size_t>(duration / system.recommended_time_step_s(0.2));
  system.set_time_step(duration / static_cast<double>(n_steps));
  system.step(n_steps);
  const SphereStore& s = system.spheres();
  EXPECT_NEAR(s.velocity_m_per_s[0].y, 0.0, 1e-6);  // stays on the plane
  EXPECT_NEAR(s.velocity_m_per_s[0].z, 0.0, 1e-12);
  return {s.velocity_m_per_s[0].x, -s.angular_velocity_rad_per_s[0].z};
}

// The speed and spin are the half-step values at t = duration - dt/2; dt / duration ~ 3e-6,
// far below the tolerances.  The contact's start-up transient (a few periods of 3e-5 s,
// while the spring loads) moves the speed by about 1e-4 of the final one: 0.3 % bounds both
// with margin.
constexpr double tolerance = 3e-3;

TEST(SphereTiltedPlane, RollsWithoutSlippingBelowTheTransition) {
  const double mu = 0.2;  // transition at tan(theta) = 0.7
  for (const double tan_theta : {0.3, 0.55}) {
    const double theta = std::atan(tan_theta);
    const double expected = 5.0 / 7.0 * g * std::sin(theta) * duration;
    const Motion motion = run_on_slope(tan_theta, mu);
    EXPECT_NEAR(motion.speed_m_per_s, expected, tolerance * expected) << "tan " << tan_theta;
    // No slip: w r = v (the lever arm is r less half the overlap, 1e-6 of r).
    EXPECT_NEAR(motion.spin_rad_per_s * radius, motion.speed_m_per_s,
                tolerance * motion.speed_m_per_s)
        << "tan " << tan_theta;
  }
}

TEST(SphereTiltedPlane, SlidesWithCoulombFrictionAboveTheTransition) {
  const double mu = 0.2;
  for (const double tan_theta : {0.85, 1.2}) {
    const double theta = std::atan(tan_theta);
    const double expected = g * (std::sin(theta) - mu * std::cos(theta)) * duration;
    const double expected_spin = 2.5 * mu * g * std::cos(theta) / radius * duration;
    const Motion motion = run_on_slope(tan_theta, mu);
    EXPECT_NEAR(motion.speed_m_per_s, expected, tolerance * expected) << "tan " << tan_theta;
    EXPECT_NEAR(motion.spin_rad_per_s, expected_spin, tolerance * expected_spin)
        << "tan " << tan_theta;
    // It slips: the contact point moves down the slope.
    EXPECT_GT(motion.speed_m_per_s - motion.spin_rad_per_s * radius, 0.1 * motion.speed_m_per_s);
  }
}

}  // namespace
}  // namespace hgmf::dem
