// Spheres against walls of revolution (revolved_wall.hpp), and the ring loads a sector's
// wall forces stand for (sector_ring_loads.hpp).
//  - A sphere sliding and rolling on a revolved flat bottom, with a hoop and a radial
//    velocity, moves exactly as on the plane y = 0: the meridian geometry of a flat face is
//    the plane's, so the same contact law must give the same motion (friction and the
//    shear spring in 3D, the hoop direction included).
//  - A sphere striking the chamber's cylinder obliquely, along the hoop: the impulse is the
//    one on the plane tangent to the cylinder where it strikes, to within the angle the
//    sphere travels round the cylinder during the contact.
//  - A deforming (external) profile set from outside each step, rising at U, meets a sphere
//    resting out of its reach at the list build and throws it off at 2U (an undamped linear
//    contact with an immovable wall gives back all the approach speed): the lists follow the
//    profile's vertices.
//  - Rings of spheres resting on a revolved bottom in a quadrant: the ring loads sum to the
//    weight of the whole round bed the quadrant stands for (2 pi / Theta times its own), and
//    a uniform load per unit area gives a uniform pressure on each revolved segment.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "dem/spheres/sector_ring_loads.hpp"
#include "dem/spheres/sphere_system.hpp"
#include "verification/dem/sphere_test_material.hpp"

