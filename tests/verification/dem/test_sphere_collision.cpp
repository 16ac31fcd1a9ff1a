// Two spheres colliding head on, the 3D twin of test_restitution.cpp.
// Linear law with a normal dashpot c = 2 zeta sqrt(m_eff k): the overlap obeys
//   m_eff delta'' + c delta' + k delta = 0,
// omega_n = sqrt(k / m_eff), omega_d = omega_n sqrt(1 - zeta^2); the contact lasts
// t_c = pi / omega_d and the relative speed comes back times e = exp(-pi zeta / sqrt(1 - zeta^2))
// (with the dashpot allowed to pull while the contact opens).
// Hertz's impact (Johnson, Contact Mechanics, 1985, sec. 11.4): two elastic
// spheres meeting at relative speed v stay in contact t = 2.87 (m_eff^2 / (R* E*^2 v))^(1/5),
// 1/m_eff = 1/m_1 + 1/m_2, 1/R* = 1/R_1 + 1/R_2, and part at speed v (no dissipation).
// The collision runs along an oblique line (not an axis), so that all three components
// take part.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

const Vec3 line_of_centres = Vec3{1.0, 2.0, 2.0} / 3.0;

struct Collision {
  double restitution;
  double contact_time_s;
};

/// Spheres of radius r at +-(r + 1e-9) along the line, closing at 2 * speed, dt given.
Collision collide(SphereSystem& system, const double radius, const double speed,
                  const double time_step_s, const int n_steps) {
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  system.add_sphere(-(radius + 1e-9) * line_of_centres, radius, m, speed * line_of_centres);
  system.add_sphere((radius + 1e-9) * line_of_centres, radius, m, -speed * line_of_centres);
  system.set_time_step(time_step_s);
  int steps_in_contact = 0;
  for (int s = 0; s < n_steps; ++s) {
    const SphereStore& p = system.spheres();  // indices may change at a rebuild, ids do not
    if (norm(p.position_m[p.index_of_id[1]] - p.position_m[p.index_of_id[0]]) < 2.0 * radius) {
      ++steps_in_contact;
    }
    system.step();
  }
  const SphereStore& p = system.spheres();
  const double separating = dot(
      p.velocity_m_per_s[p.index_of_id[1]] - p.velocity_m_per_s[p.index_of_id[0]], line_of_centres);
  return {separating / (2.0 * speed), steps_in_contact * time_step_s};
}

TEST(SphereCollision, LinearLawMatchesTheDampedOscillator) {
  for (const double zeta : {0.05, 0.2, 0.5}) {
    SphereSettings settings = sphere_testing::quiet_settings();
    settings.damping.normal_damping_ratio = zeta;
    settings.damping.dashpot_tension_cutoff = false;
    SphereSystem system(settings);
    const SphereMaterial material = sphere_testing::sphere_material();
    const double radius = 1.5e-4;
    const double mass = sphere_mass_kg(material.density_kg_per_m3, radius);
    const double k =
        series_stiffness(material.normal_stiffness_N_per_m, material.normal_stiffness_N_per_m);
    const double omega_n = std::sqrt(k / (0.5 * mass));
    const double contact_time = pi / (omega_n * std::sqrt(1.0 - zeta * zeta));
    const Collision outcome = collide(system, radius, 0.1, contact_time / 1000.0, 3000);
    // dt = t_c / 1000: counting steps in contact is exact to +-1 step (0.1 %), the
    // leapfrog's phase error is O((omega dt)^2) ~ 1e-5: 0.3 % covers both (as in 2D).
    EXPECT_NEAR(outcome.contact_time_s, contact_time, 3e-3 * contact_time) << "zeta " << zeta;
    // The speed leaves through a first-order (in dt) start and end of the contact: 0.5 %.
    const double expected = std::exp(-pi * zeta / std::sqrt(1.0 - zeta * zeta));
    EXPECT_NEAR(outcome.restitution, expected, 5e-3 * expected) << "zeta " << zeta;
  }
}

TEST(SphereCollision, HertzContactTimeIsJohnsons) {
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.contact_model = HertzMindlinModel{};
  SphereSystem system(settings);
  const SphereMaterial material = sphere_testing::sphere_material();
  const double radius = 1.5e-4;
  const double speed = 0.1;  // each sphere; the relative speed is twice that
  const double mass = sphere_mass_kg(material.density_kg_per_m3, radius);
  const double effective_mass = 0.5 * mass;
  const double effective_radius = 0.5 * radius;
  const double effective_modulus =
      hertz_effective_modulus(material.youngs_modulus_Pa, material.poisson_ratio,
                              material.youngs_modulus_Pa, material.poisson_ratio);
  const double expected_time =
      2.87 * std::pow(effective_mass * effective_mass /
                          (effective_radius * effective_modulus * effective_modulus * 2.0 * speed),
                      0.2);
  const Collision outcome = collide(system, radius, speed, expected_time / 2000.0, 5000);
  // Johnson's 2.87 is rounded to three digits (2.94 (15/16)^(2/5) = 2.868): 0.2 %; counting
  // steps adds 1 in 2000 (0.05 %).  0.3 % bounds both.
  EXPECT_NEAR(outcome.contact_time_s, expected_time, 3e-3 * expected_time);
  // Elastic: the spheres part at the speed they met, to the leapfrog's first-order start
  // and end of the contact (1 in 2000 of a step's change): 0.2 %.
  EXPECT_NEAR(outcome.restitution, 1.0, 2e-3);
}

}  // namespace
}  // namespace hgmf::dem
