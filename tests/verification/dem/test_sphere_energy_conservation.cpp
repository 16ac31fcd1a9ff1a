// Without damping and friction the sphere engine conserves energy to the integrator's order
// (the 3D twin of test_energy_conservation.cpp).  A box of six frictionless planes holds
// 64 spheres thrown with random velocities under strong gravity; E = kinetic +
// gravitational + elastic, elastic = sum over touching contacts of k delta^2 / 2 (pairs and
// walls, series stiffnesses).  The leapfrog keeps half-step velocities: the kinetic energy
// at step n uses v_n = (v_{n-1/2} + v_{n+1/2}) / 2 with the positions x_n, so E_n is
// second-order accurate and, the integrator being symplectic, its error stays bounded
// instead of drifting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "dem/random.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

constexpr double side = 2.4e-3;  // the cubic box [m]

double potential_energy(const SphereSystem& system, const double k_pair, const double k_wall,
                        const double gravity) {
  const SphereStore& p = system.spheres();
  double energy = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    energy += p.mass_kg[i] * gravity * p.position_m[i].y;
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double overlap =
          p.radius_m[i] + p.radius_m[j] - norm(p.position_m[j] - p.position_m[i]);
      if (overlap > 0.0) energy += 0.5 * k_pair * overlap * overlap;
    }
    for (const PlaneWall& wall : system.walls()) {
      const double overlap = p.radius_m[i] - plane_distance_m(wall, p.position_m[i]);
      if (overlap > 0.0) energy += 0.5 * k_wall * overlap * overlap;
    }
  }
  return energy;
}

TEST(SphereEnergyConservation, UndampedFrictionlessBoxKeepsItsEnergy) {
  const double gravity = 4000.0;  // strong: the spheres pack and stay in contact
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.gravity_m_per_s2 = {0.0, -gravity, 0.0};
  settings.damping.dashpot_tension_cutoff = false;
  SphereSystem system(settings);
  SphereMaterial material = sphere_testing::sphere_material();
  material.friction = 0.0;
  const SphereWallMaterial wall_material = sphere_testing::sphere_wall_material(0.0);
  const MaterialIndex m = system.add_material(material);
  for (const Vec3 normal : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
    system.add_wall(make_plane_wall({}, normal, wall_material));
    system.add_wall(make_plane_wall(side * Vec3{1, 1, 1}, -normal, wall_material));
  }
  Random random(11);
  // 4 x 4 x 4 spheres on a loose grid, thrown with random velocities of up to 0.5 m/s.
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) {
        const double radius = random.uniform(1.2e-4, 1.7e-4);
        system.add_sphere(
            {4e-4 + 5.5e-4 * i, 4e-4 + 5.5e-4 * j, 4e-4 + 5.5e-4 * k}, radius, m,
            {random.uniform(-0.5, 0.5), random.uniform(-0.5, 0.5), random.uniform(-0.5, 0.5)});
      }
    }
  }
  const double k_pair =
      series_stiffness(material.normal_stiffness_N_per_m, material.normal_stiffness_N_per_m);
  const double k_wall =
      series_stiffness(material.normal_stiffness_N_per_m, wall_material.normal_stiffness_N_per_m);
  // A tenth of the oscillation time of the stiffest, lightest contact.
  system.set_time_step(system.recommended_time_step_s(0.1));
  double initial = 0.0;
  double worst = 0.0;
  std::size_t contact_steps = 0;
  for (int s = 0; s < 30000; ++s) {
    // By id: a step's list rebuild may reorder the spheres.
    std::vector<Vec3> v_before(system.spheres().size());
    for (std::size_t i = 0; i < v_before.size(); ++i) {
      v_before[system.spheres().id[i]] = system.spheres().velocity_m_per_s[i];
    }
    const double potential = potential_energy(system, k_pair, k_wall, gravity);
    system.step();
    const SphereStore& p = system.spheres();
    double kinetic = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      kinetic += 0.5 * p.mass_kg[i] * norm2(0.5 * (v_before[p.id[i]] + p.velocity_m_per_s[i]));
    }
    const double energy = kinetic + potential;
    if (s == 0) initial = energy;
    worst = std::max(worst, std::abs(energy - initial));
    for (const double f : system.pair_contacts().normal_force_N) contact_steps += f > 0.0;
  }
  // Without friction no torque acts but rounding's (n x (-Fn n) is zero to rounding only):
  // the spins stay below 1e-6 rad/s, against v / r ~ 3e3 rad/s, and the energy is
  // translational.
  for (const Vec3 w : system.spheres().angular_velocity_rad_per_s) EXPECT_LT(norm(w), 1e-6);
  // Without dissipation the spheres stay a gas; they must have collided a lot (a collision
  // lasts ~30 steps).
  EXPECT_GT(contact_steps, 3000U) << contact_steps;
  // omega dt = 0.1 sqrt(2) at most: the leapfrog's energy error is of relative order
  // (omega dt)^2 / 8 ~ 2.5e-3 of the energy held in contacts, a fraction of the total.
  // 1e-3 of the total bounds it with margin (the same bound as in 2D; measured: the output).
  EXPECT_LT(worst / initial, 1e-3) << "worst relative energy error " << worst / initial;
  std::printf("worst relative energy error %.3g over %zu contact-steps\n", worst / initial,
              contact_steps);
}

}  // namespace
}  // namespace hgmf::dem