namespace hgmf::dem {
namespace {

constexpr double radius = 1.5e-4;

Wall polyline(const std::vector<Vec2>& vertices) {
  return make_polyline_wall(vertices, WallMaterial{});
}

struct Motion {
  Vec3 position, velocity, spin;
};

Motion slide(const bool revolved) {
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.gravity_m_per_s2 = {0.0, -9.81, 0.0};
  settings.damping = {0.0, 0.1, 0.1, true};
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  const SphereWallMaterial wall = sphere_testing::sphere_wall_material(0.3);
  if (revolved) {
    (void)system.add_revolved_wall(make_revolved_wall(polyline({{0.0, 0.0}, {0.02, 0.0}}), wall));
  } else {
    (void)system.add_wall(make_plane_wall({}, {0.0, 1.0, 0.0}, wall));
  }
  // At rho = 3 mm, phi = 0.9, coming down with a radial and a hoop velocity and a spin:
  // it slides, then rolls.
  const double phi = 0.9;
  const Vec3 e_rho{std::cos(phi), 0.0, std::sin(phi)};
  const Vec3 e_hoop{-std::sin(phi), 0.0, std::cos(phi)};
  system.add_sphere(3e-3 * e_rho + Vec3{0.0, radius + 2e-6, 0.0}, radius, m,
                    0.05 * e_rho + 0.2 * e_hoop + Vec3{0.0, -0.02, 0.0}, {30.0, 0.0, -50.0});
  system.step(20000);
  const SphereStore& s = system.spheres();
  return {s.position_m[0], s.velocity_m_per_s[0], s.angular_velocity_rad_per_s[0]};
}

void expect_near(const Vec3 a, const Vec3 b, const double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(SphereRevolvedWall, SlidingOnARevolvedFlatIsSlidingOnAPlane) {
  const Motion plane = slide(false);
  const Motion revolved = slide(true);
  // The geometry of the two is the same to rounding: the profile's closest point
  // a + t (b - a) is rho only to rounding, which tilts the normal by ~1e-15; 20,000 steps of
  // sliding and rolling grow that to 5e-13 of the spin (measured).  1e-11 of each quantity.
  expect_near(revolved.position, plane.position, 1e-11 * norm(plane.position));
  expect_near(revolved.velocity, plane.velocity, 1e-11 * norm(plane.velocity));
  expect_near(revolved.spin, plane.spin, 1e-11 * norm(plane.spin));
  // And it did slide along the hoop and roll: the test is not of a sphere at rest.
  EXPECT_GT(norm(plane.velocity), 0.05);
  EXPECT_GT(norm(plane.spin), 100.0);
}

Motion strike(const bool cylinder, const double phi) {
  const double mu = 0.1;
  const double chamber = 0.05;
  SphereSettings settings = sphere_testing::quiet_settings();
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  const SphereWallMaterial wall = sphere_testing::sphere_wall_material(mu);
  const Vec3 e_rho{std::cos(phi), 0.0, std::sin(phi)};
  const Vec3 e_hoop{-std::sin(phi), 0.0, std::cos(phi)};
  if (cylinder) {
    (void)system.add_revolved_wall(
        make_revolved_wall(polyline({{chamber, 0.0}, {chamber, 0.02}}), wall));
  } else {
    (void)system.add_wall(make_plane_wall(chamber * e_rho, -1.0 * e_rho, wall));
  }
  system.add_sphere((chamber - radius - 1e-9) * e_rho + Vec3{0.0, 0.01, 0.0}, radius, m,
                    0.1 * e_rho + 1.0 * e_hoop);
  const SphereMaterial material = sphere_testing::sphere_material();
  const double mass = sphere_mass_kg(material.density_kg_per_m3, radius);
  const double contact_time =
      pi * std::sqrt(mass / series_stiffness(material.normal_stiffness_N_per_m,
                                             wall.normal_stiffness_N_per_m));
  system.set_time_step(contact_time / 2000.0);
  system.step(2200);  // the contact, and just off the wall
  const SphereStore& s = system.spheres();
  return {s.position_m[0], s.velocity_m_per_s[0], s.angular_velocity_rad_per_s[0]};
}

TEST(SphereRevolvedWall, ObliqueImpactAlongTheHoopOfTheChamber) {
  const double phi = 0.6;
  const Motion flat = strike(false, phi);
  const Motion round = strike(true, phi);
  // The velocity change (-2 v_n radially, -2 mu v_n along the hoop: 0.2 and 0.02 m/s) on the
  // cylinder and on its tangent plane differ by the normal's turn during the contact,
  // (v_t t_c / R) = 5e-5 rad, times the normal impulse: 1e-5 m/s; 1e-4 bounds it.
  expect_near(round.velocity, flat.velocity, 1e-4);
  expect_near(round.spin, flat.spin, 1e-4 / radius);
  // It was a sliding impact with friction: the hoop speed dropped by about 2 mu v_n.
  const Vec3 e_hoop{-std::sin(phi), 0.0, std::cos(phi)};
  EXPECT_NEAR(dot(flat.velocity, e_hoop), 1.0 - 0.02, 1e-6);
}

TEST(SphereRevolvedWall, ARisingExternalProfileThrowsTheSphereOff) {
  SphereSettings settings = sphere_testing::quiet_settings();
  settings.neighbour_skin_m = 2e-6;
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  Wall sheet = polyline({{0.0, 0.0}, {2e-3, 0.0}, {4e-3, 0.0}});
  sheet.drive = WallDrive::external;
  const std::size_t w = system.add_revolved_wall(
      make_revolved_wall(sheet, sphere_testing::sphere_wall_material(0.3)));
  // At rho = 2.5 mm, phi = 1, fifteen skins above the profile.
  system.add_sphere({2.5e-3 * std::cos(1.0), radius + 3e-5, 2.5e-3 * std::sin(1.0)}, radius, m);
  const double rise = 0.5;
  const double dt = 0.01 * system.recommended_time_step_s(1.0);
  system.set_time_step(dt);
  const std::vector<Vec2> velocities(3, Vec2{0.0, rise});
  std::vector<Vec2> vertices = system.revolved_walls()[w].profile.vertices_m;
  const std::size_t builds_before = system.n_list_builds();
  for (int step = 0; step < 100000 && system.spheres().velocity_m_per_s[0].y < 1.5 * rise; ++step) {
    system.set_revolved_wall_vertices(w, vertices, velocities);
    system.step(1);
    for (Vec2& v : vertices) v.y += rise * dt;
  }
  for (int step = 0; step < 1000; ++step) {  // to the end of the contact
    system.set_revolved_wall_vertices(w, vertices, velocities);
    system.step(1);
    for (Vec2& v : vertices) v.y += rise * dt;
  }
  EXPECT_GT(system.n_list_builds(), builds_before + 5);
  const Vec3 v = system.spheres().velocity_m_per_s[0];
  // The contact lasts some 300 steps; the leapfrog's error on the rebound is of order
  // (omega dt)^2, 1e-4 here: 1e-3 bounds the speed.  No friction acts (no tangential slip).
  EXPECT_NEAR(v.y, 2.0 * rise, 1e-3 * 2.0 * rise);
  EXPECT_NEAR(std::hypot(v.x, v.z), 0.0, 1e-12);
  EXPECT_EQ(system.revolved_walls()[w].n_contacts, 0U);  // and has left it
}

TEST(SphereRevolvedWall, RingLoadsOfRestingRingsAreTheWeightOfTheRoundBed) {
  // A quadrant (Theta = pi/2), a flat bottom of four revolved segments of width h = 4 r.
  // Ring k (mid-radius (k + 1/2) h) holds 2k + 1 spheres, spread evenly in azimuth
  // (0.79 h apart, no pair touches): the quadrant's part of segment k has the area
  // (Theta/2) h^2 (2k + 1), so every segment carries one weight per (Theta/2) h^2.
  const double theta = 0.5 * pi;
  const double h = 4.0 * radius;
  SphereSettings settings = sphere_testing::quiet_settings();
  const double g = 9.81;
  settings.gravity_m_per_s2 = {0.0, -g, 0.0};
  settings.damping = {0.7, 0.3, 0.3, true};
  SphereSystem system(settings);
  const MaterialIndex m = system.add_material(sphere_testing::sphere_material());
  const std::vector<Vec2> bottom{{0.0, 0.0}, {h, 0.0}, {2 * h, 0.0}, {3 * h, 0.0}, {4 * h, 0.0}};
  (void)system.add_revolved_wall(
      make_revolved_wall(polyline(bottom), sphere_testing::sphere_wall_material(0.3)));
  std::size_t n_spheres = 0;
  for (int k = 0; k < 4; ++k) {
    const int n = 2 * k + 1;
    for (int j = 0; j < n; ++j) {
      const double phi = (j + 0.5) * theta / n;
      const double rho = (k + 0.5) * h;
      system.add_sphere({rho * std::cos(phi), radius + 1e-6, rho * std::sin(phi)}, radius, m);
      ++n_spheres;
    }
  }
  system.step(30000);  // falls 1 um and settles
  const RevolvedWall& wall = system.revolved_walls()[0];
  const double weight =
      sphere_mass_kg(sphere_testing::sphere_material().density_kg_per_m3, radius) * g;
  ASSERT_EQ(wall.n_contacts, n_spheres);
  const std::vector<RingLoad> rings = sector_ring_loads(wall.vertex_force, theta);
  double axial = 0.0;
  double radial = 0.0;
  double hoop = 0.0;
  for (const RingLoad& ring : rings) {
    axial += ring.axial_N;
    radial += ring.radial_N;
    hoop += ring.hoop_N;
  }
  // Settled, each contact carries its sphere's weight: the ring loads sum to the round
  // bed's weight, 4 x 16 spheres.  After 30,000 damped steps the residual acceleration is
  // at rounding level (measured: the sum off by 1.5e-16 of it, radial and hoop exactly 0);
  // 1e-12.
  const double round_bed_weight = 2.0 * pi / theta * static_cast<double>(n_spheres) * weight;
  EXPECT_NEAR(axial, -round_bed_weight, 1e-12 * round_bed_weight);
  EXPECT_NEAR(radial, 0.0, 1e-12 * round_bed_weight);
  EXPECT_NEAR(hoop, 0.0, 1e-12 * round_bed_weight);
  // Each segment's ring load over its revolved area pi (r_{k+1}^2 - r_k^2): one pressure,
  // the quadrant's own, a weight per (Theta/2) h^2.
  const double expected_pressure = weight / (0.5 * theta * h * h);
  for (std::size_t k = 0; k < 4; ++k) {
    const double area = pi * (bottom[k + 1].x * bottom[k + 1].x - bottom[k].x * bottom[k].x);
    const double pressure = -(2.0 * pi / theta) * wall.segment_force[k].axial_N / area;
    EXPECT_NEAR(pressure, expected_pressure, 1e-12 * expected_pressure) << "segment " << k;
  }
}

}  // namespace
}  // namespace hgmf::dem
